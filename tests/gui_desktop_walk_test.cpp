// Issue 13 point 4, walked in a real window (session 10) and each defect found
// there replayed headless through ImGuiIO: mouse and keys as the window gets them.
// Where a widget is, is read from ImGui's own records of the last frame (window
// positions, the style's line heights), never from the code under test.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <optional>
#include <cstdlib>
#include <string>
#include <vector>

#include <GLFW/glfw3.h>  // key codes, as imgui_impl_glfw fills io.KeysDown
#include <imgui.h>
#include <imgui_internal.h>

#include "gui/inspector_view.h"
#include "gui/key_taps.h"
#include "gui_lesson_ui.h"
#include "model/model_engine.h"
#include "scene/gltf_loader.h"

namespace pl::gui {
namespace {

ImGuiWindow* findWindow(const std::string& prefix) {
    for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows)
        if (w->WasActive && std::string(w->Name).rfind(prefix, 0) == 0) return w;
    return nullptr;
}

// Where the widget `label` under PushID(pushed) of `window` is: the mouse moved down a
// column of the window until ImGui reports it hovered (nullopt: not on screen).
std::optional<ImVec2> findWidget(HeadlessUi& ui, ImGuiWindow* window, int pushed, const char* label) {
    const ImGuiID id = ImHashStr(label, 0, ImHashData(&pushed, sizeof pushed, window->IDStack.back()));
    const float x = window->Pos.x + window->Size.x * 0.3f;
    // A page at a time from the top, when the window scrolls.
    for (float scroll = 0; scroll <= window->ScrollMax.y + 1.0f; scroll += window->Size.y * 0.8f) {
        ImGui::SetScrollY(window, scroll);
        ui.frame();
        for (float y = window->Pos.y; y < window->Pos.y + window->Size.y; y += 3.0f) {
            ui.frame([&](ImGuiIO& io) { io.MousePos = ImVec2(x, y); });
            if (ImGui::GetCurrentContext()->HoveredId == id) return ImVec2(x, y);
        }
    }
    return std::nullopt;
}

// A click: the button down in one frame, up in the next (ImGui 1.86 fires on the release).
void click(HeadlessUi& ui, ImVec2 at) {
    ui.frame([&](ImGuiIO& io) {
        io.MousePos = at;
        io.MouseDown[0] = false;
    });
    ui.frame([&](ImGuiIO& io) {
        io.MousePos = at;
        io.MouseDown[0] = true;
    });
    ui.frame([&](ImGuiIO& io) {
        io.MousePos = at;
        io.MouseDown[0] = false;
    });
}

// The File menu opened by a click on its title in the menu bar: the bar's first
// item is the "pipelens" label, then "File" (ImGui spaces menu titles by ItemSpacing.x).
ImGuiWindow* openFileMenu(HeadlessUi& ui) {
    ImGuiWindow* bar = findWindow("##MainMenuBar");
    if (!bar) return nullptr;
    const ImGuiStyle& st = ImGui::GetStyle();
    const float x = bar->DC.CursorStartPos.x + ImGui::CalcTextSize("pipelens").x + 2 * st.ItemSpacing.x +
                    ImGui::CalcTextSize("Fi").x;
    click(ui, ImVec2(x, bar->Pos.y + ImGui::GetFrameHeight() * 0.5f));
    return findWindow("##Menu_00");
}

// Seen in the window: a path typed into File ▸'s field and Enter did nothing (only
// the button opened it), and the menu stayed open over the views after "open", so
// the next click only closed it. Now Enter opens the file and the menu closes.
TEST(GuiDesktopWalk, EnterInTheFileMenusPathFieldOpensTheFileAndClosesTheMenu) {
    auto ui = openLesson("05-point-lights");
    ASSERT_TRUE(ui);
    settle(*ui);
    ImGuiWindow* menu = openFileMenu(*ui);
    ASSERT_NE(menu, nullptr) << "the File menu did not open";
    // The path field is the menu's third row, after "open lesson" and "open recent".
    const ImGuiStyle& st = ImGui::GetStyle();
    const ImVec2 field(menu->DC.CursorStartPos.x + 40,
                       menu->DC.CursorStartPos.y + 2 * (ImGui::GetTextLineHeight() + st.ItemSpacing.y) +
                           ImGui::GetFrameHeight() * 0.5f);
    click(*ui, field);
    ASSERT_TRUE(ImGui::GetIO().WantTextInput) << "the click did not reach the path field";
    const std::string path = std::string(PIPELENS_TEST_DATA) + "/gltf/Box.gltf";
    ui->frame([&](ImGuiIO& io) {
        io.MousePos = field;
        for (char c : path) io.AddInputCharacter(ImWchar(c));
    });
    ui->frame([&](ImGuiIO& io) { io.KeysDown[GLFW_KEY_ENTER] = true; });
    ui->frame([&](ImGuiIO& io) { io.KeysDown[GLFW_KEY_ENTER] = false; });
    settle(*ui);
    EXPECT_EQ(ui->app().message(), "loaded " + path);
    EXPECT_EQ(ui->session().lesson(), nullptr) << "the lesson is still open: the file was not loaded";
    EXPECT_EQ(findWindow("##Menu_00"), nullptr) << "the File menu is still open";
}

// Seen in the window: in presentation mode at 1280×720 a File ▸ message (an export's
// "wrote …", a malformed file's error) sat under the scene view's fold, its first line
// cut in half, readable only by scrolling. The images now leave the message its room.
TEST(GuiDesktopWalk, TheMessageLineShowsWithoutScrolling) {
    for (bool presentation : {false, true}) {
        auto ui = openLesson("05-point-lights");
        ASSERT_TRUE(ui);
        ui->app().requestPresentation(presentation);
        settle(*ui);
        ui->app().dropFiles({"/work/a-rather-long-folder-name/with-another-long-folder/and-a-third-one/BoxTextured.gltf"});
        ASSERT_NE(ui->app().message().find("the previous scene stays"), std::string::npos) << ui->app().message();
        for (int i = 0; i < 3; ++i) ui->frame();
        ImGuiWindow* scene = findWindow("Scene view");
        ASSERT_NE(scene, nullptr);
        EXPECT_LE(scene->ScrollMax.y, 0.0f) << (presentation ? "presentation: " : "")
                                            << "the scene view scrolls: its last lines are under the fold";
        EXPECT_LE(scene->DC.CursorMaxPos.y, scene->InnerClipRect.Max.y + 1.0f)
            << (presentation ? "presentation: " : "") << "content reaches y=" << scene->DC.CursorMaxPos.y
            << ", visible to y=" << scene->InnerClipRect.Max.y;
    }
}

// The numbers after the first " = " of a row's text, in order ("(0.53, 0.75, 1.07) · 0.8188^64" → 0.53 0.75 1.07 0.8188 64).
std::vector<double> numbersAfterEquals(const std::string& text) {
    std::vector<double> out;
    const size_t eq = text.find(" = ");
    if (eq == std::string::npos) return out;
    const char* p = text.c_str() + eq + 3;
    while (*p) {
        if ((*p >= '0' && *p <= '9') || (*p == '-' && p[1] >= '0' && p[1] <= '9')) {
            char* end = nullptr;
            out.push_back(std::strtod(p, &end));
            p = end;
        } else {
            ++p;
        }
    }
    return out;
}

// Seen in the inspector (lesson 05, the fill light at image pixel (215, 300)): the
// specular line read "β · C_s · (n·h)^(4α) · (n·l), cosine 0.8188" — one number of
// four, where the diffuse line beside it gave them all. Now it gives β, C_s, the
// cosine and its power k, n·l; multiplied out by hand here they are the row's value.
TEST(GuiDesktopWalk, TheSpecularLineGivesEveryFactorWithItsNumber) {
    auto lesson = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(lesson) << lesson.error().message();
    const int x = 215, y = lesson->settings.height - 1 - 300;
    auto model = renderModel(lesson->scene, lesson->settings, TraceRequest::pixel(x, y));
    ASSERT_TRUE(model.ok());
    InspectorInputs in;
    in.scene = &lesson->scene;
    in.model = &*model;
    in.windowX = x;
    in.windowY = y;
    const InspectorView view = buildInspectorView(in);
    ASSERT_FALSE(view.fragments.empty());
    int checked = 0;
    for (const InspectorRow& r : view.fragments[0].rows) {
        if (r.label != "specular" || r.text.rfind("0: not lit", 0) == 0) continue;
        const std::vector<double> n = numbersAfterEquals(r.text);
        ASSERT_EQ(n.size(), 9u) << "β (3), C_s (3), cosine, power, n·l in: " << r.text;
        ASSERT_EQ(r.values.size(), 3u);
        // Blinn-Phong: k = 4α, α = 16 in lesson 05's material.
        EXPECT_EQ(n[7], 4.0 * double(lesson->scene.meshes[0].material.alpha)) << r.text;
        for (int c = 0; c < 3; ++c) {
            const double byHand = n[size_t(c)] * n[size_t(3 + c)] * std::pow(n[6], n[7]) * n[8];
            EXPECT_NEAR(byHand, r.values[size_t(c)], 0.01 * std::fabs(r.values[size_t(c)]) + 1e-9) << r.text;
        }
        ++checked;
    }
    EXPECT_GT(checked, 0) << "no lit specular line at this pixel";
}

// Seen in the window: `pipelens gui FILE.glb` opened on a Lesson tab with no title and
// no word of what it shows, where the same file dropped on the window says "No lesson
// is open: this is the file …" above its notes. Started on a file, it says the same.
TEST(GuiDesktopWalk, AWindowStartedOnAFileSaysNoLessonIsOpen) {
    const std::string box = std::string(PIPELENS_TEST_DATA) + "/gltf/Box.gltf";
    auto scene = loadGltf(box);
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    GuiStart start;
    start.tab = Tab::Lesson;
    auto ui = HeadlessUi::create(1280, 720, *scene, RenderSettings{}, box, start);
    ASSERT_TRUE(ui.ok()) << ui.error().message();
    (*ui)->frame();
    EXPECT_EQ((*ui)->app().lessonTitle(), box);
    // The same words a dropped file gets.
    (*ui)->app().dropFiles({box});
    const std::string dropped = (*ui)->app().lessonTitle();
    EXPECT_EQ(dropped, (*ui)->session().label());
}

// Seen in the window: a value typed into a slider (Ctrl+click, "300") and xdotool's
// `key Return` stayed in the field, as did Ctrl+A there: a key pressed and released
// between two frames is down in neither, and ImGui 1.86 reads keys only at NewFrame.
// The window now holds such a tap down for one frame (KeyTaps). Here: Enter in the
// File menu's path field, once as a lost tap (nothing happens), once through KeyTaps.
TEST(GuiDesktopWalk, AKeyTapBetweenTwoFramesReachesATextField) {
    auto ui = openLesson("05-point-lights");
    ASSERT_TRUE(ui);
    settle(*ui);
    ImGuiWindow* menu = openFileMenu(*ui);
    ASSERT_NE(menu, nullptr) << "the File menu did not open";
    const ImGuiStyle& st = ImGui::GetStyle();
    const ImVec2 field(menu->DC.CursorStartPos.x + 40,
                       menu->DC.CursorStartPos.y + 2 * (ImGui::GetTextLineHeight() + st.ItemSpacing.y) +
                           ImGui::GetFrameHeight() * 0.5f);
    click(*ui, field);
    ASSERT_TRUE(ImGui::GetIO().WantTextInput) << "the click did not reach the path field";
    const std::string path = std::string(PIPELENS_TEST_DATA) + "/gltf/Box.gltf";
    ui->frame([&](ImGuiIO& io) {
        io.MousePos = field;
        for (char c : path) io.AddInputCharacter(ImWchar(c));
    });
    auto notDown = [](int) { return false; };  // the key is up again when the frame starts
    // The tap as ImGui alone sees it: pressed and released before the frame, so never down.
    ui->frame();
    ui->frame();
    EXPECT_NE(ui->session().lesson(), nullptr) << "a lost tap opened the file: this test cannot tell taps apart";
    KeyTaps taps;
    taps.pressed(GLFW_KEY_ENTER);
    bool owed = false;
    ui->frame([&](ImGuiIO& io) { owed = taps.apply(io, notDown); });
    EXPECT_TRUE(owed) << "the held tap's release is owed to the next frame";
    ui->frame([&](ImGuiIO& io) { owed = taps.apply(io, notDown); });
    EXPECT_FALSE(owed);
    EXPECT_FALSE(ImGui::GetIO().KeysDown[GLFW_KEY_ENTER]) << "the tap was not let up";
    settle(*ui);
    EXPECT_EQ(ui->app().message(), "loaded " + path);
    EXPECT_EQ(ui->session().lesson(), nullptr) << "Enter never reached the field";
}

// Ctrl+A as one tap: both keys are held in the same frame, so ImGui sees Ctrl with A;
// a key the window still has down is left to it.
TEST(GuiDesktopWalk, KeyTapsHoldModifiersWithTheirKey) {
    ImGuiIO io{};
    KeyTaps taps;
    taps.pressed(GLFW_KEY_LEFT_CONTROL);
    taps.pressed(GLFW_KEY_A);
    taps.pressed(GLFW_KEY_B);
    io.KeysDown[GLFW_KEY_B] = true;  // really held: not a tap
    auto down = [](int k) { return k == GLFW_KEY_B; };
    EXPECT_TRUE(taps.apply(io, down));
    EXPECT_TRUE(io.KeysDown[GLFW_KEY_A]);
    EXPECT_TRUE(io.KeyCtrl);
    EXPECT_FALSE(io.KeyShift);
    EXPECT_FALSE(taps.apply(io, down));
    EXPECT_FALSE(io.KeysDown[GLFW_KEY_A]);
    EXPECT_FALSE(io.KeyCtrl);
    EXPECT_TRUE(io.KeysDown[GLFW_KEY_B]);
}

// Seen in the window: only the lesson's own parameters could be reset one at a time;
// the Parameters tab's other fields (the lights, the material, the camera, the BRDF,
// the qualifiers — and everything of a glTF file, which has no lesson) had no way back
// but undo. A right-click on a field now offers "reset to the value as loaded".
TEST(GuiDesktopWalk, ARightClickResetsOneParameterToItsLoadedValue) {
    auto lesson = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(lesson) << lesson.error().message();
    const float loaded = lesson->scene.lights[0].intensity;
    auto ui = openLesson("05-point-lights");
    ASSERT_TRUE(ui);
    ui->app().showTab(Tab::Parameters);
    settle(*ui);
    ui->session().editScene().lights[0].intensity = loaded * 0.5f;
    ui->session().editScene().lights[1].intensity = 7.0f;
    settle(*ui);
    ImGuiWindow* params = findWindow("Inspect/params");
    ASSERT_NE(params, nullptr);
    // Light 0's intensity field: "intensity" under PushID(0) in the panel's child window.
    const std::optional<ImVec2> at = findWidget(*ui, params, 0, "intensity");
    ASSERT_TRUE(at.has_value()) << "light 0's intensity field is not in the Parameters tab";
    ui->frame([&](ImGuiIO& io) { io.MouseDown[1] = true; });
    ui->frame([&](ImGuiIO& io) { io.MouseDown[1] = false; });
    ImGuiContext& g = *ImGui::GetCurrentContext();
    ASSERT_GT(g.OpenPopupStack.Size, 0) << "a right-click on the field opened no menu";
    ImGuiWindow* popup = g.OpenPopupStack.back().Window;
    ASSERT_NE(popup, nullptr);
    click(*ui, ImVec2(popup->DC.CursorStartPos.x + 20, popup->DC.CursorStartPos.y + ImGui::GetTextLineHeight() * 0.5f));
    settle(*ui);
    EXPECT_EQ(ui->session().scene().lights[0].intensity, loaded);
    EXPECT_EQ(ui->session().scene().lights[1].intensity, 7.0f) << "the other light's intensity was reset too";
    // One undo step: the reset is undone like any change.
    ui->app().undo();
    EXPECT_EQ(ui->session().scene().lights[0].intensity, loaded * 0.5f);
}

// Seen in the window: lesson 11's fill light has intensity 4000 and the field's range
// ended at 1000, so the first pixels of a drag to the left set it to ~1000 (a glTF's
// default rig, ~10⁶, the same; the Fox's near 75.5 against a cap of 10). A drag of a
// few pixels now moves it by a few of its drag steps: 0.5% of the value a pixel.
TEST(GuiDesktopWalk, ADragFromAValueAboveTheOldCapMovesItALittle) {
    auto lesson = loadLesson("11-texture-mapping", lessonDir());
    ASSERT_TRUE(lesson) << lesson.error().message();
    ASSERT_GE(lesson->scene.lights.size(), 2u);
    const float loaded = lesson->scene.lights[1].intensity;
    ASSERT_GT(loaded, 1000.0f) << "the lesson's fill light no longer tests a value above 1000";
    auto ui = openLesson("11-texture-mapping");
    ASSERT_TRUE(ui);
    settle(*ui);
    ui->app().showTab(Tab::Parameters);
    for (int i = 0; i < 3; ++i) ui->frame();
    ImGuiWindow* params = findWindow("Inspect/params");
    ASSERT_NE(params, nullptr);
    const std::optional<ImVec2> at = findWidget(*ui, params, 1, "intensity");
    ASSERT_TRUE(at.has_value()) << "light 1's intensity field is not in the Parameters tab";
    ui->frame([&](ImGuiIO& io) { io.MouseDown[0] = true; });
    for (int i = 1; i <= 4; ++i)
        ui->frame([&](ImGuiIO& io) {
            io.MouseDown[0] = true;
            io.MousePos = ImVec2(at->x - 2.0f * float(i), at->y);
        });
    ui->frame([&](ImGuiIO& io) { io.MouseDown[0] = false; });
    settle(*ui);
    const float now = ui->session().scene().lights[1].intensity;
    // 8 pixels at 0.5% a pixel (ImGui's drag threshold takes a few): within 5% of the start, below it.
    EXPECT_LT(now, loaded);
    EXPECT_GT(now, loaded * 0.95f) << "the drag snapped " << loaded << " to " << now;
}

// Point 4's "Ctrl for fine" on a slider (lesson parameters, material, camera):
// lesson 05's key light intensity, a slider over [0, 3000]. Dragged 40 px, it moves
// by 40 px' share of the range; with Ctrl pressed during the drag the next 40 px
// move it a tenth of that (the range narrowed ten times around the value).
TEST(GuiDesktopWalk, CtrlDuringASliderDragMovesItTenTimesFiner) {
    auto ui = openLesson("05-point-lights");
    ASSERT_TRUE(ui);
    ui->app().showTab(Tab::Parameters);
    settle(*ui);
    for (int i = 0; i < 3; ++i) ui->frame();
    ImGuiWindow* params = findWindow("Inspect/params");
    ASSERT_NE(params, nullptr);
    // The slider's ID: its label under PushID(the parameter's path).
    const char* path = "lights[0].intensity";
    const ImGuiID pathId = ImHashStr(path, 0, params->IDStack.back());
    const ImGuiID id = ImHashStr("key light intensity", 0, pathId);
    std::optional<ImVec2> at;
    for (float y = params->Pos.y; y < params->Pos.y + params->Size.y && !at; y += 3.0f)
        for (float x = params->Pos.x + 10; x < params->Pos.x + params->Size.x * 0.6f && !at; x += 20.0f) {
            ui->frame([&](ImGuiIO& io) { io.MousePos = ImVec2(x, y); });
            if (ImGui::GetCurrentContext()->HoveredId == id) at = ImVec2(x, y);
        }
    ASSERT_TRUE(at.has_value()) << "the key light intensity slider is not in the Parameters tab";
    auto held = [&](float x, bool ctrl) {
        ui->frame([&](ImGuiIO& io) {
            io.MousePos = ImVec2(x, at->y);
            io.MouseDown[0] = true;
            io.KeyCtrl = ctrl;
        });
    };
    held(at->x, false);  // the press sets the value under the mouse
    held(at->x, false);
    const float start = ui->session().scene().lights[0].intensity;
    held(at->x + 40, false);
    held(at->x + 40, false);
    const float coarse = ui->session().scene().lights[0].intensity;
    held(at->x + 40, true);  // Ctrl down: the range narrows around the value
    held(at->x + 40, true);
    const float atCtrl = ui->session().scene().lights[0].intensity;
    held(at->x + 80, true);
    held(at->x + 80, true);
    const float fine = ui->session().scene().lights[0].intensity;
    ui->frame([&](ImGuiIO& io) { io.MouseDown[0] = false; io.KeyCtrl = false; });
    settle(*ui);
    const float coarseStep = coarse - start;
    ASSERT_GT(coarseStep, 10.0f) << "a 40 px drag moved the slider by " << coarseStep;
    EXPECT_NEAR(atCtrl, coarse, coarseStep * 0.05f) << "pressing Ctrl moved the value";
    EXPECT_NEAR(fine - atCtrl, coarseStep * 0.1f, coarseStep * 0.02f)
        << "40 px with Ctrl moved it " << fine - atCtrl << ", 40 px without " << coarseStep;
}

}  // namespace
}  // namespace pl::gui
