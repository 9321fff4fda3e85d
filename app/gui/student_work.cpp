// The learner's work in the window: shader checks off the UI thread, and the
// inspector with predicted quantities hidden (student_work.h).
#include "gui/student_work.h"

#include <chrono>

namespace pl::gui {

ShaderCheckJob::~ShaderCheckJob() { wait(); }

bool ShaderCheckJob::start(std::shared_ptr<const Lesson> lesson, int task, ShaderPairFiles pair, std::string pairName) {
    if (status_.running || !lesson || task < 0 || task >= int(lesson->tasks.size())) return false;
    lesson_ = std::move(lesson);
    status_ = ShaderCheckStatus{};
    status_.task = task;
    status_.running = true;
    status_.pairName = std::move(pairName);
    const Lesson* l = lesson_.get();
    future_ = std::async(std::launch::async, [l, task, pair = std::move(pair)] { return runShaderTaskCheck(*l, size_t(task), pair); });
    return true;
}

bool ShaderCheckJob::poll() {
    if (!status_.running || !future_.valid()) return false;
    if (future_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return false;
    Expected<ShaderCheckOutcome> r = future_.get();
    status_.running = false;
    if (!r) {
        status_.error = r.error().message();
        return true;
    }
    status_.studentStory = describeStory(r->studentStory, r->studentPieces);
    status_.referenceStory = describeStory(r->referenceStory, r->referencePieces);
    status_.outcome = std::move(*r);
    return true;
}

void ShaderCheckJob::wait() {
    if (future_.valid()) future_.wait();
    poll();
}

const ShaderPairFiles* pairToCheck(const std::optional<ShaderPairFiles>& editorPair, const Lesson& lesson, std::string* name) {
    if (editorPair) {
        const bool starter = lesson.shaders && editorPair->vertexText == lesson.shaders->vertexText &&
                             editorPair->fragmentText == lesson.shaders->fragmentText;
        if (name) *name = starter ? "the lesson's starter pair" : "the Shader tab's pair";
        return &*editorPair;
    }
    if (lesson.shaders) {
        if (name) *name = "the lesson's starter pair";
        return &*lesson.shaders;
    }
    return nullptr;
}

InspectorView maskPredicted(const InspectorView& view, const PredictSession& predictions) {
    InspectorView out = view;
    for (InspectorFragment& f : out.fragments)
        for (InspectorRow& r : f.rows)
            if (predictions.hidesKey(r.key)) {
                r.values.clear();
                r.text = kHiddenValueText;
            }
    return out;
}

}  // namespace pl::gui
