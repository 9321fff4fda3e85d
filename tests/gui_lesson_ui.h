#pragma once
// A headless window on a lesson, and frames run until its session is idle: for
// the GUI tests that drive the session as the window does (gui_session_test,
// gui_frame_skip_test).
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "data_paths.h"
#include "gui/headless_ui.h"
#include "lesson/lesson.h"

namespace pl::gui {

// The lesson opened at 1280×720 with its pick and stepper, or null (a test failure said why).
inline std::unique_ptr<HeadlessUi> openLesson(const std::string& id) {
    auto lesson = loadLesson(id, lessonDir());
    if (!lesson) {
        ADD_FAILURE() << lesson.error().message();
        return nullptr;
    }
    Scene scene = lesson->scene;
    RenderSettings settings = lesson->settings;
    GuiStart start;
    if (lesson->pick) start.pickImage = lesson->pick;
    startWithLesson(start, std::make_shared<const Lesson>(std::move(*lesson)));
    auto ui = HeadlessUi::create(1280, 720, std::move(scene), settings, id, std::move(start));
    if (!ui) {
        ADD_FAILURE() << ui.error().message();
        return nullptr;
    }
    return std::move(*ui);
}

// Frames until the worker is idle and every result is taken (at most 100).
inline void settle(HeadlessUi& ui) {
    for (int i = 0; i < 100; ++i) {
        ui.frame();
        if (!ui.session().busy()) {
            ui.frame();
            if (!ui.session().busy()) return;
        }
        ui.session().waitForResult();
    }
}

// One update() that should post a job, and that job's result taken: update()
// waits a few milliseconds for a quick result and then takes it itself (a
// fast model's pixel or frame trace), else the job is waited for and the next
// update takes it. Whether a job went and its result was taken.
inline bool updateAndTakeJob(Session& session, Selection& sel) {
    if (session.update(sel)) return true;
    if (!session.busy()) return false;
    session.waitForResult();
    return session.update(sel);
}

}  // namespace pl::gui
