// Key taps the UI would otherwise never see. ImGui 1.86 reads io.KeysDown once,
// at NewFrame; a key pressed and released between two frames (a quick tap,
// xdotool's `key`) is down in neither, so a text field lost Enter, Ctrl+A and
// the arrows (a typed slider value stayed in its field). The window notes each
// press; before NewFrame a press whose key is already up again is held down for
// that one frame and let up before the next, which should then come at once.
#pragma once
#include <functional>
#include <vector>

#include <imgui.h>

namespace pl::gui {

class KeyTaps {
public:
    // A press seen by the window (io.KeysDown index, here the GLFW key code).
    void pressed(int key);
    // Before NewFrame: let up the taps held in the last frame (to the key's real
    // state, `isDown`), hold down this frame's taps whose key is up, and set
    // io.KeyCtrl/KeyShift/KeyAlt/KeySuper from the modifier keys so held.
    // True: a tap is held, and its release is owed to the next frame.
    bool apply(ImGuiIO& io, const std::function<bool(int key)>& isDown);

private:
    std::vector<int> pressed_, held_;
};

}  // namespace pl::gui
