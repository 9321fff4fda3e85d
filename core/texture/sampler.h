// The CPU sampler: texture(sampler2D, uv) in a fragment shader, GL 4.6 §8.14,
// with every choice made the way llvmpipe (Mesa 22.3 gallivm) makes it —
// measured through OSMesa and recorded with the evidence in docs/textures.md:
//   - derivatives per 2×2 quad (the pixels (x0, y0), (x0+1, y0), (x0, y0+1),
//     x0 and y0 even in window coordinates): one λ for the quad's four pixels;
//   - ρ² = max((∂s/∂x)² + (∂t/∂x)², (∂s/∂y)² + (∂t/∂y)²), s = u·w, t = v·h
//     (eq. 8.7–8.9 with the exact lengths, no approximation), in float;
//   - λ = ½·log2(ρ²) with log2 piecewise linear between powers of two
//     (gallivm's lp_build_fast_log2: ⌊log2 x⌋ − 1 + x/2^⌊log2 x⌋), no bias, no clamp;
//   - magnified when λ ≤ 0 (c = 0, §8.14.2), otherwise minified;
//   - *_MIPMAP_NEAREST: level ⌊(e + 1)/2⌋ with e the binary exponent of ρ²
//     (round(log2 ρ), exact); *_MIPMAP_LINEAR: levels ⌊λ⌋ and ⌊λ⌋+1 blended by
//     λ − ⌊λ⌋; both clamped to the chain (§8.14.3);
//   - sRGB texels decoded before filtering by gallivm's polynomial
//     (c ≤ 15: c/(12.6·255); else 0.3012x³ + 0.6935x² + 0.0030x + 0.0023, x = c/255),
//     not the exact curve (which differs by up to 1.2e-3);
//   - filtering in float: the lerps v0 + w·(v1 − v0), s first, then t, then levels.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "model/lanes.h"
#include "texture/texture.h"

namespace pl {

// A uv pair, the three uv of a quad and an rgba of any number type: float for
// one lookup, FloatLanes for eight fragments (one lane each, core/model/lanes.h).
template <class F>
struct UvOf {
    F u, v;
};
template <class F>
struct QuadOf {
    UvOf<F> atOrigin, atRight, atAbove;  // as QuadUv below
};
using UvLanes = UvOf<FloatLanes>;
using QuadUvLanes = QuadOf<FloatLanes>;
struct RgbaLanes {
    FloatLanes r, g, b, a;
};

// uv at the three pixels of a 2×2 quad that its derivatives come from.
struct QuadUv {
    glm::vec2 atOrigin{0.0f};  // (x0, y0)
    glm::vec2 atRight{0.0f};   // (x0 + 1, y0)
    glm::vec2 atAbove{0.0f};   // (x0, y0 + 1)
};

inline QuadOf<float> quadOf(const QuadUv& q) {
    return {{q.atOrigin.x, q.atOrigin.y}, {q.atRight.x, q.atRight.y}, {q.atAbove.x, q.atAbove.y}};
}

// The quad of fragment lane `lane` when eight lanes are two 2×2 quads (lanes
// 0–3 and 4–7, core/shader/shader_executor.h): uv at the quad's origin lane,
// the lane to its right (+1) and the one above it (+2). `uvAt(l)` gives lane l's uv.
template <class UvAt>
QuadUv quadUvOfLane(UvAt uvAt, int lane) {
    const int origin = lane & ~3;
    return QuadUv{uvAt(origin), uvAt(origin + 1), uvAt(origin + 2)};
}

// The level of detail a quad gets (§8.14.1), for the trace.
struct TextureLod {
    glm::vec2 dUvDx{0.0f}, dUvDy{0.0f};  // the quad's differences (ddx, ddy) in uv
    float rhoSquared = 0.0f;               // ρ², in texels of level 0
    float lambda = 0.0f;                   // λ (llvmpipe's log2)
    bool magnified = true;                 // λ ≤ 0: the magnification filter
    int level0 = 0, level1 = 0;            // the level(s) read
    float levelWeight = 0.0f;              // weight of level1 (0 unless *_MIPMAP_LINEAR between two)
};
TextureLod textureLod(const Texture& texture, const QuadUv& quad);

// One texel the filter read, with its weight in the result.
struct TexelRead {
    int level = 0, x = 0, y = 0;
    float weight = 0.0f;
    glm::vec4 value{0.0f};  // decoded (linear) rgba
};
struct TextureSample {
    TextureLod lod;
    glm::vec4 color{0.0f};        // the filtered result, linear rgba
    std::vector<TexelRead> texels;  // filled only when asked (the picked fragment)
};

// texture(sampler, uv) at one pixel of the quad (`quad` is its quad's).
glm::vec4 sampleTexture(const Texture& texture, glm::vec2 uv, const QuadUv& quad);
// The same, with the story: λ, levels, every texel and weight.
TextureSample sampleTextureTraced(const Texture& texture, glm::vec2 uv, const QuadUv& quad);
// Every level's texels decoded to linear float r, g, b, a (what fetching the
// byte texel gives, sRGB or not: the same bits), for the frame's eight-lane
// lookups: one 16-byte load a lane and a transpose instead of a byte load, the
// unpacking and the sRGB polynomial per texel (−45 instructions a texel read).
struct DecodedTexels {
    // level l: 4 floats a texel, rows as TextureImage; empty for a level past
    // kMaxDecodedLevelTexels, which is sampled from its bytes.
    std::vector<std::vector<float>> levels;
    // What they were made from: a Texture changed in place after (levels or srgb) no longer matches.
    bool srgb = false;
    std::vector<const uint8_t*> sources;
    std::vector<size_t> sizes;
};
// A level of up to this many texels (4 MiB of floats) is decoded. A larger one
// is read from its bytes, decoded as it is read: its floats, four times the
// bytes, are more than the caches hold, and the frame waited on them
// (pipelens_benchmarks model-1thread/gltf-MultiUVTest/1920x1080, a 1024² base
// colour, alternated: 13.2 and 13.4 ms with its level 0 decoded, 11.3 and 11.8
// from its bytes).
constexpr size_t kMaxDecodedLevelTexels = size_t(512) * 512;
// The texture's decoded copy, made once and kept in `texture.decodedSlot` (thread-safe);
// null when no level is small enough to decode. Valid while `texture` is unchanged.
std::shared_ptr<const DecodedTexels> decodedTexelsOf(const Texture& texture);

// Eight lookups at once, each lane with its own quad (λ, level and filter per
// lane): lane i is bit for bit sampleTexture of lane i's uv and quad. With
// `decoded` (decodedTexelsOf(texture)) texels are read from it: the same bits.
RgbaLanes sampleTexture(const Texture& texture, const UvLanes& uv, const QuadUvLanes& quad,
                        const DecodedTexels* decoded = nullptr);

// The decode llvmpipe applies to an sRGB-encoded 8-bit channel (see above), and
// to a linear one (c/255).
float linearFromSrgbLlvmpipe(uint8_t code);
float linearFromUnorm8(uint8_t code);
// gallivm's lp_build_fast_log2.
float fastLog2(float x);

}  // namespace pl
