// Stage 7 — per-fragment operations: the depth test and the conversion of the
// colour to the framebuffer's unsigned normalised format (GL 4.6 §17.3, §2.3.5.2).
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

// glDepthFunc(GL_LESS), the default: the fragment passes if nearer than what is stored.
inline bool depthTestLess(uint32_t fragmentDepth24, uint32_t storedDepth24) { return fragmentDepth24 < storedDepth24; }

// Float to unorm8 (eq. 2.3): clamp to [0,1], round(c · 255) half to even;
// NaN and −0 give 0, +Inf gives 255 (REFERENCE.md, measured on llvmpipe).
uint8_t unorm8FromFloat(float c);
std::array<uint8_t, 4> unorm8FromColor(const glm::vec4& color);

}  // namespace pl
