// `pipelens gui [LESSON|SCENE] [options]`: the window when there is a display,
// or, with --screenshot / --dump-inspector, a few frames rendered headless
// through OSMesa (no display needed).
#pragma once
#include <string>
#include <vector>

namespace pl::gui {

// args: everything after "gui".
int runGui(const std::vector<std::string>& args);
// DISPLAY or WAYLAND_DISPLAY is set and GLFW can initialise.
bool displayAvailable();
void printGuiHelp();

}  // namespace pl::gui
