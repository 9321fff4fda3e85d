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

}  // namespace pl
