// The learner's own work in the window (issue 14, items 3–4), as data without
// ImGui: a lesson's shader check run off the UI thread, and predict-then-reveal
// applied to what the fragment inspector shows. The lesson panel and the
// inspector draw these; tests drive them headless.
#pragma once
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gui/inspector_view.h"
#include "lesson/lesson.h"
#include "lesson/predict.h"
#include "lesson/shader_check.h"

namespace pl::gui {

// One shader check at a time, on a thread of its own (the interpreter draws the
// learner's pair and the reference twice each: a second or so at a lesson's size).
struct ShaderCheckStatus {
    int task = -1;            // the task checked (or being checked); −1: none yet
    bool running = false;
    std::string pairName;     // whose pair: "the Shader tab's pair" or "the lesson's starter pair"
    std::optional<ShaderCheckOutcome> outcome;
    std::string error;        // the pair did not compile, or the check could not run
    std::vector<std::string> studentStory, referenceStory;  // describeStory of each, at the first difference
};

class ShaderCheckJob {
public:
    ~ShaderCheckJob();
    // Start checking `task` with `pair`; ignored (false) while another check runs.
    bool start(std::shared_ptr<const Lesson> lesson, int task, ShaderPairFiles pair, std::string pairName);
    // Take a finished check's result; true if the status changed.
    bool poll();
    void wait();
    const ShaderCheckStatus& status() const { return status_; }

private:
    std::shared_ptr<const Lesson> lesson_;  // kept alive while the thread reads it
    std::future<Expected<ShaderCheckOutcome>> future_;
    ShaderCheckStatus status_;
};

// The pair a check runs on: the Shader tab's (Session::shaderPair), else the lesson's own.
// Null when there is neither.
const ShaderPairFiles* pairToCheck(const std::optional<ShaderPairFiles>& editorPair, const Lesson& lesson,
                                   std::string* name = nullptr);

// The inspector as the learner sees it while predicting: every row showing a
// hidden quantity keeps its label but loses its value and its working (which
// may quote the value, as L_o's sum does).
constexpr const char* kHiddenValueText = "? (predict it: type a guess above, or reveal)";
InspectorView maskPredicted(const InspectorView& view, const PredictSession& predictions);

}  // namespace pl::gui
