// Vertex table: each vertex through the spaces of the vertex stage —
// object → world → view → clip → NDC → window — with the matrices that take it
// from one to the next. Values are the trace's VertexRecords.
#include "gui/panels/panels.h"

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <string>

namespace pl::gui {

namespace {
// Numbers at 3 decimals (or `decimals`), space-separated, no "-0.000" (a tiny negative rounds to 0).
std::string numbers(std::initializer_list<float> values, int width = 0, int decimals = 3) {
    std::string s;
    for (float v : values) {
        std::string n = formatNumber(v, decimals);
        if (!s.empty()) s += ' ';
        if (int(n.size()) < width) s += std::string(size_t(width) - n.size(), ' ');  // right-aligned rows
        s += n;
    }
    return s;
}

void matrixText(const char* name, const glm::mat4& m) {
    ImGui::BeginGroup();
    ImGui::TextColored(ImVec4(0.45f, 0.7f, 1.0f, 1), "%s (uniform)", name);
    for (int r = 0; r < 4; ++r)
        ImGui::TextUnformatted(numbers({m[0][r], m[1][r], m[2][r], m[3][r]}, 7).c_str());  // GLM is column-major
    ImGui::EndGroup();
}
}  // namespace

void drawVertexTablePanel(const VertexTableInputs& in) {
    if (!in.trace || in.trace->vertexCount() == 0) {
        textAtSpacesf("No vertices recorded: pick a pixel, or start stepping, to record the frame's vertices.");
        return;
    }
    const Trace& t = *in.trace;
    if (ImGui::CollapsingHeader("matrices", ImGuiTreeNodeFlags_DefaultOpen)) {
        uint32_t mesh = 0;
        if (!in.highlighted.empty() && in.highlighted[0] < t.vertexCount()) mesh = t.vertex(in.highlighted[0]).mesh;
        // Side by side while they fit, else one under the other.
        const float matrixW = ImGui::CalcTextSize("-00.000 -00.000 -00.000 -00.000").x;
        if (mesh < t.worldFromObject.size()) matrixText("worldFromObject", t.worldFromObject[mesh]);
        sameLineIfFits(matrixW);
        matrixText("viewFromWorld", t.viewFromWorld);
        sameLineIfFits(matrixW);
        matrixText("clipFromView", t.clipFromView);
        textAtSpacesf("NDC = clip.xyz / clip.w;   window: x_w = (x_ndc + 1)·%d/2,  y_w = (y_ndc + 1)·%d/2,  "
                    "z_w = (f − n)/2 · z_ndc + (n + f)/2 with n = %.2f, f = %.2f (§13.8)",
                    t.width, t.height, t.settings.depthRangeNear, t.settings.depthRangeFar);
    }
    // The columns share the panel's width (clip, with four values, a little more);
    // a cell's numbers wrap inside it rather than run under the next column.
    const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_ScrollY | ImGuiTableFlags_BordersInnerV |
                                  ImGuiTableFlags_Resizable | ImGuiTableFlags_SizingStretchProp;
    if (!ImGui::BeginTable("vertices", 7, flags, ImVec2(0, ImGui::GetContentRegionAvail().y))) return;
    ImGui::PushTextWrapPos(0.0f);  // the scrolling table is a window of its own
    ImGui::TableSetupScrollFreeze(0, 1);
    ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_WidthFixed, ImGui::CalcTextSize("00000 ◀").x);
    // Each column's share of the width as wide as its widest number (window's "639.999"
    // split at 1280x720 in presentation mode when it had object's share).
    const char* heads[] = {"object", "world", "view", "clip", "NDC", "window"};
    const char* widest[] = {"-0.000", "-0.000", "-0.000", "-00.000", "-0.000", "000.000"};
    for (int c = 0; c < 6; ++c)
        ImGui::TableSetupColumn(heads[c], ImGuiTableColumnFlags_WidthStretch, ImGui::CalcTextSize(widest[c]).x);
    ImGui::TableHeadersRow();
    // A cell's numbers wrap between numbers, never inside one ("2.062 1." / "891"):
    // where the column is narrower than its widest number (presentation mode's
    // narrow table, lesson 11's "-37.911") they are shown with fewer decimals.
    auto cell = [](std::initializer_list<float> values) {
        const float columnWidth = ImGui::GetContentRegionAvail().x;
        int decimals = 3;
        for (; decimals > 0; --decimals) {
            float widest = 0.0f;
            for (float v : values) widest = std::max(widest, ImGui::CalcTextSize(formatNumber(v, decimals).c_str()).x);
            if (widest <= columnWidth) break;
        }
        textAtSpaces(numbers(values, 0, decimals));
    };
    auto v3 = [&](const glm::vec3& v) { cell({v.x, v.y, v.z}); };
    auto marked = [&](size_t i) { return std::find(in.highlighted.begin(), in.highlighted.end(), uint32_t(i)) != in.highlighted.end(); };
    // The highlighted vertices first, then the rest in order (clipped to what is visible).
    std::vector<uint32_t> order(in.highlighted.begin(), in.highlighted.end());
    ImGuiListClipper clipper;
    const int rest = int(t.vertexCount());
    clipper.Begin(int(order.size()) + rest);
    while (clipper.Step()) {
        for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
            size_t i = row < int(order.size()) ? order[size_t(row)] : size_t(row - int(order.size()));
            if (i >= t.vertexCount()) continue;
            const VertexRecord& v = t.vertex(i);
            ImGui::TableNextRow();
            if (row < int(order.size()) || marked(i))
                ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(120, 90, 10, 200));
            ImGui::TableSetColumnIndex(0);
            ImGui::Text("%zu%s", i, row < int(order.size()) ? " ◀" : "");
            ImGui::TableSetColumnIndex(1); v3(v.posObject);
            ImGui::TableSetColumnIndex(2); v3(v.posWorld);
            ImGui::TableSetColumnIndex(3); v3(v.posView);
            ImGui::TableSetColumnIndex(4); cell({v.posClip.x, v.posClip.y, v.posClip.z, v.posClip.w});
            ImGui::TableSetColumnIndex(5);
            if (v.posClip.w > 0.0f) v3(v.posNdc); else ImGui::TextDisabled("w ≤ 0: behind");
            ImGui::TableSetColumnIndex(6);
            if (v.posClip.w > 0.0f) v3(v.posWindow); else ImGui::TextDisabled("—");
        }
    }
    ImGui::PopTextWrapPos();
    ImGui::EndTable();
}

}  // namespace pl::gui
