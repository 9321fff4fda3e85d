// Lesson text: the lesson's markdown with its equations as written (the font
// has the glyphs). Headings, paragraphs, bullet lists and code/equation blocks.
#include "gui/panels/panels.h"
#include "gui/panels/lesson_markdown.h"

#include <cctype>
#include <cstdio>
#include <sstream>

#include "lesson/lesson.h"

namespace pl::gui {

namespace {

// A shader task: "check" runs the learner's pair against the reference (off the
// UI thread); then the verdict, the first differing pixel with a button that
// picks it, and what both fragment shaders computed there.
void drawShaderCheck(const LessonInputs& in, int task, LessonAction& action) {
    const ShaderCheckStatus* st = in.shaderCheck;
    const bool running = st && st->running;
    ImGui::BeginDisabled(running || in.checkPairName.empty());
    if (ImGui::SmallButton("check")) action.checkTask = task;
    ImGui::EndDisabled();
    const ImVec4& grey = ImGui::GetStyle().Colors[ImGuiCol_TextDisabled];
    textAtSpaces(in.checkPairName.empty() ? "no shader pair to check" : "checks " + in.checkPairName, &grey);
    if (!st || st->task != task) return;
    if (st->running) {
        textAtSpaces("checking " + st->pairName + " against the reference…", &grey);
        return;
    }
    if (!st->error.empty()) {
        const ImVec4 red(1.0f, 0.45f, 0.4f, 1.0f);
        textAtSpaces("not yet: " + st->error, &red);
        return;
    }
    if (!st->outcome) return;
    const ShaderCheckOutcome& o = *st->outcome;
    const ImVec4 good(0.5f, 0.9f, 0.5f, 1.0f), bad(1.0f, 0.6f, 0.35f, 1.0f);
    textAtSpaces(std::string(o.passed ? "right: " : "not yet: ") + st->pairName + " " + describeMatch(o.model) +
                     " (model engine)", o.passed ? &good : &bad);
    if (!o.model.first) return;
    const PixelDifference& d = *o.model.first;
    if (ImGui::SmallButton("pick that pixel")) action.pickPixel = Pick{d.windowX, d.windowY};
    if (ImGui::TreeNode("both fragments at that pixel")) {
        textAtSpaces("yours:", &grey);
        for (const std::string& l : st->studentStory) textAtSpaces(l);
        textAtSpaces("the reference:", &grey);
        for (const std::string& l : st->referenceStory) textAtSpaces(l);
        ImGui::TreePop();
    }
}

}  // namespace

LessonAction drawLessonPanel(const LessonInputs& in) {
    LessonAction action;
    if (!in.title.empty()) {
        if (in.headingFont) ImGui::PushFont(in.headingFont);
        textAtSpaces(in.title);
        if (in.headingFont) ImGui::PopFont();
        ImGui::Separator();
    }
    std::istringstream lines(in.markdown);
    std::string line, paragraph;
    bool block = false, bullet = false;
    // Markdown emphasis and code marks are dropped; the words stay. HTML comments
    // (the lesson's machine-checked <!-- value … --> tags, lessons/README.md) are
    // for the tests, not the reader.
    // A quoted number is followed by its tag: the number is shown as measured at
    // the current pick when that differs (with the lesson's own in brackets).
    int quoted = 0;
    auto followPick = [&](std::string& s, size_t tagAt) {
        const int index = quoted++;
        if (!in.quotedValues || index >= int(in.quotedValues->size()) || (*in.quotedValues)[size_t(index)].empty()) return;
        // The number is the nearest of the last few words before the tag ("d = 4.287 away <!-- … -->").
        auto numeric = [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-'; };
        size_t end = tagAt, begin = tagAt;
        for (int words = 0; words < 4; ++words) {
            while (end > 0 && s[end - 1] == ' ') --end;
            begin = end;
            while (begin > 0 && s[begin - 1] != ' ') --begin;
            // Trim what is not the number itself (brackets, a comma, ², a unit).
            size_t a = begin, b = end;
            while (a < b && !std::isdigit(static_cast<unsigned char>(s[a])) && s[a] != '-') ++a;
            while (b > a && !std::isdigit(static_cast<unsigned char>(s[b - 1]))) --b;
            bool number = a < b;
            for (size_t i = a; i < b; ++i) number = number && numeric(s[i]);
            if (number) {
                begin = a;
                end = b;
                break;
            }
            end = begin;
            if (end == 0) return;
        }
        if (begin >= end || !std::isdigit(static_cast<unsigned char>(s[end - 1]))) return;
        const std::string written = s.substr(begin, end - begin);
        const size_t dot = written.find('.');
        const int decimals = dot == std::string::npos ? 0 : int(written.size() - dot - 1);
        char now[64];
        std::snprintf(now, sizeof now, "%.*f", decimals, (*in.quotedValues)[size_t(index)][0]);
        if (written != now) s.replace(begin, end - begin, std::string(now) + " (lesson's pick: " + written + ")");
    };
    // Markdown emphasis and code marks are dropped; the words stay. HTML comments
    // (the lesson's machine-checked <!-- value … --> tags, lessons/README.md) are
    // for the tests, not the reader.
    auto plain = [&](std::string s) {
        for (size_t open; (open = s.find("<!--")) != std::string::npos;) {
            if (s.compare(open, 11, "<!-- value ") == 0) {
                const size_t before = s.size();
                followPick(s, open);
                open += s.size() - before;
            }
            size_t close = s.find("-->", open);
            // The space before a tag goes with it: "4.287 away <!-- … -->, and" reads "away, and".
            size_t from = open;
            while (from > 0 && s[from - 1] == ' ') --from;
            s.erase(from, close == std::string::npos ? std::string::npos : close + 3 - from);
        }
        return withoutEmphasisMarks(s);
    };
    auto flush = [&] {
        if (!paragraph.empty()) {
            if (bullet) {
                ImGui::Bullet();
                ImGui::SameLine();
            }
            textAtSpaces(plain(paragraph));
        }
        paragraph.clear();
        bullet = false;
    };
    while (std::getline(lines, line)) {
        if (line.rfind("```", 0) == 0 || line.rfind("$$", 0) == 0) {
            flush();
            block = !block;
            continue;
        }
        if (block) {
            // Equations and code keep their lines, set off in colour.
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.6f, 0.85f, 1.0f, 1));
            ImGui::Indent();
            textAtSpaces(plain(line));
            ImGui::Unindent();
            ImGui::PopStyleColor();
            continue;
        }
        if (line.empty()) { flush(); ImGui::Spacing(); continue; }
        if (line[0] == '#') {
            flush();
            size_t n = line.find_first_not_of('#');
            std::string text = n == std::string::npos ? "" : line.substr(n);
            if (!text.empty() && text[0] == ' ') text.erase(0, 1);
            ImGui::Spacing();
            const ImVec4 heading(1, 0.8f, 0.4f, 1);
            textAtSpaces(plain(text), &heading);
            continue;
        }
        if (line.rfind("- ", 0) == 0 || line.rfind("* ", 0) == 0) {
            flush();
            bullet = true;
            paragraph = line.substr(2);
            continue;
        }
        if (line.rfind("    ", 0) == 0 && !bullet) {
            flush();
            const ImVec4 equation(0.6f, 0.85f, 1.0f, 1);
            ImGui::Indent();
            textAtSpaces(plain(line), &equation);
            ImGui::Unindent();
            continue;
        }
        size_t first = line.find_first_not_of(' ');
        paragraph += (paragraph.empty() ? "" : " ") + line.substr(first == std::string::npos ? 0 : first);
    }
    flush();
    if (in.lesson && !in.lesson->tasks.empty()) {
        ImGui::Separator();
        if (in.headingFont) ImGui::PushFont(in.headingFont);
        ImGui::TextUnformatted("Tasks");
        if (in.headingFont) ImGui::PopFont();
        textAtSpaces("Each task sets its values on top of the lesson as loaded; the engines re-render and "
                     "the pick stays. Reset goes back to the lesson.");
        ImGui::BeginDisabled(!in.modified);
        if (ImGui::Button("reset to the lesson")) action.reset = true;
        ImGui::EndDisabled();
        for (size_t i = 0; i < in.lesson->tasks.size(); ++i) {
            const LessonTask& t = in.lesson->tasks[i];
            ImGui::PushID(int(i));
            ImGui::Spacing();
            const bool applied = int(i) == in.appliedTask;
            const ImVec4 heading(1, 0.8f, 0.4f, 1), expectation(0.6f, 0.85f, 1.0f, 1);
            textAtSpaces(std::to_string(i + 1) + ". " + t.title + (applied ? "  (applied)" : ""), &heading);
            textAtSpaces(plain(t.instruction));
            textAtSpaces("expect: " + plain(t.expectation), &expectation);
            if (t.reference) {
                drawShaderCheck(in, int(i), action);
            } else {
                if (ImGui::SmallButton(applied ? "apply again" : "apply")) action.applyTask = int(i);
                if (!t.set.empty() && ImGui::IsItemHovered()) ImGui::SetTooltip("sets %s", t.set.dump().c_str());
            }
            ImGui::PopID();
        }
    }
    if (in.sceneNotes && !in.sceneNotes->empty()) {
        // What the loader decided and what it does not draw (skins, animations,
        // other extensions, …): wrapped, since a note is a sentence, not a label.
        ImGui::Separator();
        ImGui::TextUnformatted("Scene notes");
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        for (const std::string& n : *in.sceneNotes) textAtSpaces(n);
        ImGui::PopStyleColor();
    }
    return action;
}

}  // namespace pl::gui
