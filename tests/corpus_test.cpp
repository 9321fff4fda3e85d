// The two engines on real models and on the depth test at its limit (issue 10):
// every glTF model in ../shared/gltf-real (one folder each) and
// ../shared/gltf-samples, every built-in scene, every lesson, and the
// depth-stress scene at far/near ratios 10^2 … 10^7, each rendered by the model
// and by GL (llvmpipe) and held to:
//   - the same coverage;
//   - the same 24-bit depth wherever both cover a pixel (the depth buffers,
//     compared value for value), hence no depth-test verdict flip;
//   - colour within 1/255.
// The models are used where they lie (CI copies shared/ beside a clean clone);
// without them those cases skip and say so. Features the loader ignores
// (textures, instancing) do not matter: both engines draw the same Scene.
// Each case prints one line: pixels and fragments compared, depth24
// mismatches, verdict flips, max colour difference. Then random scenes, for
// what no file here has: random meshes and placements, far/near up to 10^7.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "compare/frame_compare.h"
#include "data_paths.h"
#include "lesson/lesson.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "scene/procedural.h"
#include "shared_gl_engine.h"

using namespace pl;
namespace fs = std::filesystem;

namespace {

using testing_support::sharedGl;

struct Case {
    std::string name;
    std::string gltfPath;  // a model file, or
    std::string builtin;   // a built-in scene id, or
    std::string lesson;    // a lesson id
    float farOverNear = 0.0f;  // > 0: the camera's near plane moved to far / this
    std::string missing;   // why the case cannot run (the shared models are absent)
};

// What gtest prints for a case (instead of its bytes).
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string testName(std::string n) {
    for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
    return n;
}

// The first .gltf or .glb in a folder (sorted, so the choice is stable).
std::string modelIn(const fs::path& folder) {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(folder)) {
        const std::string ext = e.path().extension().string();
        if (e.is_regular_file() && (ext == ".gltf" || ext == ".glb")) found.push_back(e.path().string());
    }
    std::sort(found.begin(), found.end());
    return found.empty() ? "" : found.front();
}

std::vector<Case> cases() {
    std::vector<Case> out;
    const fs::path shared = fs::path(PIPELENS_SHARED_DIR);
    const fs::path real = shared / "gltf-real", samples = shared / "gltf-samples";
    if (fs::is_directory(real) && fs::is_directory(samples)) {
        std::vector<fs::path> folders;
        for (const auto& e : fs::directory_iterator(real))
            if (e.is_directory()) folders.push_back(e.path());
        std::sort(folders.begin(), folders.end());
        for (const fs::path& f : folders) {
            Case c;
            c.name = "real_" + testName(f.filename().string());
            c.gltfPath = modelIn(f);
            if (c.gltfPath.empty()) c.missing = f.string() + " holds no .gltf or .glb";
            out.push_back(c);
        }
        std::vector<fs::path> files;
        for (const auto& e : fs::directory_iterator(samples)) {
            const std::string ext = e.path().extension().string();
            if (ext == ".gltf" || ext == ".glb") files.push_back(e.path());
        }
        std::sort(files.begin(), files.end());
        for (const fs::path& f : files) {
            Case c;
            c.name = "sample_" + testName(f.stem().string());
            c.gltfPath = f.string();
            out.push_back(c);
        }
    } else {
        Case c;
        c.name = "shared_models";
        c.missing = "no " + real.string() + " and " + samples.string() +
                    ": copy shared/ beside the source tree to run the real-model corpus";
        out.push_back(c);
    }
    for (const BuiltinSceneInfo& info : builtinScenes()) {
        Case c;
        c.name = "builtin_" + testName(info.id);
        c.builtin = info.id;
        out.push_back(c);
    }
    for (float ratio : {1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f}) {
        Case c;
        c.builtin = "depth-stress";
        c.farOverNear = ratio;
        c.name = "depth_stress_far_over_near_1e" + std::to_string(int(std::lround(std::log10(ratio))));
        out.push_back(c);
    }
    for (const std::string& folder : lessonFolders(lessonDir())) {
        Case c;
        c.lesson = fs::path(folder).filename().string();
        c.name = "lesson_" + testName(c.lesson);
        out.push_back(c);
    }
    return out;
}

class Corpus : public ::testing::TestWithParam<Case> {};

TEST_P(Corpus, EnginesAgreeOnCoverageDepthAndColour) {
    const Case& c = GetParam();
    if (!c.missing.empty()) GTEST_SKIP() << c.missing;
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";

    Scene scene;
    RenderSettings settings;  // 640×480, depth test on
    if (!c.lesson.empty()) {
        auto lesson = loadLesson(c.lesson, lessonDir());
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        scene = lesson->scene;
        settings = lesson->settings;
    } else {
        auto loaded = loadScene(c.gltfPath.empty() ? c.builtin : c.gltfPath);
        ASSERT_TRUE(loaded.ok()) << loaded.error().message();
        scene = *loaded;
        settings.exposure = scene.exposure;  // as the CLI and the GUI start a file (a glTF file's own)
    }
    if (c.farOverNear > 0.0f) scene.camera.zNear = scene.camera.zFar / c.farOverNear;

    // The model's frame trace counts every fragment that reached the depth test.
    auto model = renderModel(scene, settings, TraceRequest::frame());
    ASSERT_TRUE(model.ok()) << model.error().message();
    auto glr = gl->render(scene, settings, TraceRequest::off());
    ASSERT_TRUE(glr.ok()) << glr.error().message();
    const Frame &m = model->frame, &g = glr->frame;
    // With the frame trace, a pixel whose depths differ is also checked for a flip:
    // GL's stored depth matched to the model's fragments there (frame_compare.h).
    const FrameComparison cmp = compareFrames(m, g, &model->trace);

    std::vector<uint32_t> fragmentsAt(m.depth24.size(), 0);
    for (const FragmentSummary& f : model->trace.frameFragments) ++fragmentsAt[size_t(f.y) * m.width + f.x];
    uint64_t fragments = 0;
    for (size_t p = 0; p < m.depth24.size(); ++p)
        if (m.coverage[p] && g.coverage[p]) fragments += fragmentsAt[p];
    std::printf("%s: %llu pixels (%llu fragments) compared; depth24 mismatches %llu (worst %u steps), verdict flips "
                "%llu, max colour |delta| %d/255; coverage only model %llu, only gl %llu\n",
                c.name.c_str(), (unsigned long long)cmp.coveredBoth, (unsigned long long)fragments,
                (unsigned long long)cmp.depthMismatches, cmp.maxDepthSteps, (unsigned long long)cmp.depthFlips,
                cmp.maxDelta, (unsigned long long)cmp.coveredOnlyA, (unsigned long long)cmp.coveredOnlyB);
    EXPECT_GT(cmp.coveredBoth, 100u) << "the scene should cover part of the frame";
    EXPECT_EQ(cmp.coveredOnlyA, 0u) << "pixels only the model covered";
    EXPECT_EQ(cmp.coveredOnlyB, 0u) << "pixels only GL covered";
    EXPECT_EQ(cmp.depthMismatches, 0u) << "pixels whose 24-bit depth differs (worst " << cmp.maxDepthSteps << " steps)";
    EXPECT_TRUE(cmp.flipsKnown);
    EXPECT_EQ(cmp.depthFlips, 0u) << "pixels where the depth test kept another surface";
    EXPECT_LE(cmp.maxDelta, 1) << describeComparison(cmp, "model", "gl");
}

INSTANTIATE_TEST_SUITE_P(Everything, Corpus, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

// Random scenes (fixed seed): one to five meshes — random triangles through a
// 4-unit cube, or UV spheres — each turned and moved at random, a camera with
// far/near between 10 and 10^7 (every seventh with a near plane that cuts the
// meshes), frame sizes that are not powers of two, each cull mode and both
// provoking conventions. The same three bounds as above.
TEST(CorpusRandomScenes, EnginesAgreeOnCoverageDepthAndColour) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    std::mt19937 rng(20261215);
    std::uniform_real_distribution<float> signedUnit(-1.0f, 1.0f), unit(0.0f, 1.0f);
    uint64_t pixels = 0, depthMismatches = 0, coverageMismatches = 0;
    int maxDelta = 0;
    for (int s = 0; s < 40; ++s) {
        Scene scene = *makeBuiltinScene("sphere");  // its lights and material defaults
        scene.meshes.clear();
        for (int m = 0; m < 1 + s % 5; ++m) {
            std::vector<glm::vec3> pos;
            std::vector<uint32_t> indices;
            for (int t = 0; t < 20 + 3 * s; ++t)
                for (int k = 0; k < 3; ++k) {
                    pos.push_back(2.0f * glm::vec3(signedUnit(rng), signedUnit(rng), signedUnit(rng)));
                    indices.push_back(uint32_t(indices.size()));
                }
            Mesh mesh = s % 3 == 0 ? makeUvSphere(0.5f + unit(rng), 8 + s % 30) : makeTriangles(pos, indices);
            mesh.material.Cd = {unit(rng), unit(rng), unit(rng)};
            const glm::vec3 axis = glm::normalize(glm::vec3(signedUnit(rng), signedUnit(rng), signedUnit(rng)) + 0.01f);
            mesh.worldFromObject =
                glm::translate(glm::mat4(1.0f), glm::vec3(signedUnit(rng), signedUnit(rng), 1e-3f * signedUnit(rng))) *
                glm::rotate(glm::mat4(1.0f), 3.0f * signedUnit(rng), axis);
            scene.meshes.push_back(std::move(mesh));
        }
        scene.camera.eyeWorld = {3.0f * signedUnit(rng), 3.0f * signedUnit(rng), 4.0f + signedUnit(rng)};
        scene.camera.zFar = 10.0f + 100.0f * unit(rng);
        scene.camera.zNear = scene.camera.zFar / std::pow(10.0f, 1.0f + 6.0f * unit(rng));
        if (s % 7 == 0) scene.camera.zNear = 3.0f;
        RenderSettings settings;
        settings.width = 320 + 37 * (s % 5);
        settings.height = 240 + 13 * (s % 4);
        settings.cull = s % 3 == 0 ? CullMode::None : s % 3 == 1 ? CullMode::Back : CullMode::Front;
        settings.provoking = s % 2 ? ProvokingVertex::First : ProvokingVertex::Last;
        auto model = renderModel(scene, settings, TraceRequest::off());
        auto glr = gl->render(scene, settings, TraceRequest::off());
        ASSERT_TRUE(model.ok() && glr.ok());
        const Frame &m = model->frame, &g = glr->frame;
        const FrameComparison cmp = compareFrames(m, g);
        coverageMismatches += cmp.coveredOnlyA + cmp.coveredOnlyB;
        maxDelta = std::max(maxDelta, cmp.maxDelta);
        pixels += cmp.coveredBoth;
        depthMismatches += cmp.depthMismatches;
    }
    std::printf("40 random scenes: %llu pixels compared; depth24 mismatches %llu, coverage mismatches %llu, max colour "
                "|delta| %d/255\n",
                (unsigned long long)pixels, (unsigned long long)depthMismatches,
                (unsigned long long)coverageMismatches, maxDelta);
    EXPECT_GT(pixels, 100000u);
    EXPECT_EQ(coverageMismatches, 0u);
    EXPECT_EQ(depthMismatches, 0u);
    EXPECT_LE(maxDelta, 1);
}

}  // namespace
