// Issue 13 point 4, walked in a real window (session 10) and each defect found
// there replayed headless through ImGuiIO: mouse and keys as the window gets them.
// Where a widget is, is read from ImGui's own records of the last frame (window
// positions, the style's line heights), never from the code under test.
#include <gtest/gtest.h>

#include <cfloat>
#include <string>

#include <GLFW/glfw3.h>  // key codes, as imgui_impl_glfw fills io.KeysDown
#include <imgui.h>
#include <imgui_internal.h>

#include "gui_lesson_ui.h"

namespace pl::gui {
namespace {

ImGuiWindow* findWindow(const std::string& prefix) {
    for (ImGuiWindow* w : ImGui::GetCurrentContext()->Windows)
        if (w->WasActive && std::string(w->Name).rfind(prefix, 0) == 0) return w;
    return nullptr;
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

}  // namespace
}  // namespace pl::gui
