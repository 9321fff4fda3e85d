// The shading equation at its edges (REFERENCE.md, known failure modes): a light
// on the surface, l = −v, n·l < 0, a zero-length normal, α from 0 to 10^4.
// Every result finite; the exact ones worked from the equation by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "model/shading.h"
#include "model/stage1_vertex.h"
#include "model/stage6_fragment.h"
#include "model/stage7_output.h"

using namespace pl;

namespace {
FrameUniforms oneLight(glm::vec3 Y, glm::vec3 eye, float phi) {
    FrameUniforms f;
    f.eyeWorld = eye;
    f.ambient = glm::vec3(0.03f);
    f.lightCount = 1;
    f.lightPositionWorld[0] = Y;
    f.lightPhi[0] = glm::vec3(phi);
    f.brdf = Brdf::BlinnPhong;
    return f;
}
bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
const glm::vec3 kN(0, 0, 1);
}  // namespace

TEST(StabilityShading, LightOnTheSurface) {
    // |Y − X| = 0: β = φ/(4π · 10^−8) (the clamp), l falls back to n: large and finite, saturating to 255.
    Material m;
    FrameUniforms f = oneLight({0, 0, 0}, {0, 0, 5}, 10.0f);
    glm::vec3 L = shading::shadePoint(f, m, {0, 0, 0}, kN, kN, m.Cd, nullptr);
    EXPECT_TRUE(finite(L));
    EXPECT_EQ(unorm8FromFloat(L.x), 255);
    // And approaching it: |Y − X| = 10^−k stays finite all the way.
    for (int k = 1; k <= 30; ++k)
        EXPECT_TRUE(finite(shading::shadePoint(oneLight({0, 0, std::pow(10.0f, -float(k))}, {0, 0, 5}, 10.0f), m,
                                               {0, 0, 0}, kN, kN, m.Cd, nullptr)));
}

TEST(StabilityShading, LightOppositeTheViewerAndBehindTheSurface) {
    Material m;
    // l = −v: h = normalize(l + v) is undefined (falls back to n); n·l and n·v cannot both be > 0,
    // so L = A exactly.
    glm::vec3 v = glm::normalize(glm::vec3(0.3f, 0, 1));
    FrameUniforms f = oneLight(-3.0f * v, 3.0f * v, 100.0f);
    EXPECT_EQ(shading::shadePoint(f, m, {0, 0, 0}, kN, v, m.Cd, nullptr), glm::vec3(0.03f));
    // n·l < 0: light under the surface, L = A.
    FrameUniforms under = oneLight({0, 0, -2}, {0, 0, 5}, 100.0f);
    EXPECT_EQ(shading::shadePoint(under, m, {0, 0, 0}, kN, kN, m.Cd, nullptr), glm::vec3(0.03f));
}

TEST(StabilityShading, ZeroLengthInterpolatedNormal) {
    // Opposite normals interpolated half-way give n = 0: lit.frag takes n = v instead.
    // Light at the eye (0, 0, 2), X = 0, φ = 16π: β = 16π/(4π·4) = 1, n = v = l = ẑ, n·h = 1:
    // L = A + (C_d ρ/π + C_s) = 0.03 + 0.8/π + 0.5 = 0.78465.
    Material m;
    m.Cd = glm::vec3(0.8f);
    m.Cs = glm::vec3(0.5f);
    FrameUniforms f = oneLight({0, 0, 2}, {0, 0, 2}, 16.0f * 3.14159265f);
    VaryingValues in{};
    setVarying<4>(in, Varying::Color, glm::vec4(1));
    RenderSettings s;
    glm::vec4 c = runFragmentShader(in, f, m, s, nullptr, nullptr);
    EXPECT_NEAR(c.x, 0.03 + 0.8 / 3.14159265358979 + 0.5, 1e-5);
}

TEST(StabilityShading, ShininessFromZeroToTenThousand) {
    // Light at (0, 1, 1)·2/√2 (45°), eye straight above: n·l = cos 45° = 0.7071, n·h = cos 22.5° = 0.9239.
    // α = 0: cos^0 = 1, specular = β C_s (n·l). Larger α: (0.9239)^(4α) → 0, monotonically, never NaN.
    Material m;
    m.Cd = glm::vec3(0.0f);  // specular alone
    m.Cs = glm::vec3(1.0f);
    glm::vec3 Y = glm::vec3(0, 1, 1) * 1.41421356f;  // |Y| = 2: β = φ/(16π)
    FrameUniforms f = oneLight(Y, {0, 0, 5}, 16.0f * 3.14159265f);
    double previous = 1e30;
    for (float alpha : {0.0f, 0.5f, 1.0f, 16.0f, 100.0f, 1000.0f, 10000.0f}) {
        m.alpha = alpha;
        glm::vec3 L = shading::shadePoint(f, m, {0, 0, 0}, kN, kN, m.Cd, nullptr) - f.ambient;
        ASSERT_TRUE(finite(L)) << alpha;
        double expected = 0.70710678 * std::pow(0.92387953, 4.0 * alpha);  // β = 1
        EXPECT_NEAR(L.x, expected, 1e-5) << alpha;
        EXPECT_LE(L.x, previous);
        previous = L.x;
    }
}
