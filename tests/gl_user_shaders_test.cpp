// A user's shader pair on both engines (issue 11, items 2 and 5): the model runs
// it on the GLSL interpreter through drawWithShaders, GL compiles it as written.
// Two shaders written for this (tests/data/shaders: a toon shader with bands, a
// procedural pattern with loops, a struct, an array and a function with out
// parameters) must give the same coverage and depth24 and colour within 1/255
// on several scenes; the lit shaders on the interpreter the same against GL on
// every built-in scene and lesson; a shader with an error on a known line is
// reported at that line by both engines.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "lesson/lesson.h"
#include "model/scene_shaders.h"
#include "scene/builtin_scenes.h"
#include "shader/lit_program.h"
#include "shared_gl_engine.h"

using namespace pl;
using pl::testing_support::sharedGl;

namespace {

const std::string kShaders = std::string(PIPELENS_TEST_DATA) + "/shaders/";

ShaderPairFiles pairOf(const std::string& vertex, const std::string& fragment) {
    auto pair = readShaderPair(kShaders + vertex, kShaders + fragment);
    EXPECT_TRUE(pair.ok()) << pair.error().message();
    return pair.ok() ? *pair : ShaderPairFiles{};
}

// The GL engine drawing `pair` for the test's length, the lit shaders after.
struct PairOnGl {
    GlEngine& gl;
    PairOnGl(GlEngine& engine, const ShaderPairFiles& pair) : gl(engine) {
        Status s = gl.useShaderPair(&pair);
        EXPECT_TRUE(s.ok()) << s.error->message();
    }
    ~PairOnGl() { gl.useShaderPair(nullptr); }
};

FrameComparison compareInterpreterWithGl(const std::string& name, const Scene& scene, const RenderSettings& settings,
                                         shader::GlslInterpreter& shaders, GlEngine& gl) {
    auto model = drawSceneWithInterpreter(scene, settings, shaders);
    EXPECT_TRUE(model.ok()) << model.error().message();
    auto glr = gl.render(scene, settings, TraceRequest::off());
    EXPECT_TRUE(glr.ok()) << glr.error().message();
    if (!model.ok() || !glr.ok()) return {};
    FrameComparison c = compareFrames(*model, glr->frame);
    std::printf("%s: covered %llu, coverage only model %llu / only gl %llu, depth24 mismatches %llu, "
                "max |delta| %d/255, within 1/255 %llu\n",
                name.c_str(), (unsigned long long)c.coveredBoth, (unsigned long long)c.coveredOnlyA,
                (unsigned long long)c.coveredOnlyB, (unsigned long long)c.depthMismatches, c.maxDelta,
                (unsigned long long)c.within(1));
    return c;
}

TEST(UserShaders, ToonAndPatternAgreeWithGl) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no GL";
    const std::pair<const char*, const char*> pairs[] = {{"toon.vert", "toon.frag"},
                                                         {"pattern.vert", "pattern.frag"}};
    int worst = 0;
    for (const auto& [vs, fs] : pairs) {
        const ShaderPairFiles pair = pairOf(vs, fs);
        auto shaders = makeSceneInterpreter(pair);
        ASSERT_TRUE(shaders.ok()) << shaders.error().message();
        PairOnGl onGl(*gl, pair);
        for (const char* id : {"sphere", "cube", "checker-plane", "sphere-10k"}) {
            std::optional<Scene> scene = makeBuiltinScene(id);
            if (!scene) continue;
            RenderSettings settings;
            settings.width = 320;
            settings.height = 240;
            const FrameComparison c =
                compareInterpreterWithGl(std::string(fs) + " on " + id, *scene, settings, **shaders, *gl);
            EXPECT_GT(c.coveredBoth, 1000u) << fs << " on " << id;
            EXPECT_EQ(c.coveredOnlyA, 0u) << fs << " on " << id;
            EXPECT_EQ(c.coveredOnlyB, 0u) << fs << " on " << id;
            EXPECT_EQ(c.depthMismatches, 0u) << fs << " on " << id;
            EXPECT_LE(c.maxDelta, 1) << fs << " on " << id << ": " << describeComparison(c, "model", "gl");
            worst = std::max(worst, c.maxDelta);
        }
    }
    std::printf("user shaders: max colour |delta| over every scene %d/255\n", worst);
}

// The lit shaders on the interpreter against llvmpipe on every built-in scene
// and lesson: same coverage and depth24, colour within 1/255.
TEST(UserShaders, LitOnInterpreterAgreesWithGl) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no GL";
    auto check = [&](const std::string& name, const Scene& scene, const RenderSettings& settings) {
        auto lit = shader::makeLitInterpreter(shaderDir(), settings);
        ASSERT_TRUE(lit.ok()) << lit.error().message();
        const FrameComparison c = compareInterpreterWithGl("lit on the interpreter, " + name, scene, settings, **lit, *gl);
        EXPECT_EQ(c.coveredOnlyA, 0u) << name;
        EXPECT_EQ(c.coveredOnlyB, 0u) << name;
        EXPECT_EQ(c.depthMismatches, 0u) << name;
        EXPECT_LE(c.maxDelta, 1) << name << ": " << describeComparison(c, "model", "gl");
    };
    for (const BuiltinSceneInfo& info : builtinScenes()) {
        std::optional<Scene> scene = makeBuiltinScene(info.id);
        ASSERT_TRUE(scene);
        RenderSettings settings;
        settings.width = 320;
        settings.height = 240;
        check(info.id, *scene, settings);
    }
    for (const std::string& folder : lessonFolders(lessonDir())) {
        const std::string id = std::filesystem::path(folder).filename().string();
        auto lesson = loadLesson(id, lessonDir());
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        check(id, lesson->scene, lesson->settings);
    }
}

// broken.frag uses an undeclared name on its line 9.
TEST(UserShaders, CompileErrorNamesFileAndLineOnBothEngines) {
    const ShaderPairFiles pair = pairOf("toon.vert", "broken.frag");
    auto model = makeSceneInterpreter(pair);
    ASSERT_FALSE(model.ok());
    EXPECT_NE(model.error().message().find("broken.frag:9"), std::string::npos) << model.error().message();
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no GL";
    Status s = gl->useShaderPair(&pair);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error->message().find("broken.frag:9"), std::string::npos) << s.error->message();
    // The lit shaders draw again after a failed pair.
    gl->useShaderPair(nullptr);
    std::optional<Scene> scene = makeBuiltinScene("sphere");
    RenderSettings settings;
    settings.width = 64;
    settings.height = 48;
    EXPECT_TRUE(gl->render(*scene, settings, TraceRequest::off()).ok());
}

// A lesson naming a pair of its own (tests/data/lessons/own-shaders: the toon
// files in its folder) is drawn with it on both engines.
TEST(UserShaders, LessonsOwnPairOnBothEngines) {
    auto lesson = loadLesson(std::string(PIPELENS_TEST_DATA) + "/lessons/own-shaders", lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    ASSERT_TRUE(lesson->shaders.has_value());
    EXPECT_NE(lesson->shaders->fragmentName.find("own-shaders/toon.frag"), std::string::npos);
    EXPECT_NE(lesson->shaders->fragmentText.find("BANDS"), std::string::npos);
    auto shaders = makeSceneInterpreter(*lesson->shaders);
    ASSERT_TRUE(shaders.ok()) << shaders.error().message();
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no GL";
    PairOnGl onGl(*gl, *lesson->shaders);
    const FrameComparison c = compareInterpreterWithGl("lesson own-shaders", lesson->scene, lesson->settings, **shaders, *gl);
    EXPECT_GT(c.coveredBoth, 1000u);
    EXPECT_EQ(c.coveredOnlyA + c.coveredOnlyB, 0u);
    EXPECT_LE(c.maxDelta, 1);
}

TEST(UserShaders, UnreadableFilesNamed) {
    auto missing = readShaderPair(kShaders + "toon.vert", kShaders + "no-such.frag");
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message().find("no-such.frag"), std::string::npos) << missing.error().message();
    auto folder = readShaderPair(kShaders, kShaders + "toon.frag");  // a folder is not a regular file
    ASSERT_FALSE(folder.ok());
    EXPECT_NE(folder.error().message().find("shaders"), std::string::npos) << folder.error().message();
}

}  // namespace
