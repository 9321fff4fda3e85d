// Stage 3 — the perspective divide and the viewport transform (GL 4.6 §13.8).
//   posNdc    = posClip.xyz / posClip.w
//   posWindow = (p_x/2 · x_d + o_x,  p_y/2 · y_d + o_y,  (f − n)/2 · z_d + (n + f)/2)
// and 1/w_c is kept: it becomes gl_FragCoord.w and weights smooth interpolation.
#pragma once
#include <glm/glm.hpp>

#include "render_settings.h"
#include "trace/trace.h"

namespace pl {

// The viewport as a scale and a translation: posWindow = posNdc · scale + translate.
struct Viewport {
    glm::vec3 scale{1.0f};
    glm::vec3 translate{0.0f};
};
Viewport makeViewport(const RenderSettings& settings);

struct WindowPosition {
    glm::vec3 posNdc;
    glm::vec3 posWindow;
    float invW;
};

// For vertices straight from the vertex shader. llvmpipe divides once
// (1/w by a true division), multiplies, and applies the viewport with a fused
// multiply-add, as its JIT code does.
WindowPosition windowFromClip(const glm::vec4& posClip, const Viewport& viewport);

// For vertices the clipper made. Mesa's clipper (C code, no FMA) computes
// x · (1/w) · scale + translate with separately rounded operations; the model
// does the same so the new vertices snap to the same subpixel.
WindowPosition windowFromClipForClippedVertex(const glm::vec4& posClip, const Viewport& viewport);

// False for a vertex at w = 0 inside every plane, i.e. (0,0,0,0): its divide
// gives NaN, and nothing can be drawn from it.
bool isFinite(const WindowPosition& w);

// Divide and viewport for a vertex of a (clipped) polygon, by the rule of
// whoever made it (the shader or the clipper); sets posWindow and invW and
// returns isFinite.
bool placeInWindow(ClippedVertex& cv, const Viewport& viewport);

}  // namespace pl
