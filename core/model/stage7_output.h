// Stage 7 — per-fragment operations: the depth test and the conversion of the
// colour to the framebuffer's unsigned normalised format (GL 4.6 §17.3, §2.3.5.2).
// The conversions themselves (24-bit depth, unorm8 with llvmpipe's rounding) are
// in core/framebuffer_formats.h, shared with the GL engine's probe.
#pragma once
#include <cstdint>

#include "framebuffer_formats.h"

namespace pl {

// glDepthFunc(GL_LESS), the default: the fragment passes if nearer than what is stored.
inline bool depthTestLess(uint32_t fragmentDepth24, uint32_t storedDepth24) { return fragmentDepth24 < storedDepth24; }

}  // namespace pl
