#include "model/stage4_raster.h"

#include <algorithm>
#include <cmath>

namespace pl {

int64_t snapToSubpixel(float windowCoord, int subpixelBits) {
    // The −0.5 is done in float, as llvmpipe does, before scaling (exact: a power of two).
    float fromCentre = windowCoord - 0.5f;
    return int64_t(std::nearbyint(double(fromCentre) * double(int64_t(1) << subpixelBits)));
}

DepthPlane llvmpipeDepthPlane(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
    // Float throughout, no FMA (the file is built with -ffp-contract=off): as
    // llvmpipe's setup code, whose multiplies and subtractions LLVM keeps apart.
    const float dx01 = p0.x - p1.x, dy01 = p0.y - p1.y;
    const float dx20 = p2.x - p0.x, dy20 = p2.y - p0.y;
    const float oneOverArea = 1.0f / (dx01 * dy20 - dy01 * dx20);
    const float dx20ooa = dx20 * oneOverArea, dy20ooa = dy20 * oneOverArea;
    const float dx01ooa = dx01 * oneOverArea, dy01ooa = dy01 * oneOverArea;
    const float dz01 = p0.z - p1.z, dz20 = p2.z - p0.z;
    DepthPlane plane;
    plane.dzdx = dz01 * dy20ooa - dz20 * dy01ooa;
    plane.dzdy = dz20 * dx01ooa - dz01 * dx20ooa;
    // From p0 back to the centre of pixel (0, 0), at window (½, ½).
    const float x0FromCentre = p0.x - 0.5f, y0FromCentre = p0.y - 0.5f;
    plane.a0 = p0.z - (plane.dzdx * x0FromCentre + plane.dzdy * y0FromCentre);
    return plane;
}

std::array<int, 3> llvmpipeSetupOrder(bool counterClockwise, ProvokingVertex provoking) {
    if (!counterClockwise) return {0, 1, 2};
    return provoking == ProvokingVertex::First ? std::array<int, 3>{0, 2, 1} : std::array<int, 3>{1, 0, 2};
}

int subpixelBitsOf(const RenderSettings& settings) {
    return std::clamp(settings.subpixelBits, kMinSubpixelBits, kMaxSubpixelBits);
}

TriangleSetup setupCoverage(const std::array<glm::vec3, 3>& posWindow, const RenderSettings& settings,
                            bool frontFaceCcw, std::optional<CullMode> meshCull) {
    const int bits = subpixelBitsOf(settings);
    std::array<std::array<int64_t, 2>, 3> snapped;
    for (int i = 0; i < 3; ++i)
        snapped[i] = {snapToSubpixel(posWindow[i].x, bits), snapToSubpixel(posWindow[i].y, bits)};
    return setupCoverage(snapped, settings, frontFaceCcw, meshCull);
}

CoverageBounds coverageBounds(const std::array<std::array<int64_t, 2>, 3>& snapped, const RenderSettings& settings,
                              bool frontFaceCcw, std::optional<CullMode> meshCull) {
    CoverageBounds b;
    const CullMode cull = meshCull.value_or(settings.cull);
    // 2·area = (v1 − v0) × (v2 − v0), positive for counter-clockwise (eq. 14.8).
    const auto& p0 = snapped[0];
    const auto& p1 = snapped[1];
    const auto& p2 = snapped[2];
    b.doubleArea = (p1[0] - p0[0]) * (p2[1] - p0[1]) - (p2[0] - p0[0]) * (p1[1] - p0[1]);
    if (b.doubleArea == 0) {
        b.fate = PrimitiveFate::ZeroArea;
        return b;
    }
    // glFrontFace(GL_CCW) is the default: counter-clockwise is front.
    const bool counterClockwise = b.doubleArea > 0;
    b.frontFacing = counterClockwise == frontFaceCcw;
    if (cull == CullMode::Back && !b.frontFacing) b.fate = PrimitiveFate::CulledBack;
    if (cull == CullMode::Front && b.frontFacing) b.fate = PrimitiveFate::CulledFront;
    if (b.fate != PrimitiveFate::Rasterized) return b;

    // Pixels whose centre (i·2^bits in snapped units) can lie inside, clamped to the frame.
    // ⌈v / 2^bits⌉ and ⌊v / 2^bits⌋ by arithmetic shifts (an arithmetic right
    // shift rounds towards −∞): the same integers as dividing, without the four
    // 64-bit divisions a triangle.
    const int bits = subpixelBitsOf(settings);
    auto ceilDiv = [bits](int64_t v) { return -((-v) >> bits); };
    auto floorDiv = [bits](int64_t v) { return v >> bits; };
    int64_t minX = std::min({p0[0], p1[0], p2[0]}), maxX = std::max({p0[0], p1[0], p2[0]});
    int64_t minY = std::min({p0[1], p1[1], p2[1]}), maxY = std::max({p0[1], p1[1], p2[1]});
    b.xMin = int(std::max<int64_t>(ceilDiv(minX), 0));
    b.xMax = int(std::min<int64_t>(floorDiv(maxX), settings.width - 1));
    b.yMin = int(std::max<int64_t>(ceilDiv(minY), 0));
    b.yMax = int(std::min<int64_t>(floorDiv(maxY), settings.height - 1));
    return b;
}

TriangleSetup setupCoverage(const std::array<std::array<int64_t, 2>, 3>& snapped, const RenderSettings& settings,
                            bool frontFaceCcw, std::optional<CullMode> meshCull) {
    return setupCoverage(coverageBounds(snapped, settings, frontFaceCcw, meshCull), snapped, settings);
}

TriangleSetup setupCoverage(const CoverageBounds& bounds, const std::array<std::array<int64_t, 2>, 3>& snapped,
                            const RenderSettings& settings) {
    TriangleSetup s;
    s.subpixelBits = subpixelBitsOf(settings);
    s.snapped = snapped;
    s.doubleArea = bounds.doubleArea;
    s.frontFacing = bounds.frontFacing;
    s.fate = bounds.fate;
    if (s.fate != PrimitiveFate::Rasterized) return s;
    s.xMin = bounds.xMin;
    s.xMax = bounds.xMax;
    s.yMin = bounds.yMin;
    s.yMax = bounds.yMax;
    // No pixel centre can be covered: nothing a rasterizer reads is needed.
    if (s.xMin > s.xMax || s.yMin > s.yMax) return s;

    const bool counterClockwise = s.doubleArea > 0;
    // Walk the edges counter-clockwise whatever the winding: coverage does not
    // depend on it (measured on llvmpipe: both windings behave the same).
    s.ccw = counterClockwise ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{0, 2, 1};
    for (int k = 0; k < 3; ++k) {
        const auto& a = s.snapped[s.ccw[k]];
        const auto& b = s.snapped[s.ccw[(k + 1) % 3]];
        int64_t dx = b[0] - a[0], dy = b[1] - a[1];
        // Counter-clockwise, the interior is to the left of a→b. A left edge runs
        // downwards (dy < 0); a bottom edge runs rightwards (dy = 0, dx > 0).
        bool inclusive = dy < 0 || (dy == 0 && dx > 0);
        s.edgeBias[k] = inclusive ? 1 : 0;
    }
    return s;
}

void setupInterpolation(TriangleSetup& s, const std::array<glm::vec3, 3>& posWindow, const RenderSettings& settings) {
    if (s.fate != PrimitiveFate::Rasterized || s.xMin > s.xMax || s.yMin > s.yMax) return;
    const int64_t step = int64_t(1) << s.subpixelBits;
    for (int i = 0; i < 3; ++i) s.posWindowXY[i] = glm::dvec2(posWindow[i].x, posWindow[i].y);
    const glm::dvec2& w0 = s.posWindowXY[0];
    const glm::dvec2& w1 = s.posWindowXY[1];
    const glm::dvec2& w2 = s.posWindowXY[2];
    double areaWindow = (w1.x - w0.x) * (w2.y - w0.y) - (w2.x - w0.x) * (w1.y - w0.y);
    if (areaWindow == 0.0) {
        // A sliver that is flat before snapping but not after: weigh by the snapped positions.
        for (int i = 0; i < 3; ++i)
            s.posWindowXY[i] = glm::dvec2(double(s.snapped[i][0]) / step + 0.5, double(s.snapped[i][1]) / step + 0.5);
        areaWindow = double(s.doubleArea) / double(step * step);
    }
    s.invDoubleAreaWindow = 1.0 / areaWindow;

    // The winding llvmpipe orders by is the snapped area's, as here.
    const std::array<int, 3> o = llvmpipeSetupOrder(s.doubleArea > 0, settings.provoking);
    s.depthPlane = llvmpipeDepthPlane(posWindow[o[0]], posWindow[o[1]], posWindow[o[2]]);
}

TriangleSetup setupTriangle(const std::array<glm::vec3, 3>& posWindow, const RenderSettings& settings,
                            bool frontFaceCcw, std::optional<CullMode> meshCull) {
    TriangleSetup s = setupCoverage(posWindow, settings, frontFaceCcw, meshCull);
    setupInterpolation(s, posWindow, settings);
    return s;
}

glm::dvec3 screenBarycentrics(const TriangleSetup& s, int x, int y) {
    Vec3<double> b = screenBarycentricsAtPixel<double>(s, x, y);
    return {b.x, b.y, b.z};
}

glm::vec3 screenBarycentricsFloat(const TriangleSetup& s, int x, int y) {
    Vec3<float> b = screenBarycentricsAtPixel<float>(s, x, y);
    return {b.x, b.y, b.z};
}

}  // namespace pl
