// The GLFW window: GL 4.5 core context, ImGui's GLFW + OpenGL3 backends, the GL
// engine drawing in the window's own context, dropped files.
#pragma once
#include <string>

#include "gui/gui_app.h"
#include "render_settings.h"
#include "scene/scene.h"

namespace pl::gui {

struct WindowOptions {
    int width = 1280, height = 720;
    int frames = 0;  // quit after this many frames (0: when closed)
    bool printTimes = false;
    std::string label;
};

// glfwInit succeeds (needs X or Wayland).
bool windowSystemAvailable();
int runWindow(const WindowOptions& options, Scene scene, RenderSettings settings, GuiStart start);

}  // namespace pl::gui
