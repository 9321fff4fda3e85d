#include "model/stage5_interpolate.h"
#include "model/stage5_weights.h"

#include <algorithm>
#include <type_traits>

namespace pl {

int provokingIndex(ProvokingVertex provoking) { return provoking == ProvokingVertex::First ? 0 : 2; }

namespace {

// Without a pixel (given barycentrics): eq. 14.10, z = a·z_a + b·z_b + c·z_c.
template <class T>
float depthFromBarycentrics(const std::array<ClippedVertex, 3>& v, const Vec3<T>& bary) {
    T z = bary.x * T(v[0].posWindow.z) + bary.y * T(v[1].posWindow.z) + bary.z * T(v[2].posWindow.z);
    return std::min(float(z), 1.0f);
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
        for (int k = kVaryingOffset[vi]; k < kVaryingOffset[vi] + kVaryingComponents[vi]; ++k) {
            if (q == Qualifier::Flat) out[k] = splat<FloatOf<T>>(v[provoking].varyings[k]);
            else out[k] = blendComponent(w, v[0].varyings[k], v[1].varyings[k], v[2].varyings[k]);
        }
    }
}

// One fragment at given barycentrics (x, y: the pixel, for a span).
// The depth is the caller's: it depends on whether there is a pixel.
template <class T>
InterpolatedFragment interpolateOne(const TriangleVertices& v, const TriangleSetup* setup, int x, int y,
                                    const Vec3<T>& bary, const RenderSettings& settings, uint32_t varyingMask) {
    InterpolatedFragment out;
    const T invW = invWAt(v, bary);
    const Vec3<T> smooth = smoothWeights(v, setup, IntLanes{x}, IntLanes{y}, bary, invW, settings);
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
    const T invW = invWAt(v, bary);
    const Vec3<T> smooth = smoothWeights(v, &setup, f.x, f.y, bary, invW, settings);
    blendVaryings(v, smooth, bary, settings, varyingMask, f.varyings);
}

}  // namespace

uint32_t varyingsReadByFragmentShader(const RenderSettings& settings) {
    const uint32_t shaded = 1u << int(Varying::ShadedColor);
    // With Gouraud shading lit.frag still reads color.a (the material's alpha).
    const uint32_t color = 1u << int(Varying::Color);
    return settings.shadingRate == ShadingRate::PerVertex ? shaded | color : kAllVaryings & ~shaded;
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

void interpolateVaryingsLanes(const TriangleVertices& v, const TriangleSetup& setup,
                              const RenderSettings& settings, uint32_t varyingMask, FragmentLanes& f) {
    if (settings.precision == Precision::Float) varyingLanes<FloatLanes>(v, setup, settings, varyingMask, f);
    else varyingLanes<DoubleLanes>(v, setup, settings, varyingMask, f);
}

void interpolateVec2Lanes(const TriangleVertices& v, const TriangleSetup& setup, const RenderSettings& settings,
                          int component, IntLanes x, IntLanes y, FloatLanes& outU, FloatLanes& outV,
                          FragmentLanes& scratch) {
    int varying = 0;
    while (varying + 1 < kVaryingCount && kVaryingOffset[varying + 1] <= component) ++varying;
    if (settings.precision != Precision::Double || settings.interpolation != InterpolationMethod::PerspectiveCorrect ||
        settings.qualifiers[varying] != Qualifier::Smooth) {
        scratch.x = x, scratch.y = y;
        interpolateVaryingsLanes(v, setup, settings, 1u << varying, scratch);
        outU = scratch.varyings[component], outV = scratch.varyings[component + 1];
        return;
    }
    // The same operations in the same order as screenBarycentricsAt, invWAt,
    // perspectiveWeights and blendComponent in double (no FMA: -ffp-contract=off).
    typedef double D4 __attribute__((vector_size(32)));
    typedef int32_t I4 __attribute__((vector_size(16)));
    typedef float F4 __attribute__((vector_size(16)));
    auto d4 = [](double e) { return D4{e, e, e, e}; };
    const D4 half = d4(0.5), inv = d4(setup.invDoubleAreaWindow);
    const D4 iw0 = d4(v[0].invW), iw1 = d4(v[1].invW), iw2 = d4(v[2].invW);
    auto blend = [&](const D4& w0, const D4& w1, const D4& w2, int k) {
        return __builtin_convertvector(w0 * d4(v[0].varyings[k]) + w1 * d4(v[1].varyings[k]) + w2 * d4(v[2].varyings[k]),
                                       F4);
    };
    F4 u[2], t[2];
    for (int h = 0; h < 2; ++h) {
        const I4 xi = h ? __builtin_shufflevector(x, x, 4, 5, 6, 7) : __builtin_shufflevector(x, x, 0, 1, 2, 3);
        const I4 yi = h ? __builtin_shufflevector(y, y, 4, 5, 6, 7) : __builtin_shufflevector(y, y, 0, 1, 2, 3);
        const D4 px = __builtin_convertvector(xi, D4) + half, py = __builtin_convertvector(yi, D4) + half;
        D4 dx[3], dy[3];
        for (int i = 0; i < 3; ++i) dx[i] = d4(setup.posWindowXY[i].x) - px, dy[i] = d4(setup.posWindowXY[i].y) - py;
        const D4 b0 = (dx[1] * dy[2] - dy[1] * dx[2]) * inv;
        const D4 b1 = (dx[2] * dy[0] - dy[2] * dx[0]) * inv;
        const D4 b2 = (dx[0] * dy[1] - dy[0] * dx[1]) * inv;
        const D4 invW = b0 * iw0 + b1 * iw1 + b2 * iw2;
        const D4 w0 = b0 * iw0 / invW, w1 = b1 * iw1 / invW, w2 = b2 * iw2 / invW;
        u[h] = blend(w0, w1, w2, component);
        t[h] = blend(w0, w1, w2, component + 1);
    }
    outU = __builtin_shufflevector(u[0], u[1], 0, 1, 2, 3, 4, 5, 6, 7);
    outV = __builtin_shufflevector(t[0], t[1], 0, 1, 2, 3, 4, 5, 6, 7);
}

}  // namespace pl
