#include "gui/panels/panels.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

#include <imgui_internal.h>

namespace pl::gui {

ImVec4 roleColor(const std::string& role, const PanelStyle& style) {
    const bool hc = style.highContrast;
    if (role == "uniform") return hc ? ImVec4(0.55f, 0.8f, 1.0f, 1) : ImVec4(0.45f, 0.7f, 1.0f, 1);
    if (role == "varying") return hc ? ImVec4(0.5f, 1.0f, 0.5f, 1) : ImVec4(0.45f, 0.9f, 0.45f, 1);
    if (role == "built-in") return ImVec4(0.8f, 0.7f, 1.0f, 1);
    if (role == "gl") return ImVec4(1.0f, 0.6f, 0.3f, 1);
    if (role == "result" || role == "test") return ImVec4(1.0f, 0.9f, 0.4f, 1);
    return hc ? ImVec4(1, 1, 1, 1) : ImVec4(0.9f, 0.9f, 0.9f, 1);
}

void sameLineIfFits(float nextWidth) {
    const float right = ImGui::GetWindowPos().x + ImGui::GetContentRegionMax().x;  // the cell's edge in a table
    const float next = ImGui::GetItemRectMax().x + ImGui::GetStyle().ItemSpacing.x + nextWidth;
    if (next <= right) ImGui::SameLine();
}

float buttonWidth(const char* label) {
    return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

bool pressButton(const char* label, bool repeat) {
    return ImGui::ButtonEx(label, ImVec2(0, 0), ImGuiButtonFlags_PressedOnClick | (repeat ? ImGuiButtonFlags_Repeat : 0));
}

bool pressArrowButton(const char* id, ImGuiDir dir, bool repeat) {
    const float side = ImGui::GetFrameHeight();
    return ImGui::ArrowButtonEx(id, dir, ImVec2(side, side),
                                ImGuiButtonFlags_PressedOnClick | (repeat ? ImGuiButtonFlags_Repeat : 0));
}

bool sliderFloatFine(const char* label, float* v, float min, float max, const char* format, ImGuiSliderFlags flags) {
    // One slider is dragged at a time: the fine range is kept for it alone.
    static ImGuiID fineId = 0;
    static float fineMin = 0, fineMax = 0;
    const ImGuiID id = ImGui::GetID(label);
    const bool fineWanted = ImGui::GetActiveID() == id && ImGui::IsMouseDown(ImGuiMouseButton_Left) &&
                            ImGui::GetIO().KeyCtrl && max > min;
    if (!fineWanted) {
        if (fineId == id) fineId = 0;
    } else if (fineId != id) {
        const float a = std::clamp(*v, min, max);
        fineId = id;
        if ((flags & ImGuiSliderFlags_Logarithmic) && min > 0.0f) {
            fineMin = a * std::pow(min / a, 0.1f);
            fineMax = a * std::pow(max / a, 0.1f);
        } else {
            fineMin = a - (a - min) * 0.1f;
            fineMax = a + (max - a) * 0.1f;
        }
    }
    const bool fine = fineId == id;
    return ImGui::SliderFloat(label, v, fine ? fineMin : min, fine ? fineMax : max, format, flags);
}

float checkboxWidth(const char* label) {
    return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize(label, nullptr, true).x;
}

namespace {
// The words of `text` (its runs without a space) in order, each with the number
// of spaces before it: textAtSpaces draws them, textAtSpacesHeight counts the
// lines they take, and both must break in the same places.
template <class Word>
void forEachWord(const std::string& text, Word&& word) {
    for (size_t at = 0, spaces = 0; at < text.size();) {
        if (text[at] == ' ') {
            ++spaces;
            ++at;
            continue;
        }
        size_t end = text.find(' ', at);
        if (end == std::string::npos) end = text.size();
        word(text.c_str() + at, text.c_str() + end, spaces);
        spaces = 0;
        at = end;
    }
}
}  // namespace

void textAtSpaces(const std::string& text, const ImVec4* color) {
    const float spaceW = ImGui::CalcTextSize(" ").x;
    const float right = ImGui::GetWindowPos().x + ImGui::GetContentRegionMax().x;
    if (color) ImGui::PushStyleColor(ImGuiCol_Text, *color);
    ImGui::BeginGroup();
    bool first = true;
    // A run of spaces keeps its width on the line (an equation's wide gaps); at a wrap it goes.
    forEachWord(text, [&](const char* b, const char* e, size_t spaces) {
        const float gap = spaceW * float(spaces);
        const float wordW = ImGui::CalcTextSize(b, e).x;
        if (!first && ImGui::GetItemRectMax().x + gap + wordW <= right) ImGui::SameLine(0, gap);
        // A word wider than the whole line still wraps (at its punctuation): recorded for the
        // tests when that splits a number or a dotted name ("0.319", "gl_FragCoord.xyz"); a
        // call broken after its '(' ("normalize(" / "normalWorld)") reads as a formula's break.
        const bool splitHurts = std::any_of(b, e, [](char c) { return c == '.' || (c >= '0' && c <= '9'); });
        if (splitHurts && ImGui::GetCursorScreenPos().x + wordW > right + 1.0f && wordsSplitByWrap().size() < 16)
            wordsSplitByWrap().emplace_back(b, e);
        ImGui::TextUnformatted(b, e);
        first = false;
    });
    if (first) ImGui::TextUnformatted("");
    ImGui::EndGroup();
    if (color) ImGui::PopStyleColor();
}

float textAtSpacesHeight(const std::string& text, float trailingWidth) {
    // textAtSpaces' own line breaking, counted instead of drawn.
    const float spaceW = ImGui::CalcTextSize(" ").x;
    const float width = std::max(1.0f, ImGui::GetContentRegionAvail().x);
    const float itemSpacing = ImGui::GetStyle().ItemSpacing.x;
    int lines = 1;
    float x = 0;       // where the line's last word ends
    float widest = 0;  // the group's right edge: sameLineIfFits puts a button after that, not after the last line
    bool first = true;
    forEachWord(text, [&](const char* b, const char* e, size_t spaces) {
        const float wordW = ImGui::CalcTextSize(b, e).x;
        if (!first && x + spaceW * float(spaces) + wordW <= width) {
            x += spaceW * float(spaces) + wordW;
        } else {
            if (!first) ++lines;
            // A word wider than the line is wrapped inside by ImGui: as many lines as it needs.
            const int inside = std::max(1, int(std::ceil(wordW / width)));
            lines += inside - 1;
            x = inside > 1 ? width : wordW;
        }
        widest = std::max(widest, x);
        first = false;
    });
    const float lineH = ImGui::GetTextLineHeightWithSpacing();
    float h = float(lines) * lineH;
    if (trailingWidth > 0 && widest + itemSpacing + trailingWidth > width) h += lineH;  // on a line of its own (a small button)
    return h;
}

std::vector<std::string>& wordsSplitByWrap() {
    static std::vector<std::string> words;
    return words;
}

bool beginChildKeepingType(const char* id, ImVec2 size, bool border) {
    const float typeOutside = ImGui::GetFontSize();
    const bool visible = ImGui::BeginChild(id, size, border);
    ImGuiWindow* child = ImGui::GetCurrentWindow();
    ImGui::SetWindowFontScale(child->FontWindowScale * typeOutside / ImGui::GetFontSize());
    return visible;
}

float widestWord(const std::string& text) {
    float widest = 0;
    for (size_t at = 0; at < text.size();) {
        size_t end = text.find(' ', at);
        if (end == std::string::npos) end = text.size();
        if (end > at) widest = std::max(widest, ImGui::CalcTextSize(text.c_str() + at, text.c_str() + end).x);
        at = end + 1;
    }
    return widest;
}

void textAtSpacesf(const char* format, ...) {
    char text[1024];
    va_list args;
    va_start(args, format);
    std::vsnprintf(text, sizeof text, format, args);
    va_end(args);
    textAtSpaces(text);
}

ImagePlacement drawFrameImage(const GuiTexture& texture, int width, int height, ImVec2 size) {
    ImagePlacement p;
    p.topLeft = ImGui::GetCursorScreenPos();
    p.size = size;
    p.width = width;
    p.height = height;
    if (texture.valid()) {
        // Frames keep row 0 at the bottom (GL order): flip with the texture coordinates.
        ImGui::Image(texture.id(), size, ImVec2(0, 1), ImVec2(1, 0));
    } else {
        ImGui::Dummy(size);
        ImGui::GetWindowDrawList()->AddRect(p.topLeft, ImVec2(p.topLeft.x + size.x, p.topLeft.y + size.y),
                                            IM_COL32(120, 120, 120, 255));
    }
    return p;
}

std::optional<Pick> clickedPixel(const ImagePlacement& image) {
    if (!ImGui::IsItemHovered() || !ImGui::IsMouseClicked(ImGuiMouseButton_Left)) return std::nullopt;
    ImVec2 m = ImGui::GetMousePos();
    float u = (m.x - image.topLeft.x) / image.size.x, v = (m.y - image.topLeft.y) / image.size.y;
    int x = std::clamp(int(u * float(image.width)), 0, image.width - 1);
    int yFromTop = std::clamp(int(v * float(image.height)), 0, image.height - 1);
    return Pick{x, image.height - 1 - yFromTop};
}

void drawPickMarker(const ImagePlacement& image, const Pick& pick) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    ImVec2 a = image.toScreen(float(pick.x), float(pick.y + 1));
    ImVec2 b = image.toScreen(float(pick.x + 1), float(pick.y));
    ImVec2 c((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
    float r = std::max(6.0f, (b.x - a.x) * 2.0f);
    dl->AddCircle(c, r, IM_COL32(0, 0, 0, 255), 0, 3.5f);
    dl->AddCircle(c, r, IM_COL32(255, 60, 200, 255), 0, 2.0f);
    dl->AddLine(ImVec2(c.x - r - 6, c.y), ImVec2(c.x - r + 2, c.y), IM_COL32(255, 60, 200, 255), 2.0f);
    dl->AddLine(ImVec2(c.x + r - 2, c.y), ImVec2(c.x + r + 6, c.y), IM_COL32(255, 60, 200, 255), 2.0f);
    dl->AddLine(ImVec2(c.x, c.y - r - 6), ImVec2(c.x, c.y - r + 2), IM_COL32(255, 60, 200, 255), 2.0f);
    dl->AddLine(ImVec2(c.x, c.y + r - 2), ImVec2(c.x, c.y + r + 6), IM_COL32(255, 60, 200, 255), 2.0f);
}

const std::vector<Shortcut>& shortcuts() {
    static const std::vector<Shortcut> list = {
        {"→ / ←", "next / previous element (vertex k, primitive k, fragment k)"},
        {"↑ / ↓", "next / previous stage"},
        {"Home / End", "first step / last step (the finished frame)"},
        {"Space", "play / pause the stepper"},
        {"+ / −", "faster / slower"},
        {"S", "start or stop stepping (records the whole frame)"},
        {"1 2 3 4", "scene view: side by side, GL, model, difference"},
        {"P", "presentation mode (large type, high contrast, fewer panels)"},
        {"[ / ]", "Line by line: previous / next statement"},
        {"Esc", "clear the pick"},
        {"F1 or ?", "this help"},
        {"click", "pick a pixel in the scene view"},
        {"drop a file", "load a .gltf / .glb"},
    };
    return list;
}

void drawHelpOverlay(bool* open, const PanelStyle&) {
    if (!*open) return;
    ImGuiIO& io = ImGui::GetIO();
    ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x * 0.5f, io.DisplaySize.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowBgAlpha(1.0f);  // opaque: the panels behind must not show through the text
    if (ImGui::Begin("Keyboard shortcuts", open, ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse)) {
        if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
            for (const Shortcut& s : shortcuts()) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextColored(ImVec4(1, 0.85f, 0.3f, 1), "%s", s.keys);
                ImGui::TableSetColumnIndex(1);
                ImGui::TextUnformatted(s.what);
            }
            ImGui::EndTable();
        }
        ImGui::TextDisabled("F1 or ? closes this.");
    }
    ImGui::End();
}

}  // namespace pl::gui
