// Stage 7, the colour's way into the colour buffer: blending and the sRGB
// encoding (stage7_output.h). The depth test and the plain unorm8 store are
// inline in the header, eight lanes at a time.
#include "model/stage7_output.h"

#include <cmath>

namespace pl {

std::array<uint8_t, 4> outputColor(const glm::vec4& fragColor, bool blend, bool srgb, const uint8_t* dst,
                                   OutputRecord* record) {
    auto encode = [&](const glm::vec4& c) -> std::array<uint8_t, 4> {
        if (!srgb) return unorm8FromColor(c);
        return {srgb8FromLinear(c.r), srgb8FromLinear(c.g), srgb8FromLinear(c.b), unorm8FromFloat(c.a)};
    };
    std::array<uint8_t, 4> out{};
    glm::vec4 dstLinear(0.0f), result = fragColor;
    if (!blend) {
        out = encode(fragColor);
    } else if (!srgb) {
        // llvmpipe blends a unorm8 buffer in unorm8: the source is converted first.
        const std::array<uint8_t, 4> s = unorm8FromColor(fragColor);
        for (int c = 0; c < 4; ++c) {
            out[c] = blendUnorm8(s[c], s[3], dst[c]);
            dstLinear[c] = float(dst[c]) / 255.0f;
        }
        result = glm::vec4(out[0], out[1], out[2], out[3]) / 255.0f;
    } else {
        // §17.3.6.1: with sRGB encoding on, the destination's rgb is decoded to
        // linear before blending; alpha is stored linear.
        dstLinear = glm::vec4(linearFromSrgb8(dst[0]), linearFromSrgb8(dst[1]), linearFromSrgb8(dst[2]),
                              float(dst[3]) / 255.0f);
        // §17.3.6: for a fixed-point buffer, source, destination and factors
        // are clamped to [0, 1] before the blend equation.
        const glm::vec4 src = glm::clamp(fragColor, 0.0f, 1.0f);
        const float a = src.a;
        // As llvmpipe: lerp(dst, src, α) = fma(α, src − dst, dst) for the
        // complementary factors (lp_build_blend → lp_build_lerp).
        for (int c = 0; c < 4; ++c) result[c] = std::fma(a, src[c] - dstLinear[c], dstLinear[c]);
        out = encode(result);
    }
    if (record) {
        record->blended = blend;
        record->srgb = srgb;
        record->src = fragColor;
        for (int c = 0; c < 4; ++c) record->dst[c] = dst[c];
        record->dstLinear = dstLinear;
        record->result = result;
    }
    return out;
}

}  // namespace pl
