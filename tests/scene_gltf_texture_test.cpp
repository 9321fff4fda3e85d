// The glTF loader's textures: images embedded (data: URI, bufferView) or
// external (inside the file's folder only), the sampler's values, texCoord's
// choice of TEXCOORD_n, and the notes and errors for what cannot be drawn.
// Files are made here (gltf_writer.h); the PNGs by stb_image_write.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <stb_image_write.h>

#include "gltf_writer.h"
#include "scene/gltf_loader.h"

using namespace pl;
using pl::testing::GltfWriter;
namespace fs = std::filesystem;

namespace {

// A 2 × 1 PNG: red, then blue.
std::string twoTexelPng() {
    const uint8_t rgba[8] = {255, 0, 0, 255, 0, 0, 255, 255};
    std::string out;
    stbi_write_png_to_func([](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
    }, &out, 2, 1, 4, rgba, 8);
    return out;
}

// One triangle with TEXCOORD_0 = 0 and TEXCOORD_1 = (0.75, 0.5), a material whose
// base colour texture is texture 0 with `texCoord`, image 0 = `image` (JSON).
GltfWriter texturedTriangle(const nlohmann::json& image, int texCoord, const nlohmann::json& sampler = nullptr) {
    GltfWriter g;
    int pos = g.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    int uv0 = g.addVec2({{0, 0}, {0, 0}, {0, 0}});
    int uv1 = g.addVec2({{0.75f, 0.5f}, {0.75f, 0.5f}, {0.75f, 0.5f}});
    int mesh = g.addMesh({{pos, -1}});
    g.root["meshes"][size_t(mesh)]["primitives"][0]["attributes"]["TEXCOORD_0"] = uv0;
    g.root["meshes"][size_t(mesh)]["primitives"][0]["attributes"]["TEXCOORD_1"] = uv1;
    g.root["meshes"][size_t(mesh)]["primitives"][0]["material"] = 0;
    g.addNode({{"mesh", mesh}});
    g.root["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}, {"texCoord", texCoord}}}}}}};
    g.root["textures"] = {{{"source", 0}}};
    if (!sampler.is_null()) {
        g.root["samplers"] = {sampler};
        g.root["textures"][0]["sampler"] = 0;
    }
    g.root["images"] = {image};
    return g;
}

struct TempFolder {
    fs::path path;
    TempFolder() {
        path = fs::temp_directory_path() / ("pipelens_tex_" + std::to_string(::getpid()) + "_" +
                                            std::to_string(reinterpret_cast<uintptr_t>(this)));
        fs::create_directories(path / "model");
    }
    ~TempFolder() { fs::remove_all(path); }
};

bool hasNote(const Scene& scene, const std::string& part) {
    for (const std::string& n : scene.notes)
        if (n.find(part) != std::string::npos) return true;
    return false;
}

}  // namespace

TEST(GltfTextures, EmbeddedPngAsDataUriWithTexCoord1AndSampler) {
    TempFolder tmp;
    const std::string png = twoTexelPng();
    GltfWriter g = texturedTriangle({{"uri", "data:image/png;base64," + GltfWriter::base64(png)}}, 1,
                                    {{"wrapS", 33071}, {"wrapT", 33648}, {"magFilter", 9728}, {"minFilter", 9985}});
    const std::string file = (tmp.path / "model" / "t.gltf").string();
    GltfWriter::write(file, g.gltfText());
    auto scene = loadGltf(file);
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    ASSERT_EQ(scene->textures.size(), 1u);
    const Texture& t = *scene->textures[0];
    EXPECT_TRUE(t.srgb);
    ASSERT_EQ(t.levels.size(), 2u);  // 2×1, 1×1
    EXPECT_EQ(t.levels[0].texel(0, 0)[0], 255);
    EXPECT_EQ(t.levels[0].texel(1, 0)[2], 255);
    EXPECT_EQ(t.sampler.wrapS, TextureWrap::ClampToEdge);
    EXPECT_EQ(t.sampler.wrapT, TextureWrap::MirroredRepeat);
    EXPECT_EQ(t.sampler.magFilter, TextureFilter::Nearest);
    EXPECT_EQ(t.sampler.minFilter, TextureFilter::LinearMipmapNearest);
    ASSERT_EQ(scene->meshes.size(), 1u);
    EXPECT_EQ(scene->meshes[0].material.baseColorTexture, 0);
    EXPECT_EQ(scene->meshes[0].uv[0], glm::vec2(0.75f, 0.5f));  // TEXCOORD_1, as texCoord says
}

TEST(GltfTextures, BufferViewAndExternalImagesAndTheDefaultsOfNoSampler) {
    TempFolder tmp;
    const std::string png = twoTexelPng();
    {
        GltfWriter g = texturedTriangle(nullptr, 0);
        int view = g.addBytes(png);
        g.root["images"] = {{{"bufferView", view}, {"mimeType", "image/png"}}};
        const std::string file = (tmp.path / "model" / "view.gltf").string();
        GltfWriter::write(file, g.gltfText());
        auto scene = loadGltf(file);
        ASSERT_TRUE(scene.ok()) << scene.error().message();
        ASSERT_EQ(scene->textures.size(), 1u);
        // No sampler: REPEAT, and the viewer's filters (LINEAR, LINEAR_MIPMAP_LINEAR).
        EXPECT_EQ(scene->textures[0]->sampler.wrapS, TextureWrap::Repeat);
        EXPECT_EQ(scene->textures[0]->sampler.minFilter, TextureFilter::LinearMipmapLinear);
        EXPECT_EQ(scene->meshes[0].uv[0], glm::vec2(0.0f));  // TEXCOORD_0
    }
    {
        GltfWriter::write((tmp.path / "model" / "red-blue.png").string(), png);
        GltfWriter g = texturedTriangle({{"uri", "red-blue.png"}}, 0);
        const std::string file = (tmp.path / "model" / "external.gltf").string();
        GltfWriter::write(file, g.gltfText());
        auto scene = loadGltf(file);
        ASSERT_TRUE(scene.ok()) << scene.error().message();
        ASSERT_EQ(scene->textures.size(), 1u);
        EXPECT_NE(scene->textures[0]->name.find("red-blue.png"), std::string::npos);
    }
}

TEST(GltfTextures, UndrawableImagesAreNotesAndBadSamplersAreErrors) {
    TempFolder tmp;
    GltfWriter::write((tmp.path / "outside.png").string(), twoTexelPng());
    GltfWriter::write((tmp.path / "model" / "junk.png").string(), "this is not a PNG");
    const std::string file = (tmp.path / "model" / "t.gltf").string();
    // Outside the folder: refused like a buffer would be, naming the field.
    GltfWriter::write(file, texturedTriangle({{"uri", "../outside.png"}}, 0).gltfText());
    auto outside = loadGltf(file);
    ASSERT_FALSE(outside.ok());
    EXPECT_NE(outside.error().message().find("images[0].uri"), std::string::npos) << outside.error().message();
    EXPECT_NE(outside.error().message().find("leaves the glTF file's folder"), std::string::npos);
    // Not an image, or not there: drawn without it, with a note naming texture and image.
    for (const char* uri : {"junk.png", "missing.png"}) {
        SCOPED_TRACE(uri);
        GltfWriter::write(file, texturedTriangle({{"uri", uri}}, 0).gltfText());
        auto scene = loadGltf(file);
        ASSERT_TRUE(scene.ok()) << scene.error().message();
        EXPECT_TRUE(scene->textures.empty());
        EXPECT_EQ(scene->meshes[0].material.baseColorTexture, -1);
        EXPECT_TRUE(hasNote(*scene, std::string("textures[0]: images[0] (") + uri + ")"));
        EXPECT_TRUE(hasNote(*scene, "drawn without the texture"));
    }
    EXPECT_TRUE(hasNote(*loadGltf(file), "not read"));  // missing.png, the last one
    GltfWriter g = texturedTriangle({{"uri", "data:image/png;base64," + GltfWriter::base64(twoTexelPng())}}, 0,
                                    {{"wrapS", 1234}});
    const std::string badSampler = (tmp.path / "model" / "bad-sampler.gltf").string();
    GltfWriter::write(badSampler, g.gltfText());
    auto scene = loadGltf(badSampler);
    ASSERT_FALSE(scene.ok());
    EXPECT_NE(scene.error().message().find("samplers[0].wrapS"), std::string::npos) << scene.error().message();
}
