// Internal to stage 5 (stage5_interpolate.cpp, stage5_slots.cpp): the weights
// of eq. 14.9 and 14.10 and of the study's methods, and the blend of one
// component, and llvmpipe's depth at a pixel, shared by the engine's varyings (the lit shader's 15 floats) and a
// shader draw's slots. In an unnamed namespace, so each of the two files gets
// its own internal copy and inlines as it did when they were its own: with the
// shader draw's code in the same file, GCC inlined less into the engine's lane
// loop and the depth lanes (callgrind, one thread, checker-plane 1280×720:
// 73.3 M instructions a frame against 71.1 M before; split, 71.1 M again).
#pragma once
#include <algorithm>
#include <array>

#include "model/lanes.h"
#include "model/stage4_raster.h"
#include "model/stage5_interpolate.h"

namespace pl {
namespace {

// T is the arithmetic of the study's precision setting, double or float, for one
// fragment, or DoubleLanes / FloatLanes for eight (core/model/lanes.h).
template <class T>
using E = typename ElementOf<T>::type;

// A per-triangle value (a vertex's 1/w or a varying) in every lane.
template <class T>
T uniform(float x) {
    return splat<T>(E<T>(x));
}

// gl_FragCoord.w = 1/w, linear in window space: a/w_a + b/w_b + c/w_c.
// A triangle's three 1/w_c: the engine's TriangleVertices or a shader draw's
// VertexInvW. The code below is templated on which, so that the engine's path
// reads them where they are, as it did before shader draws.
inline float vertexInvW(const TriangleVertices& v, int i) { return v[i].invW; }
inline float vertexInvW(const VertexInvW& v, int i) { return v[i]; }

template <class T, class V>
T invWAt(const V& v, const Vec3<T>& bary) {
    return bary.x * uniform<T>(vertexInvW(v, 0)) + bary.y * uniform<T>(vertexInvW(v, 1)) +
           bary.z * uniform<T>(vertexInvW(v, 2));
}

// Eq. 14.9's weights: (a/w_a, b/w_b, c/w_c) over their sum, which is 1/w at the point.
template <class T, class V>
Vec3<T> perspectiveWeights(const V& v, const Vec3<T>& bary, T invW) {
    return {bary.x * uniform<T>(vertexInvW(v, 0)) / invW, bary.y * uniform<T>(vertexInvW(v, 1)) / invW,
            bary.z * uniform<T>(vertexInvW(v, 2)) / invW};
}

// The two anchors of one span, memoised per thread: a row's fragments arrive
// left to right, so neighbours share them. The key holds everything the
// anchors are computed from, so a hit returns exactly what recomputing would —
// output never depends on the cache (nor on threads).
struct SpanAnchors {
    bool valid = false;
    std::array<glm::dvec2, 3> posWindowXY{};
    double invDoubleAreaWindow = 0.0;
    std::array<float, 3> invW{};
    int y = 0, x0 = 0, n = 0;
    Precision precision = Precision::Double;
    bool divisible = false;  // both anchors have 1/w > 0
    Vec3<double> weights0{}, weights1{};

    template <class V>
    bool matches(const V& v, const TriangleSetup& s, int y_, int x0_, int n_, Precision p) const {
        return valid && y == y_ && x0 == x0_ && n == n_ && precision == p &&
               invDoubleAreaWindow == s.invDoubleAreaWindow && posWindowXY == s.posWindowXY &&
               invW[0] == vertexInvW(v, 0) && invW[1] == vertexInvW(v, 1) && invW[2] == vertexInvW(v, 2);
    }
};

// SpanSubdivided's weights for one fragment (T = double or float): eq. 14.9 at
// the span's anchors, linear in between; eq. 14.9 itself where an anchor is
// beyond the plane's horizon.
template <class T, class V>
Vec3<T> spanWeights(const V& v, const TriangleSetup& setup, int x, int y,
                    const Vec3<T>& bary, T invW, const RenderSettings& settings) {
    thread_local SpanAnchors cache;
    const int n = std::max(1, settings.spanLength);
    // Anchors at absolute multiples of N (x ≥ 0 inside the frame): the same
    // spans for every triangle, as a scanline renderer walking the frame has.
    const int x0 = x - x % n;
    if (!cache.matches(v, setup, y, x0, n, settings.precision)) {
        Vec3<T> b0 = screenBarycentricsAtPixel<T>(setup, x0, y), b1 = screenBarycentricsAtPixel<T>(setup, x0 + n, y);
        T invW0 = invWAt(v, b0), invW1 = invWAt(v, b1);
        Vec3<T> w0 = perspectiveWeights(v, b0, invW0), w1 = perspectiveWeights(v, b1, invW1);
        cache = SpanAnchors{true, setup.posWindowXY, setup.invDoubleAreaWindow,
                            {vertexInvW(v, 0), vertexInvW(v, 1), vertexInvW(v, 2)}, y, x0, n, settings.precision,
                            // An anchor beyond the plane's horizon (1/w ≤ 0) cannot be divided at.
                            invW0 > T(0) && invW1 > T(0),
                            {double(w0.x), double(w0.y), double(w0.z)}, {double(w1.x), double(w1.y), double(w1.z)}};
    }
    if (!cache.divisible) return perspectiveWeights(v, bary, invW);
    const Vec3<T> w0{T(cache.weights0.x), T(cache.weights0.y), T(cache.weights0.z)};
    const Vec3<T> w1{T(cache.weights1.x), T(cache.weights1.y), T(cache.weights1.z)};
    const T t = T(x - x0) / T(n);
    return w0 + (w1 - w0) * t;
}

// The weights smooth varyings get, by the interpolation method.
// A span needs the pixel's place on its row: without a set-up triangle and a
// pixel (`setup` null), SpanSubdivided is taken perspective-correct.
template <class T, class V>
Vec3<T> smoothWeights(const V& v, const TriangleSetup* setup, const IntLanes& x, const IntLanes& y,
                      const Vec3<T>& bary, T invW, const RenderSettings& settings) {
    switch (settings.interpolation) {
        case InterpolationMethod::Affine: return bary;  // 1/w is still linear, but nothing is divided by it
        case InterpolationMethod::PerspectiveCorrect: return perspectiveWeights(v, bary, invW);
        case InterpolationMethod::SpanSubdivided: break;
    }
    if (!setup) return perspectiveWeights(v, bary, invW);
    if constexpr (!isLanes<T>) {
        return spanWeights(v, *setup, x[0], y[0], bary, invW, settings);
    } else {
        // Lane by lane: each has its own place on its row.
        Vec3<T> w;
        for (int i = 0; i < kLanes; ++i) {
            Vec3<E<T>> one = spanWeights<E<T>>(v, *setup, x[i], y[i], {bary.x[i], bary.y[i], bary.z[i]}, invW[i],
                                               settings);
            w.x[i] = one.x, w.y[i] = one.y, w.z[i] = one.z;
        }
        return w;
    }
}

// One varying component from the three vertex values a, b, c weighted by `w`:
// eq. 14.9's weights for smooth, the window-space barycentrics for
// noperspective (eq. 14.10). (Flat is the provoking vertex's value.)
template <class T>
FloatOf<T> blendComponent(const Vec3<T>& w, float a, float b, float c) {
    return toFloat(w.x * uniform<T>(a) + w.y * uniform<T>(b) + w.z * uniform<T>(c));
}

// gl_FragCoord.z at pixels (x, y): llvmpipe's plane equation for z (stage 4's
// DepthPlane), evaluated from the pixels' integer coordinates as lp_bld_interp
// does — fma(dzdy, y, fma(dzdx, x, a0)) — and then held to at most 1, as its
// shader sees it (lp_bld_interp.c clamps only the top: the plane, referred to
// pixel (0, 0), can overshoot). That min is x86's minps(z, 1), which gives its
// second operand when z is NaN — a plane fitted to a sliver whose float area is
// 0 though its snapped area is not — so such a fragment gets z = 1 and fails
// GL_LESS, as on llvmpipe (tests/gl_depth_test.cpp). The depth test then
// clamps to [0, 1] (depth24FromWindowZ); it does not clamp to glDepthRange's
// [n, f]: with depth clipping on, the clipper has already kept z_w within it
// (lp_state_fs.c). One pixel (F = float, I = int) or eight (FloatLanes, IntLanes).
template <class F, class I>
F depthAtPixels(const DepthPlane& plane, I x, I y) {
    F xf, yf;
    if constexpr (isLanes<F>) xf = __builtin_convertvector(x, F), yf = __builtin_convertvector(y, F);
    else xf = F(x), yf = F(y);
    const F z = fmaOf(splat<F>(plane.dzdy), yf, fmaOf(splat<F>(plane.dzdx), xf, splat<F>(plane.a0)));
    const F one = splat<F>(1.0f);
    return select(z < one, z, one);  // minps(z, 1): NaN gives 1
}

}  // namespace
}  // namespace pl
