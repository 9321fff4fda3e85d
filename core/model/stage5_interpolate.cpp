#include "model/stage5_interpolate.h"

#include <algorithm>
#include <type_traits>

namespace pl {

int provokingIndex(ProvokingVertex provoking) { return provoking == ProvokingVertex::First ? 0 : 2; }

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
template <class T>
T invWAt(const VertexInvW& invW, const Vec3<T>& bary) {
    return bary.x * uniform<T>(invW[0]) + bary.y * uniform<T>(invW[1]) + bary.z * uniform<T>(invW[2]);
}

// Eq. 14.9's weights: (a/w_a, b/w_b, c/w_c) over their sum, which is 1/w at the point.
template <class T>
Vec3<T> perspectiveWeights(const VertexInvW& v, const Vec3<T>& bary, T invW) {
    return {bary.x * uniform<T>(v[0]) / invW, bary.y * uniform<T>(v[1]) / invW, bary.z * uniform<T>(v[2]) / invW};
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

// Without a pixel (given barycentrics): eq. 14.10, z = a·z_a + b·z_b + c·z_c.
template <class T>
float depthFromBarycentrics(const std::array<ClippedVertex, 3>& v, const Vec3<T>& bary) {
    T z = bary.x * T(v[0].posWindow.z) + bary.y * T(v[1].posWindow.z) + bary.z * T(v[2].posWindow.z);
    return std::min(float(z), 1.0f);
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

    bool matches(const VertexInvW& v, const TriangleSetup& s, int y_, int x0_, int n_, Precision p) const {
        return valid && y == y_ && x0 == x0_ && n == n_ && precision == p &&
               invDoubleAreaWindow == s.invDoubleAreaWindow && posWindowXY == s.posWindowXY &&
               invW[0] == v[0] && invW[1] == v[1] && invW[2] == v[2];
    }
};

// SpanSubdivided's weights for one fragment (T = double or float): eq. 14.9 at
// the span's anchors, linear in between; eq. 14.9 itself where an anchor is
// beyond the plane's horizon.
template <class T>
Vec3<T> spanWeights(const VertexInvW& v, const TriangleSetup& setup, int x, int y,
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
        cache = SpanAnchors{true, setup.posWindowXY, setup.invDoubleAreaWindow, v,
                            y, x0, n, settings.precision,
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
template <class T>
Vec3<T> smoothWeights(const VertexInvW& v, const TriangleSetup* setup, const IntLanes& x, const IntLanes& y,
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

// One varying component by its qualifier: the provoking vertex's value (flat),
// or the three vertex values a, b, c weighted by `w` — eq. 14.9's weights for
// smooth, the window-space barycentrics for noperspective (eq. 14.10).
template <class T>
FloatOf<T> blendComponent(Qualifier q, const Vec3<T>& w, float provokingValue, float a, float b, float c) {
    if (q == Qualifier::Flat) return splat<FloatOf<T>>(provokingValue);
    return toFloat(w.x * uniform<T>(a) + w.y * uniform<T>(b) + w.z * uniform<T>(c));
}

// Every varying in the mask by its qualifier. out[k] is component k.
template <class T, class Out>
void blendVaryings(const TriangleVertices& v, const Vec3<T>& smooth, const Vec3<T>& bary,
                   const RenderSettings& settings, uint32_t varyingMask, Out& out) {
    const int provoking = provokingIndex(settings.provoking);
    for (int vi = 0; vi < kVaryingCount; ++vi) {
        if (!(varyingMask & (1u << vi))) continue;
        const Qualifier q = settings.qualifiers[vi];
        const Vec3<T>& w = q == Qualifier::Smooth ? smooth : bary;
        for (int k = kVaryingOffset[vi]; k < kVaryingOffset[vi] + kVaryingComponents[vi]; ++k)
            out[k] = blendComponent(q, w, v[provoking].varyings[k], v[0].varyings[k], v[1].varyings[k],
                                    v[2].varyings[k]);
    }
}

VertexInvW invWOf(const TriangleVertices& v) { return {v[0].invW, v[1].invW, v[2].invW}; }

// One fragment at given barycentrics (x, y: the pixel, for a span).
// The depth is the caller's: it depends on whether there is a pixel.
template <class T>
InterpolatedFragment interpolateOne(const TriangleVertices& v, const TriangleSetup* setup, int x, int y,
                                    const Vec3<T>& bary, const RenderSettings& settings, uint32_t varyingMask) {
    InterpolatedFragment out;
    const T invW = invWAt(invWOf(v), bary);
    const Vec3<T> smooth = smoothWeights(invWOf(v), setup, IntLanes{x}, IntLanes{y}, bary, invW, settings);
    out.baryScreen = glm::dvec3(bary.x, bary.y, bary.z);
    out.baryPerspective = glm::vec3(smooth.x, smooth.y, smooth.z);
    out.invW = float(invW);
    blendVaryings(v, smooth, bary, settings, varyingMask, out.varyings);
    return out;
}

// The lanes' barycentrics in the setting's precision. The double ones are
// handed on by reference: returned by value, GCC copied them in 16-byte halves
// that the next 32-byte reads waited for (measured: checker-plane 5.30 → 5.04 ms).
const Vec3<DoubleLanes>& laneBarycentrics(const FragmentLanes& f, DoubleLanes) { return f.baryScreen; }
Vec3<FloatLanes> laneBarycentrics(const FragmentLanes& f, FloatLanes) {
    return {toFloat(f.baryScreen.x), toFloat(f.baryScreen.y), toFloat(f.baryScreen.z)};
}

template <class T>
void varyingLanes(const TriangleVertices& v, const TriangleSetup& setup, const RenderSettings& settings,
                  uint32_t varyingMask, FragmentLanes& f) {
    const Vec3<T> b = screenBarycentricsAtPixel<T>(setup, f.x, f.y);
    f.baryScreen = {__builtin_convertvector(b.x, DoubleLanes), __builtin_convertvector(b.y, DoubleLanes),
                    __builtin_convertvector(b.z, DoubleLanes)};
    const auto& bary = laneBarycentrics(f, T{});
    const T invW = invWAt(invWOf(v), bary);
    const Vec3<T> smooth = smoothWeights(invWOf(v), &setup, f.x, f.y, bary, invW, settings);
    blendVaryings(v, smooth, bary, settings, varyingMask, f.varyings);
}

// Any slots (a shader draw's varyings), by the same weights and blend.
template <class T>
void slotLanes(const VertexInvW& invW, const std::array<const float*, 3>& vertexSlots, const SlotsByQualifier& slots,
               const TriangleSetup& setup, const RenderSettings& settings, IntLanes x, IntLanes y, FloatLanes* out,
               FloatLanes& invWOut) {
    const Vec3<T> bary = screenBarycentricsAtPixel<T>(setup, x, y);
    const T invWHere = invWAt(invW, bary);
    invWOut = toFloat(invWHere);
    const float *a = vertexSlots[0], *b = vertexSlots[1], *c = vertexSlots[2];
    if (!slots.smooth.empty()) {
        const Vec3<T> smooth = smoothWeights(invW, &setup, x, y, bary, invWHere, settings);
        for (int k : slots.smooth) out[k] = blendComponent(Qualifier::Smooth, smooth, 0.0f, a[k], b[k], c[k]);
    }
    for (int k : slots.noPerspective) out[k] = blendComponent(Qualifier::NoPerspective, bary, 0.0f, a[k], b[k], c[k]);
    const float* p = vertexSlots[provokingIndex(settings.provoking)];
    for (int k : slots.flat) out[k] = splat<FloatLanes>(p[k]);
}

}  // namespace

uint32_t varyingsReadByFragmentShader(const RenderSettings& settings) {
    const uint32_t shaded = 1u << int(Varying::ShadedColor);
    return settings.shadingRate == ShadingRate::PerVertex ? shaded : kAllVaryings & ~shaded;
}

TriangleVertices interpolationVertices(const ClippedVertex& a, const ClippedVertex& b, const ClippedVertex& c) {
    auto one = [](const ClippedVertex& cv) { return InterpolationVertex{cv.invW, cv.varyings}; };
    return {one(a), one(b), one(c)};
}

float windowDepthAt(const TriangleSetup& setup, int x, int y) { return depthAtPixels<float>(setup.depthPlane, x, y); }

InterpolatedFragment interpolateFragment(const std::array<ClippedVertex, 3>& cv, const glm::dvec3& baryScreen,
                                         const RenderSettings& settings) {
    const TriangleVertices v = interpolationVertices(cv);
    InterpolatedFragment out;
    if (settings.precision == Precision::Float) {
        const Vec3<float> bary{float(baryScreen.x), float(baryScreen.y), float(baryScreen.z)};
        out = interpolateOne(v, nullptr, 0, 0, bary, settings, kAllVaryings);
        out.zWindow = depthFromBarycentrics(cv, bary);
    } else {
        const Vec3<double> bary{baryScreen.x, baryScreen.y, baryScreen.z};
        out = interpolateOne(v, nullptr, 0, 0, bary, settings, kAllVaryings);
        out.zWindow = depthFromBarycentrics(cv, bary);
    }
    return out;
}

InterpolatedFragment interpolateFragment(const std::array<ClippedVertex, 3>& v, const TriangleSetup& setup, int x,
                                         int y, const RenderSettings& settings, uint32_t varyingMask) {
    return interpolateFragment(interpolationVertices(v), setup, x, y, settings, varyingMask);
}

InterpolatedFragment interpolateFragment(const TriangleVertices& v, const TriangleSetup& setup, int x, int y,
                                         const RenderSettings& settings, uint32_t varyingMask) {
    InterpolatedFragment out =
        settings.precision == Precision::Float
            ? interpolateOne(v, &setup, x, y, screenBarycentricsAtPixel<float>(setup, x, y), settings, varyingMask)
            : interpolateOne(v, &setup, x, y, screenBarycentricsAtPixel<double>(setup, x, y), settings, varyingMask);
    out.zWindow = windowDepthAt(setup, x, y);
    return out;
}

void interpolateDepthLanes(const TriangleSetup& setup, FragmentLanes& f) {
    for (int i = f.count; i < kLanes; ++i) f.x[i] = f.x[f.count - 1], f.y[i] = f.y[f.count - 1];
    f.zWindow = depthAtPixels<FloatLanes>(setup.depthPlane, f.x, f.y);
}

FloatLanes windowDepthLanes(const TriangleSetup& setup, IntLanes x, IntLanes y) {
    return depthAtPixels<FloatLanes>(setup.depthPlane, x, y);
}

void interpolateSlotsLanes(const VertexInvW& invW, const std::array<const float*, 3>& vertexSlots,
                           const SlotsByQualifier& slots, const TriangleSetup& setup, const RenderSettings& settings,
                           IntLanes x, IntLanes y, FloatLanes* out, FloatLanes& invWOut) {
    if (settings.precision == Precision::Float)
        slotLanes<FloatLanes>(invW, vertexSlots, slots, setup, settings, x, y, out, invWOut);
    else slotLanes<DoubleLanes>(invW, vertexSlots, slots, setup, settings, x, y, out, invWOut);
}

void interpolateVaryingsLanes(const TriangleVertices& v, const TriangleSetup& setup,
                              const RenderSettings& settings, uint32_t varyingMask, FragmentLanes& f) {
    if (settings.precision == Precision::Float) varyingLanes<FloatLanes>(v, setup, settings, varyingMask, f);
    else varyingLanes<DoubleLanes>(v, setup, settings, varyingMask, f);
}

}  // namespace pl
