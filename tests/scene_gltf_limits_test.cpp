// The glTF loader against hostile and careless files (issue 15 items 3–4, issue 10
// items 4–5): every file here is made by the test itself (tests/gltf_writer.h) or
// by the file system (FIFOs, links, sparse files), and each refusal must name the
// file, the field and the limit. Files that load must cost bounded memory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>

#include <sys/stat.h>
#include <unistd.h>

#include "gltf_writer.h"
#include "model/model_engine.h"
#include "scene/gltf_loader.h"

namespace pl {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::GltfWriter;
using testing::gridWithBadCorners;

// A fresh folder per test, removed afterwards.
class GltfHostile : public ::testing::Test {
protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() /
                  ("pipelens_hostile_" + std::to_string(::getpid()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(folder_);
        fs::create_directories(folder_);
    }
    void TearDown() override { fs::remove_all(folder_); }

    std::string file(const std::string& name) const { return (folder_ / name).string(); }
    std::string write(const std::string& name, const std::string& bytes) const {
        GltfWriter::write(file(name), bytes);
        return file(name);
    }
    // The error of loading `path`, which must fail, naming the file.
    Error refusal(const std::string& path) const {
        Expected<Scene> scene = loadGltf(path);
        EXPECT_FALSE(scene.ok()) << path << " loaded";
        if (scene.ok()) return Error{};
        EXPECT_EQ(scene.error().where.rfind(path, 0), 0u) << scene.error().message();
        return scene.error();
    }

    fs::path folder_;
};

// One triangle in the z = 0 plane, on one root node.
GltfWriter oneTriangle() {
    GltfWriter gltf;
    int position = gltf.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    int mesh = gltf.addMesh({{position, -1}});
    gltf.addNode({{"mesh", mesh}});
    return gltf;
}

void expectMessage(const Error& error, const std::string& field, const std::string& phrase) {
    EXPECT_NE(error.where.find(field), std::string::npos) << "should name " << field << ": " << error.message();
    EXPECT_NE(error.message().find(phrase), std::string::npos) << "should say '" << phrase << "': " << error.message();
}

bool hasNote(const Scene& scene, const std::string& text) {
    for (const std::string& note : scene.notes)
        if (note.find(text) != std::string::npos) return true;
    return false;
}

// ------------------------------------------------------------ the file fence

TEST_F(GltfHostile, DeepJsonIsRefusedBeforeParsing) {
    // 20,000 levels of "extras" overflowed the stack in tinygltf's recursive parse.
    GltfWriter gltf = oneTriangle();
    std::string text = gltf.gltfText();
    std::string deep(20000, '[');
    deep += std::string(20000, ']');
    text.insert(text.size() - 1, ",\"extras\":" + deep);
    Error error = refusal(write("deep.gltf", text));
    expectMessage(error, "deep.gltf:1", "nested more than 128 levels");
}

TEST_F(GltfHostile, NestingJustUnderTheLimitLoads) {
    GltfWriter gltf = oneTriangle();
    std::string text = gltf.gltfText();
    // The top-level object is level 1, so 127 more brackets reach exactly 128.
    text.insert(text.size() - 1, ",\"extras\":" + std::string(127, '[') + std::string(127, ']'));
    Expected<Scene> scene = loadGltf(write("deep_ok.gltf", text));
    EXPECT_TRUE(scene.ok()) << scene.error().message();
}

TEST_F(GltfHostile, FifoDirectoryAndDeviceAreRefused) {
    ASSERT_EQ(::mkfifo(file("pipe.gltf").c_str(), 0600), 0);
    expectMessage(refusal(file("pipe.gltf")), "pipe.gltf", "FIFO");
    fs::create_directory(file("folder.gltf"));
    expectMessage(refusal(file("folder.gltf")), "folder.gltf", "directory");
    fs::create_symlink("/dev/zero", file("zero.glb"));
    expectMessage(refusal(file("zero.glb")), "zero.glb", "character device");
}

TEST_F(GltfHostile, SizeIsCappedBeforeReading) {
    // A sparse file: 300 MiB long, no disk used, never read.
    { std::ofstream(file("huge.gltf")) << "{"; }
    fs::resize_file(file("huge.gltf"), size_t(300) << 20);
    expectMessage(refusal(file("huge.gltf")), "huge.gltf", "more than the 256 MiB");
}

TEST_F(GltfHostile, ExternalBuffersGoThroughTheFence) {
    GltfWriter gltf = oneTriangle();
    json root = gltf.root;
    root["buffers"] = json::array({{{"byteLength", gltf.bin.size()}, {"uri", "data.bin"}}});
    const std::string path = write("scene.gltf", root.dump());

    // Missing: the field and the path tried.
    expectMessage(refusal(path), "buffers[0].uri", "tried " + file("data.bin"));
    // A FIFO (opened without blocking, then refused) and a link to /dev/zero.
    ASSERT_EQ(::mkfifo(file("data.bin").c_str(), 0600), 0);
    expectMessage(refusal(path), "buffers[0].uri", "FIFO");
    fs::remove(file("data.bin"));
    fs::create_symlink("/dev/zero", file("data.bin"));
    expectMessage(refusal(path), "buffers[0].uri", "character device");
    fs::remove(file("data.bin"));
    // Shorter than byteLength.
    write("data.bin", gltf.bin.substr(0, 8));
    expectMessage(refusal(path), "buffers[0].byteLength", "holds only 8 bytes");
    // The real thing loads.
    write("data.bin", gltf.bin);
    Expected<Scene> scene = loadGltf(path);
    EXPECT_TRUE(scene.ok()) << scene.error().message();
}

TEST_F(GltfHostile, AllowedFolderHoldsTheFileItself) {
    fs::create_directories(folder_ / "lesson");
    write("outside.gltf", oneTriangle().gltfText());
    fs::create_symlink(file("outside.gltf"), folder_ / "lesson" / "scene.gltf");
    const std::string path = (folder_ / "lesson" / "scene.gltf").string();
    // Anywhere: the link is followed. Held to the folder: refused.
    EXPECT_TRUE(loadGltf(path).ok());
    Expected<Scene> fenced = loadGltf(path, (folder_ / "lesson").string());
    ASSERT_FALSE(fenced.ok());
    EXPECT_NE(fenced.error().message().find("outside"), std::string::npos) << fenced.error().message();
}

// ------------------------------------------------------------ the .glb container

TEST_F(GltfHostile, GlbBinChunkPastTheEndIsRefusedBeforeTinygltf) {
    std::string glb = oneTriangle().glb();
    ASSERT_TRUE(loadGltf(write("good.glb", glb)).ok());
    // The BIN chunk's length field sits 8 bytes before its data; claim 8 bytes more
    // than are there — the case tinygltf 2.7 over-reads.
    uint32_t jsonLength;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    const size_t binHeader = 20 + jsonLength;
    uint32_t binLength;
    std::memcpy(&binLength, glb.data() + binHeader, 4);
    uint32_t claimed = binLength + 8;
    std::memcpy(glb.data() + binHeader, &claimed, 4);
    Error error = refusal(write("overread.glb", glb));
    expectMessage(error, "chunk 1 (BIN)",
                  "claims " + std::to_string(claimed) + " bytes, but only " + std::to_string(binLength) + " follow");
}

TEST_F(GltfHostile, GlbLengthsThatDisagreeAreNamed) {
    std::string glb = oneTriangle().glb();
    // Truncated: header.length says more than the file holds.
    expectMessage(refusal(write("cut.glb", glb.substr(0, glb.size() - 4))), "header.length",
                  "says the file is " + std::to_string(glb.size()) + " bytes, but it is " +
                      std::to_string(glb.size() - 4));
    // The JSON chunk longer than the file.
    std::string longJson = glb;
    uint32_t huge = uint32_t(glb.size());
    std::memcpy(longJson.data() + 12, &huge, 4);
    expectMessage(refusal(write("json.glb", longJson)), "chunk 0 (JSON)", "claims " + std::to_string(huge));
}

TEST_F(GltfHostile, GlbBufferOfByteLengthZeroGetsARealMessage) {
    GltfWriter gltf = oneTriangle();
    std::string glb = gltf.glb();
    // Rewrite the JSON with byteLength 0 (same length: pad with spaces).
    uint32_t jsonLength;
    std::memcpy(&jsonLength, glb.data() + 12, 4);
    std::string text = glb.substr(20, jsonLength);
    const std::string from = "\"byteLength\":" + std::to_string(gltf.bin.size()) + "}]";
    size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    std::string to = "\"byteLength\":0}]";
    to += std::string(from.size() - to.size(), ' ');
    text.replace(at, from.size(), to);
    glb.replace(20, jsonLength, text);
    Error error = refusal(write("empty.glb", glb));
    expectMessage(error, "buffers[0].byteLength", "at least 1, not 0");
    EXPECT_EQ(error.message().find("_M_range_check"), std::string::npos);
}

// ------------------------------------------------------------ limits before building

// A triangle's three indices, `count` of them (count a multiple of 3).
std::vector<uint32_t> repeatedTriangle(size_t count) {
    std::vector<uint32_t> indices(count);
    for (size_t i = 0; i < count; ++i) indices[i] = uint32_t(i % 3);
    return indices;
}

// 64 accessors over one index buffer, each on its own primitive of one mesh.
GltfWriter sharedIndexBuffer(size_t indicesPerAccessor) {
    GltfWriter gltf;
    int position = gltf.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    int first = gltf.addIndices(repeatedTriangle(indicesPerAccessor));
    std::vector<std::pair<int, int>> primitives = {{position, first}};
    for (int k = 1; k < 64; ++k) primitives.push_back({position, gltf.addIndexAccessor(gltf.viewOf(first), indicesPerAccessor)});
    gltf.addNode({{"mesh", gltf.addMesh(primitives)}});
    return gltf;
}

// `nodes` nodes drawing one mesh of `primitives` primitives (one triangle each).
GltfWriter instancedPrimitives(size_t nodes, size_t primitives, const std::string& name = "") {
    GltfWriter gltf;
    int position = gltf.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    std::vector<std::pair<int, int>> list(primitives, {position, -1});
    int mesh = gltf.addMesh(list, name);
    for (size_t n = 0; n < nodes; ++n) gltf.addNode({{"mesh", mesh}, {"translation", {double(n), 0.0, 0.0}}});
    return gltf;
}

TEST_F(GltfHostile, TotalIndicesAreCappedBeforeBuilding) {
    // 64 × 99,999 indices asked for in a 540 KB file; the limit 3 · 2²¹ = 6,291,456
    // is passed at the 63rd accessor (63 × 99,999 = 6,299,937), primitives[62].
    Error error = refusal(write("indices.gltf", sharedIndexBuffer(99999).gltfText()));
    expectMessage(error, "meshes[0].primitives[62].indices", "6,299,937 indices over all mesh instances");
    expectMessage(error, ".indices", "limit of 6,291,456");
}

TEST_F(GltfHostile, TotalTrianglesCountStripsAsTheyExpand) {
    // One strip of 2,100,000 vertices would make 2,099,998 triangles > 2²¹, but the
    // accessor alone is refused first (4 M elements is the per-accessor limit), so
    // reach it by instancing: 30 nodes × 70,002 strip vertices = 2,100,000 triangles.
    GltfWriter gltf;
    std::vector<glm::vec3> strip(70002);
    for (size_t i = 0; i < strip.size(); ++i) strip[i] = {float(i / 2), float(i % 2), 0.0f};
    int position = gltf.addPositions(strip);
    int mesh = gltf.addMesh({{position, -1}});
    gltf.root["meshes"][0]["primitives"][0]["mode"] = 5;  // TRIANGLE_STRIP
    for (int n = 0; n < 30; ++n) gltf.addNode({{"mesh", mesh}});
    Error error = refusal(write("strips.gltf", gltf.gltfText()));
    expectMessage(error, "meshes[0].primitives[0].attributes.POSITION", "2,100,000 triangles over all mesh instances");
    expectMessage(error, "POSITION", "limit of 2,097,152");
}

TEST_F(GltfHostile, TotalVerticesAreCapped) {
    // 70 nodes × 60,000 vertices = 4.2 M > 2²² = 4,194,304 (20,000 triangles each).
    GltfWriter gltf;
    int position = gltf.addPositions(std::vector<glm::vec3>(60000, glm::vec3(0.0f)));
    int mesh = gltf.addMesh({{position, -1}});
    for (int n = 0; n < 70; ++n) gltf.addNode({{"mesh", mesh}});
    expectMessage(refusal(write("vertices.gltf", gltf.gltfText())), "attributes.POSITION",
                  "4,200,000 vertices over all mesh instances (drawn by nodes[69]), more than pipelens' limit of 4,194,304");
}

TEST_F(GltfHostile, ManyNodesTimesManyPrimitivesStopAtTheInstanceLimit) {
    // 20,000 nodes × 3,001 primitives = 60 M meshes asked for (2 GB and 22 s
    // before the old after-the-fact check); refused at instance 65,537.
    Error error = refusal(write("instances.gltf", instancedPrimitives(20000, 3001).gltfText()));
    expectMessage(error, "meshes[0].primitives[", "65,537 primitive instances");
    expectMessage(error, "meshes[0]", "limit of 65,536");
    expectMessage(error, "meshes[0]", "drawn by nodes[21]");  // 21 · 3001 + k > 65,536 first on node 21
}

TEST_F(GltfHostile, LongNamesAreKeptShortAndNotCopiedPerPrimitive) {
    const std::string name(500000, 'n');
    Expected<Scene> scene = loadGltf(write("names.gltf", instancedPrimitives(2000, 1, name).gltfText()));
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    ASSERT_EQ(scene->meshes.size(), 2000u);
    for (const Mesh& mesh : scene->meshes) ASSERT_LE(mesh.name.size(), 128u + 32u);
    EXPECT_TRUE(hasNote(*scene, "meshes[0].name: 500000 bytes long; names are kept to their first 128"));
}

// Peak memory of one load in a fresh process (tests/gltf_load_rss.cpp).
struct LoadCost {
    bool ok = false;
    long baselineKib = 0, peakKib = 0;
    size_t sceneBytes = 0;
};

LoadCost measureLoad(const std::string& path) {
    LoadCost cost;
    std::string command = std::string(PIPELENS_GLTF_LOAD_RSS) + " '" + path + "'";
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return cost;
    char status[16] = {};
    if (std::fscanf(pipe, "%15s %ld %ld %zu", status, &cost.baselineKib, &cost.peakKib, &cost.sceneBytes) == 4)
        cost.ok = std::string(status) == "ok";
    ::pclose(pipe);
    return cost;
}

// The bound held: the load's peak above the process's baseline is at most
// 4 × what the scene needs (its meshes, 48 bytes a vertex, 4 an index, names)
// + 32 × the file's size (the text, nlohmann's and tinygltf's parse trees)
// + 16 MiB (allocator and library slack). The old loader took 2 GB on the name
// case and 2.1 GB on the shared index buffer.
// An AddressSanitizer build (./dev.sh asan) adds shadow memory, redzones and a
// quarantine of freed blocks to every allocation, so its peak says nothing about
// the loader's: the bound is asserted on the ordinary build only.
#if defined(__SANITIZE_ADDRESS__)
#define PIPELENS_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define PIPELENS_ASAN 1
#endif
#endif

TEST_F(GltfHostile, PeakMemoryIsBoundedByTheSceneOnAmplificationCases) {
#ifdef PIPELENS_ASAN
    GTEST_SKIP() << "peak memory is measured on the build without AddressSanitizer (./dev.sh test)";
#endif
    struct Case {
        const char* name;
        GltfWriter gltf;
        bool loads;
    };
    std::vector<Case> cases;
    cases.push_back({"shared_indices_ok.gltf", sharedIndexBuffer(30000), true});     // 1.9 M indices
    cases.push_back({"shared_indices_over.gltf", sharedIndexBuffer(99999), false});  // refused
    cases.push_back({"long_name.gltf", instancedPrimitives(2000, 1, std::string(500000, 'n')), true});
    cases.push_back({"nodes_x_primitives_ok.gltf", instancedPrimitives(2000, 30), true});  // 60,000 meshes
    cases.push_back({"nodes_x_primitives_over.gltf", instancedPrimitives(20000, 3001), false});
    {
        // At the vertex limit: 69 nodes × 60,000 vertices = 4,140,000 (a 950 KB file).
        GltfWriter gltf;
        std::vector<glm::vec3> positions(60000);
        for (size_t i = 0; i < positions.size(); ++i) positions[i] = {float(i % 300), float(i / 300), 0.0f};
        int mesh = gltf.addMesh({{gltf.addPositions(positions), -1}});
        for (int n = 0; n < 69; ++n) gltf.addNode({{"mesh", mesh}, {"translation", {0.0, 0.0, double(n)}}});
        cases.push_back({"vertex_limit_ok.gltf", gltf, true});
    }
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const std::string path = write(c.name, c.gltf.gltfText());
        const size_t fileBytes = fs::file_size(path);
        LoadCost cost = measureLoad(path);
        ASSERT_GT(cost.peakKib, 0) << "the helper did not run";
        EXPECT_EQ(cost.ok, c.loads);
        const double usedBytes = double(cost.peakKib - cost.baselineKib) * 1024.0;
        const double bound = 4.0 * double(cost.sceneBytes) + 32.0 * double(fileBytes) + 16.0 * 1024 * 1024;
        std::printf("[ measured ] %s: file %zu B, scene %zu B, peak above baseline %.1f MiB, bound %.1f MiB\n",
                    c.name, fileBytes, cost.sceneBytes, usedBytes / 1048576.0, bound / 1048576.0);
        EXPECT_LE(usedBytes, bound);
    }
}

// ------------------------------------------------------------ values in their stored type

GltfWriter withCamera(const json& perspective) {
    GltfWriter gltf = oneTriangle();
    gltf.root["cameras"] = json::array({{{"type", "perspective"}, {"perspective", perspective}}});
    gltf.addNode({{"camera", 0}, {"translation", {0.0, 0.0, 3.0}}});
    return gltf;
}

TEST_F(GltfHostile, CameraValuesAreCheckedAsFloats) {
    struct Bad {
        json perspective;
        const char* field;
        const char* phrase;
    };
    const Bad cases[] = {
        {{{"yfov", 0.8}, {"znear", 5e-324}}, "cameras[0].perspective.znear", "positive (normal) 32-bit float"},
        {{{"yfov", 1e-50}, {"znear", 0.1}}, "cameras[0].perspective.yfov", "(0 as a 32-bit float)"},
        {{{"yfov", 3.1415926535}, {"znear", 0.1}}, "cameras[0].perspective.yfov", "as a float it must be in (0, π)"},
        {{{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 0.1000000001}}, "cameras[0].perspective.zfar",
         "greater than znear"},
        {{{"yfov", 0.8}, {"znear", 0.1}, {"zfar", 1e39}}, "cameras[0].perspective.zfar", "finite"},
    };
    int i = 0;
    for (const Bad& bad : cases) {
        SCOPED_TRACE(bad.perspective.dump());
        expectMessage(refusal(write("camera" + std::to_string(i++) + ".gltf", withCamera(bad.perspective).gltfText())),
                      bad.field, bad.phrase);
    }
    // Just inside: the largest float below π loads.
    Expected<Scene> scene = loadGltf(
        write("camera_ok.gltf", withCamera({{"yfov", double(std::nextafter(3.14159265f, 0.0f))}, {"znear", 0.1}}).gltfText()));
    EXPECT_TRUE(scene.ok()) << scene.error().message();
}

TEST_F(GltfHostile, NodeMatricesMustBeAffineAndFinite) {
    std::vector<double> identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    auto withMatrix = [&](std::vector<double> m) {
        GltfWriter gltf = oneTriangle();
        gltf.root["nodes"][0]["matrix"] = m;
        return gltf.gltfText();
    };
    ASSERT_TRUE(loadGltf(write("identity.gltf", withMatrix(identity))).ok());
    std::vector<double> projective = identity;
    projective[11] = -1.0;  // row 3, column 2 (column-major element 11)
    expectMessage(refusal(write("projective.gltf", withMatrix(projective))), "nodes[0].matrix", "must be affine");
    std::vector<double> scaledW = identity;
    scaledW[15] = 2.0;
    expectMessage(refusal(write("w2.gltf", withMatrix(scaledW))), "nodes[0].matrix", "(0, 0, 0, 2)");
    std::vector<double> huge = identity;
    huge[0] = 1e39;
    expectMessage(refusal(write("huge.gltf", withMatrix(huge))), "nodes[0].matrix[0]", "not a finite 32-bit float");
}

TEST_F(GltfHostile, TransformsLightsAndMaterialsAreCheckedAsFloats) {
    // A translation of 1e39 is +Inf as a float.
    GltfWriter translated = oneTriangle();
    translated.root["nodes"][0]["translation"] = {1e39, 0.0, 0.0};
    expectMessage(refusal(write("translation.gltf", translated.gltfText())), "nodes[0].translation[0]",
                  "not a finite 32-bit float");
    // Two scales of 1e20, each a float, multiply past float's range in the world transform.
    GltfWriter nested = oneTriangle();
    nested.root["nodes"][0]["scale"] = {1e20, 1e20, 1e20};
    nested.root["nodes"][0].erase("mesh");
    nested.addNode({{"mesh", 0}, {"scale", {1e20, 1e20, 1e20}}}, false);
    nested.root["nodes"][0]["children"] = {1};
    expectMessage(refusal(write("nested.gltf", nested.gltfText())), "nodes[1]", "world transform");
    // A base colour of 1e39.
    GltfWriter material = oneTriangle();
    material.root["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorFactor", {1e39, 0.5, 0.5, 1.0}}}}}});
    material.root["meshes"][0]["primitives"][0]["material"] = 0;
    expectMessage(refusal(write("material.gltf", material.gltfText())),
                  "materials[0].pbrMetallicRoughness.baseColorFactor[0]", "not a finite 32-bit float");
    // A light of intensity 1e39 is skipped with a note, and the default rig lights the scene.
    GltfWriter lit = oneTriangle();
    lit.root["extensionsUsed"] = {"KHR_lights_punctual"};
    lit.root["extensions"] = {{"KHR_lights_punctual", {{"lights", json::array({{{"type", "point"}, {"intensity", 1e39}}})}}}};
    lit.addNode({{"translation", {0.0, 0.0, 2.0}}, {"extensions", {{"KHR_lights_punctual", {{"light", 0}}}}}});
    Expected<Scene> scene = loadGltf(write("light.gltf", lit.gltfText()));
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    EXPECT_TRUE(hasNote(*scene, "extensions.KHR_lights_punctual.lights[0].intensity: 1e+39 is not a finite float"));
    EXPECT_EQ(scene->lights.size(), 2u);  // the default rig
}

// ------------------------------------------------------------ non-finite positions

TEST_F(GltfHostile, NonFinitePositionsAreLeftOutAndTheRestIsDrawn) {
    Expected<Scene> loaded = loadGltf(write("grid.gltf", gridWithBadCorners().gltfText()));
    ASSERT_TRUE(loaded.ok()) << loaded.error().message();
    const Scene& scene = *loaded;
    // Worked from the grid: 3 bad vertices, 2 + 1 + 2 = 5 triangles use them.
    EXPECT_EQ(scene.triangleCount(), 32u - 5u);
    EXPECT_TRUE(hasNote(scene, "positions: 3 vertices not finite or beyond ±1e18"));
    EXPECT_TRUE(hasNote(scene, "the 5 triangles using them are not drawn"));
    // Bounds of the 22 good vertices: x, y in [0, 4], z = 0.
    Bounds bounds = worldBounds(scene);
    EXPECT_EQ(bounds.min, glm::vec3(0.0f));
    EXPECT_EQ(bounds.max, glm::vec3(4.0f, 4.0f, 0.0f));
    for (const Light& light : scene.lights)
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(light.positionWorld[k])) << light.name;
    for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(scene.camera.eyeWorld[k]));

    // The model engine draws it: the framed grid covers the middle of the frame.
    RenderSettings settings;
    settings.width = 160;
    settings.height = 120;
    Expected<RenderResult> result = renderModel(scene, settings, TraceRequest::off());
    ASSERT_TRUE(result.ok()) << result.error().message();
    size_t covered = 0;
    for (uint8_t c : result->frame.coverage) covered += c;
    EXPECT_GT(covered, size_t(160 * 120) / 10) << "the frame is (nearly) blank";
    EXPECT_EQ(result->frame.coverage[size_t(60) * 160 + 80], 1) << "the centre pixel is not covered";
}

TEST_F(GltfHostile, NonFiniteNormalsAndColoursAreReplacedWithANote) {
    GltfWriter gltf = oneTriangle();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    int normals = gltf.addPositions({{0, 0, 1}, {nan, 0, 1}, {0, 0, 1}});  // a FLOAT VEC3 accessor
    int colors = gltf.addPositions({{1, 0, 0}, {0, 1, 0}, {0, 0, std::numeric_limits<float>::infinity()}});
    gltf.root["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = normals;
    gltf.root["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = colors;
    Expected<Scene> scene = loadGltf(write("attributes.gltf", gltf.gltfText()));
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    const Mesh& mesh = scene->meshes[0];
    EXPECT_EQ(mesh.normalObject[1], glm::vec3(0, 0, 1));
    EXPECT_EQ(mesh.color[2], glm::vec4(1.0f));
    EXPECT_EQ(mesh.color[0], glm::vec4(1, 0, 0, 1));
    EXPECT_TRUE(hasNote(*scene, "meshes[0].primitives[0].attributes.NORMAL: 1 values not finite"));
    EXPECT_TRUE(hasNote(*scene, "meshes[0].primitives[0].attributes.COLOR_0: 1 values not finite"));
}

TEST_F(GltfHostile, FileCameraIsAimedAtTheFiniteCentre) {
    GltfWriter gltf = gridWithBadCorners();
    gltf.root["cameras"] = json::array({{{"type", "perspective"}, {"perspective", {{"yfov", 0.8}, {"znear", 0.1}}}}});
    gltf.addNode({{"camera", 0}, {"translation", {2.0, 2.0, 10.0}}});
    Expected<Scene> scene = loadGltf(write("grid_camera.gltf", gltf.gltfText()));
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    // Looking down −z from (2, 2, 10): the target is the centre's depth, (2, 2, 0);
    // the infinite far plane becomes 2 × (10 + half the diagonal 2√2).
    EXPECT_EQ(scene->camera.targetWorld, glm::vec3(2.0f, 2.0f, 0.0f));
    EXPECT_NEAR(scene->camera.zFar, 2.0f * (10.0f + 2.0f * std::sqrt(2.0f)), 1e-4f);
}

TEST_F(GltfHostile, AllPositionsNonFiniteIsAnErrorNamingThePositions) {
    GltfWriter gltf;
    const float inf = std::numeric_limits<float>::infinity();
    int position = gltf.addPositions({{inf, 0, 0}, {1, inf, 0}, {0, 1, inf}});
    gltf.addNode({{"mesh", gltf.addMesh({{position, -1}})}});
    expectMessage(refusal(write("all_inf.gltf", gltf.gltfText())), "meshes[0].primitives[0].attributes.POSITION",
                  "every triangle uses a position that is not finite");
}

// ------------------------------------------------------------ messages safe to print

TEST_F(GltfHostile, ControlCharactersInFileTextAreEscaped) {
    GltfWriter gltf = oneTriangle();
    json root = gltf.root;
    root["buffers"] = json::array({{{"byteLength", gltf.bin.size()}, {"uri", "\x1b[2J\x1b[H.bin"}}});
    Error error = refusal(write("esc.gltf", root.dump()));
    const std::string message = error.message();
    EXPECT_EQ(message.find('\x1b'), std::string::npos) << "a raw ESC reached the message";
    EXPECT_NE(message.find("\\x1b[2J\\x1b[H.bin"), std::string::npos) << message;

    GltfWriter named = instancedPrimitives(1, 1, "bell\a and\x1b[31m red");
    Expected<Scene> scene = loadGltf(write("named.gltf", named.gltfText()));
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    EXPECT_EQ(scene->meshes[0].name.rfind("bell\\x07 and\\x1b[31m red #0", 0), 0u) << scene->meshes[0].name;
}

TEST_F(GltfHostile, IdenticalNotesArePrintedOnceWithACount) {
    Expected<Scene> scene = loadGltf(write("twelve.gltf", instancedPrimitives(12, 1).gltfText()));
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    EXPECT_TRUE(hasNote(*scene, "meshes[0].primitives[0]: no NORMAL; area-weighted smooth normals computed (×12)"));
    size_t normalNotes = 0;
    for (const std::string& note : scene->notes) normalNotes += note.find("no NORMAL") != std::string::npos;
    EXPECT_EQ(normalNotes, 1u);
}

}  // namespace
}  // namespace pl
