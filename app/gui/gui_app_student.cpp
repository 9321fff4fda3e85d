// The learner's work in the window (issue 14, items 3–4): a shader task's check
// started from the Lesson tab, and predict-then-reveal at the picked fragment.
// The numbers come from core (runShaderTaskCheck, fragmentQuantityAt,
// scoreGuess); this wires them to the session's pick and trace.
#include "gui/gui_app.h"
#include "model/model_engine.h"
#include "lesson/lesson_check.h"

namespace pl::gui {

Status GuiApp::checkTask(int index) {
    const Lesson* lesson = session_.lesson();
    if (!lesson) return Error{"task " + std::to_string(index + 1), "no lesson is open", ""};
    if (index < 0 || index >= int(lesson->tasks.size()) || !lesson->tasks[size_t(index)].reference)
        return Error{"task " + std::to_string(index + 1), "is not a shader task", "its \"apply\" button sets its values"};
    std::string name;
    const ShaderPairFiles* pair = pairToCheck(session_.shaderPair(), *lesson, &name);
    if (!pair) return Error{"task " + std::to_string(index + 1), "no shader pair to check", "write one in the Shader tab"};
    // The check runs on the task's own state (its `set` on the lesson as loaded),
    // as `pipelens check` does, whatever the parameters show now.
    if (!shaderCheck_.start(start_.lesson, index, *pair, name))
        return Error{"task " + std::to_string(index + 1), "another check is still running", "wait for its verdict"};
    return Status::success();
}

void GuiApp::waitForShaderCheck() { shaderCheck_.wait(); }

void GuiApp::updateStudentWork() {
    shaderCheck_.poll();
    const Lesson* lesson = session_.lesson();
    if (lesson != predictLesson_) {
        predictLesson_ = lesson;
        predict_.setPredictions(lesson ? lesson->predictions : std::vector<LessonPrediction>{});
        predictInputs_.assign(predict_.entries().size(), {});
    }
    std::optional<std::pair<int, int>> pick;
    if (sel_.pick) pick = std::make_pair(sel_.pick->x, sel_.pick->y);
    // A new pick asks again (a guess is about one fragment); the fields clear with it.
    if (predict_.setPick(pick)) predictInputs_.assign(predict_.entries().size(), {});
}

void GuiApp::submitGuess(int index, const std::string& text) {
    if (index < 0 || size_t(index) >= predict_.entries().size()) return;
    const std::string& quantity = predict_.entries()[size_t(index)].prediction.quantity;
    Expected<std::vector<double>> actual = Error{quantity, "pick a pixel first", ""};
    const std::optional<Pick>& rendered = session_.renderedPick();
    if (sel_.pick && session_.drawsUserPair()) {
        // A learner's pair has no stage records: the lesson's quantities are the
        // course's (the lit shaders' twin), so they are measured with a one-pixel
        // run of it at the pick (renderModelPixel: only the triangles there).
        Expected<RenderResult> lit = renderModelPixel(session_.scene(), session_.settings(), sel_.pick->x, sel_.pick->y);
        actual = lit ? fragmentQuantityAt(quantity, lit->trace, sel_.pick->x, sel_.pick->y)
                     : Expected<std::vector<double>>(lit.error());
    } else if (sel_.pick && rendered && *rendered == *sel_.pick)
        actual = fragmentQuantityAt(quantity, session_.model().trace, sel_.pick->x, sel_.pick->y);
    else if (sel_.pick)
        actual = Error{quantity, "the picked fragment is still being rendered", "guess again in a moment"};
    predict_.submit(size_t(index), text, actual);
}

void GuiApp::revealPrediction(int index) {
    if (index >= 0) predict_.reveal(size_t(index));
}

InspectorView GuiApp::shownInspectorView() { return maskPredicted(inspectorView(), predict_); }

}  // namespace pl::gui
