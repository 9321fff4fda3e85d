// Tests for core/scene: scene.cpp (camera matrices, bounds, framing, light rig),
// procedural.cpp (plane, cube, UV sphere) and builtin_scenes.cpp.
// Expected numbers come from the formulas in the comments, not from the code.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/builtin_scenes.h"
#include "scene/procedural.h"
#include "scene/scene.h"

namespace pl {
namespace {

constexpr float kPi = 3.14159265358979f;

// Every triangle (a, b, c) of the mesh is CCW seen from the side its vertex
// normals point to: (b − a) × (c − a) · (n_a + n_b + n_c) > 0.
void expectCcwOutward(const Mesh& mesh) {
    for (size_t t = 0; t < mesh.indices.size(); t += 3) {
        uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        glm::vec3 faceNormal = glm::cross(mesh.posObject[b] - mesh.posObject[a], mesh.posObject[c] - mesh.posObject[a]);
        glm::vec3 vertexNormals = mesh.normalObject[a] + mesh.normalObject[b] + mesh.normalObject[c];
        ASSERT_GT(glm::dot(faceNormal, vertexNormals), 0.0f) << mesh.name << " triangle " << t / 3;
    }
}

void expectWellFormed(const Mesh& mesh) {
    const size_t n = mesh.vertexCount();
    ASSERT_GT(n, 0u);
    EXPECT_EQ(mesh.normalObject.size(), n);
    EXPECT_EQ(mesh.color.size(), n);
    EXPECT_EQ(mesh.uv.size(), n);
    EXPECT_EQ(mesh.indices.size() % 3, 0u);
    for (uint32_t index : mesh.indices) ASSERT_LT(index, n);
    for (const glm::vec3& normal : mesh.normalObject) ASSERT_NEAR(glm::length(normal), 1.0f, 1e-5f);
}

// ---------------------------------------------------------------- procedural

TEST(Procedural, PlaneCountsAndLayout) {
    // cells × cells quads: (cells+1)² vertices, 2·cells² triangles.
    Mesh plane = makePlane(2.0f, 4, 3.0f);
    expectWellFormed(plane);
    EXPECT_EQ(plane.vertexCount(), 25u);
    EXPECT_EQ(plane.triangleCount(), 32u);
    for (size_t i = 0; i < plane.vertexCount(); ++i) {
        EXPECT_EQ(plane.posObject[i].y, 0.0f);
        EXPECT_LE(std::abs(plane.posObject[i].x), 1.0f);
        EXPECT_LE(std::abs(plane.posObject[i].z), 1.0f);
        EXPECT_EQ(plane.normalObject[i], glm::vec3(0.0f, 1.0f, 0.0f));
        EXPECT_EQ(plane.color[i], glm::vec4(1.0f));
        // u runs with x, v with z, 0..uvScale: u = 3 (x + 1)/2.
        EXPECT_NEAR(plane.uv[i].x, 3.0f * (plane.posObject[i].x + 1.0f) / 2.0f, 1e-6f);
        EXPECT_NEAR(plane.uv[i].y, 3.0f * (plane.posObject[i].z + 1.0f) / 2.0f, 1e-6f);
    }
    // CCW seen from +y.
    expectCcwOutward(plane);
}

TEST(Procedural, PlaneClampsAbsurdParameters) {
    // Size −3 → 1 and cells 0 → 1: a single quad from −0.5 to 0.5.
    Mesh tiny = makePlane(-3.0f, 0);
    EXPECT_EQ(tiny.vertexCount(), 4u);
    EXPECT_EQ(tiny.triangleCount(), 2u);
    EXPECT_EQ(tiny.posObject.front(), glm::vec3(-0.5f, 0.0f, -0.5f));
    EXPECT_EQ(tiny.posObject.back(), glm::vec3(0.5f, 0.0f, 0.5f));
    // Cells above the 1024 limit are clamped: 1025² vertices, 2·1024² triangles.
    Mesh huge = makePlane(1.0f, 1 << 20);
    EXPECT_EQ(huge.vertexCount(), 1025u * 1025u);
    EXPECT_EQ(huge.triangleCount(), 2u * 1024u * 1024u);
}

TEST(Procedural, CubeHas24VerticesAndFlatOutwardFaces) {
    Mesh cube = makeCube(2.0f);
    expectWellFormed(cube);
    EXPECT_EQ(cube.vertexCount(), 24u);
    EXPECT_EQ(cube.triangleCount(), 12u);
    for (size_t i = 0; i < cube.vertexCount(); ++i) {
        const glm::vec3& p = cube.posObject[i];
        const glm::vec3& n = cube.normalObject[i];
        // Corners at ±1, on the face plane their normal names: p · n = size/2 = 1.
        for (int c = 0; c < 3; ++c) EXPECT_EQ(std::abs(p[c]), 1.0f);
        EXPECT_FLOAT_EQ(glm::dot(p, n), 1.0f);
        // An axis normal: one component ±1, the others 0.
        EXPECT_FLOAT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f);
    }
    // Each of the six axis directions is the normal of exactly 4 vertices.
    for (glm::vec3 axis : {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, -1, 0),
                           glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)}) {
        int count = 0;
        for (const glm::vec3& n : cube.normalObject) count += (n == axis);
        EXPECT_EQ(count, 4);
    }
    expectCcwOutward(cube);
    // Outward also in the geometric sense: the face normal points away from the centre.
    for (size_t t = 0; t < cube.indices.size(); t += 3) {
        glm::vec3 a = cube.posObject[cube.indices[t]], b = cube.posObject[cube.indices[t + 1]],
                  c = cube.posObject[cube.indices[t + 2]];
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f), 0.0f);
    }
}

TEST(Procedural, UvSphereCountsRadiusAndWinding) {
    // segments S around, rings R = S/2: (R+1)(S+1) vertices (poles and seam
    // repeated), S·(2R − 2) triangles (one per segment in each polar band).
    Mesh sphere = makeUvSphere(1.5f, 16);
    expectWellFormed(sphere);
    EXPECT_EQ(sphere.vertexCount(), 9u * 17u);
    EXPECT_EQ(sphere.triangleCount(), 16u * 14u);
    for (size_t i = 0; i < sphere.vertexCount(); ++i) {
        EXPECT_NEAR(glm::length(sphere.posObject[i]), 1.5f, 1e-5f);
        // Smooth normals: n = p / r.
        EXPECT_NEAR(glm::length(sphere.normalObject[i] - sphere.posObject[i] / 1.5f), 0.0f, 1e-5f);
        EXPECT_GE(sphere.uv[i].x, 0.0f);
        EXPECT_LE(sphere.uv[i].x, 1.0f);
        EXPECT_GE(sphere.uv[i].y, 0.0f);
        EXPECT_LE(sphere.uv[i].y, 1.0f);
    }
    expectCcwOutward(sphere);
    // No triangle has zero area (the degenerate pole triangles are left out).
    for (size_t t = 0; t < sphere.indices.size(); t += 3) {
        glm::vec3 a = sphere.posObject[sphere.indices[t]], b = sphere.posObject[sphere.indices[t + 1]],
                  c = sphere.posObject[sphere.indices[t + 2]];
        EXPECT_GT(glm::length(glm::cross(b - a, c - a)), 1e-6f);
        // Outward: the face normal points away from the centre.
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), a + b + c), 0.0f);
    }
    // The area, against the polyhedron's own formula: each band between polar
    // angles θ₁, θ₂ is S planar isosceles trapezoids (triangles at the poles) with
    // parallel sides c(θ) = 2r sin θ sin(π/S) and height the distance between the
    // sides' midpoints, at radius ϱ(θ) = r sin θ cos(π/S) and height r cos θ.
    const int S = 16, R = 8;
    const double r = 1.5, pi = 3.14159265358979323846;
    double expected = 0.0;
    for (int band = 0; band < R; ++band) {
        double t1 = pi * band / R, t2 = pi * (band + 1) / R;
        double c1 = 2 * r * std::sin(t1) * std::sin(pi / S), c2 = 2 * r * std::sin(t2) * std::sin(pi / S);
        double dRadius = r * (std::sin(t1) - std::sin(t2)) * std::cos(pi / S);
        double dHeight = r * (std::cos(t1) - std::cos(t2));
        expected += S * 0.5 * (c1 + c2) * std::sqrt(dRadius * dRadius + dHeight * dHeight);
    }
    double area = 0.0;
    for (size_t t = 0; t < sphere.indices.size(); t += 3) {
        glm::vec3 a = sphere.posObject[sphere.indices[t]], b = sphere.posObject[sphere.indices[t + 1]],
                  c = sphere.posObject[sphere.indices[t + 2]];
        area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
    EXPECT_NEAR(area, expected, 1e-4 * expected);
    EXPECT_LT(area, 4.0 * pi * r * r);  // inscribed: less than the sphere's 4πr²
}

TEST(Procedural, UvSphereClampsSegments) {
    // Segments 1 → 3, rings max(3/2, 2) = 2: 3 · 4 = 12 vertices, 3 · 2 = 6 triangles.
    Mesh sphere = makeUvSphere(0.0f, 1);
    EXPECT_EQ(sphere.vertexCount(), 12u);
    EXPECT_EQ(sphere.triangleCount(), 6u);
    EXPECT_NEAR(glm::length(sphere.posObject[5]), 1.0f, 1e-6f);  // radius 0 → 1
    expectCcwOutward(sphere);
}

// ---------------------------------------------------------------- scene.cpp

TEST(SceneCamera, ViewFromWorldPutsTheEyeAtTheOriginLookingDownMinusZ) {
    Camera camera;
    camera.eyeWorld = {1.0f, 2.0f, 3.0f};
    camera.targetWorld = {1.0f, 2.0f, -7.0f};  // straight down −z, 10 away
    glm::mat4 viewFromWorld = camera.viewFromWorld();
    glm::vec4 eyeView = viewFromWorld * glm::vec4(camera.eyeWorld, 1.0f);
    glm::vec4 targetView = viewFromWorld * glm::vec4(camera.targetWorld, 1.0f);
    EXPECT_NEAR(glm::length(glm::vec3(eyeView)), 0.0f, 1e-6f);
    EXPECT_NEAR(targetView.x, 0.0f, 1e-6f);
    EXPECT_NEAR(targetView.y, 0.0f, 1e-6f);
    EXPECT_NEAR(targetView.z, -10.0f, 1e-5f);
    // A point one unit up in the world is one unit up in view space.
    glm::vec4 upView = viewFromWorld * glm::vec4(camera.eyeWorld + glm::vec3(0, 1, 0), 1.0f);
    EXPECT_NEAR(upView.y, 1.0f, 1e-6f);
}

TEST(SceneCamera, ClipFromViewFollowsGlConventions) {
    Camera camera;
    camera.fovYRadians = kPi / 2.0f;  // tan(fovY/2) = 1
    camera.zNear = 0.5f;
    camera.zFar = 50.0f;
    glm::mat4 clipFromView = camera.clipFromView(2.0f);
    // GL: z_ndc = −1 on the near plane, +1 on the far plane, w_clip = −z_view.
    glm::vec4 onNear = clipFromView * glm::vec4(0.0f, 0.0f, -0.5f, 1.0f);
    glm::vec4 onFar = clipFromView * glm::vec4(0.0f, 0.0f, -50.0f, 1.0f);
    EXPECT_NEAR(onNear.w, 0.5f, 1e-6f);
    EXPECT_NEAR(onNear.z / onNear.w, -1.0f, 1e-5f);
    EXPECT_NEAR(onFar.z / onFar.w, 1.0f, 1e-5f);
    // x_ndc = x_view / (−z_view · tan(fovY/2) · aspect): the point (2, 1, −1) is at
    // the top-right corner (1, 1) for aspect 2.
    glm::vec4 corner = clipFromView * glm::vec4(2.0f, 1.0f, -1.0f, 1.0f);
    EXPECT_NEAR(corner.x / corner.w, 1.0f, 1e-5f);
    EXPECT_NEAR(corner.y / corner.w, 1.0f, 1e-5f);
}

TEST(SceneBounds, WorldBoundsApplyTheTransform) {
    Scene scene;
    EXPECT_TRUE(worldBounds(scene).empty);
    Mesh cube = makeCube(2.0f);
    cube.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(10.0f, -2.0f, 3.0f));
    scene.meshes.push_back(cube);
    Bounds bounds = worldBounds(scene);
    EXPECT_FALSE(bounds.empty);
    EXPECT_EQ(bounds.min, glm::vec3(9.0f, -3.0f, 2.0f));
    EXPECT_EQ(bounds.max, glm::vec3(11.0f, -1.0f, 4.0f));
    EXPECT_EQ(scene.triangleCount(), 12u);
}

// All of a scene's vertices, in clip space, strictly inside the view volume
// −w < x, y, z < w (GL 4.6 §13.7): nothing needs clipping.
void expectWholeSceneInView(const Scene& scene, float aspect, float margin = 1.0f) {
    glm::mat4 clipFromWorld = scene.camera.clipFromView(aspect) * scene.camera.viewFromWorld();
    for (const Mesh& mesh : scene.meshes) {
        for (const glm::vec3& p : mesh.posObject) {
            glm::vec4 posClip = clipFromWorld * mesh.worldFromObject * glm::vec4(p, 1.0f);
            ASSERT_GT(posClip.w, 0.0f) << scene.id;
            ASSERT_LT(std::abs(posClip.x), margin * posClip.w) << scene.id;
            ASSERT_LT(std::abs(posClip.y), margin * posClip.w) << scene.id;
            ASSERT_LT(std::abs(posClip.z), posClip.w) << scene.id;
        }
    }
}

TEST(SceneFraming, FrameCameraOnBoundsShowsEverythingUnclipped) {
    Scene scene;
    Mesh sphere = makeUvSphere(2.0f, 32);
    sphere.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(10.0f, -2.0f, 3.0f));
    scene.meshes.push_back(sphere);
    frameCameraOnBounds(scene);
    EXPECT_GT(scene.camera.zNear, 0.0f);
    EXPECT_GT(scene.camera.zFar, scene.camera.zNear);
    EXPECT_EQ(scene.camera.targetWorld, glm::vec3(10.0f, -2.0f, 3.0f));
    // Square and 4:3 frames both show it all.
    expectWholeSceneInView(scene, 1.0f);
    expectWholeSceneInView(scene, 4.0f / 3.0f);
    ASSERT_FALSE(scene.notes.empty());
    EXPECT_NE(scene.notes.back().find("camera"), std::string::npos);
}

TEST(SceneFraming, EmptySceneKeepsTheDefaultCamera) {
    Scene scene;
    frameCameraOnBounds(scene);
    EXPECT_EQ(scene.camera.eyeWorld, Camera{}.eyeWorld);
    EXPECT_EQ(scene.notes.size(), 1u);
}

TEST(SceneLights, DefaultRigIsWarmAndCoolWithBetaOfOrderOne) {
    Scene scene;
    scene.meshes.push_back(makeUvSphere(1.0f, 16));
    addDefaultLightRig(scene);
    ASSERT_EQ(scene.lights.size(), 2u);
    const Light& warm = scene.lights[0];
    const Light& cool = scene.lights[1];
    EXPECT_GT(warm.color.r, warm.color.b);
    EXPECT_GT(cool.color.b, cool.color.r);
    for (const Light& light : scene.lights) {
        // β = φ/(4π d²) at the centre, with φ the brightest channel.
        float d = glm::length(light.positionWorld);
        float phi = light.intensity * std::max({light.color.r, light.color.g, light.color.b});
        float beta = phi / (4.0f * kPi * d * d);
        EXPECT_GT(beta, 0.3f);
        EXPECT_LT(beta, 5.0f);
        // Outside the object, in front of it (+z, where the framed camera looks from).
        EXPECT_GT(d, 1.5f);
        EXPECT_GT(light.positionWorld.z, 0.0f);
    }
    EXPECT_FALSE(scene.notes.empty());
}

// Issue 12: a file camera looking from −z must not see the model lit from behind.
// The rig is placed in the camera's frame: both lights on the camera's side of
// the centre (towards the eye), the key to the camera's right.
TEST(SceneLights, DefaultRigFollowsTheCamera) {
    Scene scene;
    scene.meshes.push_back(makeUvSphere(1.0f, 16));
    scene.camera.eyeWorld = {0.0f, 0.0f, -5.0f};  // looking from −z towards +z
    scene.camera.targetWorld = {0.0f, 0.0f, 0.0f};
    addDefaultLightRig(scene);
    ASSERT_EQ(scene.lights.size(), 2u);
    for (const Light& light : scene.lights) EXPECT_LT(light.positionWorld.z, -1.5f) << light.name;
    // The camera's right, seen from −z with y up, is world −x; the key is to the right.
    EXPECT_LT(scene.lights[0].positionWorld.x, 0.0f);
    EXPECT_GT(scene.lights[1].positionWorld.x, 0.0f);
    // Above, as from the default camera.
    EXPECT_GT(scene.lights[0].positionWorld.y, 0.0f);
    // The default camera (from +z, y up) gives the world-axis rig: the key at
    // 3 · normalize(1, 1, 1.2) from the centre.
    Scene front;
    front.meshes.push_back(makeUvSphere(1.0f, 16));
    addDefaultLightRig(front);
    const Bounds bounds = worldBounds(front);
    const float radius = 0.5f * glm::length(bounds.max - bounds.min);  // the bounding sphere's, as the rig takes it
    const glm::vec3 expected = 3.0f * radius * glm::vec3(1.0f, 1.0f, 1.2f) / std::sqrt(1.0f + 1.0f + 1.44f);
    const glm::vec3 centre = 0.5f * (bounds.min + bounds.max);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(front.lights[0].positionWorld[k], centre[k] + expected[k], 1e-5f);
}

// ---------------------------------------------------------------- built-ins

TEST(BuiltinScenes, EveryListedIdMakesADrawableLitScene) {
    std::vector<BuiltinSceneInfo> infos = builtinScenes();
    ASSERT_GE(infos.size(), 4u);
    for (const char* id : {"sphere", "checker-plane", "cube", "triangle"}) {
        bool listed = false;
        for (const auto& info : infos) listed |= info.id == id;
        EXPECT_TRUE(listed) << id;
    }
    for (const BuiltinSceneInfo& info : infos) {
        SCOPED_TRACE(info.id);
        EXPECT_FALSE(info.description.empty());
        std::optional<Scene> scene = makeBuiltinScene(info.id);
        ASSERT_TRUE(scene.has_value());
        EXPECT_EQ(scene->id, info.id);
        EXPECT_GT(scene->triangleCount(), 0u);
        EXPECT_FALSE(scene->lights.empty());
        for (const Mesh& mesh : scene->meshes) {
            expectWellFormed(mesh);
            expectCcwOutward(mesh);
        }
        // Every built-in shows its whole object in a 640×480 frame.
        expectWholeSceneInView(*scene, 640.0f / 480.0f);
        Expected<Scene> loaded = loadScene(info.id);
        ASSERT_TRUE(loaded.ok());
        EXPECT_EQ(loaded->triangleCount(), scene->triangleCount());
    }
    EXPECT_FALSE(makeBuiltinScene("no-such-scene").has_value());
}

TEST(BuiltinScenes, UnknownIdErrorListsTheIds) {
    Expected<Scene> scene = loadScene("spehre");
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().where, "spehre");
    for (const BuiltinSceneInfo& info : builtinScenes())
        EXPECT_NE(scene.error().message().find(info.id), std::string::npos) << scene.error().message();
}

TEST(BuiltinScenes, SphereIsTwoColouredLightsOnA64SegmentSphere) {
    Scene scene = *makeBuiltinScene("sphere");
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& sphere = scene.meshes[0];
    // 64 segments, 32 rings: 33 · 65 vertices, 64 · 62 triangles.
    EXPECT_EQ(sphere.vertexCount(), 33u * 65u);
    EXPECT_EQ(sphere.triangleCount(), 64u * 62u);
    EXPECT_NEAR(glm::length(sphere.posObject[100]), 1.0f, 1e-5f);
    EXPECT_NEAR(scene.ambient.r, 0.03f, 1e-6f);
    EXPECT_EQ(sphere.material.rho, 1.0f);
    EXPECT_GE(sphere.material.alpha, 8.0f);
    EXPECT_GT(sphere.material.Cs.r, 0.0f);

    ASSERT_EQ(scene.lights.size(), 2u);
    int warm = 0, cool = 0;
    for (const Light& light : scene.lights) {
        warm += light.color.r > light.color.b;
        cool += light.color.b > light.color.r;
        // β at the nearest surface point, d = |Y| − 1: of order 1.
        float d = glm::length(light.positionWorld) - 1.0f;
        float beta = light.intensity * std::max({light.color.r, light.color.g, light.color.b}) / (4.0f * kPi * d * d);
        EXPECT_GT(beta, 0.5f);
        EXPECT_LT(beta, 5.0f);
    }
    EXPECT_EQ(warm, 1);
    EXPECT_EQ(cool, 1);

    // The whole sphere is in view, with a margin, and fills a fair part of the
    // height: its silhouette subtends asin(1/D) of the fovY/2 half-angle.
    expectWholeSceneInView(scene, 4.0f / 3.0f, 0.95f);
    float distance = glm::length(scene.camera.eyeWorld - scene.camera.targetWorld);
    float fraction = std::tan(std::asin(1.0f / distance)) / std::tan(0.5f * scene.camera.fovYRadians);
    EXPECT_GT(fraction, 0.4f);
    EXPECT_LT(fraction, 0.95f);
}

TEST(BuiltinScenes, CheckerPlaneIsInsideTheFrustumAtAGrazingAngle) {
    Scene scene = *makeBuiltinScene("checker-plane");
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& plane = scene.meshes[0];
    EXPECT_GT(plane.material.checkerCount, 0.0f);
    EXPECT_FALSE(scene.lights.empty());

    // Project every vertex with the camera's own matrices for a 640×480 view.
    const float width = 640.0f, height = 480.0f;
    glm::mat4 clipFromWorld = scene.camera.clipFromView(width / height) * scene.camera.viewFromWorld();
    std::vector<glm::vec2> posWindow;
    float wMin = 1e30f, wMax = 0.0f;
    for (const glm::vec3& p : plane.posObject) {
        glm::vec4 posClip = clipFromWorld * plane.worldFromObject * glm::vec4(p, 1.0f);
        // Inside the view volume: −w < x, y, z < w, with w > 0.
        ASSERT_GT(posClip.w, 0.0f);
        ASSERT_LT(std::abs(posClip.x), posClip.w);
        ASSERT_LT(std::abs(posClip.y), posClip.w);
        ASSERT_LT(std::abs(posClip.z), posClip.w);
        wMin = std::min(wMin, posClip.w);
        wMax = std::max(wMax, posClip.w);
        // Window coordinates (GL 4.6 §13.8): x_w = (x_ndc + 1) · width/2.
        posWindow.push_back({(posClip.x / posClip.w + 1.0f) * 0.5f * width,
                             (posClip.y / posClip.w + 1.0f) * 0.5f * height});
    }
    // Perspective matters: the far vertex is at least twice as deep as the near one,
    // so affine uv is visibly wrong.
    EXPECT_GT(wMax / wMin, 2.0f);

    // Grazing: the view direction meets the plane (normal +y) at under 30°.
    glm::vec3 view = glm::normalize(scene.camera.targetWorld - scene.camera.eyeWorld);
    float elevation = std::asin(-view.y);
    EXPECT_GT(elevation, 0.0f);
    EXPECT_LT(elevation, 30.0f * kPi / 180.0f);

    // It covers a good part of the frame: the window-space area of its triangles.
    float area = 0.0f;
    for (size_t t = 0; t < plane.indices.size(); t += 3) {
        glm::vec2 a = posWindow[plane.indices[t]], b = posWindow[plane.indices[t + 1]],
                  c = posWindow[plane.indices[t + 2]];
        area += 0.5f * std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
    }
    EXPECT_GT(area, 0.2f * width * height);
}

TEST(BuiltinScenes, TriangleHasRedGreenBlueCorners) {
    Scene scene = *makeBuiltinScene("triangle");
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& triangle = scene.meshes[0];
    EXPECT_EQ(triangle.vertexCount(), 3u);
    EXPECT_EQ(triangle.triangleCount(), 1u);
    EXPECT_EQ(triangle.color[0], glm::vec4(1, 0, 0, 1));
    EXPECT_EQ(triangle.color[1], glm::vec4(0, 1, 0, 1));
    EXPECT_EQ(triangle.color[2], glm::vec4(0, 0, 1, 1));
}

}  // namespace
}  // namespace pl
