#include "texture/sampler.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#ifdef __AVX__
#include <immintrin.h>
#endif

namespace pl {

// The sampler is written once, as templates on its number type F (as stages
// 5–7 are, core/model/lanes.h): float for one lookup (the trace, the shader
// interpreter, tests), FloatLanes for eight fragments of the frame at once.
// Per-lane choices (magnified or not, nearest or linear, which level) are lane
// masks and selects; every operation is the same IEEE float operation in each
// lane, so lane i is bit for bit the one-lookup result (tests/texture_lanes_test.cpp).

float linearFromSrgbLlvmpipe(uint8_t code) {
    // gallivm's lp_build_srgb_to_linear: a linear piece for the first 16 codes,
    // then a cubic in x = c/255, evaluated in float (Horner). Measured: every
    // code's result through GL_SRGB8_ALPHA8 within 6e-8 of this.
    const float c = float(code);
    if (c <= 15.0f) return c * (1.0f / (12.6f * 255.0f));
    const float x = c * (1.0f / 255.0f);
    return ((0.3012f * x + 0.6935f) * x + 0.0030f) * x + 0.0023f;
}

float linearFromUnorm8(uint8_t code) { return float(code) * (1.0f / 255.0f); }

float fastLog2(float x) {
    // log2 x ≈ e − 1 + x/2^e with e = ⌊log2 x⌋ (exact at powers of two, linear between).
    int e = 0;
    const float mantissa = std::frexp(x, &e);  // x = mantissa · 2^e, mantissa in [0.5, 1)
    // x/2^(e−1) = 2·mantissa in [1, 2): the exponent ⌊log2 x⌋ is e − 1.
    return float(e - 1) - 1.0f + 2.0f * mantissa;
}

namespace {

// ---- the number types: one lookup (float, int, bool) or eight (lanes) ----

template <class F>
using IntOf = std::conditional_t<isLanes<F>, IntLanes, int>;
using ::pl::select;  // lanes.h's, beside the one for indices
inline int select(bool mask, int a, int b) { return mask ? a : b; }
inline float toFloatOf(int i) { return float(i); }
inline FloatLanes toFloatOf(IntLanes i) { return __builtin_convertvector(i, FloatLanes); }
// int(x), truncating (cvttss2si / cvttps2dq: out of range gives INT_MIN in both).
inline int toIntOf(float x) { return int(x); }
inline IntLanes toIntOf(FloatLanes x) { return __builtin_convertvector(x, IntLanes); }
inline int bitsOf(float x) {
    int32_t bits;
    std::memcpy(&bits, &x, 4);
    return bits;
}
inline IntLanes bitsOf(FloatLanes x) { return __builtin_bit_cast(IntLanes, x); }
inline float floatFromBits(int bits) {
    float x;
    std::memcpy(&x, &bits, 4);
    return x;
}
inline FloatLanes floatFromBits(IntLanes bits) { return __builtin_bit_cast(FloatLanes, bits); }
// A uniform choice as a mask (bool for one lookup).
template <class F>
MaskOf<F> maskOf(bool b) {
    return b ? allLanes<F>() : !allLanes<F>();
}
// fn(i) for each lane: per-lane work with no lane form (integer modulo, loads).
template <class I, class Fn>
I eachIndex(I i, Fn fn) {
    if constexpr (std::is_same_v<I, int>) {
        return fn(0, i);
    } else {
        for (int lane = 0; lane < kLanes; ++lane) i[lane] = fn(lane, i[lane]);
        return i;
    }
}
// ⌊x⌋: one roundps for eight lanes (lanes.h's floorOf goes lane by lane, and
// GCC keeps it so: 8 extracts, roundss and inserts a floor, ~19 instructions a
// fragment in the sampler's three floors). The same value: floor is exact.
inline float floorLanes(float x) { return std::floor(x); }
inline FloatLanes floorLanes(FloatLanes x) {
#ifdef __AVX__
    return __builtin_bit_cast(FloatLanes, _mm256_floor_ps(__builtin_bit_cast(__m256, x)));
#else
    return floorOf(x);
#endif
}
// Whether any lane of a mask holds: one vptest (lanes.h's anyLane tests lane by
// lane; the sampler asks five to eight times a group).
inline bool anyLaneOf(bool mask) { return mask; }
inline bool anyLaneOf(IntLanes mask) {
#ifdef __AVX__
    const __m256i m = __builtin_bit_cast(__m256i, mask);
    return !_mm256_testz_si256(m, m);
#else
    return anyLane(mask);
#endif
}
inline int laneOf(int x, int) { return x; }
inline int laneOf(IntLanes x, int lane) { return x[lane]; }
// std::clamp and std::min on indices (lanes.h's clampOf and minOf are for float types).
template <class I>
I clampIndex(I i, I lo, I hi) {
    return select(i < lo, lo, select(hi < i, hi, i));
}
template <class I>
I minIndex(I a, I b) {
    return select(b < a, b, a);
}

// ---- sRGB and unorm8 decode ----

// The two decodes for every code, made once from the functions above (a lookup
// instead of a cubic per channel per texel, for one lookup at a time).
struct DecodeTables {
    std::array<float, 256> srgb{}, unorm{};
    DecodeTables() {
        for (int c = 0; c < 256; ++c) {
            srgb[size_t(c)] = linearFromSrgbLlvmpipe(uint8_t(c));
            unorm[size_t(c)] = linearFromUnorm8(uint8_t(c));
        }
    }
};
const DecodeTables& decodeTables() {
    static const DecodeTables tables;
    return tables;
}

// linearFromSrgbLlvmpipe on eight codes: the same float operations (a lane
// form is cheaper than eight table reads, which a vector cannot do at once).
FloatLanes srgbLanes(IntLanes code) {
    const FloatLanes c = toFloatOf(code);
    const FloatLanes x = c * (1.0f / 255.0f);
    const FloatLanes cubic = ((0.3012f * x + 0.6935f) * x + 0.0030f) * x + 0.0023f;
    return select(c <= 15.0f, c * (1.0f / (12.6f * 255.0f)), cubic);
}
FloatLanes unormLanes(IntLanes code) { return toFloatOf(code) * (1.0f / 255.0f); }

template <class F>
struct Rgba {
    F r, g, b, a;
};

// The level each lane reads, with its size. Eight lanes mostly read one level
// (λ changes slowly across a triangle): then its size and texels are looked up
// once, not lane by lane.
template <class F>
struct LevelOf {
    IntOf<F> index, width, height;
    const uint8_t* sharedTexels = nullptr;  // the level's texels when every lane reads it
    const float* sharedDecoded = nullptr;   // and their decoded copy, when there is one
};
template <class F>
LevelOf<F> levelOf(const Texture& texture, IntOf<F> index, const DecodedTexels* decoded) {
    LevelOf<F> l;
    l.index = index;
    const TextureImage& first = texture.levels[size_t(laneOf(index, 0))];
    if (!anyLaneOf(index != laneOf(index, 0))) {
        l.width = IntOf<F>{} + first.width;
        l.height = IntOf<F>{} + first.height;
        l.sharedTexels = first.rgba8.data();
        const std::vector<float>* copy = decoded ? &decoded->levels[size_t(laneOf(index, 0))] : nullptr;
        if (copy && !copy->empty()) l.sharedDecoded = copy->data();
        return l;
    }
    l.width = eachIndex(index, [&](int, int k) { return texture.levels[size_t(k)].width; });
    l.height = eachIndex(index, [&](int, int k) { return texture.levels[size_t(k)].height; });
    return l;
}

// Texel k of eight lanes from a decoded level (4 floats a texel): a lane's four
// channels are one 16-byte load, and eight such rows become the four channel
// vectors by a 4×4 transpose in each half.
Rgba<FloatLanes> fetchDecoded(const float* level, IntLanes k) {
#ifdef __AVX__
    auto row = [&](int lane) { return _mm_loadu_ps(level + size_t(uint32_t(k[lane])) * 4); };
    const __m256 t0 = _mm256_insertf128_ps(_mm256_castps128_ps256(row(0)), row(4), 1);  // lanes 0 | 4
    const __m256 t1 = _mm256_insertf128_ps(_mm256_castps128_ps256(row(1)), row(5), 1);
    const __m256 t2 = _mm256_insertf128_ps(_mm256_castps128_ps256(row(2)), row(6), 1);
    const __m256 t3 = _mm256_insertf128_ps(_mm256_castps128_ps256(row(3)), row(7), 1);
    const __m256 rg01 = _mm256_unpacklo_ps(t0, t1), ba01 = _mm256_unpackhi_ps(t0, t1);  // r0 r1 g0 g1 | r4 r5 g4 g5
    const __m256 rg23 = _mm256_unpacklo_ps(t2, t3), ba23 = _mm256_unpackhi_ps(t2, t3);
    auto lanes = [](__m256 x) { return __builtin_bit_cast(FloatLanes, x); };
    return {lanes(_mm256_shuffle_ps(rg01, rg23, 0x44)), lanes(_mm256_shuffle_ps(rg01, rg23, 0xEE)),
            lanes(_mm256_shuffle_ps(ba01, ba23, 0x44)), lanes(_mm256_shuffle_ps(ba01, ba23, 0xEE))};
#else
    Rgba<FloatLanes> c;
    for (int lane = 0; lane < kLanes; ++lane) {
        const float* t = level + size_t(uint32_t(k[lane])) * 4;
        c.r[lane] = t[0], c.g[lane] = t[1], c.b[lane] = t[2], c.a[lane] = t[3];
    }
    return c;
#endif
}

// Texels k and k + 1 of eight lanes from a decoded level: the two neighbours a
// bilinear lookup reads on one row when no lane wraps between them (i1 = i0 + 1),
// one 32-byte load a lane and an 8×8 transpose instead of two 16-byte loads and
// two 4×4 transposes (half the loads and lane extracts). The same floats.
struct TexelPair {
    Rgba<FloatLanes> left, right;
};
[[gnu::always_inline]] inline TexelPair fetchDecodedPair(const float* level, IntLanes k) {
#ifdef __AVX__
    auto row = [&](int lane) { return _mm256_loadu_ps(level + size_t(uint32_t(k[lane])) * 4); };
    // x_l = r g b a (texel k) | r g b a (texel k + 1) of lane l.
    const __m256 x0 = row(0), x1 = row(1), x2 = row(2), x3 = row(3), x4 = row(4), x5 = row(5), x6 = row(6), x7 = row(7);
    const __m256 rg01 = _mm256_unpacklo_ps(x0, x1), ba01 = _mm256_unpackhi_ps(x0, x1);  // r0 r1 g0 g1 | (k + 1)
    const __m256 rg23 = _mm256_unpacklo_ps(x2, x3), ba23 = _mm256_unpackhi_ps(x2, x3);
    const __m256 rg45 = _mm256_unpacklo_ps(x4, x5), ba45 = _mm256_unpackhi_ps(x4, x5);
    const __m256 rg67 = _mm256_unpacklo_ps(x6, x7), ba67 = _mm256_unpackhi_ps(x6, x7);
    // Lanes 0–3 of one channel for k in the low half, for k + 1 in the high half.
    const __m256 r03 = _mm256_shuffle_ps(rg01, rg23, 0x44), g03 = _mm256_shuffle_ps(rg01, rg23, 0xEE);
    const __m256 b03 = _mm256_shuffle_ps(ba01, ba23, 0x44), a03 = _mm256_shuffle_ps(ba01, ba23, 0xEE);
    const __m256 r47 = _mm256_shuffle_ps(rg45, rg67, 0x44), g47 = _mm256_shuffle_ps(rg45, rg67, 0xEE);
    const __m256 b47 = _mm256_shuffle_ps(ba45, ba67, 0x44), a47 = _mm256_shuffle_ps(ba45, ba67, 0xEE);
    auto low = [](__m256 a, __m256 b) { return __builtin_bit_cast(FloatLanes, _mm256_permute2f128_ps(a, b, 0x20)); };
    auto high = [](__m256 a, __m256 b) { return __builtin_bit_cast(FloatLanes, _mm256_permute2f128_ps(a, b, 0x31)); };
    return {{low(r03, r47), low(g03, g47), low(b03, b47), low(a03, a47)},
            {high(r03, r47), high(g03, g47), high(b03, b47), high(a03, a47)}};
#else
    return {fetchDecoded(level, k), fetchDecoded(level, k + 1)};
#endif
}

// Eight texel words (bytes r, g, b, a, r lowest) decoded: rgb through the sRGB
// polynomial when the texture is sRGB, alpha always c/255.
Rgba<FloatLanes> decodeTexelWords(IntLanes word, bool srgb) {
    const IntLanes r = word & 0xFF, g = (word >> 8) & 0xFF, b = (word >> 16) & 0xFF;
    const IntLanes a = (word >> 24) & 0xFF;
    if (srgb) return {srgbLanes(r), srgbLanes(g), srgbLanes(b), unormLanes(a)};
    return {unormLanes(r), unormLanes(g), unormLanes(b), unormLanes(a)};
}

// Texels k and k + 1 of eight lanes from a level's bytes, decoded as
// fetchTexel decodes them: one 8-byte load a lane for the two neighbours a
// bilinear row reads (no lane wrapping between them), for a level the decoded
// copy leaves out (kMaxDecodedLevelTexels).
[[gnu::always_inline]] inline TexelPair fetchBytePair(const uint8_t* texels, IntLanes k, bool srgb) {
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "texel words assume little-endian bytes");
    IntLanes left, right;
    for (int lane = 0; lane < kLanes; ++lane) {
        uint64_t two;
        std::memcpy(&two, texels + size_t(uint32_t(k[lane])) * 4, 8);
        left[lane] = int32_t(uint32_t(two));
        right[lane] = int32_t(uint32_t(two >> 32));
    }
    return {decodeTexelWords(left, srgb), decodeTexelWords(right, srgb)};
}

// Texel (i, j) of each lane's level, decoded: rgb through the sRGB polynomial
// when the texture is sRGB, alpha always c/255.
template <class F>
[[gnu::always_inline]] inline Rgba<F> fetchTexel(const Texture& texture, const LevelOf<F>& level, IntOf<F> i, IntOf<F> j) {
    if constexpr (isLanes<F>)
        if (level.sharedDecoded) return fetchDecoded(level.sharedDecoded, j * level.width + i);
    // One 32-bit load a lane: the texel's four bytes r, g, b, a (little-endian: r lowest).
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "texel words assume little-endian bytes");
    const IntOf<F> offset = (j * level.width + i) * 4;  // < 2^28: 8192 × 8192 texels at most
    const IntOf<F> word = eachIndex(offset, [&](int lane, int at) {
        const uint8_t* texels = level.sharedTexels;
        if (!texels) texels = texture.levels[size_t(laneOf(level.index, lane))].rgba8.data();
        int32_t w;
        std::memcpy(&w, texels + at, 4);
        return w;
    });
    if constexpr (isLanes<F>) {
        return decodeTexelWords(word, texture.srgb);
    } else {
        const int r = word & 0xFF, g = (word >> 8) & 0xFF, b = (word >> 16) & 0xFF, a = (word >> 24) & 0xFF;
        const DecodeTables& d = decodeTables();
        const std::array<float, 256>& rgb = texture.srgb ? d.srgb : d.unorm;
        return {rgb[size_t(r)], rgb[size_t(g)], rgb[size_t(b)], d.unorm[size_t(a)]};
    }
}

// ---- wrap modes (§8.14.2, Table 8.20) ----

// mirror(a) of Table 8.20.
int mirror(int a) { return a >= 0 ? a : -(1 + a); }

int wrapOne(TextureWrap wrap, int i, int size) {
    switch (wrap) {
    case TextureWrap::Repeat: {
        int m = i % size;
        return m < 0 ? m + size : m;
    }
    case TextureWrap::MirroredRepeat: {
        int m = i % (2 * size);
        if (m < 0) m += 2 * size;
        return (size - 1) - mirror(m - size);
    }
    case TextureWrap::ClampToEdge:
    default:
        return std::clamp(i, 0, size - 1);
    }
}

// A texel index i (possibly outside [0, size)) wrapped by the mode. With a
// power-of-two size REPEAT is i & (size − 1), the same number as i mod size
// (two's complement) without a division; CLAMP_TO_EDGE is a lane min/max.
template <class I>
[[gnu::always_inline]] inline I wrapIndex(TextureWrap wrap, I i, I size, bool powerOfTwo) {
    if (wrap == TextureWrap::Repeat && powerOfTwo) return i & (size - 1);
    if (wrap == TextureWrap::ClampToEdge) return clampIndex(i, I{} + 0, size - 1);
    if (wrap == TextureWrap::MirroredRepeat && powerOfTwo) {
        // wrapOne's mirror with i mod 2·size as i & (2·size − 1), in every lane at once.
        const I a = (i & (2 * size - 1)) - size;
        return (size - 1) - select(a >= 0, a, -(1 + a));
    }
    return eachIndex(i, [&](int lane, int x) { return wrapOne(wrap, x, laneOf(size, lane)); });
}

// ---- one level, nearest or linear (§8.14.2 eq. 8.10–8.11) ----

// The sampler's uv held to ±2^20 (NaN to 0: llvmpipe's conversions give texel 0
// as well, not measured) before it is scaled to texels.
constexpr float kMaxCoordinate = 1048576.0f;  // 2^20
template <class F>
F boundedCoordinate(F u) {
    return select(u == u, clampOf(u, splat<F>(-kMaxCoordinate), splat<F>(kMaxCoordinate)), splat<F>(0.0f));
}

template <class F>
Rgba<F> lerp(F w, const Rgba<F>& v0, const Rgba<F>& v1) {
    // v0 + w·(v1 − v0), as gallivm's lp_build_lerp.
    return {v0.r + w * (v1.r - v0.r), v0.g + w * (v1.g - v0.g), v0.b + w * (v1.b - v0.b), v0.a + w * (v1.a - v0.a)};
}
template <class M, class F>
Rgba<F> select(M mask, const Rgba<F>& a, const Rgba<F>& b) {
    return {select(mask, a.r, b.r), select(mask, a.g, b.g), select(mask, a.b, b.b), select(mask, a.a, b.a)};
}
glm::vec4 vec4Of(const Rgba<float>& c) { return {c.r, c.g, c.b, c.a}; }

// `levelWeight` is this level's share of the result, for the texels' weights in the trace.
template <class F>
Rgba<F> filterLevel(const Texture& texture, const DecodedTexels* decoded, IntOf<F> levelIndex, MaskOf<F> linear,
                    UvOf<F> uv, float levelWeight, std::vector<TexelRead>* texels) {
    const LevelOf<F> level = levelOf<F>(texture, levelIndex, decoded);
    const IntOf<F> width = level.width, height = level.height;
    const F u = boundedCoordinate(uv.u) * toFloatOf(width);
    const F v = boundedCoordinate(uv.v) * toFloatOf(height);
    const SamplerState& s = texture.sampler;
    // Every level of a power-of-two texture is a power of two (the chain halves it).
    const TextureImage& base = texture.levels[0];
    const bool pot = (base.width & (base.width - 1)) == 0 && (base.height & (base.height - 1)) == 0;
    Rgba<F> nearest{}, bilinear{};
    if (anyLaneOf(!linear)) {
        // ⌊u'⌋, ⌊v'⌋.
        const IntOf<F> i = wrapIndex(s.wrapS, toIntOf(floorLanes(u)), width, pot);
        const IntOf<F> j = wrapIndex(s.wrapT, toIntOf(floorLanes(v)), height, pot);
        nearest = fetchTexel<F>(texture, level, i, j);
        if constexpr (!isLanes<F>)
            if (texels) texels->push_back({levelIndex, i, j, levelWeight, vec4Of(nearest)});
    }
    if (anyLaneOf(linear)) {
        // The four texels around (u' − ½, v' − ½); a, b are the weights of i1 and j1.
        const F us = u - 0.5f, vs = v - 0.5f;
        const F i0f = floorLanes(us), j0f = floorLanes(vs);
        const F a = us - i0f, b = vs - j0f;
        const IntOf<F> i0 = wrapIndex(s.wrapS, toIntOf(i0f), width, pot);
        const IntOf<F> i1 = wrapIndex(s.wrapS, toIntOf(i0f) + 1, width, pot);
        const IntOf<F> j0 = wrapIndex(s.wrapT, toIntOf(j0f), height, pot);
        const IntOf<F> j1 = wrapIndex(s.wrapT, toIntOf(j0f) + 1, height, pot);
        if constexpr (isLanes<F>) {
            if (level.sharedDecoded && !anyLaneOf(i1 != i0 + 1)) {
                // Each row's two texels side by side in the decoded copy: one load a lane a row.
                const TexelPair p0 = fetchDecodedPair(level.sharedDecoded, j0 * width + i0);
                const TexelPair p1 = fetchDecodedPair(level.sharedDecoded, j1 * width + i0);
                bilinear = lerp(b, lerp(a, p0.left, p0.right), lerp(a, p1.left, p1.right));
                return select(linear, bilinear, nearest);
            }
            if (level.sharedTexels && !level.sharedDecoded && !anyLaneOf(i1 != i0 + 1)) {
                // The same from the level's bytes (a level too large to decode).
                const TexelPair p0 = fetchBytePair(level.sharedTexels, j0 * width + i0, texture.srgb);
                const TexelPair p1 = fetchBytePair(level.sharedTexels, j1 * width + i0, texture.srgb);
                bilinear = lerp(b, lerp(a, p0.left, p0.right), lerp(a, p1.left, p1.right));
                return select(linear, bilinear, nearest);
            }
        }
        // Row by row (s first, then t), so that eight lanes hold few texels at once.
        const Rgba<F> t00 = fetchTexel<F>(texture, level, i0, j0), t10 = fetchTexel<F>(texture, level, i1, j0);
        const Rgba<F> row0 = lerp(a, t00, t10);
        const Rgba<F> t01 = fetchTexel<F>(texture, level, i0, j1), t11 = fetchTexel<F>(texture, level, i1, j1);
        if constexpr (!isLanes<F>) {
            if (texels) {
                texels->push_back({levelIndex, i0, j0, levelWeight * (1.0f - a) * (1.0f - b), vec4Of(t00)});
                texels->push_back({levelIndex, i1, j0, levelWeight * a * (1.0f - b), vec4Of(t10)});
                texels->push_back({levelIndex, i0, j1, levelWeight * (1.0f - a) * b, vec4Of(t01)});
                texels->push_back({levelIndex, i1, j1, levelWeight * a * b, vec4Of(t11)});
            }
        }
        bilinear = lerp(b, row0, lerp(a, t01, t11));
    }
    return select(linear, bilinear, nearest);
}

bool minLinear(TextureFilter f) {
    return f == TextureFilter::Linear || f == TextureFilter::LinearMipmapNearest ||
           f == TextureFilter::LinearMipmapLinear;
}

// ---- level of detail (§8.14.1, §8.14.3) ----

template <class F>
struct Lod {
    F rhoSquared, lambda;
    MaskOf<F> magnified;
    IntOf<F> level0, level1;
    F levelWeight;
};

// fastLog2 of a positive finite x: ⌊log2 x⌋ and x/2^⌊log2 x⌋ from the float's
// bits (what frexp gives, a denormal scaled by 2^24 first), the same sum.
template <class F>
F fastLog2Positive(F x) {
    const MaskOf<F> denormal = x < std::numeric_limits<float>::min();
    const F scaled = select(denormal, x * 16777216.0f, x);  // 2^24: exact
    const IntOf<F> bits = bitsOf(scaled);
    const IntOf<F> e = ((bits >> 23) & 0xFF) - 127 - select(denormal, IntOf<F>{} + 24, IntOf<F>{});
    const F mantissa = floatFromBits((bits & 0x007FFFFF) | 0x3F800000);  // in [1, 2)
    return toFloatOf(e) - 1.0f + mantissa;
}

template <class F>
Lod<F> textureLodOf(const Texture& texture, const QuadOf<F>& quad) {
    Lod<F> lod;
    const F w = splat<F>(float(texture.levels[0].width)), h = splat<F>(float(texture.levels[0].height));
    const F dsdx = (quad.atRight.u - quad.atOrigin.u) * w, dtdx = (quad.atRight.v - quad.atOrigin.v) * h;
    const F dsdy = (quad.atAbove.u - quad.atOrigin.u) * w, dtdy = (quad.atAbove.v - quad.atOrigin.v) * h;
    const F rho2 = maxOf(dsdx * dsdx + dtdx * dtdx, dsdy * dsdy + dtdy * dtdy);
    lod.rhoSquared = rho2;
    // A quad with no derivatives (ρ = 0) or NaN ones is magnified (not measured for NaN).
    const F inf = splat<F>(std::numeric_limits<float>::infinity());
    const MaskOf<F> finite = rho2 > 0.0f && rho2 < inf;
    lod.lambda = select(finite, 0.5f * fastLog2Positive(select(finite, rho2, splat<F>(1.0f))),
                        select(rho2 == inf, splat<F>(1000.0f), splat<F>(-1000.0f)));
    lod.magnified = !(rho2 > 1.0f);  // λ > 0 ⇔ ρ² > 1
    lod.level0 = lod.level1 = IntOf<F>{};
    lod.levelWeight = splat<F>(0.0f);
    const int lastLevel = int(texture.levels.size()) - 1;
    const IntOf<F> last = IntOf<F>{} + lastLevel;
    const TextureFilter minFilter = texture.sampler.minFilter;
    if (!isMipmapped(minFilter) || !anyLaneOf(!lod.magnified)) return lod;
    const IntOf<F> zero = IntOf<F>{};
    if (minFilter == TextureFilter::NearestMipmapNearest || minFilter == TextureFilter::LinearMipmapNearest) {
        // e = ⌊log2 ρ²⌋, the binary exponent (ρ² > 1 here: a normal number, or ∞
        // whose exponent 128 is past any chain).
        const IntOf<F> e = ((bitsOf(rho2) >> 23) & 0xFF) - 127;
        const IntOf<F> level = select(lod.magnified, zero, clampIndex((e + 1) >> 1, zero, last));
        lod.level0 = lod.level1 = level;
        return lod;
    }
    // Levels ⌊λ⌋ and ⌊λ⌋ + 1, weight λ − ⌊λ⌋, clamped to the chain with the weight zeroed at the ends.
    const F ipart = floorLanes(lod.lambda);
    F fpart = lod.lambda - ipart;
    IntOf<F> level = toIntOf(clampOf(ipart, splat<F>(-1.0f), splat<F>(float(lastLevel) + 1.0f)));
    const MaskOf<F> below = level < 0;
    level = select(below, zero, level);
    fpart = select(below, splat<F>(0.0f), fpart);
    const MaskOf<F> beyond = level >= lastLevel;
    level = select(beyond, last, level);
    fpart = select(beyond, splat<F>(0.0f), fpart);
    lod.level0 = select(lod.magnified, zero, level);
    lod.level1 = select(lod.magnified, zero, minIndex(level + 1, last));
    lod.levelWeight = select(lod.magnified, splat<F>(0.0f), fpart);
    return lod;
}

// The filter(s) at the level(s) the quad chose: magnified lanes read level 0
// with the magnification filter, the others their level(s) with the
// minification filter, blended c0 + w·(c1 − c0) between two levels.
template <class F>
Rgba<F> sampleWith(const Texture& texture, const DecodedTexels* decoded, UvOf<F> uv, const Lod<F>& lod,
                   std::vector<TexelRead>* texels) {
    const SamplerState& s = texture.sampler;
    const MaskOf<F> magLinear = maskOf<F>(s.magFilter == TextureFilter::Linear);
    const MaskOf<F> minLinearMask = maskOf<F>(minLinear(s.minFilter));
    const MaskOf<F> linear = (lod.magnified && magLinear) || (!lod.magnified && minLinearMask);
    const MaskOf<F> twoLevels = lod.levelWeight != 0.0f;  // never magnified: the weight is 0 there
    // Each level's share of the result, for the trace's texel weights (one lookup).
    float w0 = 1.0f, w1 = 0.0f;
    if constexpr (!isLanes<F>)
        if (twoLevels) w0 = 1.0f - lod.levelWeight, w1 = lod.levelWeight;
    const Rgba<F> c0 = filterLevel<F>(texture, decoded, lod.level0, linear, uv, w0, texels);
    if (!anyLaneOf(twoLevels)) return c0;
    const Rgba<F> c1 = filterLevel<F>(texture, decoded, lod.level1, linear, uv, w1, texels);
    return select(twoLevels, lerp(lod.levelWeight, c0, c1), c0);
}

}  // namespace

TextureLod textureLod(const Texture& texture, const QuadUv& quad) {
    const Lod<float> l = textureLodOf<float>(texture, quadOf(quad));
    TextureLod lod;
    lod.dUvDx = quad.atRight - quad.atOrigin;
    lod.dUvDy = quad.atAbove - quad.atOrigin;
    lod.rhoSquared = l.rhoSquared;
    lod.lambda = l.lambda;
    lod.magnified = l.magnified;
    lod.level0 = l.level0;
    lod.level1 = l.level1;
    lod.levelWeight = l.levelWeight;
    return lod;
}

glm::vec4 sampleTexture(const Texture& texture, glm::vec2 uv, const QuadUv& quad) {
    return vec4Of(sampleWith<float>(texture, nullptr, {uv.x, uv.y}, textureLodOf<float>(texture, quadOf(quad)), nullptr));
}

TextureSample sampleTextureTraced(const Texture& texture, glm::vec2 uv, const QuadUv& quad) {
    TextureSample out;
    out.lod = textureLod(texture, quad);
    const Lod<float> lod = textureLodOf<float>(texture, quadOf(quad));
    out.color = vec4Of(sampleWith<float>(texture, nullptr, {uv.x, uv.y}, lod, &out.texels));
    return out;
}

RgbaLanes sampleTexture(const Texture& texture, const UvLanes& uv, const QuadUvLanes& quad,
                        const DecodedTexels* decoded) {
    const Rgba<FloatLanes> c =
        sampleWith<FloatLanes>(texture, decoded, uv, textureLodOf<FloatLanes>(texture, quad), nullptr);
    return {c.r, c.g, c.b, c.a};
}

namespace {
bool madeFrom(const DecodedTexels& d, const Texture& texture) {
    if (d.srgb != texture.srgb || d.sources.size() != texture.levels.size()) return false;
    for (size_t l = 0; l < texture.levels.size(); ++l)
        if (d.sources[l] != texture.levels[l].rgba8.data() || d.sizes[l] != texture.levels[l].rgba8.size()) return false;
    return true;
}
}  // namespace

std::shared_ptr<const DecodedTexels> decodedTexelsOf(const Texture& texture) {
    auto decodable = [](const TextureImage& level) { return level.rgba8.size() / 4 <= kMaxDecodedLevelTexels; };
    if (std::none_of(texture.levels.begin(), texture.levels.end(), decodable)) return nullptr;
    DecodedTexelsSlot& slot = texture.decodedSlot;
    const std::lock_guard<std::mutex> lock(slot.mutex);
    if (slot.decoded && madeFrom(*slot.decoded, texture)) return slot.decoded;
    // The one-lookup decode (the tables), which the lane decode equals bit for bit.
    const DecodeTables& tables = decodeTables();
    const std::array<float, 256>& rgb = texture.srgb ? tables.srgb : tables.unorm;
    auto d = std::make_shared<DecodedTexels>();
    d->srgb = texture.srgb;
    for (const TextureImage& level : texture.levels) {
        std::vector<float> out;
        if (decodable(level)) {
            out.resize(level.rgba8.size());
            for (size_t k = 0; k + 3 < level.rgba8.size(); k += 4) {
                out[k] = rgb[level.rgba8[k]];
                out[k + 1] = rgb[level.rgba8[k + 1]];
                out[k + 2] = rgb[level.rgba8[k + 2]];
                out[k + 3] = tables.unorm[level.rgba8[k + 3]];
            }
        }
        d->levels.push_back(std::move(out));
        d->sources.push_back(level.rgba8.data());
        d->sizes.push_back(level.rgba8.size());
    }
    slot.decoded = d;
    return d;
}

}  // namespace pl
