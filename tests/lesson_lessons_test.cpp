// Every lesson in lessons/, one parameterised test each: it loads, renders in
// both engines within the agreement bounds of the core issue (zero coverage
// mismatches; |Δ| ≤ 1/255 on ≥ 99.9% of covered pixels, ≤ 2/255 on all), every
// "try this" check passes, and every number the text quotes is what the model
// engine computes.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "compare/frame_compare.h"
#include "data_paths.h"
#include "gl/gl_engine.h"
#include "shared_gl_engine.h"
#include "lesson/lesson.h"
#include "lesson/lesson_check.h"
#include "lesson/shader_check.h"
#include "model/model_engine.h"

using namespace pl;

namespace {

using testing_support::sharedGl;

std::vector<std::string> lessonIds() {
    std::vector<std::string> ids;
    for (const std::string& f : lessonFolders(lessonDir())) ids.push_back(std::filesystem::path(f).filename().string());
    return ids;
}

class EveryLesson : public ::testing::TestWithParam<std::string> {};

TEST(Lessons, AtLeastTheTenOfTheIssue) {
    std::vector<std::string> ids = lessonIds();
    EXPECT_GE(ids.size(), 10u);
    EXPECT_EQ(listLessons(lessonDir()).size(), ids.size()) << "a lesson folder whose title cannot be read";
}

TEST_P(EveryLesson, Loads) {
    auto lesson = loadLesson(GetParam(), lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    EXPECT_EQ(lesson->id, GetParam());
    EXPECT_FALSE(lesson->title.empty());
    EXPECT_FALSE(lesson->textMarkdown.empty());
    EXPECT_FALSE(lesson->scene.meshes.empty());
    EXPECT_FALSE(lesson->tasks.empty()) << "every lesson has something to try";
    EXPECT_NE(lesson->textMarkdown.find("[eq:"), std::string::npos) << "the lesson text has its equations, tagged";
}

TEST_P(EveryLesson, ModelAndGlAgree) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    auto lesson = loadLesson(GetParam(), lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    testing_support::expectFramesAgree(GetParam(), lesson->scene, lesson->settings, *gl);
}

TEST_P(EveryLesson, PickedFragmentAgrees) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    auto lesson = loadLesson(GetParam(), lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    if (!lesson->pick) GTEST_SKIP() << "no picked pixel";
    int x = lesson->pick->first, y = lesson->settings.height - 1 - lesson->pick->second;
    auto m = renderModel(lesson->scene, lesson->settings, TraceRequest::pixel(x, y));
    auto g = gl->render(lesson->scene, lesson->settings, TraceRequest::pixel(x, y));
    ASSERT_TRUE(m.ok() && g.ok());
    auto fm = m->trace.fragmentsAt(x, y);
    auto fg = g->trace.fragmentsAt(x, y);
    ASSERT_EQ(fm.size(), fg.size());
    ASSERT_FALSE(fm.empty()) << "the picked pixel should show the scene";
    for (size_t i = 0; i < fm.size(); ++i) {
        for (int k = 0; k < 4; ++k) {
            double a = fm[i]->shading.color[k], b = fg[i]->shading.color[k];
            EXPECT_NEAR(a, b, 2e-5 * std::max({1.0, std::abs(a), std::abs(b)}))
                << "colour channel " << k << " (a lobe of exponent 4α = 128 amplifies float rounding: 1.8e-5 relative seen)";
        }
    }
}

TEST_P(EveryLesson, EveryTaskCheckPasses) {
    auto lesson = loadLesson(GetParam(), lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    for (size_t i = 0; i < lesson->tasks.size(); ++i) {
        // A shader check judges the learner's pair: tests/lesson_student_test.cpp
        // feeds it right and wrong answers.
        if (isShaderCheck(lesson->tasks[i])) continue;
        auto outcome = runTaskCheck(*lesson, i);
        ASSERT_TRUE(outcome.ok()) << outcome.error().message();
        EXPECT_TRUE(outcome->passed) << "task " << i << " \"" << lesson->tasks[i].title << "\": " << outcome->detail
                                     << "\n  the learner is told: " << lesson->tasks[i].expectation;
        std::printf("%s task %zu: %s\n", GetParam().c_str(), i, outcome->detail.c_str());
    }
}

TEST_P(EveryLesson, QuotedNumbersAreWhatTheCodeComputes) {
    auto lesson = loadLesson(GetParam(), lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    Status s = checkQuotedValues(*lesson);
    EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error->message());
}

INSTANTIATE_TEST_SUITE_P(Folder, EveryLesson, ::testing::ValuesIn(lessonIds()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                             std::string n = info.param;
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return "L" + n;
                         });

}  // namespace
