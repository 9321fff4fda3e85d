// The learner's work in the whole front end, headless (issue 14, items 3–4):
// predict-then-reveal at a picked fragment of lesson 12 (the asked value hidden
// in the inspector until a guess, the guess scored, hidden again at a new pick),
// and a shader task's check run from the app on the starter (wrong: a first
// differing pixel) and on a right answer in the Shader tab's place.
#include <gtest/gtest.h>

#include <cmath>

#include "data_paths.h"
#include "gui/headless_ui.h"
#include "lesson/lesson.h"
#include "lesson/shader_check.h"

namespace pl::gui {
namespace {

std::unique_ptr<HeadlessUi> lessonUi(const std::string& id, Tab tab) {
    auto lesson = loadLesson(id, lessonDir());
    if (!lesson) {
        ADD_FAILURE() << lesson.error().message();
        return nullptr;
    }
    GuiStart start;
    start.tab = tab;
    start.pickImage = lesson->pick;
    Scene scene = lesson->scene;
    RenderSettings settings = lesson->settings;
    startWithLesson(start, std::make_shared<const Lesson>(std::move(*lesson)));
    auto ui = HeadlessUi::create(1280, 720, std::move(scene), settings, id, std::move(start));
    if (!ui) {
        ADD_FAILURE() << ui.error().message();
        return nullptr;
    }
    return std::move(*ui);
}

const InspectorRow* rowWithKey(const InspectorView& v, const std::string& key) {
    for (const InspectorFragment& f : v.fragments)
        for (const InspectorRow& r : f.rows)
            if (r.key == key) return &r;
    return nullptr;
}

TEST(GuiStudent, PredictThenReveal) {
    auto ui = lessonUi("12-write-lambert", Tab::Fragment);
    ASSERT_TRUE(ui);
    for (int i = 0; i < 3; ++i) ui->frame();
    GuiApp& app = ui->app();
    // The lesson opens with its own (starter) pair, which has no stage records;
    // the hidden inspector rows are the course shaders' inspector's, so this
    // test draws those (a learner's pair is scored by a one-pixel lit run, below).
    ui->session().setShaderPair(std::nullopt);
    for (int i = 0; i < 3; ++i) ui->frame();
    ASSERT_EQ(app.predictions().entries().size(), 1u);
    EXPECT_TRUE(app.predictions().hidden(0));
    const std::string key = "shading.lights[0].n_dot_l";
    // The whole view has the value; the one shown has the row without it.
    const InspectorRow* full = rowWithKey(app.inspectorView(), key);
    ASSERT_TRUE(full);
    ASSERT_EQ(full->values.size(), 1u);
    const double nDotL = full->values[0];
    InspectorView shown = app.shownInspectorView();
    const InspectorRow* hidden = rowWithKey(shown, key);
    ASSERT_TRUE(hidden);
    EXPECT_TRUE(hidden->values.empty());
    EXPECT_EQ(hidden->text, kHiddenValueText);
    ASSERT_TRUE(rowWithKey(shown, "shading.lights[0].distance"));
    EXPECT_FALSE(rowWithKey(shown, "shading.lights[0].distance")->values.empty()) << "only the asked value is hidden";
    // Not a number: still hidden, and the app says why.
    app.submitGuess(0, "bright");
    ui->frame();
    EXPECT_TRUE(app.predictions().hidden(0));
    EXPECT_FALSE(app.predictions().entries()[0].error.empty());
    // A guess of 0.5: scored against the value the inspector had, then shown.
    app.submitGuess(0, "0.5");
    ui->frame();
    ASSERT_FALSE(app.predictions().hidden(0));
    const auto& score = app.predictions().entries()[0].score;
    ASSERT_TRUE(score);
    EXPECT_NEAR(score->maxAbsolute, std::abs(0.5 - nDotL), 1e-6);
    ASSERT_TRUE(score->maxRelative);
    EXPECT_NEAR(*score->maxRelative, std::abs(0.5 - nDotL) / std::abs(nDotL), 1e-6);
    shown = app.shownInspectorView();
    ASSERT_TRUE(rowWithKey(shown, key));
    EXPECT_EQ(rowWithKey(shown, key)->values, full->values);
    // A new pick asks again.
    const Pick p = *app.selection().pick;
    app.pick(Pick{p.x - 8, p.y});
    for (int i = 0; i < 3; ++i) ui->frame();
    EXPECT_TRUE(app.predictions().hidden(0));
    app.revealPrediction(0);
    ui->frame();
    EXPECT_FALSE(app.predictions().hidden(0));
    EXPECT_FALSE(app.predictions().entries()[0].score) << "revealed without a guess: nothing to score";
}

TEST(GuiStudent, ShaderCheckFromTheLessonTab) {
    auto ui = lessonUi("12-write-lambert", Tab::Lesson);
    ASSERT_TRUE(ui);
    ui->frame();
    GuiApp& app = ui->app();
    EXPECT_FALSE(app.checkTask(1).ok()) << "task 2 is a parameter task";
    // The starter (no Shader tab pair yet): wrong, with the first differing pixel.
    ASSERT_TRUE(app.checkTask(0).ok());
    ui->frame();  // the UI goes on while the check runs
    app.waitForShaderCheck();
    ui->frame();
    const ShaderCheckStatus& st = app.shaderCheck();
    EXPECT_EQ(st.task, 0);
    EXPECT_EQ(st.pairName, "the lesson's starter pair");
    ASSERT_TRUE(st.outcome) << st.error;
    EXPECT_FALSE(st.outcome->passed);
    ASSERT_TRUE(st.outcome->model.first);
    EXPECT_FALSE(st.studentStory.empty());
    EXPECT_FALSE(st.referenceStory.empty());
    // "pick that pixel" picks the first difference (window coordinates).
    const PixelDifference d = *st.outcome->model.first;
    EXPECT_EQ(d.windowY, ui->session().settings().height - 1 - d.imageY);
    // A right answer in the Shader tab's place.
    auto right = readShaderPair(ui->session().lesson()->shaders->vertexName,
                                std::string(PIPELENS_TEST_DATA) + "/student/lambert-right.frag");
    ASSERT_TRUE(right.ok()) << right.error().message();
    ui->session().setShaderPair(*right);
    ui->frame();
    ASSERT_TRUE(app.checkTask(0).ok());
    app.waitForShaderCheck();
    for (int i = 0; i < 2; ++i) ui->frame();
    EXPECT_EQ(app.shaderCheck().pairName, "the Shader tab's pair");
    ASSERT_TRUE(app.shaderCheck().outcome) << app.shaderCheck().error;
    EXPECT_TRUE(app.shaderCheck().outcome->passed) << app.shaderCheck().outcome->detail;
    // A pair that does not compile: the error, and the UI keeps going.
    ShaderPairFiles broken = *right;
    broken.fragmentText = "#version 330 core\nvoid main() { oops; }\n";
    ui->session().setShaderPair(broken);
    ui->frame();
    ASSERT_TRUE(app.checkTask(0).ok());
    app.waitForShaderCheck();
    for (int i = 0; i < 2; ++i) ui->frame();
    EXPECT_FALSE(app.shaderCheck().outcome);
    EXPECT_NE(app.shaderCheck().error.find(":2"), std::string::npos) << app.shaderCheck().error;
    ui->session().setShaderPair(std::nullopt);
    ui->frame();
}

}  // namespace
}  // namespace pl::gui
