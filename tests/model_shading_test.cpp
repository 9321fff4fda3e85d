// Stage 6's shading equation, term by term, against values worked by hand:
//   β = φ/(4π d²);  diffuse = β C_d (ρ/π)(n·l);  specular = β C_s cos^k (n·l).
#include <gtest/gtest.h>

#include <cmath>

#include "model/shading.h"

using namespace pl;
using namespace pl::shading;

namespace {
constexpr double kPi = 3.14159265358979323846;

FrameUniforms oneLight(glm::vec3 position, float phi, Brdf brdf) {
    FrameUniforms f;
    f.lightCount = 1;
    f.lightPositionWorld[0] = position;
    f.lightPhi[0] = glm::vec3(phi);
    f.ambient = glm::vec3(0.0f);
    f.brdf = brdf;
    return f;
}
}  // namespace

TEST(Shading, BetaIsTheInverseSquareLaw) {
    // φ = 4π·4 at d = 2: β = 16π / (4π·4) = 1. Twice as far: a quarter.
    EXPECT_NEAR(beta(glm::vec3(16.0f * float(kPi)), 4.0f).x, 1.0, 1e-6);
    EXPECT_NEAR(beta(glm::vec3(16.0f * float(kPi)), 16.0f).x, 0.25, 1e-6);
}

TEST(Shading, LightOnTheSurfaceGivesAFiniteBeta) {
    glm::vec3 b = beta(glm::vec3(1.0f), 0.0f);
    EXPECT_TRUE(std::isfinite(b.x));
    EXPECT_NEAR(b.x, 1.0 / (4.0 * kPi * 1e-8), 1.0);
}

TEST(Shading, LambertHeadOn) {
    // Light 2 above X along n, φ = 16π: β = 1; L = β·C_d·ρ/π·1 = 0.5·0.8/π.
    Material m;
    m.Cd = glm::vec3(0.5f);
    m.rho = 0.8f;
    FrameUniforms f = oneLight({0, 0, 2}, 16.0f * float(kPi), Brdf::Lambert);
    LightTermRecord rec[1];
    glm::vec3 L = shadePoint(f, m, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}, m.Cd, rec);
    EXPECT_NEAR(L.r, 0.5 * 0.8 / kPi, 1e-6);
    EXPECT_NEAR(rec[0].distance, 2.0, 1e-6);
    EXPECT_NEAR(rec[0].nDotL, 1.0, 1e-6);
    EXPECT_NEAR(rec[0].beta.r, 1.0, 1e-6);
}

TEST(Shading, LambertAtSixtyDegreesHalves) {
    // l at 60° from n: n·l = ½, so the diffuse term halves.
    Material m;
    m.Cd = glm::vec3(1.0f);
    m.rho = 1.0f;
    float d = 2.0f;
    glm::vec3 Y(d * std::sin(float(kPi) / 3.0f), 0.0f, d * std::cos(float(kPi) / 3.0f));
    FrameUniforms f = oneLight(Y, 16.0f * float(kPi), Brdf::Lambert);
    glm::vec3 L = shadePoint(f, m, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}, m.Cd, nullptr);
    EXPECT_NEAR(L.r, 0.5 / kPi, 1e-6);
}

TEST(Shading, LightBehindTheSurfaceContributesNothing) {
    Material m;
    FrameUniforms f = oneLight({0, 0, -2}, 100.0f, Brdf::BlinnPhong);
    f.ambient = glm::vec3(0.1f);
    glm::vec3 L = shadePoint(f, m, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}, m.Cd, nullptr);
    EXPECT_FLOAT_EQ(L.r, 0.1f);  // A alone
}

TEST(Shading, EyeBehindTheSurfaceContributesNothing) {
    Material m;
    FrameUniforms f = oneLight({0, 0, 2}, 100.0f, Brdf::Phong);
    glm::vec3 L = shadePoint(f, m, {0, 0, 0}, {0, 0, 1}, {0, 0, -1}, m.Cd, nullptr);
    EXPECT_FLOAT_EQ(L.r, 0.0f);
}

TEST(Shading, MirrorGeometryPhongAndBothBlinnForms) {
    // l and v mirror each other about n at θ = 30°: r = v, h = n.
    //   Phong cos = r·v = 1; Blinn-Phong cos = n·h = 1; the notes' h·v = cos 30°.
    float t = float(kPi) / 6.0f;
    glm::vec3 n(0, 0, 1), l(std::sin(t), 0, std::cos(t)), v(-std::sin(t), 0, std::cos(t));
    glm::vec3 h = safeNormalize(l + v, n);
    glm::vec3 r = reflect(-l, n);
    EXPECT_NEAR(specularCosine(Brdf::Phong, n, l, v, h, r), 1.0, 1e-6);
    EXPECT_NEAR(specularCosine(Brdf::BlinnPhong, n, l, v, h, r), 1.0, 1e-6);
    EXPECT_NEAR(specularCosine(Brdf::BlinnPhongNotes, n, l, v, h, r), std::cos(kPi / 6.0), 1e-6);
    EXPECT_EQ(specularExponent(Brdf::Phong, 8.0f), 8.0f);
    EXPECT_EQ(specularExponent(Brdf::BlinnPhong, 8.0f), 32.0f);
}

TEST(Shading, SpecularTermValue) {
    // Blinn-Phong head-on: β = 1, n·l = 1, n·h = 1: specular = C_s · 1 · 1 = C_s.
    Material m;
    m.Cd = glm::vec3(0.0f);
    m.Cs = glm::vec3(0.25f);
    m.alpha = 10.0f;
    FrameUniforms f = oneLight({0, 0, 2}, 16.0f * float(kPi), Brdf::BlinnPhong);
    LightTermRecord rec[1];
    glm::vec3 L = shadePoint(f, m, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}, m.Cd, rec);
    EXPECT_NEAR(L.r, 0.25, 1e-6);
    EXPECT_NEAR(rec[0].specular.r, 0.25, 1e-6);
}

TEST(Shading, DegenerateCasesStayFinite) {
    // l = −v: h would be normalize(0); zero exponent: 0^0; zero-length normal.
    EXPECT_EQ(safeNormalize(glm::vec3(0.0f), glm::vec3(0, 0, 1)), glm::vec3(0, 0, 1));
    EXPECT_EQ(specularPower(0.0f, 0.0f), 1.0f);
    EXPECT_EQ(specularPower(0.0f, 4.0f), 0.0f);
    EXPECT_EQ(specularPower(0.5f, 1e4f), 0.0f);
}

TEST(Shading, CheckerAlternatesBetweenItsTwoColours) {
    Material m;
    m.Cd = glm::vec3(1.0f);
    m.checkerCd2 = glm::vec3(0.0f);
    m.checkerCount = 2.0f;  // squares of 0.5 in uv
    // Centre of square (0,0), uv = (0.25, 0.25): waves = 1·1 = 1 → t = 1 → C_d.
    EXPECT_NEAR(albedoAt(m, {0.25f, 0.25f}, glm::vec3(1.0f)).r, 1.0, 1e-6);
    // Centre of square (1,0), uv = (0.75, 0.25): waves −1·1 → t = 0 → the second colour.
    EXPECT_NEAR(albedoAt(m, {0.75f, 0.25f}, glm::vec3(1.0f)).r, 0.0, 1e-6);
}
