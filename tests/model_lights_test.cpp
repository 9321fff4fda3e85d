// KHR_lights_punctual in the shading equation (docs/lights.md), each β worked
// out by hand at a chosen point X on the plane z = 0 with n = ẑ:
//   point (candela):  β = I/d²                          (φ = 4π·I)
//   spot:             β = I/d² · clamp(cos θ · s + o, 0, 1)²
//   directional:      β = E, l = −direction, whatever X
//   range:            β · clamp(1 − (d/range)⁴, 0, 1)
// The Scene → uniforms step (core/uniforms.cpp) is part of what is tested: the
// lights are written as a glTF file gives them, not as uniforms.
#include <gtest/gtest.h>

#include <cmath>

#include "model/model_engine.h"
#include "model/shading.h"
#include "scene/builtin_scenes.h"
#include "uniforms.h"

using namespace pl;

namespace {
constexpr double kPi = 3.14159265358979323846;

// One light, Lambert, no ambient; L_o's diffuse term and the light's record at X.
struct Lit {
    glm::vec3 radiance;
    LightTermRecord record;
};
Lit shadeAt(const Light& light, glm::vec3 X) {
    Scene scene;
    scene.ambient = glm::vec3(0.0f);
    scene.lights.push_back(light);
    RenderSettings settings;
    settings.brdf = Brdf::Lambert;
    FrameUniforms frame = makeFrameUniforms(scene, settings);
    Material m;
    m.Cd = glm::vec3(1.0f);
    m.rho = 1.0f;
    Lit out{};
    // The eye straight above X: n·v = 1.
    out.radiance = shading::shadePoint(frame, m, X, {0, 0, 1}, {0, 0, 1}, m.Cd, &out.record);
    return out;
}

Light candela(Light::Type type, glm::vec3 position, float intensity) {
    Light l;
    l.type = type;
    l.unit = Light::Unit::Candela;
    l.positionWorld = position;
    l.intensity = intensity;
    return l;
}
}  // namespace

TEST(Lights, CandelaPointLightIsIOverDSquared) {
    // I = 8 cd, 2 above X: β = 8/4 = 2 (and φ = 4π·8 = 100.53).
    Lit lit = shadeAt(candela(Light::Type::Point, {0, 0, 2}, 8.0f), {0, 0, 0});
    EXPECT_NEAR(lit.record.beta.r, 2.0, 1e-5);
    EXPECT_NEAR(lit.record.phi.r, 4.0 * kPi * 8.0, 1e-4);
    EXPECT_EQ(lit.record.type, 0);
    EXPECT_EQ(lit.record.spotFactor, 1.0f);
    EXPECT_EQ(lit.record.rangeWindow, 1.0f);
    // Lambert head-on: L = β · C_d · ρ/π · 1.
    EXPECT_NEAR(lit.radiance.r, 2.0 / kPi, 1e-6);
}

TEST(Lights, PowerUnitKeepsTheLessonsMeaning) {
    // A lesson's φ = colour · intensity: φ = 16π at d = 2 gives β = 1, not 4π times it.
    Light l;
    l.positionWorld = {0, 0, 2};
    l.intensity = 16.0f * float(kPi);
    EXPECT_NEAR(shadeAt(l, {0, 0, 0}).record.beta.r, 1.0, 1e-5);
}

TEST(Lights, SpotFalloffBetweenTheCones) {
    // A spot 2 above the origin pointing down −z; inner 0, outer 60°: scale =
    // 1/(cos 0 − cos 60°) = 2, offset = −cos 60° · 2 = −1.
    Light spot = candela(Light::Type::Spot, {0, 0, 2}, 8.0f);
    spot.directionWorld = {0, 0, -1};
    spot.innerConeAngle = 0.0f;
    spot.outerConeAngle = float(kPi / 3.0);
    // X = (2, 0, 0): 45° off the axis, cos θ = √½, d² = 8.
    //   t = √½ · 2 − 1 = 0.414214, spot = t² = 0.171573; β = 8/8 · spot.
    Lit at45 = shadeAt(spot, {2, 0, 0});
    const double t = std::sqrt(0.5) * 2.0 - 1.0;
    EXPECT_NEAR(at45.record.spotFactor, t * t, 1e-5);
    EXPECT_NEAR(at45.record.beta.r, t * t, 1e-5);
    EXPECT_EQ(at45.record.type, 1);
    // Straight below: cos θ = 1, t = 1: the full I/d² = 2.
    Lit below = shadeAt(spot, {0, 0, 0});
    EXPECT_NEAR(below.record.spotFactor, 1.0, 1e-6);
    EXPECT_NEAR(below.record.beta.r, 2.0, 1e-5);
    // X = (4, 0, 0): θ = atan 2 = 63.4° > 60°: outside the outer cone, no light at all.
    Lit outside = shadeAt(spot, {4, 0, 0});
    EXPECT_EQ(outside.record.spotFactor, 0.0f);
    EXPECT_EQ(outside.record.beta.r, 0.0f);
    EXPECT_EQ(outside.radiance.r, 0.0f);
}

TEST(Lights, SpotInsideTheInnerConeIsFull) {
    // inner 30°, outer 40°: at 20° off the axis the factor is clamped to 1.
    Light spot = candela(Light::Type::Spot, {0, 0, 2}, 8.0f);
    spot.innerConeAngle = float(30.0 * kPi / 180.0);
    spot.outerConeAngle = float(40.0 * kPi / 180.0);
    const double x = 2.0 * std::tan(20.0 * kPi / 180.0);
    Lit lit = shadeAt(spot, {float(x), 0, 0});
    EXPECT_EQ(lit.record.spotFactor, 1.0f);
    // At 35°, halfway in cos: t = (cos 35° − cos 40°)/(cos 30° − cos 40°).
    const double x35 = 2.0 * std::tan(35.0 * kPi / 180.0);
    const double t = (std::cos(35.0 * kPi / 180.0) - std::cos(40.0 * kPi / 180.0)) /
                     (std::cos(30.0 * kPi / 180.0) - std::cos(40.0 * kPi / 180.0));
    Lit rim = shadeAt(spot, {float(x35), 0, 0});
    EXPECT_NEAR(rim.record.spotFactor, t * t, 2e-5);
    EXPECT_NEAR(rim.record.beta.r, 8.0 / (4.0 + x35 * x35) * t * t, 2e-5);
}

TEST(Lights, DirectionalHasNoFalloff) {
    // E = 3 lux, colour (1, 0.5, 0.25), travelling down −z at 60° from n:
    // β = E·colour everywhere, l = −direction, diffuse = β · 1/π · cos 60°.
    Light sun;
    sun.type = Light::Type::Directional;
    sun.unit = Light::Unit::Lux;
    sun.color = {1.0f, 0.5f, 0.25f};
    sun.intensity = 3.0f;
    sun.directionWorld = glm::vec3(-std::sin(float(kPi) / 3.0f), 0.0f, -std::cos(float(kPi) / 3.0f));
    for (glm::vec3 X : {glm::vec3(0.0f), glm::vec3(100.0f, -50.0f, 0.0f)}) {
        Lit lit = shadeAt(sun, X);
        EXPECT_EQ(lit.record.type, 2);
        EXPECT_NEAR(lit.record.beta.r, 3.0, 1e-6);
        EXPECT_NEAR(lit.record.beta.g, 1.5, 1e-6);
        EXPECT_NEAR(lit.record.beta.b, 0.75, 1e-6);
        EXPECT_NEAR(lit.record.l.x, std::sin(kPi / 3.0), 1e-6);
        EXPECT_NEAR(lit.record.nDotL, 0.5, 1e-6);
        EXPECT_NEAR(lit.radiance.r, 3.0 / kPi * 0.5, 1e-6);
    }
}

TEST(Lights, RangeWindow) {
    // I = 8, range 4: at d = 2, window = 1 − (2/4)⁴ = 0.9375, β = 8/4 · 0.9375 = 1.875.
    Light lamp = candela(Light::Type::Point, {0, 0, 2}, 8.0f);
    lamp.range = 4.0f;
    Lit near = shadeAt(lamp, {0, 0, 0});
    EXPECT_NEAR(near.record.rangeWindow, 0.9375, 1e-6);
    EXPECT_NEAR(near.record.beta.r, 1.875, 1e-5);
    // At d = √(2² + 3²) = √13 ≈ 3.606: window = 1 − (13/16)² = 0.339844.
    Lit farther = shadeAt(lamp, {3, 0, 0});
    EXPECT_NEAR(farther.record.rangeWindow, 1.0 - (13.0 / 16.0) * (13.0 / 16.0), 1e-5);
    EXPECT_NEAR(farther.record.beta.r, 8.0 / 13.0 * (1.0 - (13.0 / 16.0) * (13.0 / 16.0)), 1e-5);
    // Beyond the range (d = √20 > 4): none.
    Lit beyond = shadeAt(lamp, {4, 0, 0});
    EXPECT_EQ(beyond.record.rangeWindow, 0.0f);
    EXPECT_EQ(beyond.radiance.r, 0.0f);
}

TEST(Lights, SpotUniformsAreTheSpecsScaleAndOffset) {
    Scene scene;
    Light spot = candela(Light::Type::Spot, {0, 0, 0}, 1.0f);
    spot.innerConeAngle = 0.25f;
    spot.outerConeAngle = 0.5f;
    scene.lights.push_back(spot);
    FrameUniforms u = makeFrameUniforms(scene, RenderSettings{});
    const double scale = 1.0 / (std::cos(0.25) - std::cos(0.5));
    EXPECT_NEAR(u.lightSpotScale[0], scale, 1e-3);
    EXPECT_NEAR(u.lightSpotOffset[0], -std::cos(0.5) * scale, 1e-3);
    EXPECT_EQ(u.lightType[0], 1);
}

TEST(Exposure, ScalesTheColourAndEmissionAddsBeforeIt) {
    // One triangle facing the eye, no lights, ambient A = 0.1, emissive 0.2:
    // fragColor.rgb = exposure · (A + emissive) = 0.5 · 0.3 = 0.15 → round(0.15 · 255) = 38.
    std::optional<Scene> scene = makeBuiltinScene("triangle");
    ASSERT_TRUE(scene);
    scene->lights.clear();
    scene->ambient = glm::vec3(0.1f);
    for (Mesh& m : scene->meshes) m.material.emissive = glm::vec3(0.2f);
    RenderSettings settings;
    settings.width = 64;
    settings.height = 48;
    settings.exposure = 0.5f;
    const int x = 32, y = 20;
    auto r = renderModel(*scene, settings, TraceRequest::pixel(x, y));
    ASSERT_TRUE(r.ok()) << r.error().message();
    auto fragments = r->trace.fragmentsAt(x, y);
    ASSERT_FALSE(fragments.empty()) << "the triangle covers the frame's centre";
    const FragmentRecord& f = *fragments.back();
    EXPECT_EQ(f.shading.exposure, 0.5f);
    EXPECT_EQ(f.shading.emissive, glm::vec3(0.2f));
    EXPECT_NEAR(f.shading.color.r, 0.15, 1e-6);
    EXPECT_EQ(f.rgba8[0], 38);
    // Out of range: an error, not a frame.
    settings.exposure = 0.0f;
    EXPECT_FALSE(renderModel(*scene, settings, TraceRequest::off()).ok());
}
