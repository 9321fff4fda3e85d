// Lessons where the learner writes the shader (issue 14, item 3): lessons 12–14
// judged with right answers (tests/data/student, written apart from the
// references) and wrong ones (the starter, a missing cut, the exponent α for
// 4α, the wrong qualifier): a right answer matches on both engines, a wrong one
// fails with the first differing pixel and both fragments' recorded values
// there; the references draw alike on the interpreter and on llvmpipe.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "compare/frame_compare.h"
#include "data_paths.h"
#include "gl/gl_engine.h"
#include "lesson/lesson.h"
#include "lesson/lesson_check.h"
#include "lesson/shader_check.h"
#include "model/scene_shaders.h"
#include "shared_gl_engine.h"

using namespace pl;
using testing_support::sharedGl;

namespace {

const std::string kStudent = std::string(PIPELENS_TEST_DATA) + "/student/";

Lesson lessonOf(const std::string& id) {
    auto lesson = loadLesson(id, lessonDir());
    EXPECT_TRUE(lesson.ok()) << (lesson.ok() ? "" : lesson.error().message());
    return lesson.ok() ? std::move(*lesson) : Lesson{};
}

// The lesson's own vertex shader with a fragment shader of the tests, or a whole pair.
ShaderPairFiles pairOf(const Lesson& lesson, const std::string& vertex, const std::string& fragment) {
    const std::string v = vertex.empty() ? lesson.shaders->vertexName : kStudent + vertex;
    auto pair = readShaderPair(v, kStudent + fragment);
    EXPECT_TRUE(pair.ok()) << (pair.ok() ? "" : pair.error().message());
    return pair.ok() ? *pair : ShaderPairFiles{};
}

// The last value the shader recorded for `name` in the story's last fragment that
// was not rejected early (the one that reached the framebuffer on a convex mesh).
std::optional<double> lastValue(const std::vector<RecordedFragment>& story, const std::string& name, size_t component = 0) {
    for (auto f = story.rbegin(); f != story.rend(); ++f) {
        if (f->failedEarlyDepth) continue;
        std::optional<double> v;
        for (const shader::ShaderValueRecord& r : f->record.values)
            if (r.name == name && component < r.values.size()) v = r.values[component];
        return v;
    }
    return std::nullopt;
}

// The GL verdict for a pair, as the CLI gets it.
std::optional<FrameMatch> glMatch(const Lesson& lesson, size_t task, const ShaderPairFiles& student) {
    GlEngine* gl = sharedGl();
    if (!gl) return std::nullopt;
    Scene scene;
    RenderSettings settings;
    EXPECT_TRUE(taskState(lesson, task, scene, settings).ok());
    auto draw = [&](const ShaderPairFiles& p) {
        EXPECT_TRUE(gl->useShaderPair(&p).ok());
        auto r = gl->render(scene, settings, TraceRequest::off());
        EXPECT_TRUE(r.ok());
        return r.ok() ? r->frame : Frame{};
    };
    Frame a = draw(student), b = draw(*lesson.tasks[task].reference);
    (void)gl->useShaderPair(nullptr);
    return matchFrames(a, b, kDefaultShaderCheckTolerance);
}

void expectRight(const Lesson& lesson, size_t task, const ShaderPairFiles& pair) {
    auto outcome = runShaderTaskCheck(lesson, task, pair);
    ASSERT_TRUE(outcome.ok()) << outcome.error().message();
    EXPECT_TRUE(outcome->passed) << outcome->detail;
    EXPECT_FALSE(outcome->model.first);
    if (auto g = glMatch(lesson, task, pair)) {
        EXPECT_TRUE(g->match) << "GL: " << describeMatch(*g);
    }
}

ShaderCheckOutcome expectWrong(const Lesson& lesson, size_t task, const ShaderPairFiles& pair) {
    auto outcome = runShaderTaskCheck(lesson, task, pair);
    EXPECT_TRUE(outcome.ok()) << (outcome.ok() ? "" : outcome.error().message());
    if (!outcome.ok()) return {};
    EXPECT_FALSE(outcome->passed) << outcome->detail;
    EXPECT_TRUE(outcome->model.first) << "a wrong answer names its first differing pixel";
    EXPECT_FALSE(outcome->studentStory.empty()) << "the learner's fragment at that pixel, recorded";
    EXPECT_FALSE(outcome->referenceStory.empty()) << "the reference's fragment at that pixel, recorded";
    EXPECT_NE(outcome->detail.find("first in reading order at image ("), std::string::npos) << outcome->detail;
    if (auto g = glMatch(lesson, task, pair)) {
        EXPECT_FALSE(g->match) << "GL agrees the answer is wrong";
        // The engines agree on which pixel comes first (within a row of each other:
        // a pixel whose |Δ| sits right at the tolerance may fall either side).
        if (g->first && outcome->model.first) {
            EXPECT_LE(std::abs(g->first->imageY - outcome->model.first->imageY), 1);
        }
    }
    return *outcome;
}

}  // namespace

// ---- The scan order, on frames made by hand -------------------------------------

TEST(ShaderCheck, FirstDifferenceInReadingOrder) {
    Frame a, b;
    a.resize(4, 3);
    b.resize(4, 3);
    for (size_t i = 0; i < 12; ++i) a.coverage[i] = b.coverage[i] = 1;
    // Window row 0 is the image's bottom row (image y 2). Differences at window
    // (3, 2) = image (3, 0) by 5 steps, and at window (0, 0) = image (0, 2) by 9:
    // reading order meets image row 0 first.
    b.rgba8[(2 * 4 + 3) * 4 + 1] = 5;
    b.rgba8[(0 * 4 + 0) * 4 + 0] = 9;
    // A one-step difference at window (1, 2) = image (1, 0) is within the tolerance.
    b.rgba8[(2 * 4 + 1) * 4 + 2] = 1;
    FrameMatch m = matchFrames(a, b, 1);
    EXPECT_FALSE(m.match);
    EXPECT_EQ(m.pixelsDiffering, 2u);
    EXPECT_EQ(m.maxDelta, 9);
    ASSERT_TRUE(m.first);
    EXPECT_EQ(m.first->imageX, 3);
    EXPECT_EQ(m.first->imageY, 0);
    EXPECT_EQ(m.first->windowX, 3);
    EXPECT_EQ(m.first->windowY, 2);
    EXPECT_EQ(m.first->delta, 5);
    EXPECT_EQ(m.first->reference[1], 5);
    // Coverage on one side only counts whatever the colours.
    b = a;
    b.coverage[5] = 0;  // window (1, 1) = image (1, 1)
    m = matchFrames(a, b, 255);
    EXPECT_EQ(m.coverageDiffers, 1u);
    ASSERT_TRUE(m.first);
    EXPECT_EQ(m.first->imageX, 1);
    EXPECT_EQ(m.first->imageY, 1);
    EXPECT_TRUE(m.first->studentCovered);
    EXPECT_FALSE(m.first->referenceCovered);
    EXPECT_TRUE(matchFrames(a, a, 0).match);
}

// ---- Lesson 12: Lambert ----------------------------------------------------------

TEST(StudentLessons, LambertRightAnswerPasses) {
    Lesson l = lessonOf("12-write-lambert");
    ASSERT_TRUE(l.shaders);
    expectRight(l, 0, pairOf(l, "", "lambert-right.frag"));
}

TEST(StudentLessons, LambertStarterMissingTheCosineFails) {
    Lesson l = lessonOf("12-write-lambert");
    ShaderCheckOutcome o = expectWrong(l, 0, *l.shaders);
    ASSERT_TRUE(o.model.first);
    // Without the cosine every lit point is as bright as one facing the light:
    // the starter is brighter than the reference wherever they part.
    for (int c = 0; c < 3; ++c) EXPECT_GE(o.model.first->student[size_t(c)], o.model.first->reference[size_t(c)]);
    // The reference's story has the cosine it multiplied by, in [0, 1).
    auto nDotL = lastValue(o.referenceStory, "nDotL");
    ASSERT_TRUE(nDotL);
    EXPECT_GE(*nDotL, 0.0);
    EXPECT_LT(*nDotL, 1.0);
}

TEST(StudentLessons, LambertWithoutTheCutFails) {
    Lesson l = lessonOf("12-write-lambert");
    ShaderCheckOutcome o = expectWrong(l, 0, pairOf(l, "", "lambert-no-cut.frag"));
    ASSERT_TRUE(o.model.first);
    // The two differ only where the light is behind the surface: there the
    // learner's cosine is negative and the reference clamps it to 0, leaving the
    // ambient term (0.03 · 255 = 7.65 → 8, the reference's red channel, before Cd).
    auto cosine = lastValue(o.studentStory, "cosine");
    ASSERT_TRUE(cosine);
    EXPECT_LT(*cosine, 0.0);
    auto nDotL = lastValue(o.referenceStory, "nDotL");
    ASSERT_TRUE(nDotL);
    EXPECT_EQ(*nDotL, 0.0);
    EXPECT_EQ(o.model.first->reference[0], 8);
    EXPECT_LT(o.model.first->student[0], 8);
}

// ---- Lesson 13: Blinn-Phong ------------------------------------------------------

TEST(StudentLessons, BlinnPhongRightAnswerPasses) {
    Lesson l = lessonOf("13-blinn-phong-highlight");
    expectRight(l, 0, pairOf(l, "", "blinn-right.frag"));
}

TEST(StudentLessons, BlinnPhongStarterWithoutHighlightFails) {
    Lesson l = lessonOf("13-blinn-phong-highlight");
    ShaderCheckOutcome o = expectWrong(l, 0, *l.shaders);
    ASSERT_TRUE(o.model.first);
    // The highlight only adds light.
    for (int c = 0; c < 3; ++c) EXPECT_LE(o.model.first->student[size_t(c)], o.model.first->reference[size_t(c)]);
}

TEST(StudentLessons, BlinnPhongWrongExponentFails) {
    Lesson l = lessonOf("13-blinn-phong-highlight");
    ShaderCheckOutcome o = expectWrong(l, 0, pairOf(l, "", "blinn-exponent-alpha.frag"));
    ASSERT_TRUE(o.model.first);
    // (n·h)^α ≥ (n·h)^(4α) for n·h in [0, 1]: the wide highlight is brighter.
    for (int c = 0; c < 3; ++c) EXPECT_GE(o.model.first->student[size_t(c)], o.model.first->reference[size_t(c)]);
    auto highlight = lastValue(o.referenceStory, "highlight");
    ASSERT_TRUE(highlight);
    EXPECT_LT(*highlight, 1.0);
}

// ---- Lesson 14: qualifiers -------------------------------------------------------

TEST(StudentLessons, NoperspectiveRightAnswerPasses) {
    Lesson l = lessonOf("14-flat-noperspective");
    expectRight(l, 0, pairOf(l, "uv-noperspective.vert", "uv-noperspective.frag"));
}

TEST(StudentLessons, SmoothAndFlatAreWrongForNoperspective) {
    Lesson l = lessonOf("14-flat-noperspective");
    (void)expectWrong(l, 0, *l.shaders);
    ShaderCheckOutcome o = expectWrong(l, 0, pairOf(l, "uv-flat.vert", "uv-flat.frag"));
    // Flat: the provoking vertex's u, 1 for both triangles (the last of (v00, v01,
    // v11) and of (v00, v11, v10); v10 and v11 have u = 1: procedural.cpp's plane).
    // u = 1 lies on a square's edge: checkerSign(1) = clamp(12.5 (1 − 4 |fract(4.25) − ½|))
    // = 0, so t = ½ exactly and the colour is mix(0.1, 0.9, ½) = 0.5 grey, 127.5/255.
    auto t = lastValue(o.studentStory, "t");
    ASSERT_TRUE(t);
    EXPECT_EQ(*t, 0.5);
    ASSERT_TRUE(o.model.first);
    for (int c = 0; c < 3; ++c) {
        EXPECT_GE(o.model.first->student[size_t(c)], 127);
        EXPECT_LE(o.model.first->student[size_t(c)], 128);
    }
}

// A pair that does not compile is an error naming its file and line.
TEST(StudentLessons, CompileErrorNamesTheFile) {
    Lesson l = lessonOf("12-write-lambert");
    ShaderPairFiles pair = *l.shaders;
    pair.fragmentName = "mine.frag";
    pair.fragmentText = "#version 330 core\nout vec4 c;\nvoid main() {\n  c = vec4(undeclared);\n}\n";
    auto outcome = runShaderTaskCheck(l, 0, pair);
    ASSERT_FALSE(outcome.ok());
    EXPECT_NE(outcome.error().message().find("mine.frag:4"), std::string::npos) << outcome.error().message();
}

// Every shader task: the starter is not already an answer, and the reference
// draws alike on the interpreter and on llvmpipe (same coverage, depth24 equal,
// colour within 1/255) — so the verdict does not hang on the engine.
TEST(StudentLessons, ReferencesAgreeOnBothEnginesAndStartersFail) {
    int shaderTasks = 0;
    for (const std::string& folder : lessonFolders(lessonDir())) {
        Lesson l = lessonOf(std::filesystem::path(folder).filename().string());
        for (size_t t = 0; t < l.tasks.size(); ++t) {
            if (!isShaderCheck(l.tasks[t])) continue;
            ++shaderTasks;
            auto starter = runShaderTaskCheck(l, t, *l.shaders);
            ASSERT_TRUE(starter.ok()) << starter.error().message();
            EXPECT_FALSE(starter->passed) << l.id << " task " << t << ": the starter already matches";
            GlEngine* gl = sharedGl();
            if (!gl) continue;
            Scene scene;
            RenderSettings settings;
            ASSERT_TRUE(taskState(l, t, scene, settings).ok());
            auto interp = makeSceneInterpreter(*l.tasks[t].reference);
            ASSERT_TRUE(interp.ok()) << interp.error().message();
            auto model = drawSceneWithInterpreter(scene, settings, **interp);
            ASSERT_TRUE(model.ok());
            ASSERT_TRUE(gl->useShaderPair(&*l.tasks[t].reference).ok());
            auto g = gl->render(scene, settings, TraceRequest::off());
            (void)gl->useShaderPair(nullptr);
            ASSERT_TRUE(g.ok());
            FrameComparison c = compareFrames(*model, g->frame);
            std::printf("%s task %zu reference: covered %llu, max |delta| %d/255, depth24 mismatches %llu\n", l.id.c_str(), t,
                        (unsigned long long)c.coveredBoth, c.maxDelta, (unsigned long long)c.depthMismatches);
            EXPECT_GT(c.coveredBoth, 1000u);
            EXPECT_EQ(c.coveredOnlyA + c.coveredOnlyB, 0u) << l.id;
            EXPECT_EQ(c.depthMismatches, 0u) << l.id;
            EXPECT_LE(c.maxDelta, 1) << l.id << ": " << describeComparison(c, "model", "gl");
        }
    }
    EXPECT_GE(shaderTasks, 3) << "lessons 12, 13 and 14 each check the learner's shader";
}

// ---- Loading: a reference check's fields and files -------------------------------

namespace {
// A lesson folder of the test's own: a starter pair (lesson 12's files) and lesson.json.
std::string writeLesson(const std::string& name, const std::string& tasksJson, const std::string& extra = "") {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("pipelens-student-" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path src = fs::path(lessonDir()) / "12-write-lambert";
    for (const char* f : {"lit-world.vert", "starter.frag", "reference.frag"}) fs::copy_file(src / f, dir / f);
    std::ofstream(dir / "lesson.md") << "# t\n\n    f_d = C_d · ρ/π    [eq:lambert]\n";
    std::ofstream(dir / "lesson.json") << R"({"title": "t", "scene": {"kind": "builtin", "id": "sphere"},
        "shaders": {"vertex": "lit-world.vert", "fragment": "starter.frag"}, "pick": [10, 10], )"
                                        << extra << R"("tasks": )" << tasksJson << "}";
    return dir.string();
}
std::string loadError(const std::string& dir) {
    auto l = loadLesson(dir, lessonDir());
    return l.ok() ? "" : l.error().message();
}
const char* kTask = R"({"title": "t", "instruction": "i", "expectation": "e", "set": {}, "check": )";
}  // namespace

TEST(StudentLessonLoading, BadReferenceChecksNameFileAndField) {
    std::string e = loadError(writeLesson("missing", std::string("[") + kTask +
                                                         R"({"reference": {"vertex": "lit-world.vert", "fragment": "nope.frag"}, "test": "match"}}])"));
    EXPECT_NE(e.find("lesson.json: tasks[0].check.reference"), std::string::npos) << e;
    EXPECT_NE(e.find("nope.frag"), std::string::npos) << e;
    e = loadError(writeLesson("test", std::string("[") + kTask +
                                          R"({"reference": {"vertex": "lit-world.vert", "fragment": "reference.frag"}, "test": "equal"}}])"));
    EXPECT_NE(e.find("tasks[0].check.test"), std::string::npos) << e;
    e = loadError(writeLesson("tolerance", std::string("[") + kTask +
                                               R"({"reference": {"vertex": "lit-world.vert", "fragment": "reference.frag"}, "test": "match", "tolerance": 0.5}}])"));
    EXPECT_NE(e.find("tasks[0].check.tolerance"), std::string::npos) << e;
    e = loadError(writeLesson("escape", std::string("[") + kTask +
                                            R"({"reference": {"vertex": "lit-world.vert", "fragment": "../x.frag"}, "test": "match"}}])"));
    EXPECT_NE(e.find("tasks[0].check.reference.fragment"), std::string::npos) << e;
    const std::string good = writeLesson("good", std::string("[") + kTask +
                                                     R"({"reference": {"vertex": "lit-world.vert", "fragment": "reference.frag"}, "test": "match"}}])");
    auto l = loadLesson(good, lessonDir());
    ASSERT_TRUE(l.ok()) << l.error().message();
    ASSERT_TRUE(l->tasks[0].reference);
    EXPECT_NE(l->tasks[0].reference->fragmentText.find("max(dot(n, l), 0.0)"), std::string::npos);
    // runTaskCheck refuses a shader check rather than measure the wrong thing.
    EXPECT_FALSE(runTaskCheck(*l, 0).ok());
}

TEST(StudentLessonLoading, BadPredictionsNameFileAndField) {
    const std::string task = std::string("[") + kTask + R"({"quantity": "frame.covered", "test": "at-least", "value": 1}}])";
    std::string e = loadError(writeLesson("p1", task, R"("predict": [{"quantity": "frame.covered", "prompt": "?"}], )"));
    EXPECT_NE(e.find("lesson.json: predict[0].quantity"), std::string::npos) << e;
    e = loadError(writeLesson("p2", task, R"("predict": [{"quantity": "fragment.light[0].beta.r"}], )"));
    EXPECT_NE(e.find("predict[0].prompt"), std::string::npos) << e;
    e = loadError(writeLesson("p3", task, R"("predict": [{"quantity": "fragment.color", "prompt": "?", "tolerance": -1}], )"));
    EXPECT_NE(e.find("predict[0].tolerance"), std::string::npos) << e;
    e = loadError(writeLesson("p4", task, R"("predict": [{"quantity": "fragment.color", "prompt": "?", "hint": 1}], )"));
    EXPECT_NE(e.find("predict[0].hint"), std::string::npos) << e;
    auto l = loadLesson(writeLesson("p5", task, R"("predict": [{"quantity": "fragment.light[0].beta.r", "prompt": "β?"}], )"),
                        lessonDir());
    ASSERT_TRUE(l.ok()) << l.error().message();
    ASSERT_EQ(l->predictions.size(), 1u);
    EXPECT_EQ(l->predictions[0].quantity, "fragment.light[0].beta.r");
    EXPECT_EQ(l->predictions[0].tolerance, 0.05);
}
