// Stage 5 — interpolation of the vertex outputs at a fragment (GL 4.6 §14.6.1).
// With a, b, c the window-space barycentrics of the fragment centre and w the
// clip-space w of each vertex:
//   smooth (perspective-correct), eq. 14.9:
//       f = (a·f_a/w_a + b·f_b/w_b + c·f_c/w_c) / (a/w_a + b/w_b + c/w_c)
//   noperspective, and depth z_w, eq. 14.10:   f = a·f_a + b·f_b + c·f_c
//   flat: the provoking vertex's value (§13.6; last vertex by default).
// gl_FragCoord.w = 1/w_c is itself linear in window space (a/w_a + b/w_b + c/w_c).
#pragma once
#include <array>

#include <glm/glm.hpp>

#include "render_settings.h"
#include "trace/trace.h"

namespace pl {

struct InterpolatedFragment {
    VaryingValues varyings{};
    glm::vec3 baryPerspective{0.0f};  // a/w_a, b/w_b, c/w_c normalised to sum to 1
    float zWindow = 0.0f;             // clamped to the depth range, as llvmpipe does
    float invW = 0.0f;                // gl_FragCoord.w
};

// Index (0..2) within a rasterized triangle of its provoking vertex.
int provokingIndex(ProvokingVertex provoking);

InterpolatedFragment interpolateFragment(const std::array<ClippedVertex, 3>& v, const glm::dvec3& baryScreen,
                                         const RenderSettings& settings);

}  // namespace pl
