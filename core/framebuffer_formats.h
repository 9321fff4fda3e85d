// What a framebuffer stores, as llvmpipe stores it: the conversions both
// engines use (the model to write its frame, the GL engine to turn probed
// floats into the values the framebuffer got). GL 4.6 §2.3.5.2, §17.3.
#pragma once
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace pl {

constexpr uint32_t kDepth24Max = (1u << 24) - 1;  // 16777215: depth 1.0

// z_w ∈ [0,1] to a 24-bit depth value: round_half_even(float(z · (2^24 − 1))).
// The product is rounded to float first — llvmpipe matches this for every
// pixel; rounding the exact product matches only ~94% (REFERENCE.md, measured).
uint32_t depth24FromWindowZ(float zWindow);

// Float to unorm8 (eq. 2.3): clamp to [0,1], round(c · 255) half to even;
// NaN and −0 give 0, +Inf gives 255 (REFERENCE.md, measured on llvmpipe).
uint8_t unorm8FromFloat(float c);
std::array<uint8_t, 4> unorm8FromColor(const glm::vec4& color);

// sRGB output encoding (GL_FRAMEBUFFER_SRGB into GL_SRGB8_ALPHA8, GL 4.6
// §17.3.7 eq. 17.1), as llvmpipe computes it (Mesa, gallivm/lp_bld_format_srgb.c,
// lp_build_linear_to_srgb; docs/materials.md): c clamped to [0, 1], then
//   c ≤ 0.0031308:  c · (12.92·255)
//   otherwise:      a·c^0.375 + fma(b, c^0.5, k),  a = 0.675·1.0622·255,
//                   b = 0.325·1.0622·255, k = −0.062·255  (a rational fit to
//                   1.055·c^(1/2.4) − 0.055, scaled to 255)
// with c^0.5 = c·rsqrt(c), c^0.375 = rsqrt(rsqrt(c^0.5·c)) by the CPU's
// approximate rsqrt instruction (rsqrtps, as lp_build_fast_rsqrt), rounded
// half to even. Alpha is not encoded (unorm8FromFloat).
uint8_t srgb8FromLinear(float c);
// Its constants, as Mesa builds them (a double expression rounded to float),
// shared with the eight-lane form (stage7_output.h's srgb8Lanes).
constexpr float kSrgbA = float(double(0.675f) * 1.0622 * 255.0);
constexpr float kSrgbB = float(double(0.325f) * 1.0622 * 255.0);
constexpr float kSrgbK = float(double(-0.0620f) * 255.0);
constexpr float kSrgbLinearScale = 12.92f * 255.0f;
constexpr float kSrgbLinearEnd = 0.0031308f;  // c ≤ this: the linear segment
// 1/√x by the CPU's approximation (rsqrtss, about 12 bits: the table of the
// rsqrtps llvmpipe's lp_build_fast_rsqrt emits; one CPU gives both the same
// bits). Without SSE, exact.
float fastRsqrt(float x);
// The exact curve (eq. 17.1) in double, for tests and comparison.
double srgbFromLinearExact(double c);
// sRGB decode of a stored byte (eq. 8.14) for blending (§17.3.6.1: the
// destination is linearised before blending), by llvmpipe's approximation
// (lp_build_srgb_to_linear: linear up to 15, a cubic above).
float linearFromSrgb8(uint8_t s);

// glClear's colour as stored: with sRGB output the rgb is encoded too (GL 4.6
// §17.4.3 clears through §17.3.7); Mesa's clear packs it with the exact curve
// rounded (util_format_linear_to_srgb_8unorm), which black and white — the
// clear colours pipelens uses — give exactly.
std::array<uint8_t, 4> clearRgba8(const glm::vec4& color, bool srgb);

// Blending glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) into an RGBA8
// unorm framebuffer as llvmpipe does it, in 8-bit unorm arithmetic: src and α
// converted to unorm8 first, then src·α/255 + dst·(255 − α)/255, each product
// divided as (t + (t >> 8) + 128) >> 8 (lp_build_mul_norm), the sum saturated.
uint8_t blendUnorm8(uint8_t src, uint8_t srcAlpha, uint8_t dst);

}  // namespace pl
