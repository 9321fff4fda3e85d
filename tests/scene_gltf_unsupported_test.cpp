// Issue 12, item 4: what a glTF file holds that pipelens does not draw is said
// once per feature, plainly — skins, animations, morph target animation,
// cameras after the first, unimplemented extensions by name (a required one
// refuses the file, naming every one), textures other than the base colour.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "gltf_writer.h"
#include "scene/gltf_loader.h"

using namespace pl;
namespace fs = std::filesystem;
using pl::testing::GltfWriter;

namespace {

const std::string kSamples = PIPELENS_GLTF_SAMPLES;

// The notes that start with `prefix`.
std::vector<std::string> notesStarting(const Scene& scene, const std::string& prefix) {
    std::vector<std::string> out;
    for (const std::string& n : scene.notes)
        if (n.rfind(prefix, 0) == 0) out.push_back(n);
    return out;
}

class GltfUnsupported : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() /
                  ("pipelens_unsupported_" + std::to_string(::getpid()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(folder_);
        fs::create_directories(folder_);
    }
    void TearDown() override { fs::remove_all(folder_); }
    std::string write(const GltfWriter& gltf) const {
        const std::string path = (folder_ / "model.gltf").string();
        GltfWriter::write(path, gltf.gltfText());
        return path;
    }
    fs::path folder_;
};

// Two nodes drawing one triangle mesh.
GltfWriter twoTriangleNodes() {
    GltfWriter gltf;
    int position = gltf.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    int mesh = gltf.addMesh({{position, -1}});
    gltf.addNode({{"mesh", mesh}});
    gltf.addNode({{"mesh", mesh}, {"translation", {2, 0, 0}}});
    return gltf;
}

TEST(GltfUnsupportedSamples, AnAnimationIsOneNoteNamingIt) {
    auto scene = loadGltf(kSamples + "/AnimatedTriangle.gltf");
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    auto notes = notesStarting(*scene, "animations:");
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("1 animation "), std::string::npos) << notes[0];
    EXPECT_NE(notes[0].find("static pose"), std::string::npos) << notes[0];
}

TEST(GltfUnsupportedSamples, MorphTargetAnimationIsSaidOnce) {
    auto scene = loadGltf(kSamples + "/SimpleMorph.gltf");
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    auto morph = notesStarting(*scene, "morph targets:");
    ASSERT_EQ(morph.size(), 1u);
    // SimpleMorph animates its weights: the default weights are drawn, the animation not played.
    EXPECT_NE(morph[0].find("1 primitive"), std::string::npos) << morph[0];
    EXPECT_NE(morph[0].find("not played"), std::string::npos) << morph[0];
}

TEST(GltfUnsupportedSamples, CamerasAfterTheFirstAreSaidOnce) {
    auto scene = loadGltf(kSamples + "/Cameras.gltf");
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    auto notes = notesStarting(*scene, "cameras:");
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("2 cameras"), std::string::npos) << notes[0];
}

TEST_F(GltfUnsupported, SkinsAreOneNoteWhateverTheNodeCount) {
    GltfWriter gltf = twoTriangleNodes();
    gltf.root["skins"] = nlohmann::json::array({{{"joints", {0}}}});
    gltf.root["nodes"][0]["skin"] = 0;
    gltf.root["nodes"][1]["skin"] = 0;
    auto scene = loadGltf(write(gltf));
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    auto notes = notesStarting(*scene, "skins:");
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("1 skin (on 2 nodes)"), std::string::npos) << notes[0];
    EXPECT_NE(notes[0].find("bind pose"), std::string::npos) << notes[0];
}

TEST_F(GltfUnsupported, UnimplementedExtensionsAreListedByName) {
    GltfWriter gltf = twoTriangleNodes();
    gltf.root["extensionsUsed"] = {"KHR_texture_transform", "KHR_lights_punctual", "KHR_materials_clearcoat",
                                   "EXT_mesh_gpu_instancing"};
    auto scene = loadGltf(write(gltf));
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    auto notes = notesStarting(*scene, "extensions:");
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("KHR_texture_transform, KHR_materials_clearcoat"), std::string::npos) << notes[0];
    EXPECT_EQ(notes[0].find("KHR_lights_punctual"), std::string::npos) << "implemented: " << notes[0];
    EXPECT_EQ(notes[0].find("EXT_mesh_gpu_instancing"), std::string::npos) << "implemented: " << notes[0];
    // Nothing unimplemented, no note.
    gltf.root["extensionsUsed"] = {"KHR_lights_punctual"};
    auto plain = loadGltf(write(gltf));
    ASSERT_TRUE(plain.ok()) << plain.error().message();
    EXPECT_TRUE(notesStarting(*plain, "extensions:").empty());
}

TEST_F(GltfUnsupported, ARequiredUnknownExtensionRefusesTheFileNamingEveryOne) {
    GltfWriter gltf = twoTriangleNodes();
    gltf.root["extensionsUsed"] = {"KHR_draco_mesh_compression", "KHR_mesh_quantization"};
    gltf.root["extensionsRequired"] = {"KHR_draco_mesh_compression", "KHR_mesh_quantization"};
    const std::string path = write(gltf);
    auto scene = loadGltf(path);
    ASSERT_FALSE(scene.ok());
    const std::string message = scene.error().message();
    EXPECT_NE(message.find("extensionsRequired[0]"), std::string::npos) << message;
    EXPECT_NE(message.find("KHR_draco_mesh_compression, KHR_mesh_quantization"), std::string::npos) << message;
    EXPECT_NE(message.find("not drawn"), std::string::npos) << message;
}

TEST_F(GltfUnsupported, TexturesOtherThanBaseColourAreCountedPerKind) {
    GltfWriter gltf = twoTriangleNodes();
    // Textures without images: only the material's references matter here.
    gltf.root["textures"] = nlohmann::json::array({nlohmann::json::object()});
    gltf.root["materials"] = {{{"normalTexture", {{"index", 0}}}, {"occlusionTexture", {{"index", 0}}}},
                              {{"normalTexture", {{"index", 0}}}}};
    gltf.root["meshes"][0]["primitives"][0]["material"] = 0;
    auto scene = loadGltf(write(gltf));
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    auto notes = notesStarting(*scene, "textures:");
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_NE(notes[0].find("normalTexture (2 materials), occlusionTexture (1 material)"), std::string::npos)
        << notes[0];
    EXPECT_EQ(notes[0].find("metallicRoughness"), std::string::npos) << notes[0];
}

}  // namespace
