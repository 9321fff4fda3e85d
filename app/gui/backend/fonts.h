// DejaVu Sans for the UI, with the glyphs the equations use (β π ρ α φ · ² → ‖
// Σ ≈ ∫ …): ImGui's default ranges and its built-in font have none of them.
#pragma once
#include <string>

#include <imgui.h>

namespace pl::gui {

struct UiFonts {
    ImFont* regular = nullptr;   // 16 px
    ImFont* large = nullptr;     // 28 px, presentation mode
    bool dejavu = false;         // false: the TTF was missing, ImGui's own font is used
    std::string message;         // why not, if not
};

// Adds the fonts to io.Fonts (call before the backend builds the atlas).
UiFonts loadUiFonts();
// Every glyph the UI's equations use, as UTF-8 (for tests and the help text).
const char* equationGlyphs();

}  // namespace pl::gui
