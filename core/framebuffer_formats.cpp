#include "framebuffer_formats.h"

#include <cmath>

#if defined(__SSE__)
#include <xmmintrin.h>
#endif

namespace pl {

uint32_t depth24FromWindowZ(float zWindow) {
    // Written so NaN fails the first test (and becomes 0).
    float z = zWindow > 0.0f ? (zWindow < 1.0f ? zWindow : 1.0f) : 0.0f;
    // std::nearbyint rounds half to even in the default rounding mode.
    return uint32_t(std::nearbyint(z * float(kDepth24Max)));
}

uint8_t unorm8FromFloat(float c) {
    if (!(c > 0.0f)) return 0;
    if (c >= 1.0f) return 255;
    return uint8_t(std::nearbyint(c * 255.0f));
}

std::array<uint8_t, 4> unorm8FromColor(const glm::vec4& color) {
    return {unorm8FromFloat(color.r), unorm8FromFloat(color.g), unorm8FromFloat(color.b), unorm8FromFloat(color.a)};
}

float fastRsqrt(float x) {
#if defined(__SSE__)
    return _mm_cvtss_f32(_mm_rsqrt_ss(_mm_set_ss(x)));
#else
    return 1.0f / std::sqrt(x);
#endif
}

uint8_t srgb8FromLinear(float c) {
    // lp_build_clamp: max(min(c, 1), 0); NaN becomes 0 here.
    const float x = c > 0.0f ? (c < 1.0f ? c : 1.0f) : 0.0f;
    float encoded;
    if (x <= kSrgbLinearEnd) {
        encoded = x * kSrgbLinearScale;
    } else {
        const float x05 = x * fastRsqrt(x);
        const float x0375 = fastRsqrt(fastRsqrt(x05 * x));
        encoded = kSrgbA * x0375 + std::fma(kSrgbB, x05, kSrgbK);  // lp_build_mad: llvm.fmuladd, fused with FMA
    }
    // lp_build_iround: cvtps2dq, half to even.
    return uint8_t(std::nearbyint(encoded > 0.0f ? (encoded < 255.0f ? encoded : 255.0f) : 0.0f));
}

double srgbFromLinearExact(double c) {
    c = c > 0.0 ? (c < 1.0 ? c : 1.0) : 0.0;
    return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

float linearFromSrgb8(uint8_t s) {
    // Mesa's lp_build_srgb_to_linear: s ≤ 15 is linear, s/(12.6·255); above, a
    // cubic in s (coefficients already divided by 255^k) evaluated as
    // lp_build_polynomial does, even and odd terms apart, each step a fused mad.
    const float x = float(s);
    if (x <= 15.0f) return x * (1.0f / (12.6f * 255.0f));
    const float c0 = 0.0023f, c1 = 0.0030f / 255.0f, c2 = 0.6935f / (255.0f * 255.0f),
                c3 = 0.3012f / (255.0f * 255.0f * 255.0f);
    const float x2 = x * x;
    const float odd = std::fma(x2, c3, c1);
    const float even = std::fma(x2, c2, c0);
    return std::fma(odd, x, even);
}

std::array<uint8_t, 4> clearRgba8(const glm::vec4& color, bool srgb) {
    std::array<uint8_t, 4> out = unorm8FromColor(color);
    if (srgb)
        for (int c = 0; c < 3; ++c) out[c] = uint8_t(std::nearbyint(255.0 * srgbFromLinearExact(color[c])));
    return out;
}

uint8_t blendUnorm8(uint8_t src, uint8_t srcAlpha, uint8_t dst) {
    // llvmpipe blends an 8-bit unorm buffer in 8-bit unorm arithmetic
    // (lp_bld_blend_aos.c): src·α + dst·(1 − α), each product x·y/255 by Jim
    // Blinn's geometric series with rounding, (t + (t >> 8) + 0x80) >> 8 with
    // t = x·y (lp_build_mul_norm), the sum saturated at 255. Measured: equal
    // to llvmpipe on a 256 × 64 grid (tests/materials_test.cpp).
    auto mul = [](uint32_t x, uint32_t y) {
        const uint32_t t = x * y;
        return (t + (t >> 8) + 0x80u) >> 8;
    };
    const uint32_t sum = mul(src, srcAlpha) + mul(dst, 255u - srcAlpha);
    return uint8_t(sum > 255 ? 255 : sum);
}

}  // namespace pl
