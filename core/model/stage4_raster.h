// Stage 4 — rasterization: triangle setup and coverage (GL 4.6 §14.6).
//
// Setup, as llvmpipe does it (lp_setup_tri.c):
//   - window positions are snapped to a grid of 1/2^8 pixel (GL_SUBPIXEL_BITS = 8),
//     measured from the centre of pixel (0, 0):  X = round_half_even((x − 0.5) · 256),
//     so pixel centres are at integer multiples of 256 and edge ties are exact;
//     RenderSettings::subpixelBits picks another grid (4..16 bits) for the study;
//   - the signed area (eq. 14.8) and the facing come from the snapped positions;
//     zero area after snapping drops the triangle.
// Coverage: a pixel is covered when its centre is inside all three edges,
//   E_ab(p) = (X_b − X_a)(Y_p − Y_a) − (Y_b − Y_a)(X_p − X_a) > 0   (edges counter-clockwise)
// and a centre exactly on an edge (E = 0) belongs to the triangle only when
// that edge is a left edge or a bottom horizontal edge. This is the rule
// llvmpipe shows in GL window coordinates (y up), measured in REFERENCE.md and
// in tests/gl_fill_rule_test.cpp; it makes a shared edge's pixels belong to
// exactly one of its two triangles (§14.6.1).
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "model/lanes.h"
#include "render_settings.h"
#include "trace/trace.h"

namespace pl {

constexpr int kSubpixelBits = 8;  // llvmpipe's FIXED_ORDER, the default
constexpr int kMinSubpixelBits = 4;  // GL's minimum SUBPIXEL_BITS (§14.5)
constexpr int kMaxSubpixelBits = 16;  // 8192 px · 2^16 · 2^17 still fits the int64 edge products

// X = round_half_even((x − 0.5) · 2^bits): nearbyint rounds half to even in the
// default rounding mode.
int64_t snapToSubpixel(float windowCoord, int subpixelBits = kSubpixelBits);

// Depth as llvmpipe computes it (Mesa 22.3, measured bit for bit: docs/depth.md).
// Its setup (lp_state_setup.c) fits a plane to the three window positions, in
// float, every operation rounded on its own, relative to the first vertex p0 of
// its own vertex order (see llvmpipeSetupOrder):
//   dx01 = x0 − x1, dy01 = y0 − y1, dx20 = x2 − x0, dy20 = y2 − y0
//   ooa  = 1 / (dx01·dy20 − dy01·dx20)                  (one over twice the signed area)
//   dzdx = (z0 − z1)·(dy20·ooa) − (z2 − z0)·(dy01·ooa)
//   dzdy = (z2 − z0)·(dx01·ooa) − (z0 − z1)·(dx20·ooa)
//   a0   = z0 − (dzdx·(x0 − ½) + dzdy·(y0 − ½))          (z at the centre of pixel (0, 0))
// and its fragment shader (lp_bld_interp.c) evaluates it from the pixel's
// integer coordinates with two fused multiply-adds (llvm.fmuladd, fused on a
// CPU with FMA): z = fma(dzdy, y, fma(dzdx, x, a0)).
struct DepthPlane {
    float a0 = 0.0f;    // z at the centre of pixel (0, 0)
    float dzdx = 0.0f;  // per pixel to the right
    float dzdy = 0.0f;  // per pixel up
};
DepthPlane llvmpipeDepthPlane(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2);

// The order llvmpipe's setup takes a triangle's vertices in (lp_setup_tri.c):
// as given when it runs clockwise in GL window coordinates (y up: its own
// "counter-clockwise"), otherwise with two swapped so that it does — v1 and v0
// with the last-vertex convention, v2 and v1 with the first. The plane's
// rounding depends on which vertex is p0 and on the order of the other two.
std::array<int, 3> llvmpipeSetupOrder(bool counterClockwise, ProvokingVertex provoking);

struct TriangleSetup {
    std::array<glm::dvec2, 3> posWindowXY{};           // unsnapped, for barycentrics
    std::array<std::array<int64_t, 2>, 3> snapped{};  // as in PrimitiveRecord
    int subpixelBits = kSubpixelBits;                 // the grid snapped to: 1/2^bits px
    int64_t doubleArea = 0;                           // snapped, signed (eq. 14.8 × 2)
    bool frontFacing = true;                          // CCW in window space is front (glFrontFace's default)
    PrimitiveFate fate = PrimitiveFate::Rasterized;
    // Coverage, with the vertices reordered counter-clockwise:
    std::array<int, 3> ccw{0, 1, 2};
    std::array<int64_t, 3> edgeBias{};  // 1 where a centre on the edge counts (left/bottom)
    int xMin = 0, xMax = -1, yMin = 0, yMax = -1;    // pixel bounds, inclusive
    double invDoubleAreaWindow = 0.0;                 // 1 / (2 · area) from unsnapped positions
    DepthPlane depthPlane{};                          // z_w over the window, as llvmpipe fits it
};

// Snap, measure, decide facing and culling; fills the bounds clamped to the frame.
// frontFaceCcw is glFrontFace: GL_CCW (the default) or GL_CW. It decides which
// side is front (culling, gl_FrontFacing) and nothing else: coverage and the
// depth plane's vertex order follow the winding alone. meshCull is a mesh's own
// cull mode (Mesh::cull, a glTF material's doubleSided), else settings.cull.
TriangleSetup setupTriangle(const std::array<glm::vec3, 3>& posWindow, const RenderSettings& settings,
                            bool frontFaceCcw = true, std::optional<CullMode> meshCull = std::nullopt);
// setupTriangle in its two halves, for a caller that drops a triangle covering
// no pixel centre (coversAnyPixel) before paying for the second:
//   setupCoverage: snapping, area, facing, culling, bounds, the edges' fill-rule bias;
//   setupInterpolation: the barycentrics' positions and 1/(2·area), the depth plane (of a
//   triangle with pixels in its bounds; nothing for any other).
TriangleSetup setupCoverage(const std::array<glm::vec3, 3>& posWindow, const RenderSettings& settings,
                            bool frontFaceCcw = true, std::optional<CullMode> meshCull = std::nullopt);
void setupInterpolation(TriangleSetup& setup, const std::array<glm::vec3, 3>& posWindow, const RenderSettings& settings);
// setupCoverage from positions already snapped (snapToSubpixel of each window
// coordinate with subpixelBitsOf(settings)): coverage needs nothing else, and a
// mesh's vertex, shared by several triangles, need be snapped once.
TriangleSetup setupCoverage(const std::array<std::array<int64_t, 2>, 3>& snapped, const RenderSettings& settings,
                            bool frontFaceCcw = true, std::optional<CullMode> meshCull = std::nullopt);
// setupCoverage's first part on its own: the snapped area, facing, culling and
// the pixel bounds, all that decides whether a triangle can cover a pixel. Most
// triangles of a fine mesh stop here (culled, or no pixel centre in their
// bounds), and need no TriangleSetup.
struct CoverageBounds {
    int64_t doubleArea = 0;
    bool frontFacing = true;
    PrimitiveFate fate = PrimitiveFate::Rasterized;
    int xMin = 0, xMax = -1, yMin = 0, yMax = -1;  // inclusive, clamped to the frame (set when Rasterized)
    bool holdsNoPixel() const { return fate != PrimitiveFate::Rasterized || xMin > xMax || yMin > yMax; }
};
CoverageBounds coverageBounds(const std::array<std::array<int64_t, 2>, 3>& snapped, const RenderSettings& settings,
                              bool frontFaceCcw = true, std::optional<CullMode> meshCull = std::nullopt);
// setupCoverage after coverageBounds: the rest (edge order and fill-rule bias).
TriangleSetup setupCoverage(const CoverageBounds& bounds, const std::array<std::array<int64_t, 2>, 3>& snapped,
                            const RenderSettings& settings);
// The grid setup snaps to: settings.subpixelBits within GL's and the int64 edge products' limits.
int subpixelBitsOf(const RenderSettings& settings);

// Window-space (screen) barycentrics of a point p: the a, b, c of eq. 14.9/14.10,
// from the unsnapped positions. Each weight is the area of the sub-triangle
// opposite its vertex. T is double (the default) or float (every operation
// rounded to float, as a GPU's setup would: RenderSettings::precision), for one
// point or for eight (DoubleLanes, FloatLanes: core/model/lanes.h).
template <class T>
Vec3<T> screenBarycentricsAt(const TriangleSetup& s, T px, T py) {
    using E = typename ElementOf<T>::type;
    T dx[3], dy[3];
    for (int i = 0; i < 3; ++i) {
        dx[i] = splat<T>(E(s.posWindowXY[i].x)) - px;
        dy[i] = splat<T>(E(s.posWindowXY[i].y)) - py;
    }
    auto cross = [&](int a, int b) { return dx[a] * dy[b] - dy[a] * dx[b]; };
    const T invDoubleArea = splat<T>(E(s.invDoubleAreaWindow));
    return {cross(1, 2) * invDoubleArea, cross(2, 0) * invDoubleArea, cross(0, 1) * invDoubleArea};
}

// At the centre of pixel (x, y): pixel centres are at half-integers (GL 4.6,
// chapter 14). One pixel (I = int) or eight (I = IntLanes, T = DoubleLanes or FloatLanes).
template <class T, class I>
Vec3<T> screenBarycentricsAtPixel(const TriangleSetup& s, I x, I y) {
    using E = typename ElementOf<T>::type;
    if constexpr (isLanes<T>) {
        const T half = splat<T>(E(0.5));
        return screenBarycentricsAt(s, __builtin_convertvector(x, T) + half, __builtin_convertvector(y, T) + half);
    } else {
        return screenBarycentricsAt(s, E(x) + E(0.5), E(y) + E(0.5));
    }
}
glm::dvec3 screenBarycentrics(const TriangleSetup& setup, int x, int y);
glm::vec3 screenBarycentricsFloat(const TriangleSetup& setup, int x, int y);

// A rectangle of pixels, inclusive: a tile of the frame, or the whole frame.
struct PixelRect {
    int xMin, yMin, xMax, yMax;
};

// The three edge functions at the centre of pixel (x0, y0), and how they step:
// +stepX per pixel right, +stepY per row up. Edge k runs from vertex ccw[k] to
// ccw[(k+1)%3]; E includes the fill rule's bias, so "covered" is E > 0 on all three.
struct EdgeWalk {
    int64_t rowStart[3], stepX[3], stepY[3];

    EdgeWalk(const TriangleSetup& setup, int x0, int y0) {
        const int64_t step = int64_t(1) << setup.subpixelBits;  // one pixel in subpixels
        for (int k = 0; k < 3; ++k) {
            const auto& a = setup.snapped[setup.ccw[k]];
            const auto& b = setup.snapped[setup.ccw[(k + 1) % 3]];
            int64_t dx = b[0] - a[0], dy = b[1] - a[1];
            int64_t px = int64_t(x0) * step, py = int64_t(y0) * step;
            rowStart[k] = dx * (py - a[1]) - dy * (px - a[0]) + setup.edgeBias[k];
            stepX[k] = -dy * step;
            stepY[k] = dx * step;
        }
    }
    // A triangle is convex, so a row's covered pixels are one run. An edge
    // whose value grows to the right (stepX > 0) says where the run can
    // start: E(x0 + n) = rowStart + n·stepX > 0 first at n = ⌊−rowStart/stepX⌋ + 1.
    // From there every such edge stays positive; the run ends at the first
    // pixel another edge excludes. At most `pixels` (the row's width).
    int64_t runStart(int64_t pixels) const {
        int64_t skip = 0;
        for (int k = 0; k < 3; ++k)
            if (stepX[k] > 0 && rowStart[k] <= 0) skip = std::max(skip, -rowStart[k] / stepX[k] + 1);
        return std::min(skip, pixels);
    }
    // Where the run ends, one past its last pixel: an edge whose value falls to
    // the right (stepX < 0) stays positive while n·(−stepX) < rowStart, that is
    // up to n = ⌊(rowStart − 1)/(−stepX)⌋ (none if rowStart ≤ 0); an edge
    // constant along the row (stepX = 0) leaves the whole row in or out.
    // At most `pixels`; at or before runStart when the row holds no pixel.
    int64_t runEnd(int64_t pixels) const {
        int64_t end = pixels;
        for (int k = 0; k < 3; ++k) {
            if (stepX[k] > 0) continue;
            if (rowStart[k] <= 0) return 0;
            if (stepX[k] < 0) end = std::min(end, (rowStart[k] - 1) / -stepX[k] + 1);
        }
        return end;
    }
    void nextRow() {
        for (int k = 0; k < 3; ++k) rowStart[k] += stepY[k];
    }
};

// Spans up to this many pixels wide are walked pixel by pixel: a 64-bit
// division for the run's start (EdgeWalk::runStart) costs more than testing them.
constexpr int kNarrowSpan = 4;

// Visit every covered run of pixels inside `rect`, rows bottom to top:
// visitSpan(y, xBegin, xEnd) for the pixels xBegin..xEnd (inclusive, never
// empty) of row y whose centres the fill rule gives this triangle. The edge
// functions are exact integers, so a pixel's coverage does not depend on which
// rectangle (tile) it was visited from. A caller that shades pixels in groups
// (the engine's eight lanes) takes a run at a time rather than pixel by pixel.
template <class VisitSpan>
void rasterizeTriangleSpans(const TriangleSetup& setup, const PixelRect& rect, VisitSpan&& visitSpan) {
    const int x0 = std::max(setup.xMin, rect.xMin), x1 = std::min(setup.xMax, rect.xMax);
    const int y0 = std::max(setup.yMin, rect.yMin), y1 = std::min(setup.yMax, rect.yMax);
    if (setup.fate != PrimitiveFate::Rasterized || x0 > x1 || y0 > y1) return;
    EdgeWalk edges(setup, x0, y0);
    const int64_t width = int64_t(x1 - x0) + 1;
    if (width <= kNarrowSpan) {
        // A narrow span (most triangles of a fine mesh): test its few pixels in
        // turn rather than divide for the run's ends; the run is the same.
        for (int y = y0; y <= y1; ++y, edges.nextRow()) {
            int64_t e0 = edges.rowStart[0], e1 = edges.rowStart[1], e2 = edges.rowStart[2];
            int first = -1, last = -1;
            for (int x = x0; x <= x1; ++x) {
                if ((e0 > 0) & (e1 > 0) & (e2 > 0)) {
                    if (first < 0) first = x;
                    last = x;
                } else if (first >= 0) {
                    break;
                }
                e0 += edges.stepX[0]; e1 += edges.stepX[1]; e2 += edges.stepX[2];
            }
            if (first >= 0) visitSpan(y, first, last);
        }
        return;
    }
    for (int y = y0; y <= y1; ++y, edges.nextRow()) {
        const int64_t begin = edges.runStart(width), end = edges.runEnd(width);
        if (begin < end) visitSpan(y, x0 + int(begin), x0 + int(end) - 1);
    }
}

// Visit every covered pixel inside `rect`, rows bottom to top, left to right:
// visit(x, y) for each pixel whose centre the fill rule gives this triangle.
template <class Visit>
void rasterizeTriangle(const TriangleSetup& setup, const PixelRect& rect, Visit&& visit) {
    rasterizeTriangleSpans(setup, rect, [&](int y, int xBegin, int xEnd) {
        for (int x = xBegin; x <= xEnd; ++x) visit(x, y);
    });
}

// Whether the fill rule gives the triangle any pixel centre at all: a row's run
// is covered iff its first pixel is, so one pixel per row decides. A triangle
// smaller than a pixel usually covers none (1M triangles at 1280×720: most of
// those whose bounds hold a centre), and is not worth keeping for the tiles.
inline bool coversAnyPixel(const TriangleSetup& setup) {
    if (setup.fate != PrimitiveFate::Rasterized || setup.xMin > setup.xMax || setup.yMin > setup.yMax) return false;
    EdgeWalk edges(setup, setup.xMin, setup.yMin);
    const int64_t width = int64_t(setup.xMax - setup.xMin) + 1;
    if (width <= kNarrowSpan) {
        // As rasterizeTriangle: a few pixels a row are tested in turn, not divided for.
        for (int y = setup.yMin; y <= setup.yMax; ++y, edges.nextRow()) {
            int64_t e0 = edges.rowStart[0], e1 = edges.rowStart[1], e2 = edges.rowStart[2];
            for (int64_t n = 0; n < width; ++n) {
                if ((e0 > 0) & (e1 > 0) & (e2 > 0)) return true;
                e0 += edges.stepX[0]; e1 += edges.stepX[1]; e2 += edges.stepX[2];
            }
        }
        return false;
    }
    for (int y = setup.yMin; y <= setup.yMax; ++y, edges.nextRow()) {
        const int64_t skip = edges.runStart(width);
        if (skip < width && edges.rowStart[0] + skip * edges.stepX[0] > 0 &&
            edges.rowStart[1] + skip * edges.stepX[1] > 0 && edges.rowStart[2] + skip * edges.stepX[2] > 0)
            return true;
    }
    return false;
}

// Every covered pixel of the triangle (its bounds are already clamped to the frame).
template <class Visit>
void rasterizeTriangle(const TriangleSetup& setup, Visit&& visit) {
    rasterizeTriangle(setup, PixelRect{setup.xMin, setup.yMin, setup.xMax, setup.yMax}, visit);
}

}  // namespace pl
