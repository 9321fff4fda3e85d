// The front end with no display: an OSMesa surface that both the GL engine and
// ImGui draw into, the ImGui context, the session and the app, made and torn
// down in the one order that works (the engine's and the textures' GL objects
// go while the context is current). `pipelens gui --screenshot` and the GUI
// tests drive it one frame at a time, with input put into ImGuiIO first.
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <imgui.h>

#include "gui/gui_app.h"
#include "gui/session.h"
#include "util/error.h"

namespace pl::gui {

class OsmesaSurface;

class HeadlessUi {
public:
    // A width × height UI over `scene`; the GL side shows why if its engine cannot start.
    static Expected<std::unique_ptr<HeadlessUi>> create(int width, int height, Scene scene, RenderSettings settings,
                                                        const std::string& label, GuiStart start);
    ~HeadlessUi();
    HeadlessUi(const HeadlessUi&) = delete;
    HeadlessUi& operator=(const HeadlessUi&) = delete;

    // One frame: `input` fills ImGuiIO (mouse, keys, characters) before NewFrame,
    // then the app builds the UI and ImGui draws it. Returns the time from the
    // start of the frame to the drawn picture (glFinish included), in ms.
    double frame(const std::function<void(ImGuiIO&)>& input = {}, float dt = 1.0f / 60.0f);
    // The last frame's pixels, RGBA8, row 0 at the bottom.
    std::vector<uint8_t> pixels() const;

    GuiApp& app() { return *app_; }
    Session& session() { return *session_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    HeadlessUi() = default;
    int width_ = 0, height_ = 0;
    std::unique_ptr<OsmesaSurface> surface_;
    std::unique_ptr<Session> session_;
    std::unique_ptr<GuiApp> app_;
    bool imgui_ = false, backend_ = false;
};

// ImGui's key map for input that does not come through GLFW (io.KeysDown is
// indexed by GLFW key codes, as imgui_impl_glfw fills it).
void mapGlfwKeys(ImGuiIO& io);

}  // namespace pl::gui
