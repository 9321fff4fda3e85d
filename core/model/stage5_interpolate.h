// Stage 5 — interpolation of the vertex outputs at a fragment (GL 4.6 §14.6.1).
// With a, b, c the window-space barycentrics of the fragment centre and w the
// clip-space w of each vertex:
//   smooth (perspective-correct), eq. 14.9:
//       f = (a·f_a/w_a + b·f_b/w_b + c·f_c/w_c) / (a/w_a + b/w_b + c/w_c)
//   noperspective, eq. 14.10:   f = a·f_a + b·f_b + c·f_c
//   flat: the provoking vertex's value (§13.6; last vertex by default).
// Depth z_w is linear in window space too (eq. 14.10), but is taken from the
// plane equation llvmpipe fits at setup (stage 4's DepthPlane) and evaluated
// as its fragment shader does, so that every fragment's 24-bit depth, and so
// every depth-test verdict, is llvmpipe's own (docs/depth.md).
// gl_FragCoord.w = 1/w_c is itself linear in window space (a/w_a + b/w_b + c/w_c).
//
// The model can trade the per-pixel divide of eq. 14.9 for speed
// (RenderSettings::interpolation, REFERENCE.md "Perspective correction"):
//   Affine: smooth varyings weighted by a, b, c as if noperspective (eq. 14.10);
//   SpanSubdivided(N): eq. 14.9's weights at the span anchors — the centres of
//     pixels x0 = ⌊x/N⌋·N and x0 + N on the fragment's row, from the plane
//     equations even where an anchor lies outside the triangle — and linear in
//     between: weights(x) = (1 − t)·weights(x0) + t·weights(x0 + N), t = (x − x0)/N.
// and do the arithmetic in double (default) or float (RenderSettings::precision).
#pragma once
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "model/lanes.h"
#include "model/stage4_raster.h"
#include "render_settings.h"
#include "trace/trace.h"

namespace pl {

struct InterpolatedFragment {
    VaryingValues varyings{};
    glm::dvec3 baryScreen{0.0};       // a, b, c at the fragment centre (eq. 14.10)
    glm::vec3 baryPerspective{0.0f};  // the weights smooth varyings got: eq. 14.9's a/w_a, b/w_b, c/w_c
                                      // normalised to sum to 1, or the method's stand-in for them
    float zWindow = 0.0f;             // gl_FragCoord.z as llvmpipe's shader has it: at most 1 (the depth
                                      // test clamps it to [0, 1]: depth24FromWindowZ)
    float invW = 0.0f;                // gl_FragCoord.w
};

// What interpolation needs of one vertex of a rasterized triangle: a
// ClippedVertex without its clip-space history (posClip, clip weights), which
// the trace keeps and the fragments never read, nor its window position (the
// setup holds what depth needs of it). 64 bytes instead of 108: the frame holds
// one triple of these per triangle between setup and raster.
struct InterpolationVertex {
    float invW = 0.0f;     // 1/w_c
    VaryingValues varyings{};
};
using TriangleVertices = std::array<InterpolationVertex, 3>;
TriangleVertices interpolationVertices(const ClippedVertex& a, const ClippedVertex& b, const ClippedVertex& c);
inline TriangleVertices interpolationVertices(const std::array<ClippedVertex, 3>& v) {
    return interpolationVertices(v[0], v[1], v[2]);
}

// The three vertices' 1/w_c: all eq. 14.9's weights need of them.
using VertexInvW = std::array<float, 3>;

// Index (0..2) within a rasterized triangle of its provoking vertex.
int provokingIndex(ProvokingVertex provoking);

// At the given screen barycentrics. Honours Affine and the precision; a span
// needs to know the pixel, so SpanSubdivided is taken per pixel here. With no
// pixel there is no llvmpipe plane to evaluate: z_w is eq. 14.10's, held to at most 1.
InterpolatedFragment interpolateFragment(const std::array<ClippedVertex, 3>& v, const glm::dvec3& baryScreen,
                                         const RenderSettings& settings);

// Which varyings to interpolate: bit i for Varying i. The fragment shader reads
// only some — per-fragment shading never reads shadedColor, Gouraud reads only
// it — and the others are left 0 unless the trace is to show them.
constexpr uint32_t kAllVaryings = (1u << kVaryingCount) - 1;
uint32_t varyingsReadByFragmentShader(const RenderSettings& settings);

// At the centre of pixel (x, y) of a set-up triangle, by every method.
InterpolatedFragment interpolateFragment(const std::array<ClippedVertex, 3>& v, const TriangleSetup& setup, int x,
                                         int y, const RenderSettings& settings, uint32_t varyingMask = kAllVaryings);

InterpolatedFragment interpolateFragment(const TriangleVertices& v, const TriangleSetup& setup, int x, int y,
                                         const RenderSettings& settings, uint32_t varyingMask = kAllVaryings);

// z_w at pixel (x, y) (gl_FragCoord.z), bit for bit what interpolateFragment
// gives: an early depth test needs nothing else. The same whatever the
// interpolation method and precision: those are the study's, depth is llvmpipe's.
float windowDepthAt(const TriangleSetup& setup, int x, int y);

// Eight pixels of one triangle at once, one per lane (core/model/lanes.h), by
// the same code as one: lane i holds bit for bit what interpolateFragment gives
// for pixel (x[i], y[i]). Lanes past `count` repeat the last pixel.
using VaryingLanes = std::array<FloatLanes, kVaryingFloats>;
struct FragmentLanes {
    int count = 0;
    IntLanes x{}, y{};                 // GL window coordinates
    Vec3<DoubleLanes> baryScreen{};    // a, b, c (float-rounded values with Precision::Float)
    FloatLanes zWindow{};
    VaryingLanes varyings{};           // varyings[k]: component k in every lane
};
// z_w (windowDepthAt) in every lane: all the early depth test needs. Fills the
// lanes past `count` with the last pixel.
void interpolateDepthLanes(const TriangleSetup& setup, FragmentLanes& f);
// Then (after interpolateDepthLanes) the barycentrics (f.baryScreen) and the
// varyings in `varyingMask`.
void interpolateVaryingsLanes(const TriangleVertices& v, const TriangleSetup& setup, const RenderSettings& settings,
                              uint32_t varyingMask, FragmentLanes& f);

// One smooth vec2 varying (uv, at component `component` of the vertices'
// varyings) at eight pixels (x, y): bit for bit what interpolateVaryingsLanes
// gives there, for the texture's quad pixels (stage6_texture.cpp). With double
// precision and perspective-correct interpolation (the defaults) it is
// eq. 14.9 on four lanes at a time, which fit in registers (the eight-lane
// double form spills: 228 instructions a call against ~110); otherwise the
// general code. `scratch` is the general code's, only read at x and y.
void interpolateVec2Lanes(const TriangleVertices& v, const TriangleSetup& setup, const RenderSettings& settings,
                          int component, IntLanes x, IntLanes y, FloatLanes& outU, FloatLanes& outV,
                          FragmentLanes& scratch);

// Any number of varying slots, for a shader draw (core/model/shader_draw.cpp),
// whose varyings are a program's, not the lit shader's. Slots are listed by
// qualifier (an integer slot is flat: its bits are copied); the lists are made
// once per draw, so the per-fragment loops do not branch on the qualifier.
struct SlotsByQualifier {
    std::vector<int> smooth, noPerspective, flat;
};
// vertexSlots[i] points at vertex i's slots. Eight pixels at (x, y), in every
// lane (helper lanes too: their derivatives need them), by the same weights
// and blend as interpolateVaryingsLanes — lane i holds bit for bit what that
// gives for a slot with the same qualifier; out[k] for each listed slot k (the
// others are left as they are). invWOut gets gl_FragCoord.w (1/w, eq. 14.10).
void interpolateSlotsLanes(const VertexInvW& invW, const std::array<const float*, 3>& vertexSlots,
                           const SlotsByQualifier& slots, const TriangleSetup& setup, const RenderSettings& settings,
                           IntLanes x, IntLanes y, FloatLanes* out, FloatLanes& invWOut);
// windowDepthAt in every lane, for pixels (x, y).
FloatLanes windowDepthLanes(const TriangleSetup& setup, IntLanes x, IntLanes y);

}  // namespace pl
