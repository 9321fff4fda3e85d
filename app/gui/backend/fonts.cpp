#include "gui/backend/fonts.h"

#include <filesystem>

namespace pl::gui {

namespace {
const char* kFontPath = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
// The ranges must outlive the atlas build (STACK.md): kept for the program's life.
ImVector<ImWchar>& glyphRanges() {
    static ImVector<ImWchar> ranges;
    return ranges;
}
}  // namespace

const char* equationGlyphs() {
    return "βπραφθωλμσΣΔ·²³⁴⁻¹₀₁₂ᵢᵀ→←↑↓‖≈∫√∞≤≥≠±×−∈∂⋅°…–—·◀✓";
}

UiFonts loadUiFonts() {
    UiFonts fonts;
    ImGuiIO& io = ImGui::GetIO();
    if (!std::filesystem::exists(kFontPath)) {
        fonts.message = std::string(kFontPath) + " is missing (Debian: fonts-dejavu-core); equations show '?'";
        fonts.regular = io.Fonts->AddFontDefault();
        fonts.large = fonts.regular;
        return fonts;
    }
    ImVector<ImWchar>& ranges = glyphRanges();
    if (ranges.empty()) {
        ImFontGlyphRangesBuilder builder;
        builder.AddRanges(io.Fonts->GetGlyphRangesDefault());  // Latin + Latin-1
        // Greek, phonetic modifier letters (ᵀ of M⁻ᵀ, ᵢ), general punctuation (‖ …),
        // super/subscripts, arrows, maths operators, shapes (◀), dingbats (✓).
        static const ImWchar extra[] = {0x0370, 0x03FF, 0x1D00, 0x1DBF, 0x2000, 0x206F, 0x2070, 0x209F,
                                        0x2190, 0x21FF, 0x2200, 0x22FF, 0x25A0, 0x25FF, 0x2700, 0x27BF, 0};
        builder.AddRanges(extra);
        builder.AddText(equationGlyphs());
        builder.BuildRanges(&ranges);
    }
    ImFontConfig config;
    config.OversampleH = 2;
    fonts.regular = io.Fonts->AddFontFromFileTTF(kFontPath, 16.0f, &config, ranges.Data);
    fonts.large = io.Fonts->AddFontFromFileTTF(kFontPath, 28.0f, &config, ranges.Data);
    fonts.dejavu = fonts.regular != nullptr && fonts.large != nullptr;
    if (!fonts.dejavu) {
        fonts.message = std::string("could not load ") + kFontPath;
        fonts.regular = fonts.large = io.Fonts->AddFontDefault();
    }
    return fonts;
}

}  // namespace pl::gui
