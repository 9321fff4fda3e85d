// Tests for core/scene/gltf_loader.cpp: the Khronos samples in tests/data/gltf
// (expected counts worked from the files, see tests/data/gltf/README.md), the
// hand-made files of tests/data/gltf/make_test_files.py, and malformed files that
// must each fail with an Error naming the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>  // getpid, for a unique temporary folder

#include "scene/builtin_scenes.h"
#include "scene/gltf_loader.h"

namespace pl {
namespace {

constexpr float kPi = 3.14159265358979f;

std::string sample(const std::string& name) { return std::string(PIPELENS_GLTF_SAMPLES) + "/" + name; }

Scene loadOk(const std::string& path) {
    Expected<Scene> scene = loadGltf(path);
    EXPECT_TRUE(scene.ok()) << scene.error().message();
    return scene.ok() ? *scene : Scene{};
}

bool hasNote(const Scene& scene, const std::string& text) {
    for (const std::string& note : scene.notes)
        if (note.find(text) != std::string::npos) return true;
    return false;
}

glm::vec3 toWorld(const Mesh& mesh, glm::vec3 posObject) {
    return glm::vec3(mesh.worldFromObject * glm::vec4(posObject, 1.0f));
}

void expectNear(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance);
    EXPECT_NEAR(actual.y, expected.y, tolerance);
    EXPECT_NEAR(actual.z, expected.z, tolerance);
}

// ------------------------------------------------------------ Khronos samples

TEST(GltfSamples, TriangleGetsComputedNormalsAndDefaults) {
    Scene scene = loadOk(sample("Triangle.gltf"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.vertexCount(), 3u);
    EXPECT_EQ(mesh.triangleCount(), 1u);
    EXPECT_EQ(mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
    EXPECT_EQ(mesh.posObject[1], glm::vec3(1, 0, 0));
    EXPECT_EQ(mesh.posObject[2], glm::vec3(0, 1, 0));
    // No NORMAL: (1,0,0) × (0,1,0) = +z at every vertex.
    for (const glm::vec3& n : mesh.normalObject) expectNear(n, {0, 0, 1});
    EXPECT_TRUE(hasNote(scene, "no NORMAL"));
    // No COLOR_0: white. No material: the glTF default, base colour 1.
    EXPECT_EQ(mesh.color[0], glm::vec4(1.0f));
    EXPECT_EQ(mesh.material.Cd, glm::vec3(1.0f));
    // No camera and no lights: framed and lit by the default rig, and said so.
    EXPECT_TRUE(hasNote(scene, "no perspective camera"));
    EXPECT_EQ(scene.lights.size(), 2u);
    EXPECT_TRUE(hasNote(scene, "no KHR_lights_punctual"));
    EXPECT_EQ(scene.source, sample("Triangle.gltf"));
}

TEST(GltfSamples, TriangleWithoutIndicesDrawsVerticesInOrder) {
    Scene scene = loadOk(sample("TriangleWithoutIndices.gltf"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].vertexCount(), 3u);
    EXPECT_EQ(scene.meshes[0].indices, (std::vector<uint32_t>{0, 1, 2}));
}

TEST(GltfSamples, SimpleMeshesInstancesOneMeshOnTwoNodes) {
    Scene scene = loadOk(sample("SimpleMeshes.gltf"));
    ASSERT_EQ(scene.meshes.size(), 2u);
    EXPECT_EQ(scene.triangleCount(), 2u);
    // Node 0 has no transform; node 1 is translated by (1, 0, 0).
    expectNear(toWorld(scene.meshes[0], scene.meshes[0].posObject[1]), {1, 0, 0});
    expectNear(toWorld(scene.meshes[1], scene.meshes[1].posObject[1]), {2, 0, 0});
    // NORMAL is given, (0, 0, 1), 36 bytes after POSITION in the same bufferView.
    for (const Mesh& mesh : scene.meshes)
        for (const glm::vec3& n : mesh.normalObject) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(GltfSamples, BoxBakesTheParentMatrixAndReadsTheMaterial) {
    Scene scene = loadOk(sample("Box.gltf"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& box = scene.meshes[0];
    EXPECT_EQ(box.vertexCount(), 24u);
    EXPECT_EQ(box.triangleCount(), 12u);
    // Node 0's matrix has columns (1,0,0), (0,0,−1), (0,1,0): (x, y, z) → (x, z, −y).
    expectNear(toWorld(box, {0.1f, 0.2f, 0.3f}), {0.1f, 0.3f, -0.2f});
    // Positions ±0.5, normals unit and per face; each triangle CCW around its normal.
    for (size_t t = 0; t < box.indices.size(); t += 3) {
        glm::vec3 a = box.posObject[box.indices[t]], b = box.posObject[box.indices[t + 1]],
                  c = box.posObject[box.indices[t + 2]];
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), box.normalObject[box.indices[t]]), 0.0f);
    }
    for (const glm::vec3& p : box.posObject)
        for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(std::abs(p[c]), 0.5f);
    // baseColorFactor (0.8, 0, 0); metallic and roughness default to 1, so
    // C_s = F0 · (1 − roughness) = 0 and α is the lower clamp 1.
    expectNear(box.material.Cd, {0.8f, 0.0f, 0.0f});
    EXPECT_EQ(box.material.Cs, glm::vec3(0.0f));
    EXPECT_EQ(box.material.alpha, 1.0f);
}

TEST(GltfSamples, BoxVertexColorsEqualPositions) {
    Scene scene = loadOk(sample("BoxVertexColors.gltf"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& box = scene.meshes[0];
    EXPECT_EQ(box.vertexCount(), 24u);
    EXPECT_EQ(box.triangleCount(), 12u);
    // COLOR_0 is VEC3 float equal to POSITION; alpha filled with 1.
    for (size_t i = 0; i < box.vertexCount(); ++i) EXPECT_EQ(box.color[i], glm::vec4(box.posObject[i], 1.0f));
    Bounds bounds = worldBounds(scene);
    EXPECT_EQ(bounds.min, glm::vec3(0.0f));
    EXPECT_EQ(bounds.max, glm::vec3(1.0f));
}

TEST(GltfSamples, CamerasGivesThePerspectiveCamera) {
    Scene scene = loadOk(sample("Cameras.gltf"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].vertexCount(), 4u);
    EXPECT_EQ(scene.triangleCount(), 2u);
    // Node 1: translation (0.5, 0.5, 3), no rotation: looks down −z with +y up.
    const Camera& camera = scene.camera;
    expectNear(camera.eyeWorld, {0.5f, 0.5f, 3.0f});
    glm::vec3 forward = glm::normalize(camera.targetWorld - camera.eyeWorld);
    expectNear(forward, {0, 0, -1});
    expectNear(camera.upWorld, {0, 1, 0});
    EXPECT_FLOAT_EQ(camera.fovYRadians, 0.7f);
    EXPECT_FLOAT_EQ(camera.zNear, 0.01f);
    EXPECT_FLOAT_EQ(camera.zFar, 100.0f);
    // The mesh node's quaternion (−0.383, 0, 0, 0.92375), normalised, is a turn of
    // θ = 2·atan2(0.383, 0.92375) ≈ 45° about −x: (0, 1, 0) goes to (0, cos θ, −sin θ).
    float angle = 2.0f * std::atan2(0.383f, 0.92375f);
    expectNear(toWorld(scene.meshes[0], {0, 1, 0}), {0, std::cos(angle), -std::sin(angle)}, 1e-4f);
    EXPECT_TRUE(hasNote(scene, "cameras[0]"));
}

TEST(GltfSamples, MultipleScenesDrawsOnlyTheDefaultScene) {
    // "scene": 1 → node 1 → mesh 1, the square (4 vertices, 2 triangles), not the triangle.
    Scene scene = loadOk(sample("MultipleScenes.gltf"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].vertexCount(), 4u);
    EXPECT_EQ(scene.triangleCount(), 2u);
}

TEST(GltfSamples, SimpleSparseAccessorIsSubstituted) {
    Scene scene = loadOk(sample("SimpleSparseAccessor.gltf"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.vertexCount(), 14u);
    EXPECT_EQ(mesh.triangleCount(), 12u);
    // Sparse indices [8, 10, 12] take the values (1,2,0), (3,3,0), (5,4,0); the rest
    // is two rows of 7 points at y = 0 and 1.
    EXPECT_EQ(mesh.posObject[8], glm::vec3(1, 2, 0));
    EXPECT_EQ(mesh.posObject[10], glm::vec3(3, 3, 0));
    EXPECT_EQ(mesh.posObject[12], glm::vec3(5, 4, 0));
    EXPECT_EQ(mesh.posObject[9], glm::vec3(2, 1, 0));
    EXPECT_EQ(worldBounds(scene).max, glm::vec3(6, 4, 0));
}

TEST(GltfSamples, AnimatedTriangleLoadsItsStaticPose) {
    Scene scene = loadOk(sample("AnimatedTriangle.gltf"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].vertexCount(), 3u);
    EXPECT_EQ(scene.triangleCount(), 1u);
    // The node's static rotation is the identity.
    expectNear(toWorld(scene.meshes[0], {1, 0, 0}), {1, 0, 0});
    EXPECT_TRUE(hasNote(scene, "animations"));
}

TEST(GltfSamples, SimpleMorphAppliesTheDefaultWeights) {
    Scene scene = loadOk(sample("SimpleMorph.gltf"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    const Mesh& mesh = scene.meshes[0];
    EXPECT_EQ(mesh.vertexCount(), 3u);
    // Vertex 2: (0.5, 0.5, 0) + 0.5·(−1, 1, 0) + 0.5·(1, 1, 0) = (0.5, 1.5, 0).
    expectNear(mesh.posObject[2], {0.5f, 1.5f, 0.0f});
    expectNear(mesh.posObject[1], {1.0f, 0.0f, 0.0f});
}

// ------------------------------------------------------------ hand-made, valid

TEST(GltfGood, BinaryGlbLoads) {
    Scene scene = loadOk(sample("good/Triangle.glb"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].vertexCount(), 3u);
    EXPECT_EQ(scene.meshes[0].posObject[2], glm::vec3(0, 1, 0));
}

TEST(GltfGood, ExternalBufferInsideTheFolderLoads) {
    Scene scene = loadOk(sample("good/TriangleExternal.gltf"));
    ASSERT_EQ(scene.meshes.size(), 1u);
    EXPECT_EQ(scene.meshes[0].posObject[1], glm::vec3(1, 0, 0));
}

TEST(GltfGood, PunctualLightsAndAnInfiniteFarCamera) {
    Scene scene = loadOk(sample("good/TriangleLit.gltf"));
    // The point light: 10 cd at (0, 0, 2), kept in candela (φ = 4π · 10 is the
    // uniforms' business); the directional one: 3 lux down the node's −Z.
    ASSERT_EQ(scene.lights.size(), 2u);
    const Light& light = scene.lights[0];
    EXPECT_EQ(light.name, "bulb");
    EXPECT_EQ(light.type, Light::Type::Point);
    EXPECT_EQ(light.unit, Light::Unit::Candela);
    expectNear(light.positionWorld, {0, 0, 2});
    expectNear(light.color, {1.0f, 0.5f, 0.25f});
    EXPECT_FLOAT_EQ(light.intensity, 10.0f);
    EXPECT_EQ(light.range, 0.0f);
    const Light& sun = scene.lights[1];
    EXPECT_EQ(sun.type, Light::Type::Directional);
    EXPECT_EQ(sun.unit, Light::Unit::Lux);
    EXPECT_FLOAT_EQ(sun.intensity, 3.0f);
    expectNear(sun.directionWorld, {0, 0, -1});
    EXPECT_FALSE(hasNote(scene, "skipped"));
    // Exposure (docs/lights.md): 1 / the median over the vertices of Σ β·|n·l| / π.
    // n = +z (the face normal); at (1, 0, 0) and (0, 1, 0): the bulb gives 10/5 · 2/√5,
    // the sun 3 · 1; at the origin 10/4 + 3 = 5.5. Median: 2 · 2/√5 + 3 = 4.788854.
    EXPECT_NEAR(scene.exposure, kPi / (4.0 / std::sqrt(5.0) + 3.0), 1e-5);
    EXPECT_TRUE(hasNote(scene, "exposure"));

    // Camera at (0.5, 0.5, 4), yfov 0.6, znear 0.05, zfar absent → finite, beyond the scene.
    expectNear(scene.camera.eyeWorld, {0.5f, 0.5f, 4.0f});
    EXPECT_FLOAT_EQ(scene.camera.fovYRadians, 0.6f);
    EXPECT_FLOAT_EQ(scene.camera.zNear, 0.05f);
    EXPECT_TRUE(std::isfinite(scene.camera.zFar));
    EXPECT_GT(scene.camera.zFar, 5.0f);  // the farthest vertex is ≈ 4.1 away
    EXPECT_TRUE(hasNote(scene, "infinite"));
}

TEST(GltfGood, SpotDirectionalRangeAndEmissiveStrength) {
    Scene scene = loadOk(sample("good/TriangleSpot.gltf"));
    ASSERT_EQ(scene.lights.size(), 2u) << "the spot with inner ≥ outer is skipped";
    EXPECT_TRUE(hasNote(scene, "inner < outer"));
    const Light& spot = scene.lights[0];
    EXPECT_EQ(spot.type, Light::Type::Spot);
    EXPECT_EQ(spot.unit, Light::Unit::Candela);
    EXPECT_FLOAT_EQ(spot.intensity, 4.0f);
    EXPECT_FLOAT_EQ(spot.range, 5.0f);
    EXPECT_FLOAT_EQ(spot.innerConeAngle, 0.2f);
    EXPECT_FLOAT_EQ(spot.outerConeAngle, 0.6f);
    expectNear(spot.positionWorld, {0.5f, 0.5f, 2.0f});
    expectNear(spot.directionWorld, {0, 0, -1});  // an unturned node's −Z
    // 90° about x turns −Z into +y (y' = y cos θ − z sin θ = 1).
    const Light& sun = scene.lights[1];
    EXPECT_EQ(sun.type, Light::Type::Directional);
    expectNear(sun.directionWorld, {0, 1, 0});
    expectNear(sun.color, {0.5f, 1.0f, 1.0f});
    // emissiveFactor (0.5, 0.25, 0) · emissiveStrength 4.
    ASSERT_EQ(scene.meshes.size(), 1u);
    expectNear(scene.meshes[0].material.emissive, {2.0f, 1.0f, 0.0f});
}

TEST(GltfGood, StripsAndFansBecomeCcwTriangleLists) {
    for (const char* file : {"good/QuadStrip.gltf", "good/QuadFan.gltf"}) {
        SCOPED_TRACE(file);
        Scene scene = loadOk(sample(file));
        ASSERT_EQ(scene.meshes.size(), 1u);
        const Mesh& quad = scene.meshes[0];
        // 4 vertices make n − 2 = 2 triangles, each CCW from +z: (b − a) × (c − a) · ẑ > 0.
        ASSERT_EQ(quad.triangleCount(), 2u);
        for (size_t t = 0; t < 6; t += 3) {
            glm::vec3 a = quad.posObject[quad.indices[t]], b = quad.posObject[quad.indices[t + 1]],
                      c = quad.posObject[quad.indices[t + 2]];
            EXPECT_NEAR(glm::cross(b - a, c - a).z, 1.0f, 1e-6f);  // area ½ each, so |cross| = 1
        }
        EXPECT_TRUE(hasNote(scene, "converted to a triangle list"));
    }
}

TEST(GltfGood, LoadSceneTakesAPath) {
    Expected<Scene> scene = loadScene(sample("Box.gltf"));
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    EXPECT_EQ(scene->triangleCount(), 12u);
}

// ------------------------------------------------------------ malformed

struct BadCase {
    const char* file;   // under tests/data/gltf/bad/
    const char* field;  // what Error::where must name after the path
    const char* what;   // a phrase the message must contain
};

class GltfBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(GltfBad, FailsNamingTheFileAndTheField) {
    const BadCase& bad = GetParam();
    std::string path = sample(std::string("bad/") + bad.file);
    Expected<Scene> scene = loadGltf(path);
    ASSERT_FALSE(scene.ok()) << bad.file << " loaded";
    const Error& error = scene.error();
    EXPECT_EQ(error.where.rfind(path, 0), 0u) << error.message();
    EXPECT_NE(error.where.find(bad.field), std::string::npos) << error.message();
    EXPECT_NE(error.message().find(bad.what), std::string::npos) << error.message();
}

INSTANTIATE_TEST_SUITE_P(
    Files, GltfBad,
    ::testing::Values(
        // The missing comma is after line 3; the parser meets "scenes" on line 4.
        BadCase{"bad_json.gltf", ".gltf:4", "bad JSON"},
        BadCase{"accessor_bufferview_out_of_range.gltf", "accessors[1].bufferView", "bufferView 7 does not exist"},
        BadCase{"index_out_of_range.gltf", "meshes[0].primitives[0].indices", "index 3"},
        BadCase{"count_too_large.gltf", "accessors[1].count", "count 100"},
        BadCase{"count_negative.gltf", "accessors[1].count", "at least 1, not -3"},
        BadCase{"accessors_object.gltf", ": accessors", "must be an array"},
        BadCase{"unknown_extension_required.gltf", "extensionsRequired[0]", "KHR_draco_mesh_compression"},
        BadCase{"uri_escapes_folder.gltf", "buffers[0].uri", "\"../secret.bin\" leaves"},
        BadCase{"uri_escapes_percent_encoded.gltf", "buffers[0].uri", "%2e%2e/secret.bin"},
        BadCase{"uri_absolute.gltf", "buffers[0].uri", "absolute path"},
        BadCase{"bufferview_past_buffer.gltf", "bufferViews[1].byteLength", "past the end of buffer 0"},
        BadCase{"position_not_vec3.gltf", "accessors[1].type", "must be VEC3"},
        BadCase{"node_cycle.gltf", "nodes[1].children[0]", "second time"},
        BadCase{"attribute_accessor_out_of_range.gltf", "meshes[0].primitives[0].attributes.NORMAL",
                "accessor 5 does not exist"},
        BadCase{"sparse_index_out_of_range.gltf", "accessors[1].sparse.indices", "index 9"},
        BadCase{"lines_only.gltf", "lines_only.gltf", "nothing to draw"},
        BadCase{"does_not_exist.gltf", "does_not_exist.gltf", "not found"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
        std::string name = info.param.file;
        name = name.substr(0, name.find('.'));
        return name;
    });

// A symlink inside the folder that points outside it passes the lexical URI
// check; the file-system fence given to tinygltf must still refuse to read it.
TEST(GltfFence, SymlinkOutOfTheFolderIsRefused) {
    namespace fs = std::filesystem;
    fs::path root = fs::temp_directory_path() / ("pipelens_fence_" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "model");
    fs::copy_file(sample("secret.bin"), root / "outside.bin");
    std::error_code ec;
    fs::create_symlink(root / "outside.bin", root / "model" / "link.bin", ec);
    if (ec) GTEST_SKIP() << "cannot make a symlink here: " << ec.message();
    {
        std::ifstream in(sample("good/TriangleExternal.gltf"));
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        text.replace(text.find("triangle.bin"), std::string("triangle.bin").size(), "link.bin");
        std::ofstream(root / "model" / "scene.gltf") << text;
    }
    std::string path = (root / "model" / "scene.gltf").string();
    Expected<Scene> scene = loadGltf(path);
    ASSERT_FALSE(scene.ok());
    EXPECT_EQ(scene.error().where.rfind(path, 0), 0u) << scene.error().message();
    EXPECT_NE(scene.error().where.find("buffers[0].uri"), std::string::npos) << scene.error().message();
    EXPECT_NE(scene.error().message().find("resolves to " + fs::canonical(root / "outside.bin").string() + ", outside"),
              std::string::npos)
        << scene.error().message();
    fs::remove_all(root);
}

TEST(GltfFence, NotAGltfNameIsRefused) {
    Expected<Scene> scene = loadGltf(sample("secret.bin"));
    ASSERT_FALSE(scene.ok());
    EXPECT_NE(scene.error().message().find(".gltf or .glb"), std::string::npos);
}

}  // namespace
}  // namespace pl
