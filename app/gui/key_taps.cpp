#include "gui/key_taps.h"

#include <algorithm>

namespace pl::gui {

namespace {
// GLFW's modifier key codes (imgui_impl_glfw 1.86 fills io.KeysDown by them).
constexpr int kLeftShift = 340, kLeftControl = 341, kLeftAlt = 342, kLeftSuper = 343;
constexpr int kRightShift = 344, kRightControl = 345, kRightAlt = 346, kRightSuper = 347;
constexpr int kKeyCount = int(sizeof(ImGuiIO::KeysDown) / sizeof(ImGuiIO::KeysDown[0]));
}  // namespace

void KeyTaps::pressed(int key) {
    if (key >= 0 && key < kKeyCount) pressed_.push_back(key);
}

bool KeyTaps::apply(ImGuiIO& io, const std::function<bool(int key)>& isDown) {
    for (int k : held_) io.KeysDown[k] = isDown(k);
    held_.clear();
    for (int k : pressed_)
        if (!io.KeysDown[k] && std::find(held_.begin(), held_.end(), k) == held_.end()) {
            io.KeysDown[k] = true;
            held_.push_back(k);
        }
    pressed_.clear();
    // The backend sets the modifiers from io.KeysDown in its key callback; a held
    // tap (Ctrl of Ctrl+A) changes io.KeysDown after that.
    io.KeyCtrl = io.KeysDown[kLeftControl] || io.KeysDown[kRightControl];
    io.KeyShift = io.KeysDown[kLeftShift] || io.KeysDown[kRightShift];
    io.KeyAlt = io.KeysDown[kLeftAlt] || io.KeysDown[kRightAlt];
    io.KeySuper = io.KeysDown[kLeftSuper] || io.KeysDown[kRightSuper];
    return !held_.empty();
}

}  // namespace pl::gui
