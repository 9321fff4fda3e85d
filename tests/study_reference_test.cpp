// The study's exact references (core/study/reference.h) on cases worked by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "scene/procedural.h"
#include "study/reference.h"

using namespace pl;
using namespace pl::study;

namespace {
constexpr double kPi = 3.14159265358979323846;

Camera camera(glm::vec3 eye, glm::vec3 target, glm::vec3 up, double fovY) {
    Camera c;
    c.eyeWorld = eye;
    c.targetWorld = target;
    c.upWorld = up;
    c.fovYRadians = float(fovY);
    c.zNear = 1.0f;
    c.zFar = 10.0f;
    return c;
}
}  // namespace

TEST(StudyReference, PixelRayThroughPixelCentre) {
    // 90° field of view: tan 45° = 1. Pixel (0, 0) of 2×2: x_ndc = y_ndc = 2·0.5/2 − 1 = −0.5,
    // d = f − 0.5 s − 0.5 u = (−0.5, −0.5, −1) for f = −z, s = +x, u = +y.
    Ray r = pixelRay(camera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, kPi / 2), 2, 2, 0, 0);
    EXPECT_DOUBLE_EQ(r.origin.z, 5.0);
    // (fovY is stored as a float: tan(float(π/2)/2) = 1 + 4.4e−8.)
    EXPECT_NEAR(r.direction.x, -0.5, 1e-7);
    EXPECT_NEAR(r.direction.y, -0.5, 1e-7);
    EXPECT_NEAR(r.direction.z, -1.0, 1e-12);
}

TEST(StudyReference, RayPlaneGivesTheTrueUv) {
    // The plane of makePlane(4, 1, 1): corner (−2, 0, −2), edges 4x̂ and 4ẑ, uv 0..1.
    PlanePatch p = planePatchFromMesh(makePlane(4.0f, 1, 1.0f));
    EXPECT_EQ(p.corner, glm::dvec3(-2, 0, -2));
    EXPECT_EQ(p.edgeS, glm::dvec3(4, 0, 0));
    EXPECT_EQ(p.edgeT, glm::dvec3(0, 0, 4));
    // From (1, 2, 0) straight down: hit (1, 0, 0) at λ = 2, s = 3/4, t = 1/2.
    auto hit = intersectPlane(Ray{{1, 2, 0}, {0, -1, 0}}, p);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->depth, 2.0, 1e-15);
    EXPECT_NEAR(hit->uv.x, 0.75, 1e-15);
    EXPECT_NEAR(hit->uv.y, 0.5, 1e-15);
    // x = 3 lies outside the square (s = 1.25); a ray parallel to the plane never hits.
    EXPECT_FALSE(intersectPlane(Ray{{3, 2, 0}, {0, -1, 0}}, p));
    EXPECT_FALSE(intersectPlane(Ray{{0, 2, 0}, {1, 0, 0}}, p));
    // Behind the eye: λ < 0.
    EXPECT_FALSE(intersectPlane(Ray{{1, 2, 0}, {0, 1, 0}}, p));
}

TEST(StudyReference, PlaneUvImageLooksStraightDown) {
    // Eye (0, 5, 0) looking down, up −z, tan(fov/2) = 0.5, 2×2 frame. Pixel (0, 0):
    // f = −ŷ, s = f × up = x̂, u = s × f = −ẑ; d = f − 0.25 s − 0.25 u = (−0.25, −1, 0.25);
    // hit (−1.25, 0, 1.25): s = (−1.25 + 2)/4 = 0.1875, t = (1.25 + 2)/4 = 0.8125.
    Scene scene;
    scene.meshes.push_back(makePlane(4.0f, 1, 1.0f));
    scene.camera = camera({0, 5, 0}, {0, 0, 0}, {0, 0, -1}, 2.0 * std::atan(0.5));
    ReferenceImage ref = planeUvReference(scene, 2, 2);
    ASSERT_TRUE(ref.coveredAt(0, 0));
    EXPECT_NEAR(ref.at(0, 0).x, 0.1875, 1e-6);
    EXPECT_NEAR(ref.at(0, 0).y, 0.8125, 1e-6);
    // Pixel (1, 1): d = (0.25, −1, −0.25), hit (1.25, 0, −1.25): uv = (0.8125, 0.1875).
    EXPECT_NEAR(ref.at(1, 1).x, 0.8125, 1e-6);
    EXPECT_NEAR(ref.at(1, 1).y, 0.1875, 1e-6);
}

TEST(StudyReference, RaySphereNearerRootAndExactNormal) {
    // From (0, 0, 5) down −z onto the unit sphere: λ = 4, X = n = (0, 0, 1).
    auto hit = intersectSphere(Ray{{0, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1.0);
    ASSERT_TRUE(hit);
    EXPECT_DOUBLE_EQ(hit->depth, 4.0);
    EXPECT_DOUBLE_EQ(hit->normal.z, 1.0);
    // Offset 0.6: z = √(1 − 0.36) = 0.8, λ = 4.2, n = (0.6, 0, 0.8).
    hit = intersectSphere(Ray{{0.6, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1.0);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->depth, 4.2, 1e-14);
    EXPECT_NEAR(hit->normal.x, 0.6, 1e-14);
    EXPECT_NEAR(hit->normal.z, 0.8, 1e-14);
    EXPECT_FALSE(intersectSphere(Ray{{1.5, 0, 5}, {0, 0, -1}}, {0, 0, 0}, 1.0));
}

namespace {
// A unit sphere seen from (0, 0, 5), one white light at (0, 0, 3) with φ = 16π:
// at X = (0, 0, 1), |Y − X|² = 4 and β = 16π/(4π·4) = 1.
Scene litScene(glm::vec3 lightPos) {
    Scene scene;
    scene.meshes.push_back(makeUvSphere(1.0f, 16));
    scene.meshes[0].material.Cd = glm::vec3(0.8f);
    scene.meshes[0].material.Cs = glm::vec3(0.5f);
    scene.meshes[0].material.rho = 1.0f;
    scene.meshes[0].material.alpha = 16.0f;
    scene.ambient = glm::vec3(0.03f);
    Light light;
    light.positionWorld = lightPos;
    light.color = glm::vec3(1.0f);
    light.intensity = float(16.0 * kPi);
    scene.lights.push_back(light);
    scene.camera = camera({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, kPi / 2);
    return scene;
}
}  // namespace

TEST(StudyReference, ShadingEquationInDouble) {
    Scene scene = litScene({0, 0, 3});
    const Material& m = scene.meshes[0].material;
    // l = v = n = ẑ: n·l = 1, h = ẑ, n·h = 1: L = A + β (C_d ρ/π + C_s) = 0.03 + 0.8/π + 0.5.
    double expected = double(0.03f) + double(0.8f) / kPi + double(0.5f);
    glm::dvec3 L = shadeExact(scene, m, Brdf::BlinnPhong, {0, 0, 1}, {0, 0, 1});
    EXPECT_NEAR(L.x, expected, 1e-6);
    // Phong: r = 2(n·l)n − l = ẑ, r·v = 1: the same.
    EXPECT_NEAR(shadeExact(scene, m, Brdf::Phong, {0, 0, 1}, {0, 0, 1}).y, expected, 1e-6);
    // Lambert: no lobe.
    EXPECT_NEAR(shadeExact(scene, m, Brdf::Lambert, {0, 0, 1}, {0, 0, 1}).z, double(0.03f) + double(0.8f) / kPi, 1e-6);
    // Light behind the surface (n·l < 0): the ambient term alone.
    Scene behind = litScene({0, 0, -3});
    EXPECT_DOUBLE_EQ(shadeExact(behind, m, Brdf::BlinnPhong, {0, 0, 1}, {0, 0, 1}).x, double(0.03f));
}

TEST(StudyReference, SphereImageCentreAndMiss) {
    // 3×3 frame, 90°: the centre pixel looks along −z and hits (0, 0, 1) (the case above);
    // pixel (0, 0) has d = (−2/3, −2/3, −1), passing |(0,0,5) × d|/|d| = 4.71/1.37 = 3.43 from the centre: a miss.
    Scene scene = litScene({0, 0, 3});
    ReferenceImage ref = sphereColourReference(scene, Brdf::BlinnPhong, 3, 3);
    ASSERT_TRUE(ref.coveredAt(1, 1));
    EXPECT_NEAR(ref.at(1, 1).x, double(0.03f) + double(0.8f) / kPi + double(0.5f), 1e-6);
    EXPECT_FALSE(ref.coveredAt(0, 0));
}
