#include "model/stage5_interpolate.h"

#include <algorithm>
#include <type_traits>

namespace pl {

int provokingIndex(ProvokingVertex provoking) { return provoking == ProvokingVertex::First ? 0 : 2; }

namespace {

// T is the arithmetic of the study's precision setting: double or float.
template <class T>
using Vec3 = glm::vec<3, T, glm::defaultp>;

// Eq. 14.9's weights: (a/w_a, b/w_b, c/w_c) over their sum, which is 1/w at the
// point (returned in invW).
template <class T>
Vec3<T> perspectiveWeights(const std::array<ClippedVertex, 3>& v, const Vec3<T>& baryScreen, T& invW) {
    Vec3<T> overW(baryScreen[0] * T(v[0].invW), baryScreen[1] * T(v[1].invW), baryScreen[2] * T(v[2].invW));
    invW = overW[0] + overW[1] + overW[2];
    return overW / invW;
}

template <class T>
Vec3<T> baryAt(const TriangleSetup& setup, int x, int y) {
    if constexpr (std::is_same_v<T, float>) return screenBarycentricsFloat(setup, x, y);
    else return screenBarycentrics(setup, x, y);
}

// Depth is linear in window space (eq. 14.10), then clamped to the depth range.
template <class T>
float depthAt(const std::array<ClippedVertex, 3>& v, const Vec3<T>& baryScreen, const RenderSettings& settings) {
    T z = baryScreen[0] * T(v[0].posWindow.z) + baryScreen[1] * T(v[1].posWindow.z) + baryScreen[2] * T(v[2].posWindow.z);
    T zLow = std::min(settings.depthRangeNear, settings.depthRangeFar);
    T zHigh = std::max(settings.depthRangeNear, settings.depthRangeFar);
    return float(std::clamp(z, zLow, zHigh));
}

// One varying of N components by its qualifier: the provoking vertex's value
// (flat), or the vertex values weighted by eq. 14.9's weights (smooth) or by the
// window-space barycentrics (noperspective, eq. 14.10).
template <class T, int N>
void blendVarying(const std::array<ClippedVertex, 3>& v, int offset, Qualifier q, int provoking,
                  const Vec3<T>& smoothWeights, const Vec3<T>& baryScreen, VaryingValues& out) {
    if (q == Qualifier::Flat) {
        for (int c = 0; c < N; ++c) out[offset + c] = v[provoking].varyings[offset + c];
        return;
    }
    const Vec3<T>& w = q == Qualifier::Smooth ? smoothWeights : baryScreen;
    for (int c = 0; c < N; ++c) {
        const int k = offset + c;
        out[k] = float(w[0] * T(v[0].varyings[k]) + w[1] * T(v[1].varyings[k]) + w[2] * T(v[2].varyings[k]));
    }
}

// Depth, then every varying in the mask by its qualifier; smooth varyings take `smoothWeights`.
template <class T>
InterpolatedFragment finish(const std::array<ClippedVertex, 3>& v, const Vec3<T>& baryScreen,
                            const Vec3<T>& smoothWeights, T invW, const RenderSettings& settings,
                            uint32_t varyingMask = kAllVaryings) {
    InterpolatedFragment out;
    out.baryScreen = glm::dvec3(baryScreen);
    out.baryPerspective = glm::vec3(smoothWeights);
    out.invW = float(invW);
    out.zWindow = depthAt(v, baryScreen, settings);

    const int provoking = provokingIndex(settings.provoking);
    for (int vi = 0; vi < kVaryingCount; ++vi) {
        if (!(varyingMask & (1u << vi))) continue;
        const Qualifier q = settings.qualifiers[vi];
        const int offset = kVaryingOffset[vi];
        // The component count as a template argument lets the compiler unroll
        // the weighted sums (this loop runs for every fragment).
        switch (kVaryingComponents[vi]) {
            case 2: blendVarying<T, 2>(v, offset, q, provoking, smoothWeights, baryScreen, out.varyings); break;
            case 3: blendVarying<T, 3>(v, offset, q, provoking, smoothWeights, baryScreen, out.varyings); break;
            default: blendVarying<T, 4>(v, offset, q, provoking, smoothWeights, baryScreen, out.varyings); break;
        }
    }
    return out;
}

// Perspective-correct or affine at given barycentrics.
template <class T>
InterpolatedFragment atBarycentrics(const std::array<ClippedVertex, 3>& v, const Vec3<T>& baryScreen,
                                    const RenderSettings& settings, uint32_t varyingMask = kAllVaryings) {
    if (settings.interpolation == InterpolationMethod::Affine) {
        // 1/w is still linear (gl_FragCoord.w), but nothing is divided by it.
        T invW = baryScreen[0] * T(v[0].invW) + baryScreen[1] * T(v[1].invW) + baryScreen[2] * T(v[2].invW);
        return finish(v, baryScreen, baryScreen, invW, settings, varyingMask);
    }
    T invW;
    Vec3<T> perspective = perspectiveWeights(v, baryScreen, invW);
    return finish(v, baryScreen, perspective, invW, settings, varyingMask);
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
    glm::dvec3 weights0{0.0}, weights1{0.0};

    bool matches(const std::array<ClippedVertex, 3>& v, const TriangleSetup& s, int y_, int x0_, int n_,
                 Precision p) const {
        return valid && y == y_ && x0 == x0_ && n == n_ && precision == p &&
               invDoubleAreaWindow == s.invDoubleAreaWindow && posWindowXY == s.posWindowXY &&
               invW[0] == v[0].invW && invW[1] == v[1].invW && invW[2] == v[2].invW;
    }
};

template <class T>
InterpolatedFragment spanSubdivided(const std::array<ClippedVertex, 3>& v, const TriangleSetup& setup, int x, int y,
                                    const RenderSettings& settings, uint32_t varyingMask) {
    thread_local SpanAnchors cache;
    const int n = std::max(1, settings.spanLength);
    // Anchors at absolute multiples of N (x ≥ 0 inside the frame): the same
    // spans for every triangle, as a scanline renderer walking the frame has.
    const int x0 = x - x % n;
    if (!cache.matches(v, setup, y, x0, n, settings.precision)) {
        T invW0, invW1;
        Vec3<T> w0 = perspectiveWeights(v, baryAt<T>(setup, x0, y), invW0);
        Vec3<T> w1 = perspectiveWeights(v, baryAt<T>(setup, x0 + n, y), invW1);
        cache = SpanAnchors{true, setup.posWindowXY, setup.invDoubleAreaWindow, {v[0].invW, v[1].invW, v[2].invW},
                            y, x0, n, settings.precision,
                            // An anchor beyond the plane's horizon (1/w ≤ 0) cannot be divided at.
                            invW0 > T(0) && invW1 > T(0), glm::dvec3(w0), glm::dvec3(w1)};
    }
    const Vec3<T> baryScreen = baryAt<T>(setup, x, y);
    // No usable anchor: this pixel is done perspective-correct instead.
    if (!cache.divisible) return atBarycentrics(v, baryScreen, settings, varyingMask);

    const Vec3<T> w0(cache.weights0), w1(cache.weights1);
    const T t = T(x - x0) / T(n);
    Vec3<T> smooth = w0 + (w1 - w0) * t;
    T invW = baryScreen[0] * T(v[0].invW) + baryScreen[1] * T(v[1].invW) + baryScreen[2] * T(v[2].invW);
    return finish(v, baryScreen, smooth, invW, settings, varyingMask);
}

}  // namespace

uint32_t varyingsReadByFragmentShader(const RenderSettings& settings) {
    const uint32_t shaded = 1u << int(Varying::ShadedColor);
    return settings.shadingRate == ShadingRate::PerVertex ? shaded : kAllVaryings & ~shaded;
}

float windowDepthAt(const std::array<ClippedVertex, 3>& v, const TriangleSetup& setup, int x, int y,
                    const RenderSettings& settings) {
    if (settings.precision == Precision::Float) return depthAt(v, screenBarycentricsFloat(setup, x, y), settings);
    return depthAt(v, screenBarycentrics(setup, x, y), settings);
}

InterpolatedFragment interpolateFragment(const std::array<ClippedVertex, 3>& v, const glm::dvec3& baryScreen,
                                         const RenderSettings& settings) {
    if (settings.precision == Precision::Float) return atBarycentrics(v, glm::vec3(baryScreen), settings);
    return atBarycentrics(v, baryScreen, settings);
}

InterpolatedFragment interpolateFragment(const std::array<ClippedVertex, 3>& v, const TriangleSetup& setup, int x,
                                         int y, const RenderSettings& settings, uint32_t varyingMask) {
    const bool span = settings.interpolation == InterpolationMethod::SpanSubdivided;
    if (settings.precision == Precision::Float)
        return span ? spanSubdivided<float>(v, setup, x, y, settings, varyingMask)
                    : atBarycentrics(v, screenBarycentricsFloat(setup, x, y), settings, varyingMask);
    return span ? spanSubdivided<double>(v, setup, x, y, settings, varyingMask)
                : atBarycentrics(v, screenBarycentrics(setup, x, y), settings, varyingMask);
}

}  // namespace pl
