// The model's stages 1 and 6 as the GLSL itself (issue 11, item 2): the
// interpreter running shaders/lit.vert + lit.frag through drawWithShaders must
// give renderModel's frames (the C++ twin) bit for bit — colour, 24-bit depth
// and coverage — on every built-in scene and every lesson. And item 3: at a
// picked pixel, the values lit.frag assigns are recorded; the per-light β
// among them equals the twin's LightTermRecord and φ/(4π|Y−X|²) worked out here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "frame_difference.h"
#include "data_paths.h"
#include "lesson/lesson.h"
#include "model/model_engine.h"
#include "model/scene_shaders.h"
#include "scene/builtin_scenes.h"
#include "shader/lit_program.h"

using namespace pl;

namespace {

void expectInterpreterEqualsTwin(const std::string& name, const Scene& scene, const RenderSettings& settings) {
    auto twin = renderModel(scene, settings, TraceRequest::off());
    ASSERT_TRUE(twin.ok()) << twin.error().message();
    auto lit = shader::makeLitInterpreter(shaderDir(), settings);
    ASSERT_TRUE(lit.ok()) << lit.error().message();
    auto drawn = drawSceneWithInterpreter(scene, settings, **lit);
    ASSERT_TRUE(drawn.ok()) << drawn.error().message();
    ASSERT_EQ(drawn->width, twin->frame.width);
    ASSERT_EQ(drawn->height, twin->frame.height);
    const test::FrameDifference d = test::differ(twin->frame, *drawn);
    EXPECT_GT(d.covered, 0u) << name << ": nothing drawn, the comparison proves nothing";
    EXPECT_EQ(d.colour, 0u) << name << ": pixels whose colour differs";
    EXPECT_EQ(d.depth, 0u) << name << ": pixels whose depth differs";
    EXPECT_EQ(d.coverage, 0u) << name << ": pixels whose coverage differs";
}

TEST(InterpreterScenes, EveryBuiltinSceneSameFrameAsTwin) {
    for (const BuiltinSceneInfo& info : builtinScenes()) {
        std::optional<Scene> scene = makeBuiltinScene(info.id);
        ASSERT_TRUE(scene) << info.id;
        RenderSettings settings;
        settings.width = 320;
        settings.height = 240;
        expectInterpreterEqualsTwin(info.id, *scene, settings);
    }
}

TEST(InterpreterScenes, EveryLessonSameFrameAsTwin) {
    const std::vector<std::string> folders = lessonFolders(lessonDir());
    ASSERT_GE(folders.size(), 10u);
    for (const std::string& folder : folders) {
        const std::string id = std::filesystem::path(folder).filename().string();
        auto lesson = loadLesson(id, lessonDir());
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        expectInterpreterEqualsTwin(id, lesson->scene, lesson->settings);
    }
}

// The defines lit_program passes: Gouraud, other qualifiers and BRDFs.
TEST(InterpreterScenes, SettingsSameFrameAsTwin) {
    std::optional<Scene> scene = makeBuiltinScene("sphere");
    ASSERT_TRUE(scene);
    for (int variant = 0; variant < 4; ++variant) {
        RenderSettings s;
        s.width = 160;
        s.height = 120;
        if (variant == 0) s.shadingRate = ShadingRate::PerVertex;
        if (variant == 1) s.setAllQualifiers(Qualifier::NoPerspective), s.brdf = Brdf::Phong;
        if (variant == 2) s.setAllQualifiers(Qualifier::Flat), s.brdf = Brdf::Lambert;
        if (variant == 3) s.cull = CullMode::Back, s.provoking = ProvokingVertex::First;
        expectInterpreterEqualsTwin("sphere variant " + std::to_string(variant), *scene, s);
    }
}

// KHR lights (spot, directional, range), emission and exposure (docs/lights.md):
// the branches shading.glsl takes on lightType and lit.frag's last step.
TEST(InterpreterScenes, LightsEmissionExposureSameFrameAsTwin) {
    std::optional<Scene> scene = makeBuiltinScene("spot-lights");
    ASSERT_TRUE(scene);
    ASSERT_GE(scene->meshes.size(), 2u);
    scene->meshes[1].material.emissive = glm::vec3(0.1f, 0.05f, 0.0f);
    for (int variant = 0; variant < 2; ++variant) {
        RenderSettings s;
        s.width = 160;
        s.height = 120;
        s.exposure = variant == 0 ? 0.37f : 2.0f;
        if (variant == 1) s.shadingRate = ShadingRate::PerVertex, s.brdf = Brdf::Phong;
        expectInterpreterEqualsTwin("spot-lights variant " + std::to_string(variant), *scene, s);
    }
}

// Item 3: the recording at a pixel of the sphere lit by its lights.
TEST(InterpreterRecording, BetaAtPixelEqualsTwinAndHandFormula) {
    std::optional<Scene> scene = makeBuiltinScene("sphere");
    ASSERT_TRUE(scene);
    ASSERT_GE(scene->lights.size(), 1u);
    RenderSettings settings;
    settings.width = 160;
    settings.height = 120;
    const int px = 85, py = 65;  // on the sphere, lit side

    auto twin = renderModel(*scene, settings, TraceRequest::pixel(px, py));
    ASSERT_TRUE(twin.ok()) << twin.error().message();
    // The sphere's front and back both reach the pixel (no culling); the back
    // one comes first or second by the mesh's order and fails the depth test
    // or is overdrawn.
    ASSERT_EQ(twin->trace.fragments.size(), 2u);

    auto lit = shader::makeLitInterpreter(shaderDir(), settings);
    ASSERT_TRUE(lit.ok()) << lit.error().message();
    std::vector<RecordedFragment> recorded;
    auto frame = drawSceneWithInterpreter(*scene, settings, **lit, px, py, &recorded);
    ASSERT_TRUE(frame.ok());
    ASSERT_EQ(recorded.size(), twin->trace.fragments.size()) << "every fragment at the pixel, losers too";
    auto pieces = shader::litPieces(shaderDir(), settings, false);
    ASSERT_TRUE(pieces.ok());
    const size_t lights = std::min<size_t>(scene->lights.size(), kMaxLights);
    int checked = 0;
    for (size_t k = 0; k < recorded.size(); ++k) {
        const FragmentRecord& f = twin->trace.fragments[k];
        EXPECT_EQ(recorded[k].x, px);
        EXPECT_EQ(recorded[k].y, py);
        // lit.frag can discard (a MASK material), so the early depth test is not
        // allowed (§14.9): every fragment runs as a covered lane and is tested after.
        ASSERT_TRUE((*lit)->usesDiscard());
        EXPECT_FALSE(recorded[k].failedEarlyDepth) << "fragment " << k;
        if (f.shading.lightCount == 0) continue;  // the twin did not light a loser
        ASSERT_EQ(f.shading.lightCount, lights);

        // Every assignment of b (shading.glsl's β in shadePoint's light loop), one per light.
        std::vector<const shader::ShaderValueRecord*> betas;
        for (const shader::ShaderValueRecord& v : recorded[k].record.values)
            if (v.name == "b") betas.push_back(&v);
        ASSERT_EQ(betas.size(), lights);
        for (size_t i = 0; i < lights; ++i) {
            const shader::ShaderValueRecord& b = *betas[i];
            EXPECT_EQ(b.type, "vec3");
            ASSERT_EQ(b.loopIterations.size(), 1u);
            EXPECT_EQ(b.loopIterations[0], int(i)) << "the light loop's iteration";
            ASSERT_GE(b.piece, 0);
            ASSERT_LT(size_t(b.piece), pieces->size());
            EXPECT_EQ((*pieces)[size_t(b.piece)].name, "shaders/shading.glsl");
            ASSERT_EQ(b.values.size(), 3u);

            // The twin's record at the same fragment: the same float bits.
            const LightTermRecord& term = twin->trace.lightTerms.at(f.shading.lightBegin + i);
            for (int c = 0; c < 3; ++c)
                EXPECT_EQ(float(b.values[c]), term.beta[c]) << "fragment " << k << " light " << i << " component " << c;

            // β = φ / (4π |Y − X|²) in double, from the scene's light and the fragment's position.
            const Light& light = scene->lights[i];
            const glm::dvec3 phi = glm::dvec3(light.color) * double(light.intensity);
            const glm::dvec3 d = glm::dvec3(light.positionWorld) - glm::dvec3(f.shading.positionWorld);
            const double distance2 = glm::dot(d, d);
            for (int c = 0; c < 3; ++c) {
                const double hand = phi[c] / (4.0 * M_PI * distance2);
                EXPECT_NEAR(b.values[c], hand, 1e-5 * std::abs(hand)) << "light " << i << " component " << c;
            }
            ++checked;
        }
    }
    EXPECT_GE(checked, int(lights)) << "at least the visible fragment's lights";
}

}  // namespace
