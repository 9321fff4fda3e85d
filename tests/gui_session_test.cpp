// The session as the window runs it (engines on the worker, results taken when
// ready), for issue 13's latency work: what a new pick while stepping renders,
// and a parameter change reaching both views from one job that runs the model
// on a thread of its own beside the GL engine.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>  // key codes, as imgui_impl_glfw fills io.KeysDown
#include <imgui.h>

#include "data_paths.h"
#include "gui/headless_ui.h"
#include "gui_lesson_ui.h"
#include "lesson/lesson.h"
#include "model/model_engine.h"
#include "trace/trace_steps.h"

namespace pl::gui {
namespace {

// Lesson 05 stepping, its whole-frame trace in hand, the session then run as the
// window runs it (results taken when ready).
std::unique_ptr<HeadlessUi> openLesson05Stepping() {
    auto ui = openLesson("05-point-lights");
    if (!ui) return nullptr;
    settle(*ui);
    if (!ui->app().selection().stepping) ui->frame([](ImGuiIO& io) { io.AddInputCharacter('s'); });
    settle(*ui);
    if (!ui->app().selection().stepping || !ui->session().modelHasFrameTrace()) {
        ADD_FAILURE() << "lesson 05 is not stepping with a frame trace";
        return nullptr;
    }
    ui->session().setSynchronous(false);
    return ui;
}

// Stepping keeps the whole frame's trace; a new pick changes only which pixel's
// full records it holds. They come from a pixel-only run: the frame trace in
// hand stays (the same summaries, not a new render of them) and the new pick's
// fragments are those a whole-frame trace at that pick holds.
TEST(GuiSession, NewPickWhileSteppingKeepsTheFrameTrace) {
    auto ui = openLesson05Stepping();
    ASSERT_TRUE(ui);
    Session& session = ui->session();
    const FragmentSummary* summariesBefore = session.model().trace.frameFragments.data();
    const Pick next{ui->app().selection().pick->x + 9, ui->app().selection().pick->y - 4};
    ui->app().pick(next);
    for (int i = 0; i < 100 && (session.busy() || !session.glMatchesPick() || session.renderedPick() != next); ++i) {
        ui->frame();
        session.waitForResult();
    }
    ASSERT_EQ(session.renderedPick(), next);
    ASSERT_TRUE(session.modelHasFrameTrace());
    const Trace& shown = session.model().trace;
    EXPECT_EQ(shown.frameFragments.data(), summariesBefore) << "the whole-frame trace was rendered again";

    auto whole = renderModel(session.scene(), session.settings(), TraceRequest::frame(next.x, next.y));
    ASSERT_TRUE(whole.ok());
    const Trace& expected = whole->trace;
    EXPECT_EQ(shown.frameFragments.size(), expected.frameFragments.size());
    EXPECT_EQ(shown.primitiveCount(), expected.primitiveCount());
    auto a = shown.fragmentsAt(next.x, next.y), b = expected.fragmentsAt(next.x, next.y);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty()) << "pick a pixel on the sphere";
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i]->primitive, b[i]->primitive);  // the same entry of the frame's primitive list
        EXPECT_EQ(a[i]->depth24, b[i]->depth24);
        EXPECT_EQ(a[i]->rgba8, b[i]->rgba8);
        EXPECT_EQ(a[i]->shading.color, b[i]->shading.color);
        ASSERT_EQ(a[i]->shading.lightCount, b[i]->shading.lightCount);
        for (uint32_t l = 0; l < a[i]->shading.lightCount; ++l)
            EXPECT_EQ(shown.lightTerms[a[i]->shading.lightBegin + l].beta,
                      expected.lightTerms[b[i]->shading.lightBegin + l].beta);
    }
    // The inspector follows the new pick, GL's probe included.
    EXPECT_TRUE(ui->app().inspectorView().havePixel);
    EXPECT_TRUE(ui->app().inspectorView().haveGl);
}

// A light's intensity changes: one result brings both engines' new frames (the
// model's on its own thread beside GL's) and their difference.
TEST(GuiSession, ParameterChangeReachesBothViewsInOneResult) {
    auto ui = openLesson("10-per-vertex-shading");
    ASSERT_TRUE(ui);
    settle(*ui);
    // Lesson 10 opens stepping; with the finished frame shown a change's frame
    // trace follows as a result of its own (the next test): stop stepping here.
    if (ui->app().selection().stepping) ui->frame([](ImGuiIO& io) { io.AddInputCharacter('s'); });
    settle(*ui);
    ASSERT_FALSE(ui->app().selection().stepping);
    Session& session = ui->session();
    session.setSynchronous(false);
    ASSERT_FALSE(session.scene().lights.empty());
    ASSERT_NE(session.gl(), nullptr);
    const PixelBuffer<uint8_t> glBefore = session.gl()->frame.rgba8;
    const uint64_t generation = session.generation();
    session.editScene().lights[0].intensity *= 1.5f;
    for (int i = 0; i < 100 && (session.generation() == generation || session.busy()); ++i) {
        ui->frame();
        session.waitForResult();
    }
    ASSERT_NE(session.generation(), generation);
    EXPECT_EQ(session.generation(), generation + 1) << "both views should come in one result";
    EXPECT_TRUE(session.error().empty()) << session.error();
    const Pick pick = *session.renderedPick();
    auto model = renderModel(session.scene(), session.settings(), TraceRequest::pixel(pick.x, pick.y));
    ASSERT_TRUE(model.ok());
    EXPECT_EQ(session.model().frame.rgba8, model->frame.rgba8);
    ASSERT_NE(session.gl(), nullptr);
    EXPECT_NE(session.gl()->frame.rgba8, glBefore) << "GL's view did not change";
    EXPECT_TRUE(session.glMatchesPick());
    EXPECT_EQ(session.difference().width, session.settings().width);
    EXPECT_EQ(session.difference().coveredOnlyA + session.difference().coveredOnlyB, 0u);
}


// Lesson 05 opens stepping with the finished frame on screen: a parameter change
// there brings both views from a pixel trace first (no whole-frame trace in that
// job), and the frame trace for the first step follows in the next. Once the step
// has moved the partial frame is on screen, and a change brings its frame trace
// in the same result.
TEST(GuiSession, ParameterChangeWhileSteppingShowsTheViewsFirst) {
    auto ui = openLesson05Stepping();
    ASSERT_TRUE(ui);
    Session& session = ui->session();
    auto change = [&] {
        const uint64_t generation = session.generation();
        session.editScene().lights[0].intensity *= 1.5f;
        // Follow-ups held, as the window holds them until a frame is presented:
        // an update that takes the views' result posts the frame trace's job and
        // waits a few milliseconds for it, and a fast model finished it in them
        // (the generation went up by two in one update).
        session.setHoldFollowUps(true);
        for (int i = 0; i < 100 && session.generation() == generation; ++i) {
            Selection sel = ui->app().selection();
            session.update(sel);
            if (session.generation() == generation) session.waitForResult();
        }
        session.setHoldFollowUps(false);
        ASSERT_EQ(session.generation(), generation + 1);
    };
    change();
    EXPECT_FALSE(session.modelHasFrameTrace()) << "the views waited for the whole-frame trace";
    const Pick pick = *session.renderedPick();
    auto expected = renderModel(session.scene(), session.settings(), TraceRequest::pixel(pick.x, pick.y));
    ASSERT_TRUE(expected.ok());
    EXPECT_EQ(session.model().frame.rgba8, expected->frame.rgba8);
    ASSERT_NE(session.gl(), nullptr);
    settle(*ui);
    ASSERT_TRUE(session.modelHasFrameTrace()) << "the frame trace for the first step did not follow";

    // Step once: the partial frame is on screen from now on.
    ui->frame([](ImGuiIO& io) { io.KeysDown[GLFW_KEY_RIGHT] = true; });
    ui->frame([](ImGuiIO& io) { io.KeysDown[GLFW_KEY_RIGHT] = false; });
    ui->frame();
    ASSERT_TRUE(ui->app().selection().partialShown);
    change();
    EXPECT_TRUE(session.modelHasFrameTrace()) << "the partial frame lost its trace";
}

// A click in the GL view picks a pixel, and the inspector drawn in that very
// frame is the new pick's: the pick's job goes as soon as the scene view has
// seen the click, before the inspector is built (issue 13: a pick within 20 ms,
// one frame). Synchronous here, so the job's end does not depend on a clock.
TEST(GuiSession, ClickedPickFillsTheInspectorInItsFrame) {
    auto ui = openLesson("05-point-lights");
    ASSERT_TRUE(ui);
    ui->app().showTab(Tab::Fragment);
    settle(*ui);
    const std::optional<Pick> before = ui->app().selection().pick;
    ASSERT_EQ(ui->app().inspectedPick(), before);
    const ImVec2 onGlImage(150, 200);  // the side-by-side view's left image at 1280x720, scale 1
    ui->frame([&](ImGuiIO& io) { io.MousePos = onGlImage; });
    ui->frame([&](ImGuiIO& io) {
        io.MousePos = onGlImage;
        io.MouseDown[0] = true;
    });
    const std::optional<Pick> picked = ui->app().selection().pick;
    ASSERT_TRUE(picked);
    ASSERT_NE(picked, before) << "the click did not pick a new pixel";
    EXPECT_EQ(ui->app().inspectedPick(), picked) << "the inspector drawn with the click was the old pick's";
    EXPECT_EQ(ui->session().renderedPick(), picked);
}

// The stepper's ▶ button steps on the press, and the model view's partial frame
// shows that step in the press's own frame: a click's press and release reach
// ImGui in two frames, and a button that fired on the release showed its step a
// UI frame later (issue 13: a step within one frame). Held, it steps on at the
// keyboard's repeat rate; the release adds no step.
TEST(GuiSession, SteppedFrameShowsInItsFrame) {
    auto ui = openLesson05Stepping();
    ASSERT_TRUE(ui);
    ui->session().setSynchronous(true);
    // Step once by key first: the partial frame is on screen from then on.
    ui->frame([](ImGuiIO& io) { io.KeysDown[GLFW_KEY_RIGHT] = true; });
    ui->frame([](ImGuiIO& io) { io.KeysDown[GLFW_KEY_RIGHT] = false; });
    settle(*ui);
    const Step before = ui->app().selection().step;
    ASSERT_EQ(ui->app().shownStep(), before);
    const ImVec2 nextButton(131, 532);  // ▶ in the stepper at 1280x720, scale 1 (bench/window_latency.sh)
    ui->frame([&](ImGuiIO& io) { io.MousePos = nextButton; });
    ui->frame([&](ImGuiIO& io) {  // pressed: the button fires
        io.MousePos = nextButton;
        io.MouseDown[0] = true;
    });
    const Step after = ui->app().selection().step;
    ASSERT_NE(after, before) << "the press on the step button did not step in its frame";
    EXPECT_EQ(ui->app().shownStep(), after) << "the partial frame shown is the step before";
    ui->frame([&](ImGuiIO& io) {
        io.MousePos = nextButton;
        io.MouseDown[0] = false;
    });
    EXPECT_EQ(ui->app().selection().step, after) << "the release stepped again";

    // Held for a second (60 frames of 1/60 s): the press steps, and past ImGui's
    // repeat delay (io.KeyRepeatDelay, 0.275 s) it steps again every half of
    // io.KeyRepeatRate (0.05 s: a held mouse button repeats twice as fast as a key,
    // IsMouseClicked), at most once a frame: 1 + 0.725 / 0.025 = 30 steps.
    const size_t heldFrom = stepIndex(ui->session().model().trace, ui->app().selection().step);
    for (int f = 0; f < 60; ++f)
        ui->frame([&](ImGuiIO& io) {
            io.MousePos = nextButton;
            io.MouseDown[0] = true;
        });
    ui->frame([&](ImGuiIO& io) {
        io.MousePos = nextButton;
        io.MouseDown[0] = false;
    });
    const size_t heldTo = stepIndex(ui->session().model().trace, ui->app().selection().step);
    EXPECT_GE(heldTo, heldFrom + 28) << "holding the step button did not step on";
    EXPECT_LE(heldTo, heldFrom + 32) << "held for 1 s, it stepped faster than the repeat rate";
}

// While a widget is held (a drag), a job goes only for new inputs: the stepper's
// frame trace a change owes waits until the widget is let go, so the drag's next
// value never waits behind it (issue 13: it ran between every two drag steps).
TEST(GuiSession, HeldWidgetDefersTheFrameTrace) {
    auto ui = openLesson05Stepping();
    ASSERT_TRUE(ui);
    Session& session = ui->session();
    Selection sel = ui->app().selection();
    ASSERT_FALSE(sel.partialShown);
    session.setInteracting(true);
    const uint64_t generation = session.generation();
    session.editScene().lights[0].intensity *= 1.5f;
    for (int i = 0; i < 100 && session.generation() == generation; ++i) {
        session.update(sel);
        if (session.generation() == generation) session.waitForResult();
    }
    ASSERT_EQ(session.generation(), generation + 1);
    EXPECT_FALSE(session.modelHasFrameTrace()) << "the views came with the frame trace";
    session.update(sel);  // no new input, the frame trace owed: held, nothing goes
    EXPECT_FALSE(session.busy()) << "a follow-up job went while the widget was held";
    // A new value while held goes at once.
    session.editScene().lights[0].intensity *= 1.1f;
    session.update(sel);
    session.waitForResult();
    session.update(sel);
    EXPECT_EQ(session.generation(), generation + 2);
    EXPECT_FALSE(session.modelHasFrameTrace());
    // Let go: the frame trace follows.
    session.setInteracting(false);
    EXPECT_TRUE(updateAndTakeJob(session, sel)) << "the frame trace did not follow the release";
    EXPECT_TRUE(session.modelHasFrameTrace());
}

}  // namespace
}  // namespace pl::gui
