// Stage 7 — per-fragment operations: the depth test and the conversion of the
// colour to the framebuffer's unsigned normalised format (GL 4.6 §17.3, §2.3.5.2).
// The conversions themselves (24-bit depth, unorm8 with llvmpipe's rounding) are
// in core/framebuffer_formats.h, shared with the GL engine's probe; the lane
// forms below give, lane by lane, exactly what those give.
#pragma once
#include <cstdint>
#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "framebuffer_formats.h"
#include "model/lanes.h"
#include "trace/trace.h"

namespace pl {

// glDepthFunc(GL_LESS), the default: the fragment passes if nearer than what is stored.
inline bool depthTestLess(uint32_t fragmentDepth24, uint32_t storedDepth24) { return fragmentDepth24 < storedDepth24; }

// Round half to even, lane by lane. rint rounds as nearbyint does (both follow
// the rounding mode, to nearest even by default); it may also raise the inexact
// flag, which nothing reads, and so compiles to one vector instruction.
inline IntLanes roundHalfEven(FloatLanes x) {
    return __builtin_convertvector(eachLane(x, [](float e) { return std::rint(e); }), IntLanes);
}

// depth24FromWindowZ, eight at once.
inline IntLanes depth24Lanes(FloatLanes zWindow) {
    // NaN fails the first test (and becomes 0).
    FloatLanes z = select(zWindow > 0.0f, select(zWindow < 1.0f, zWindow, splat<FloatLanes>(1.0f)), FloatLanes{});
    return roundHalfEven(z * float(kDepth24Max));
}

// unorm8FromFloat, eight at once.
inline IntLanes unorm8Lanes(FloatLanes c) {
    IntLanes scaled = roundHalfEven(c * 255.0f);
    return select(c > 0.0f, select(c >= 1.0f, IntLanes{} + 255, scaled), IntLanes{});
}

// fastRsqrt, eight at once: one rsqrtps (AVX), whose table is rsqrtss's.
inline FloatLanes fastRsqrtLanes(FloatLanes x) {
#if defined(__AVX__)
    return FloatLanes(_mm256_rsqrt_ps(__m256(x)));
#else
    return eachLane(x, [](float e) { return fastRsqrt(e); });
#endif
}

// srgb8FromLinear, eight at once, lane for lane the same bits (tests/srgb_lanes_test.cpp
// compares them on every float): both segments computed, the one c picks kept
// (llvmpipe's lp_build_linear_to_srgb selects the same way).
inline IntLanes srgb8Lanes(FloatLanes c) {
    const FloatLanes one = splat<FloatLanes>(1.0f);
    const FloatLanes x = select(c > 0.0f, select(c < 1.0f, c, one), FloatLanes{});  // NaN becomes 0
    const FloatLanes x05 = x * fastRsqrtLanes(x);  // NaN at x = 0, which takes the linear segment
    const FloatLanes x0375 = fastRsqrtLanes(fastRsqrtLanes(x05 * x));
    const FloatLanes curve = kSrgbA * x0375 + fmaOf(splat<FloatLanes>(kSrgbB), x05, splat<FloatLanes>(kSrgbK));
    const FloatLanes encoded = select(x <= kSrgbLinearEnd, x * kSrgbLinearScale, curve);
    const FloatLanes clamped =
        select(encoded > 0.0f, select(encoded < 255.0f, encoded, splat<FloatLanes>(255.0f)), FloatLanes{});
    return roundHalfEven(clamped);
}

// The colour one fragment leaves in the colour buffer (GL 4.6 §17.3.6–17.3.7),
// as llvmpipe computes it:
//   not blended: rgb by unorm8FromFloat, or srgb8FromLinear with sRGB output;
//                alpha by unorm8FromFloat;
//   blended, RGBA8: glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) in 8-bit
//                unorm arithmetic (blendUnorm8), alpha likewise;
//   blended, sRGB: in float, dst decoded first (§17.3.6.1, llvmpipe's
//                decode), result = src·α + dst·(1 − α) as fma(α, src − dst, dst),
//                then encoded.
// `dst` is the pixel's stored rgba8. With a record, every step is written to it.
std::array<uint8_t, 4> outputColor(const glm::vec4& fragColor, bool blend, bool srgb, const uint8_t* dst,
                                   OutputRecord* record = nullptr);

}  // namespace pl
