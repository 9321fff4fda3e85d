#include "texture/sampler.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace pl {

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

// The two decodes for every code, made once from the functions above (the same
// values; a lookup instead of a cubic per channel per texel).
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

glm::vec4 decodeTexel(const Texture& texture, const TextureImage& image, int x, int y) {
    const uint8_t* t = image.texel(x, y);
    const DecodeTables& d = decodeTables();
    const std::array<float, 256>& rgb = texture.srgb ? d.srgb : d.unorm;
    return {rgb[t[0]], rgb[t[1]], rgb[t[2]], d.unorm[t[3]]};
}

// mirror(a) of §8.14.2, Table 8.20.
int mirror(int a) { return a >= 0 ? a : -(1 + a); }

// A texel index i (possibly outside [0, size)) wrapped by the mode (§8.14.2, Table 8.20).
int wrapIndex(TextureWrap wrap, int i, int size) {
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

// ⌊x⌋ as an int, for the coordinates of one level (bounded: the sampler's uv is
// held to ±2^20 first so the int cannot overflow).
int floorToInt(float x) { return int(std::floor(x)); }

constexpr float kMaxCoordinate = 1048576.0f;  // 2^20
float boundedCoordinate(float u) {
    if (!(u == u)) return 0.0f;  // NaN: llvmpipe's conversions give texel 0 as well (not measured)
    return std::clamp(u, -kMaxCoordinate, kMaxCoordinate);
}

// One level, nearest or linear (§8.14.2 eq. 8.10–8.11): u' = u·w, v' = v·h.
glm::vec4 filterLevel(const Texture& texture, int level, bool linear, glm::vec2 uv, float levelWeight,
                      std::vector<TexelRead>* texels) {
    const TextureImage& image = texture.levels[size_t(level)];
    const float u = boundedCoordinate(uv.x) * float(image.width);
    const float v = boundedCoordinate(uv.y) * float(image.height);
    const SamplerState& s = texture.sampler;
    if (!linear) {
        const int i = wrapIndex(s.wrapS, floorToInt(u), image.width);
        const int j = wrapIndex(s.wrapT, floorToInt(v), image.height);
        glm::vec4 value = decodeTexel(texture, image, i, j);
        if (texels) texels->push_back({level, i, j, levelWeight, value});
        return value;
    }
    const float us = u - 0.5f, vs = v - 0.5f;
    const float i0f = std::floor(us), j0f = std::floor(vs);
    const float a = us - i0f, b = vs - j0f;  // the weights of i1 and j1
    const int i0 = wrapIndex(s.wrapS, int(i0f), image.width), i1 = wrapIndex(s.wrapS, int(i0f) + 1, image.width);
    const int j0 = wrapIndex(s.wrapT, int(j0f), image.height), j1 = wrapIndex(s.wrapT, int(j0f) + 1, image.height);
    const glm::vec4 t00 = decodeTexel(texture, image, i0, j0), t10 = decodeTexel(texture, image, i1, j0);
    const glm::vec4 t01 = decodeTexel(texture, image, i0, j1), t11 = decodeTexel(texture, image, i1, j1);
    // lerp(w, v0, v1) = v0 + w·(v1 − v0), as gallivm's lp_build_lerp; s first.
    auto lerp = [](float w, glm::vec4 v0, glm::vec4 v1) { return v0 + w * (v1 - v0); };
    if (texels) {
        texels->push_back({level, i0, j0, levelWeight * (1.0f - a) * (1.0f - b), t00});
        texels->push_back({level, i1, j0, levelWeight * a * (1.0f - b), t10});
        texels->push_back({level, i0, j1, levelWeight * (1.0f - a) * b, t01});
        texels->push_back({level, i1, j1, levelWeight * a * b, t11});
    }
    return lerp(b, lerp(a, t00, t10), lerp(a, t01, t11));
}

bool minLinear(TextureFilter f) {
    return f == TextureFilter::Linear || f == TextureFilter::LinearMipmapNearest ||
           f == TextureFilter::LinearMipmapLinear;
}

glm::vec4 sample(const Texture& texture, glm::vec2 uv, const TextureLod& lod, std::vector<TexelRead>* texels) {
    const SamplerState& s = texture.sampler;
    if (lod.magnified) return filterLevel(texture, 0, s.magFilter == TextureFilter::Linear, uv, 1.0f, texels);
    const bool linear = minLinear(s.minFilter);
    if (lod.levelWeight == 0.0f) return filterLevel(texture, lod.level0, linear, uv, 1.0f, texels);
    const glm::vec4 c0 = filterLevel(texture, lod.level0, linear, uv, 1.0f - lod.levelWeight, texels);
    const glm::vec4 c1 = filterLevel(texture, lod.level1, linear, uv, lod.levelWeight, texels);
    return c0 + lod.levelWeight * (c1 - c0);
}

}  // namespace

TextureLod textureLod(const Texture& texture, const QuadUv& quad) {
    TextureLod lod;
    lod.dUvDx = quad.atRight - quad.atOrigin;
    lod.dUvDy = quad.atAbove - quad.atOrigin;
    const float w = float(texture.levels[0].width), h = float(texture.levels[0].height);
    const float dsdx = lod.dUvDx.x * w, dtdx = lod.dUvDx.y * h;
    const float dsdy = lod.dUvDy.x * w, dtdy = lod.dUvDy.y * h;
    lod.rhoSquared = std::max(dsdx * dsdx + dtdx * dtdx, dsdy * dsdy + dtdy * dtdy);
    const float rho2 = lod.rhoSquared;
    // A quad with no derivatives (ρ = 0) or NaN ones is magnified (not measured for NaN).
    const bool finite = std::isfinite(rho2) && rho2 > 0.0f;
    lod.lambda = finite ? 0.5f * fastLog2(rho2) : (std::isinf(rho2) ? 1000.0f : -1000.0f);
    lod.magnified = !(rho2 > 1.0f);  // λ > 0 ⇔ ρ² > 1
    const int lastLevel = int(texture.levels.size()) - 1;
    const TextureFilter minFilter = texture.sampler.minFilter;
    if (lod.magnified || !isMipmapped(minFilter)) return lod;
    if (minFilter == TextureFilter::NearestMipmapNearest || minFilter == TextureFilter::LinearMipmapNearest) {
        // e = ⌊log2 ρ²⌋, the binary exponent (frexp's mantissa is in [0.5, 1)).
        int e = 1000;
        if (!std::isinf(rho2)) {
            std::frexp(rho2, &e);
            e -= 1;
        }
        lod.level0 = lod.level1 = std::clamp((e + 1) >> 1, 0, lastLevel);
        return lod;
    }
    const float ipart = std::floor(lod.lambda);
    float fpart = lod.lambda - ipart;
    int level = int(std::clamp(ipart, -1.0f, float(lastLevel) + 1.0f));
    if (level < 0) level = 0, fpart = 0.0f;
    if (level >= lastLevel) level = lastLevel, fpart = 0.0f;
    lod.level0 = level;
    lod.level1 = std::min(level + 1, lastLevel);
    lod.levelWeight = fpart;
    return lod;
}

glm::vec4 sampleTexture(const Texture& texture, glm::vec2 uv, const QuadUv& quad) {
    return sample(texture, uv, textureLod(texture, quad), nullptr);
}

TextureSample sampleTextureTraced(const Texture& texture, glm::vec2 uv, const QuadUv& quad) {
    TextureSample out;
    out.lod = textureLod(texture, quad);
    out.color = sample(texture, uv, out.lod, &out.texels);
    return out;
}

}  // namespace pl
