// glTF materials and the output stage (issue 12, item 3): alpha MASK and BLEND,
// doubleSided, the winding under a negative determinant, EXT_mesh_gpu_instancing
// and sRGB output encoding.
//   - the output stage's arithmetic by hand (blends, sRGB encodes);
//   - the same arithmetic against llvmpipe itself, value by value (raw draws);
//   - the loader's reading of the files (materials, instances, winding);
//   - whole scenes on both engines: same coverage, depth24 equal, colour ≤ 1/255.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "compare/frame_compare.h"
#include "framebuffer_formats.h"
#include "gl/gl_raw_draw.h"
#include "gltf_writer.h"
#include "model/model_engine.h"
#include "model/stage7_output.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_loader.h"
#include "shared_gl_engine.h"

using namespace pl;
using testing_support::sharedGl;
namespace fs = std::filesystem;

namespace {

const std::string kShared = PIPELENS_SHARED_DIR;

// ---- the output stage by hand ----------------------------------------------

TEST(OutputStage, SrgbEncodeByHand) {
    // Eq. 17.1: 12.92·c below 0.0031308, else 1.055·c^(1/2.4) − 0.055.
    EXPECT_EQ(srgb8FromLinear(0.0f), 0);
    EXPECT_EQ(srgb8FromLinear(1.0f), 255);
    EXPECT_EQ(srgb8FromLinear(2.0f), 255);   // clamped
    EXPECT_EQ(srgb8FromLinear(-1.0f), 0);    // clamped
    EXPECT_EQ(srgb8FromLinear(NAN), 0);
    // 0.001 · 12.92 · 255 = 3.29 → 3.
    EXPECT_EQ(srgb8FromLinear(0.001f), 3);
    // 0.18: 1.055 · 0.18^(1/2.4) − 0.055 = 0.4613 → 117.6 → 118 (the fit is
    // within ±0.17 of the curve: Mesa's comment, checked below).
    EXPECT_EQ(srgb8FromLinear(0.18f), 118);
    // 0.5: 0.7354 · 255 = 187.5 — the exact curve is on the tie; any of 187/188.
    EXPECT_GE(srgb8FromLinear(0.5f), 187);
    EXPECT_LE(srgb8FromLinear(0.5f), 188);
    // Over the whole range the fit stays within 0.17 of 255 · the exact curve
    // (Mesa's comment), so the rounded byte within 0.5 + 0.17 (4097 points).
    double worst = 0.0;
    for (int i = 0; i <= 4096; ++i) {
        const float c = float(i) / 4096.0f;
        worst = std::max(worst, std::fabs(double(srgb8FromLinear(c)) - 255.0 * srgbFromLinearExact(c)));
    }
    EXPECT_LE(worst, 0.67);
}

TEST(OutputStage, BlendsByHand) {
    // src·α/255 + dst·(255 − α)/255 with llvmpipe's divide (t + t/256 + 128)/256,
    // which is x·y/255 rounded to nearest in the cases below (docs/materials.md).
    // 200·64/255 = 50.2 → 50, 100·191/255 = 74.9 → 75: 125.
    EXPECT_EQ(blendUnorm8(200, 64, 100), 125);
    // α = 255: the source itself; α = 0: the destination.
    EXPECT_EQ(blendUnorm8(17, 255, 200), 17);
    EXPECT_EQ(blendUnorm8(17, 0, 200), 200);
    // 10·128/255 = 5.02 → 5, 200·127/255 = 99.6 → 100: 105.
    EXPECT_EQ(blendUnorm8(10, 128, 200), 105);
    // 253·191/255 = 189.50 → 190, 255·64/255 = 64: 254 — but llvmpipe gives
    // 253 (measured): its divide is not exact at 189.502; (t + t/256 + 128)/256 = 189.
    EXPECT_EQ(blendUnorm8(253, 191, 255), 253);

    // Through outputColor: (1, 0, 0.5, α = 0.25) over (0, 255, 0, 255), unorm8:
    // src → (255, 0, 128, 64); r = 255·64/255 = 64; g = 255·191/255 = 191;
    // b = 128·64/255 = 32.1 → 32; a = 64·64/255 = 16.1 → 16, + 191 = 207.
    const uint8_t dst[4] = {0, 255, 0, 255};
    OutputRecord record;
    std::array<uint8_t, 4> out = outputColor({1.0f, 0.0f, 0.5f, 0.25f}, true, false, dst, &record);
    EXPECT_EQ(out, (std::array<uint8_t, 4>{64, 191, 32, 207}));
    EXPECT_TRUE(record.blended);

    // sRGB: dst decoded first (§17.3.6.1). (1, 0, 0, 0.25) over sRGB (0, 0, 255, 255):
    // linear dst (0, 0, 1, 1); r = 0.25, b = 0.75, a = 0.25² + 0.75 = 0.8125.
    // Encoded: 0.25 → 0.5371·255 = 137.0; 0.75 → 0.8808·255 = 224.6 → 225; a → 207.2 → 207.
    const uint8_t blue[4] = {0, 0, 255, 255};
    out = outputColor({1.0f, 0.0f, 0.0f, 0.25f}, true, true, blue, &record);
    EXPECT_EQ(out, (std::array<uint8_t, 4>{137, 0, 225, 207}));
    EXPECT_FLOAT_EQ(record.result.b, 0.75f);

    // Opaque with sRGB: rgb encoded, alpha not.
    out = outputColor({0.18f, 0.001f, 1.0f, 1.0f}, false, true, blue);
    EXPECT_EQ(out, (std::array<uint8_t, 4>{118, 3, 255, 255}));
}

// ---- the output stage against llvmpipe, value by value ---------------------

std::unique_ptr<GlRawDrawer>& rawDrawer() {
    static std::unique_ptr<GlRawDrawer> drawer = [] {
        auto made = GlRawDrawer::createHeadless();
        return made ? std::move(*made) : nullptr;
    }();
    return drawer;
}

// Two triangles over the whole viewport.
RawTriangles fullScreen() {
    RawTriangles t;
    t.posClip = {{-1, -1, 0, 1}, {1, -1, 0, 1}, {1, 1, 0, 1}, {-1, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}};
    return t;
}

// Pixel i = x + 256·y writes c = i · scale (a power of two: exact in both).
const char* kRampFragment = R"(
uniform float unused;
layout(location = 0) out vec4 fragColor;
void main() {
    float i = floor(gl_FragCoord.y) * 256.0 + floor(gl_FragCoord.x);
    float c = i * SCALE;
    fragColor = vec4(c, c * 0.5, 1.0 - c, 0.25);
}
)";
const char* kPassVertex = R"(
layout(location = 0) in vec4 posClip;
layout(location = 1) in vec4 inColor;
void main() { gl_Position = posClip; }
)";

TEST(OutputStageOnLlvmpipe, SrgbEncodeIsLlvmpipesBitForBit) {
    auto& drawer = rawDrawer();
    if (!drawer) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    // 2^14 values spread over [0, 1), then 2^14 over [0, 2^-6) (the linear part and the knee).
    for (const char* scale : {"(1.0 / 16384.0)", "(1.0 / 1048576.0)"}) {
        RawDrawOptions o;
        o.width = 256;
        o.height = 64;
        o.target = RawTarget::Srgb8;
        o.vertexShader = kPassVertex;
        o.fragmentShader = std::string("#define SCALE ") + scale + "\n" + kRampFragment;
        auto image = drawer->draw(fullScreen(), o);
        ASSERT_TRUE(image.ok()) << image.error().message();
        const float step = std::string(scale) == "(1.0 / 16384.0)" ? 1.0f / 16384.0f : 1.0f / 1048576.0f;
        int mismatches = 0;
        for (int y = 0; y < o.height; ++y)
            for (int x = 0; x < o.width; ++x) {
                const float c = float(x + 256 * y) * step;
                const std::array<float, 4> in{c, c * 0.5f, 1.0f - c, 0.25f};
                const uint8_t* g = image->texel8(x, y);
                for (int k = 0; k < 3; ++k)
                    if (g[k] != srgb8FromLinear(in[size_t(k)]) && mismatches++ < 5)
                        ADD_FAILURE() << "linear " << in[size_t(k)] << ": llvmpipe " << int(g[k]) << ", model "
                                      << int(srgb8FromLinear(in[size_t(k)]));
                EXPECT_EQ(g[3], unorm8FromFloat(0.25f));
            }
        EXPECT_EQ(mismatches, 0) << "scale " << scale;
    }
}

TEST(OutputStageOnLlvmpipe, AlphaBlendIsLlvmpipes) {
    auto& drawer = rawDrawer();
    if (!drawer) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    // Source (c, c/2, 1 − c, α) with c and α over a grid; dst the clear colour.
    const char* fragment = R"(
layout(location = 0) out vec4 fragColor;
void main() {
    float c = floor(gl_FragCoord.x) * (1.0 / 256.0);
    float a = floor(gl_FragCoord.y) * (1.0 / 64.0);
    fragColor = vec4(c, c * 0.5, 1.0 - c, a);
}
)";
    for (RawTarget target : {RawTarget::Rgba8, RawTarget::Srgb8}) {
        RawDrawOptions o;
        o.width = 256;
        o.height = 64;
        o.target = target;
        o.alphaBlend = true;
        o.clearColor = {0.2f, 0.6f, 1.0f, 1.0f};
        o.vertexShader = kPassVertex;
        o.fragmentShader = fragment;
        auto image = drawer->draw(fullScreen(), o);
        ASSERT_TRUE(image.ok()) << image.error().message();
        const bool srgb = target == RawTarget::Srgb8;
        const std::array<uint8_t, 4> dst = unorm8FromColor(o.clearColor);  // cleared with the encoding off
        int exact = 0, worst = 0;
        for (int y = 0; y < o.height; ++y)
            for (int x = 0; x < o.width; ++x) {
                const float c = float(x) / 256.0f, a = float(y) / 64.0f;
                const std::array<uint8_t, 4> m = outputColor({c, c * 0.5f, 1.0f - c, a}, true, srgb, dst.data());
                const uint8_t* g = image->texel8(x, y);
                int d = 0;
                for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(int(g[k]) - int(m[size_t(k)])));
                worst = std::max(worst, d);
                exact += d == 0;
            }
        const int pixels = o.width * o.height;
        std::printf("blend %s: %d of %d pixels exact, worst |delta| %d/255\n", srgb ? "sRGB" : "RGBA8", exact, pixels,
                    worst);
        EXPECT_EQ(exact, pixels) << (srgb ? "sRGB: float lerp over the decoded dst" : "RGBA8: unorm8 arithmetic");
        EXPECT_LE(worst, 1);
    }
}

// ---- the loader ------------------------------------------------------------

// A quad in the z = 0 plane, corners ±1, as two triangles (own vertices each,
// so each triangle's colour can be its own).
struct QuadFile {
    pl::testing::GltfWriter w;
    int quad(float z, const std::vector<glm::vec4>& triangleColours, int material, const std::string& name) {
        std::vector<glm::vec3> p = {{-1, -1, z}, {1, -1, z}, {1, 1, z}, {-1, -1, z}, {1, 1, z}, {-1, 1, z}};
        std::vector<glm::vec4> c;
        for (int v = 0; v < 6; ++v) c.push_back(triangleColours[size_t(v / 3)]);
        const int pos = w.addPositions(p);
        const int col = addVec4(c);
        const int mesh = w.addMesh({{pos, -1}}, name);
        w.root["meshes"][size_t(mesh)]["primitives"][0]["attributes"]["COLOR_0"] = col;
        w.root["meshes"][size_t(mesh)]["primitives"][0]["material"] = material;
        return mesh;
    }
    int addVec4(const std::vector<glm::vec4>& values) {
        const int view = w.addBytes(std::string(reinterpret_cast<const char*>(values.data()), values.size() * 16));
        w.root["accessors"].push_back({{"bufferView", view}, {"componentType", 5126}, {"count", values.size()},
                                       {"type", "VEC4"}});
        return int(w.root["accessors"].size()) - 1;
    }
    int material(const nlohmann::json& m) {
        w.root["materials"].push_back(m);
        return int(w.root["materials"].size()) - 1;
    }
    std::string save(const std::string& name) {
        const std::string path = (fs::temp_directory_path() / ("pipelens_materials_" + name + ".gltf")).string();
        pl::testing::GltfWriter::write(path, w.gltfText());
        return path;
    }
};

// MASK: a front quad whose first triangle has alpha 0.25 (discarded) and second
// 0.75 (kept), in front of an opaque back quad; then the back quad shows
// through the discarded half (it would not, had the discarded fragments written depth).
std::string maskFile() {
    QuadFile f;
    f.w.root["materials"] = nlohmann::json::array();
    const int mask = f.material({{"alphaMode", "MASK"}, {"alphaCutoff", 0.5},
                                 {"pbrMetallicRoughness", {{"baseColorFactor", {1.0, 0.3, 0.2, 1.0}}}}});
    const int opaque = f.material({{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 1.0, 1.0}}}}});
    f.w.addNode({{"mesh", f.quad(0.5f, {{1, 1, 1, 0.25f}, {1, 1, 1, 0.75f}}, mask, "mask")}});
    f.w.addNode({{"mesh", f.quad(-0.5f, {{1, 1, 1, 1}, {1, 1, 1, 1}}, opaque, "back")}});
    return f.save("mask");
}

// BLEND: a blended quad listed first, an opaque one behind it, and a second
// blended quad in front of the first: drawn opaque, then blend, blend2.
std::string blendFile() {
    QuadFile f;
    f.w.root["materials"] = nlohmann::json::array();
    const int blend = f.material({{"alphaMode", "BLEND"},
                                  {"pbrMetallicRoughness", {{"baseColorFactor", {1.0, 0.2, 0.1, 0.5}}}}});
    const int opaque = f.material({{"pbrMetallicRoughness", {{"baseColorFactor", {0.2, 0.4, 1.0, 1.0}}}}});
    f.w.addNode({{"mesh", f.quad(0.0f, {{1, 1, 1, 1}, {1, 1, 1, 0.5f}}, blend, "blend")}});
    f.w.addNode({{"mesh", f.quad(-0.5f, {{1, 1, 1, 1}, {1, 1, 1, 1}}, opaque, "opaque")}});
    f.w.addNode({{"mesh", f.quad(0.5f, {{0.5f, 1, 0.5f, 0.3f}, {1, 1, 1, 0.8f}}, blend, "blend2")},
                 {"scale", {0.6, 0.6, 1.0}}});
    return f.save("blend");
}

TEST(GltfMaterials, AlphaModesAndDoubleSidedAreRead) {
    auto mask = loadGltf(maskFile());
    ASSERT_TRUE(mask.ok()) << mask.error().message();
    ASSERT_EQ(mask->meshes.size(), 2u);
    EXPECT_EQ(mask->meshes[0].material.alphaMode, Material::AlphaMode::Mask);
    EXPECT_FLOAT_EQ(mask->meshes[0].material.alphaCutoff, 0.5f);
    EXPECT_EQ(mask->meshes[1].material.alphaMode, Material::AlphaMode::Opaque);
    // Single-sided materials cull their back faces.
    EXPECT_EQ(mask->meshes[0].cull, CullMode::Back);

    auto blend = loadGltf(blendFile());
    ASSERT_TRUE(blend.ok()) << blend.error().message();
    ASSERT_EQ(blend->meshes.size(), 3u);
    // Opaque first, then the blended ones in file order.
    EXPECT_EQ(blend->meshes[0].material.alphaMode, Material::AlphaMode::Opaque);
    EXPECT_NE(blend->meshes[1].name.find("blend #"), std::string::npos) << blend->meshes[1].name;
    EXPECT_NE(blend->meshes[2].name.find("blend2"), std::string::npos) << blend->meshes[2].name;
    EXPECT_FLOAT_EQ(blend->meshes[1].material.baseAlpha, 0.5f);

    if (!fs::exists(kShared + "/gltf-real/TwoSidedPlane")) GTEST_SKIP() << "no ../shared/gltf-real";
    auto twoSided = loadGltf(kShared + "/gltf-real/TwoSidedPlane/TwoSidedPlane.gltf");
    ASSERT_TRUE(twoSided.ok()) << twoSided.error().message();
    for (const Mesh& m : twoSided->meshes) {
        EXPECT_TRUE(m.material.doubleSided);
        EXPECT_EQ(m.cull, CullMode::None);
    }
}

TEST(GltfMaterials, BadAlphaModeNamesTheField) {
    QuadFile f;
    f.w.root["materials"] = nlohmann::json::array();
    const int bad = f.material({{"alphaMode", "FADE"}});
    f.w.addNode({{"mesh", f.quad(0.0f, {{1, 1, 1, 1}, {1, 1, 1, 1}}, bad, "bad")}});
    auto loaded = loadGltf(f.save("bad_alpha"));
    ASSERT_FALSE(loaded.ok());
    EXPECT_NE(loaded.error().message().find("materials[0].alphaMode"), std::string::npos) << loaded.error().message();
}

TEST(GltfMaterials, InstancingMakesOneMeshPerInstance) {
    const std::string path = kShared + "/gltf-real/SimpleInstancing/SimpleInstancing.gltf";
    if (!fs::exists(path)) GTEST_SKIP() << "no ../shared/gltf-real";
    auto scene = loadGltf(path);
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    EXPECT_EQ(scene->meshes.size(), 125u);  // 5 × 5 × 5 cubes, one primitive each
    bool noted = false;
    for (const std::string& n : scene->notes) noted |= n.find("125 instances") != std::string::npos;
    EXPECT_TRUE(noted);
    // Every instance in a place of its own.
    std::vector<glm::vec3> centres;
    for (const Mesh& m : scene->meshes) centres.push_back(glm::vec3(m.worldFromObject[3]));
    for (size_t i = 0; i < centres.size(); ++i)
        for (size_t j = i + 1; j < centres.size(); ++j) EXPECT_GT(glm::length(centres[i] - centres[j]), 1e-3f);
}

TEST(GltfMaterials, InstancingCountsAgainstTheLimits) {
    // 70,000 instances of one triangle: past the 65,536 mesh instances, refused
    // before anything is built, naming the primitive.
    pl::testing::GltfWriter w;
    const int pos = w.addPositions({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}});
    const int mesh = w.addMesh({{pos, -1}});
    std::vector<glm::vec3> translations(70000, glm::vec3(0.0f));
    const int t = w.addPositions(translations);
    w.addNode({{"mesh", mesh}, {"extensions", {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", t}}}}}}}});
    w.root["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
    const std::string path = (fs::temp_directory_path() / "pipelens_materials_instances.gltf").string();
    pl::testing::GltfWriter::write(path, w.gltfText());
    auto loaded = loadGltf(path);
    ASSERT_FALSE(loaded.ok());
    EXPECT_NE(loaded.error().message().find("65,536"), std::string::npos) << loaded.error().message();
}

TEST(GltfMaterials, MirroredNodesFlipTheWinding) {
    const std::string path = kShared + "/gltf-real/NegativeScaleTest/NegativeScaleTest.gltf";
    if (!fs::exists(path)) GTEST_SKIP() << "no ../shared/gltf-real";
    auto scene = loadGltf(path);
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    int mirrored = 0;
    for (const Mesh& m : scene->meshes) {
        const bool negative = glm::determinant(glm::mat3(m.worldFromObject)) < 0.0f;
        EXPECT_EQ(m.frontFaceClockwise, negative) << m.name;
        mirrored += negative;
    }
    EXPECT_GT(mirrored, 0);
    // Its outer surfaces all face the camera: at every covered pixel the
    // fragment that was kept comes from a front-facing triangle (the reference
    // image shows every surface front). Back faces of the double-sided spheres
    // are rasterized but lie behind their front halves.
    RenderSettings settings = defaultSettingsFor(path);
    settings.width = 320;
    settings.height = 240;
    auto model = renderModel(*scene, settings, TraceRequest::frame());
    ASSERT_TRUE(model.ok());
    const Trace& t = model->trace;
    std::vector<int> kept(size_t(settings.width) * settings.height, -1);
    for (const FragmentSummary& f : t.frameFragments)
        if (reachedColorBuffer(f.depthTest)) kept[size_t(f.y) * settings.width + f.x] = int(f.primitive);
    uint64_t pixels = 0, back = 0;
    for (int p : kept) {
        if (p < 0) continue;
        ++pixels;
        back += t.primitive(size_t(p)).frontFacing ? 0 : 1;
    }
    EXPECT_GT(pixels, 1000u);
    EXPECT_EQ(back, 0u) << "pixels showing a back face";
    std::printf("NegativeScaleTest: %llu pixels, %llu show a back face\n", (unsigned long long)pixels,
                (unsigned long long)back);
}

// ---- whole scenes, both engines --------------------------------------------

struct SceneCase {
    std::string name;
    std::string path;  // "" : made by the test (maskFile / blendFile)
    bool srgb = true;
};

std::string pathOf(const SceneCase& c) {
    if (c.name.rfind("mask", 0) == 0) return maskFile();
    if (c.name.rfind("blend", 0) == 0) return blendFile();
    return kShared + "/gltf-real/" + c.path;
}

class MaterialScenes : public ::testing::TestWithParam<SceneCase> {};

TEST_P(MaterialScenes, EnginesAgree) {
    const SceneCase& c = GetParam();
    const std::string path = pathOf(c);
    if (!fs::exists(path)) GTEST_SKIP() << "no " << path;
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    auto scene = loadGltf(path);
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    RenderSettings settings = defaultSettingsFor(path);
    EXPECT_TRUE(settings.srgbOutput) << "a glTF file starts with sRGB output on";
    settings.srgbOutput = c.srgb;
    auto model = renderModel(*scene, settings, TraceRequest::frame());
    ASSERT_TRUE(model.ok()) << model.error().message();
    auto glr = gl->render(*scene, settings, TraceRequest::off());
    ASSERT_TRUE(glr.ok()) << glr.error().message();
    const FrameComparison cmp = compareFrames(model->frame, glr->frame, &model->trace);
    std::printf("%s: %llu pixels, depth mismatches %llu, max colour |delta| %d/255, coverage only model %llu, only gl "
                "%llu\n",
                c.name.c_str(), (unsigned long long)cmp.coveredBoth, (unsigned long long)cmp.depthMismatches,
                cmp.maxDelta, (unsigned long long)cmp.coveredOnlyA, (unsigned long long)cmp.coveredOnlyB);
    EXPECT_GT(cmp.coveredBoth, 100u);
    EXPECT_EQ(cmp.coveredOnlyA, 0u);
    EXPECT_EQ(cmp.coveredOnlyB, 0u);
    EXPECT_EQ(cmp.depthMismatches, 0u);
    EXPECT_LE(cmp.maxDelta, 1) << describeComparison(cmp, "model", "gl");
}

std::vector<SceneCase> sceneCases() {
    std::vector<SceneCase> out;
    for (bool srgb : {true, false}) {
        const std::string suffix = srgb ? "_srgb" : "_linear";
        out.push_back({"TwoSidedPlane" + suffix, "TwoSidedPlane/TwoSidedPlane.gltf", srgb});
        out.push_back({"NegativeScaleTest" + suffix, "NegativeScaleTest/NegativeScaleTest.gltf", srgb});
        out.push_back({"SimpleInstancing" + suffix, "SimpleInstancing/SimpleInstancing.gltf", srgb});
        out.push_back({"mask" + suffix, "", srgb});
        out.push_back({"blend" + suffix, "", srgb});
    }
    return out;
}

INSTANTIATE_TEST_SUITE_P(Gltf, MaterialScenes, ::testing::ValuesIn(sceneCases()),
                         [](const auto& info) { return info.param.name; });

// The MASK file: the discarded half shows the back quad, the kept half the front;
// the picked pixel's record says the fragment was discarded before the depth test.
TEST(MaterialTrace, MaskedFragmentNeverReachesTheDepthTest) {
    auto scene = loadGltf(maskFile());
    ASSERT_TRUE(scene.ok());
    RenderSettings settings;
    settings.width = 160;
    settings.height = 120;
    auto frame = renderModel(*scene, settings, TraceRequest::frame());
    ASSERT_TRUE(frame.ok());
    // Find a pixel with a discarded fragment of the front quad followed by the back quad's.
    std::vector<int> count(size_t(settings.width) * settings.height, 0);
    for (const FragmentSummary& f : frame->trace.frameFragments) ++count[size_t(f.y) * settings.width + f.x];
    int found = 0;
    for (const FragmentSummary& f : frame->trace.frameFragments)
        if (f.depthTest == DepthResult::Discarded && count[size_t(f.y) * settings.width + f.x] == 2) {
            auto pixel = renderModel(*scene, settings, TraceRequest::pixel(f.x, f.y));
            ASSERT_TRUE(pixel.ok());
            const auto fs = pixel->trace.fragmentsAt(f.x, f.y);
            ASSERT_EQ(fs.size(), 2u);
            EXPECT_EQ(fs[0]->depthTest, DepthResult::Discarded);
            EXPECT_TRUE(fs[0]->output.discarded);
            EXPECT_NEAR(fs[0]->output.alpha, 0.25f, 1e-6f);  // 1 · 0.25
            // The back quad behind it passed: the discarded fragment wrote no depth.
            EXPECT_EQ(fs[1]->depthTest, DepthResult::Passed);
            EXPECT_EQ(fs[1]->depth24Before, kDepth24Max);
            ++found;
            break;
        }
    EXPECT_EQ(found, 1);
}

// The BLEND file at a pixel where the first blended quad covers the opaque one:
// the output record shows dst (the opaque colour stored), src and the result.
TEST(MaterialTrace, BlendedFragmentShowsDstSrcAndResult) {
    auto scene = loadGltf(blendFile());
    ASSERT_TRUE(scene.ok());
    RenderSettings settings;
    settings.width = 160;
    settings.height = 120;
    settings.srgbOutput = false;
    // A pixel with exactly two fragments: the opaque quad's (mesh 0), then the
    // first blended quad's (mesh 1) — outside the small front quad.
    auto frame = renderModel(*scene, settings, TraceRequest::frame());
    ASSERT_TRUE(frame.ok());
    std::vector<std::vector<uint32_t>> meshesAt(size_t(settings.width) * settings.height);
    for (const FragmentSummary& f : frame->trace.frameFragments)
        meshesAt[size_t(f.y) * settings.width + f.x].push_back(frame->trace.primitive(f.primitive).mesh);
    int x = -1, y = -1;
    for (size_t p = 0; p < meshesAt.size() && x < 0; ++p)
        if (meshesAt[p] == std::vector<uint32_t>{0, 1}) x = int(p % settings.width), y = int(p / settings.width);
    ASSERT_GE(x, 0) << "no pixel with the opaque and the first blended quad alone";
    auto pixel = renderModel(*scene, settings, TraceRequest::pixel(x, y));
    ASSERT_TRUE(pixel.ok());
    const auto fs = pixel->trace.fragmentsAt(x, y);
    ASSERT_EQ(fs.size(), 2u) << "the opaque quad, then the blended one";
    const FragmentRecord& opaque = *fs[0];
    const FragmentRecord& blended = *fs[1];
    EXPECT_FALSE(opaque.output.blended);
    ASSERT_TRUE(blended.output.blended);
    EXPECT_EQ(blended.output.dst, opaque.rgba8);
    // α = baseColorFactor.a · vertex a = 0.5 · (1 or 0.5, by triangle).
    EXPECT_TRUE(std::fabs(blended.output.src.a - 0.5f) < 1e-6f || std::fabs(blended.output.src.a - 0.25f) < 1e-6f);
    // The stored colour is llvmpipe's unorm8 blend of the two, computed here by hand.
    const std::array<uint8_t, 4> s = unorm8FromColor(blended.output.src);
    auto divide = [](uint32_t t) { return (t + (t >> 8) + 128) >> 8; };
    for (int c = 0; c < 4; ++c) {
        const uint32_t sum = divide(uint32_t(s[c]) * s[3]) + divide(uint32_t(opaque.rgba8[c]) * (255u - s[3]));
        EXPECT_EQ(uint32_t(blended.rgba8[c]), std::min<uint32_t>(sum, 255)) << "channel " << c;
    }
}

}  // namespace
