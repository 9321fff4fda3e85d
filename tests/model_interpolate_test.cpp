// Stage 5, interpolation, on piglit's interpolation geometry (REFERENCE.md):
// eye-space vertices (−1,−1,−1), (0,2,−2), (3,−3,−3) coloured R, G, B,
// glFrustum(−1, 1, −1, 1, near 1, far 3). At every covered pixel the expected
// values come from geometry, not from the pipeline's own formulas:
//   smooth        = the 3D barycentrics of the point where the pixel's eye ray
//                   meets the triangle (what perspective-correct means);
//   noperspective = the 2D barycentrics of the pixel centre among the projected
//                   vertices, found by solving the 2×2 system;
//   flat          = the provoking (last) vertex's value: blue.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "model/stage1_vertex.h"
#include "model/stage3_viewport.h"
#include "model/stage4_raster.h"
#include "model/stage5_interpolate.h"

using namespace pl;

namespace {

const glm::dvec3 kEye[3] = {{-1, -1, -1}, {0, 2, -2}, {3, -3, -3}};
constexpr int kSize = 96;
constexpr double kNear = 1.0;

struct PiglitTriangle {
    std::array<ClippedVertex, 3> v;
    TriangleSetup raster;
    RenderSettings settings;
};

PiglitTriangle makeSetup(Qualifier q) {
    PiglitTriangle s;
    s.settings.width = s.settings.height = kSize;
    s.settings.setAllQualifiers(q);
    glm::mat4 clipFromEye = glm::frustum(-1.0f, 1.0f, -1.0f, 1.0f, float(kNear), 3.0f);
    Viewport vp = makeViewport(s.settings);
    std::array<glm::vec3, 3> win;
    for (int i = 0; i < 3; ++i) {
        s.v[i].posClip = clipFromEye * glm::vec4(glm::vec3(kEye[i]), 1.0f);
        WindowPosition w = windowFromClip(s.v[i].posClip, vp);
        s.v[i].posWindow = w.posWindow;
        s.v[i].invW = w.invW;
        glm::vec4 color(0.0f, 0.0f, 0.0f, 1.0f);
        color[i] = 1.0f;
        setVarying<4>(s.v[i].varyings, Varying::Color, color);
        win[i] = w.posWindow;
    }
    s.raster = setupTriangle(win, s.settings);
    return s;
}

// Where the eye ray through window point (xw, yw) meets the triangle, as 3D barycentrics.
glm::dvec3 barycentrics3D(double xw, double yw) {
    double xn = 2.0 * xw / kSize - 1.0, yn = 2.0 * yw / kSize - 1.0;
    glm::dvec3 dir(xn / kNear, yn / kNear, -1.0);  // glFrustum(−1,1,−1,1,n,…): x_e/(−z_e) = x_ndc/n
    glm::dvec3 e1 = kEye[1] - kEye[0], e2 = kEye[2] - kEye[0];
    glm::dvec3 normal = glm::cross(e1, e2);
    double s = glm::dot(normal, kEye[0]) / glm::dot(normal, dir);
    glm::dvec3 p = s * dir;
    // Solve p − P0 = b1·e1 + b2·e2 by areas.
    double area = glm::dot(normal, normal);
    double b1 = glm::dot(glm::cross(p - kEye[0], e2), normal) / area;
    double b2 = glm::dot(glm::cross(e1, p - kEye[0]), normal) / area;
    return {1.0 - b1 - b2, b1, b2};
}

glm::dvec3 barycentrics2D(const PiglitTriangle& s, double x, double y) {
    glm::dvec2 p0(s.v[0].posWindow), p1(s.v[1].posWindow), p2(s.v[2].posWindow);
    // [p1−p0  p2−p0] (b1, b2)ᵀ = p − p0, by Cramer's rule.
    glm::dvec2 a = p1 - p0, b = p2 - p0, r = glm::dvec2(x, y) - p0;
    double det = a.x * b.y - a.y * b.x;
    double b1 = (r.x * b.y - r.y * b.x) / det, b2 = (a.x * r.y - a.y * r.x) / det;
    return {1.0 - b1 - b2, b1, b2};
}

}  // namespace

TEST(InterpolateStage, SmoothIsPerspectiveCorrect) {
    PiglitTriangle s = makeSetup(Qualifier::Smooth);
    int checked = 0;
    double worst = 0.0;
    rasterizeTriangle(s.raster, [&](int x, int y) {
        InterpolatedFragment f = interpolateFragment(s.v, screenBarycentrics(s.raster, x, y), s.settings);
        glm::dvec3 expected = barycentrics3D(x + 0.5, y + 0.5);
        glm::vec4 c = getVarying<4>(f.varyings, Varying::Color);
        for (int i = 0; i < 3; ++i) worst = std::max(worst, std::abs(c[i] - expected[i]));
        ++checked;
    });
    EXPECT_GT(checked, 500);
    // float window positions carry ~1e-7 relative error into the weights.
    EXPECT_LT(worst, 2e-5);
}

TEST(InterpolateStage, NoperspectiveIsLinearInWindowSpace) {
    PiglitTriangle s = makeSetup(Qualifier::NoPerspective);
    double worst = 0.0, worstVsSmooth = 0.0;
    rasterizeTriangle(s.raster, [&](int x, int y) {
        InterpolatedFragment f = interpolateFragment(s.v, screenBarycentrics(s.raster, x, y), s.settings);
        glm::dvec3 expected = barycentrics2D(s, x + 0.5, y + 0.5);
        glm::dvec3 perspective = barycentrics3D(x + 0.5, y + 0.5);
        glm::vec4 c = getVarying<4>(f.varyings, Varying::Color);
        for (int i = 0; i < 3; ++i) {
            worst = std::max(worst, std::abs(c[i] - expected[i]));
            worstVsSmooth = std::max(worstVsSmooth, std::abs(c[i] - perspective[i]));
        }
    });
    EXPECT_LT(worst, 1e-5);
    // The two methods really differ on this geometry (w from 1 to 3).
    EXPECT_GT(worstVsSmooth, 0.05);
}

TEST(InterpolateStage, FlatIsTheLastVertex) {
    PiglitTriangle s = makeSetup(Qualifier::Flat);
    int checked = 0;
    rasterizeTriangle(s.raster, [&](int x, int y) {
        InterpolatedFragment f = interpolateFragment(s.v, screenBarycentrics(s.raster, x, y), s.settings);
        EXPECT_EQ(getVarying<4>(f.varyings, Varying::Color), glm::vec4(0, 0, 1, 1));
        ++checked;
    });
    EXPECT_GT(checked, 500);
    s.settings.provoking = ProvokingVertex::First;
    InterpolatedFragment f = interpolateFragment(s.v, glm::dvec3(1.0 / 3.0), s.settings);
    EXPECT_EQ(getVarying<4>(f.varyings, Varying::Color), glm::vec4(1, 0, 0, 1));
}

TEST(InterpolateStage, DepthAndInvWAreLinearInWindowSpace) {
    PiglitTriangle s = makeSetup(Qualifier::Smooth);
    rasterizeTriangle(s.raster, [&](int x, int y) {
        glm::dvec3 b = barycentrics2D(s, x + 0.5, y + 0.5);
        InterpolatedFragment f = interpolateFragment(s.v, screenBarycentrics(s.raster, x, y), s.settings);
        double z = b[0] * s.v[0].posWindow.z + b[1] * s.v[1].posWindow.z + b[2] * s.v[2].posWindow.z;
        EXPECT_NEAR(f.zWindow, std::clamp(z, 0.0, 1.0), 1e-6);
        // 1/w at the fragment is 1/(−z_eye) of the point the ray hits.
        glm::dvec3 b3 = barycentrics3D(x + 0.5, y + 0.5);
        double zEye = b3[0] * kEye[0].z + b3[1] * kEye[1].z + b3[2] * kEye[2].z;
        EXPECT_NEAR(f.invW, 1.0 / -zEye, 1e-5);
    });
}
