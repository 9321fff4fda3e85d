// Lesson text: the lesson's markdown with its equations as written (the font
// has the glyphs). Headings, paragraphs, bullet lists and code/equation blocks.
#include "gui/panels/panels.h"

#include <sstream>

namespace pl::gui {

void drawLessonPanel(const LessonInputs& in) {
    if (!in.title.empty()) {
        if (in.headingFont) ImGui::PushFont(in.headingFont);
        ImGui::TextWrapped("%s", in.title.c_str());
        if (in.headingFont) ImGui::PopFont();
        ImGui::Separator();
    }
    std::istringstream lines(in.markdown);
    std::string line, paragraph;
    bool block = false;
    auto flush = [&] {
        if (!paragraph.empty()) ImGui::TextWrapped("%s", paragraph.c_str());
        paragraph.clear();
    };
    while (std::getline(lines, line)) {
        if (line.rfind("```", 0) == 0 || line.rfind("$$", 0) == 0) {
            flush();
            block = !block;
            continue;
        }
        if (block) {
            // Equations and code keep their lines, set off in colour.
            ImGui::TextColored(ImVec4(0.6f, 0.85f, 1.0f, 1), "    %s", line.c_str());
            continue;
        }
        if (line.empty()) { flush(); ImGui::Spacing(); continue; }
        if (line[0] == '#') {
            flush();
            size_t n = line.find_first_not_of('#');
            std::string text = n == std::string::npos ? "" : line.substr(n);
            if (!text.empty() && text[0] == ' ') text.erase(0, 1);
            ImGui::Spacing();
            ImGui::TextColored(ImVec4(1, 0.8f, 0.4f, 1), "%s", text.c_str());
            continue;
        }
        if (line.rfind("- ", 0) == 0 || line.rfind("* ", 0) == 0) {
            flush();
            ImGui::Bullet();
            ImGui::SameLine();
            ImGui::TextWrapped("%s", line.substr(2).c_str());
            continue;
        }
        if (line.rfind("    ", 0) == 0) {
            flush();
            ImGui::TextColored(ImVec4(0.6f, 0.85f, 1.0f, 1), "%s", line.c_str());
            continue;
        }
        paragraph += (paragraph.empty() ? "" : " ") + line;
    }
    flush();
    if (in.sceneNotes && !in.sceneNotes->empty()) {
        ImGui::Separator();
        for (const std::string& n : *in.sceneNotes) ImGui::TextDisabled("scene: %s", n.c_str());
    }
}

}  // namespace pl::gui
