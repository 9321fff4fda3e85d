// Line by line: the picked fragment's (or vertex's) shader source with the
// values each line assigned, as gui/line_view.h lays them out; a step cursor
// over the run, a selector per loop, the first NaN/Inf and a discard marked.
#include "gui/panels/line_view_panel.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace pl::gui {

namespace {

const ImVec4 kCurrent(1.0f, 0.85f, 0.3f, 1.0f);
const ImVec4 kBad(1.0f, 0.35f, 0.35f, 1.0f);

// A source line with its indentation kept (textAtSpaces drops leading spaces).
void sourceText(const std::string& text, const ImVec4* color) {
    const size_t first = text.find_first_not_of(' ');
    if (first == std::string::npos) {
        ImGui::TextUnformatted("");
        return;
    }
    const float indent = std::min(float(first) * ImGui::CalcTextSize(" ").x, ImGui::GetContentRegionAvail().x * 0.3f);
    if (indent > 0) {
        ImGui::Dummy(ImVec2(indent, 0));
        ImGui::SameLine(0, 0);
    }
    textAtSpaces(text.substr(first), color);
}

// One assigned value: "name = (…)", GL's beside it, NaN/Inf and discard in red.
void valueText(const LineValue& v, const PanelStyle& style) {
    std::string text = v.discard ? "discard: the fragment is dropped here"
                                 : v.name + " = " + v.text;
    if (v.firstNonFinite) text += "   ← first NaN/Inf";
    if (!v.loopIterations.empty()) {
        text += "   [iteration";
        for (int i : v.loopIterations) text += " " + std::to_string(i);
        text += "]";
    }
    const ImVec4 normal = roleColor("shader", style);
    textAtSpaces(text, v.nonFinite || v.discard ? &kBad : &normal);
    if (v.haveGl) {
        const ImVec4 gl = roleColor("gl", style);
        textAtSpaces("GL " + v.glLabel + " = " + v.glText, &gl);
    }
}

bool smallButton(const char* label, bool enabled) {
    if (!enabled) ImGui::BeginDisabled();
    const bool pressed = ImGui::Button(label);
    if (!enabled) ImGui::EndDisabled();
    return pressed && enabled;
}

}  // namespace

void drawLineViewPanel(const LineViewPanelInputs& in, LineViewState& state) {
    if (!in.havePick) {
        textAtSpacesf("Click a pixel in the scene view: the shader that coloured it is shown here line by line, "
                           "run on the model's GLSL interpreter, with every value each line assigned.");
        return;
    }
    if (!in.record || !in.view) {
        textAtSpacesf("Recording the pick on the interpreter …");
        return;
    }
    const LineRecord& record = *in.record;
    const LineView& view = *in.view;
    if (record.x != state.recordX || record.y != state.recordY) {
        // A new pick: its own run, from the top.
        const bool vertexStage = state.vertexStage;
        state = LineViewState{};
        state.vertexStage = vertexStage;
        state.recordX = record.x;
        state.recordY = record.y;
    }
    if (in.busy) ImGui::TextDisabled("updating …");

    // Which run: the fragment at the pick, and its fragment or vertex shader.
    if (view.fragmentCount > 1) {
        ImGui::TextUnformatted("fragment at the pick:");
        for (int k = 0; k < view.fragmentCount; ++k) {
            char label[32];
            std::snprintf(label, sizeof label, "%d##lvfrag%d", k + 1, k);
            sameLineIfFits(ImGui::GetFrameHeight() + ImGui::CalcTextSize(label, nullptr, true).x +
                           ImGui::GetStyle().ItemInnerSpacing.x);
            if (ImGui::RadioButton(label, state.fragment == k) && state.fragment != k) {
                state.fragment = k;
                state.cursor = -1;
                state.iterations.clear();
            }
        }
    }
    if (ImGui::RadioButton("fragment shader", !state.vertexStage) && state.vertexStage) {
        state.vertexStage = false;
        state.cursor = -1;
        state.iterations.clear();
    }
    sameLineIfFits(checkboxWidth("vertex shader"));
    if (ImGui::RadioButton("vertex shader", state.vertexStage) && !state.vertexStage) {
        state.vertexStage = true;
        state.cursor = -1;
        state.iterations.clear();
    }
    if (state.vertexStage) {
        ImGui::TextUnformatted("vertex of the triangle:");
        for (int c = 0; c < 3; ++c) {
            char label[32];
            std::snprintf(label, sizeof label, "%d##lvcorner%d", c, c);
            sameLineIfFits(checkboxWidth(label));
            if (ImGui::RadioButton(label, state.corner == c) && state.corner != c) {
                state.corner = c;
                state.cursor = -1;
                state.iterations.clear();
            }
        }
    }
    for (const std::string& n : view.notes) textAtSpaces(n, &kBad);
    if (!view.haveRecord) return;

    for (const auto& [label, value] : view.header) {
        const ImVec4 builtin = roleColor(label.rfind("GL", 0) == 0 ? "gl" : "built-in", in.style);
        textAtSpaces(label + ": " + value, &builtin);
    }
    textAtSpaces(view.glNote, &ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);

    // The step cursor over the statements as executed.
    const shader::ShaderRecord* run = selectedRecord(record, state);
    const int steps = int(view.stepCount);
    if (smallButton("|<##lvfirst", steps > 0)) setLineViewCursor(state, *run, 0);
    sameLineIfFits(buttonWidth("< back"));
    if (smallButton("< back##lvback", steps > 0 && view.cursor != 0)) stepLineView(state, *run, -1);
    sameLineIfFits(buttonWidth("forward >"));
    if (smallButton("forward >##lvfwd", steps > 0 && view.cursor < steps - 1))
        stepLineView(state, *run, +1);
    sameLineIfFits(buttonWidth(">|"));
    if (smallButton(">|##lvlast", steps > 0)) setLineViewCursor(state, *run, steps - 1);
    if (view.firstNonFiniteStep) {
        sameLineIfFits(buttonWidth("first NaN/Inf"));
        if (smallButton("first NaN/Inf##lvnan", true)) setLineViewCursor(state, *run, int(*view.firstNonFiniteStep));
    }
    if (view.discardStep) {
        sameLineIfFits(buttonWidth("discard"));
        if (smallButton("discard##lvdiscard", true)) setLineViewCursor(state, *run, int(*view.discardStep));
    }
    textAtSpaces(view.cursor >= 0 ? view.cursorText
                                  : std::to_string(steps) + " assignments recorded; step forward to follow them in order.");

    // One selector per loop: which iteration's values the lines show.
    for (size_t i = 0; i < view.loops.size(); ++i) {
        const LineLoop& loop = view.loops[i];
        textAtSpaces("loop at " + loop.where + ": " + std::to_string(loop.iterations) + " iteration(s) ran");
        if (loop.iterations > 1) {
            int shown = loop.shown;
            char id[48];
            std::snprintf(id, sizeof id, "iteration##lvloop%zu", i);
            ImGui::SetNextItemWidth(std::min(ImGui::GetContentRegionAvail().x * 0.6f, 16.0f * ImGui::GetFontSize()));
            if (ImGui::SliderInt(id, &shown, 0, loop.iterations - 1, "%d", ImGuiSliderFlags_AlwaysClamp)) {
                state.iterations[loop.site] = shown;
                state.cursor = -1;  // the cursor's statement may not be in this iteration
            }
        }
    }
    ImGui::Checkbox("only the lines that ran##lvran", &state.ranOnly);
    // A new cursor (buttons, or the [ and ] keys) scrolls its line into view.
    // (The view is the state as this frame began: a button pressed above shows next frame.)
    const bool scroll = view.cursor != state.scrolledTo;
    state.scrolledTo = view.cursor;

    // The source, each line with what it assigned, in a scrolling region of its
    // own so that the controls above stay in view.
    const float sourceH = std::max(ImGui::GetContentRegionAvail().y, 12.0f * ImGui::GetTextLineHeightWithSpacing());
    beginChildKeepingType("lvsource", ImVec2(0, sourceH));
    ImGui::PushTextWrapPos(0.0f);
    const bool narrow = ImGui::GetContentRegionAvail().x < 36.0f * ImGui::GetFontSize();
    const float numberW = ImGui::CalcTextSize("0000").x;
    for (const LineSection& section : view.sections) {
        ImGui::TextColored(ImVec4(1, 0.8f, 0.4f, 1), "%s", section.name.c_str());
        if (!ImGui::BeginTable(section.name.c_str(), narrow ? 2 : 3,
                               ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp))
            continue;
        ImGui::TableSetupColumn("line", ImGuiTableColumnFlags_WidthFixed, numberW);
        ImGui::TableSetupColumn("source", ImGuiTableColumnFlags_WidthStretch, 3.0f);
        if (!narrow) ImGui::TableSetupColumn("values", ImGuiTableColumnFlags_WidthStretch, 2.0f);
        for (const LineRow& row : section.rows) {
            if (state.ranOnly && !row.executed) continue;
            ImGui::TableNextRow();
            if (row.current) {
                ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(90, 70, 20, 255));
                if (scroll) ImGui::SetScrollHereY(0.4f);
            }
            ImGui::TableSetColumnIndex(0);
            const ImVec4 number = row.executed ? ImGui::GetStyle().Colors[ImGuiCol_Text]
                                               : ImGui::GetStyle().Colors[ImGuiCol_TextDisabled];
            ImGui::TextColored(row.current ? kCurrent : number, "%d", row.line);
            ImGui::TableSetColumnIndex(1);
            sourceText(row.text, row.executed ? nullptr : &ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
            if (!narrow) ImGui::TableSetColumnIndex(2);
            for (const LineValue& v : row.values) valueText(v, in.style);
        }
        ImGui::EndTable();
    }
    ImGui::PopTextWrapPos();
    ImGui::EndChild();
}

}  // namespace pl::gui
