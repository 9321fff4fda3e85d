// Fragment inspector: every fragment that reached the picked pixel, in the order
// they arrived (depth-test losers too), each with its barycentrics, its
// varyings under all three qualifiers, and the shading equation with the
// values plugged in, beside the GL engine's value for the same pixel.
#include "gui/panels/panels.h"

#include <algorithm>
#include <cstdio>
#include <string>

namespace pl::gui {

namespace {
void colorSwatch(const char* id, const std::array<int, 4>& c) {
    ImGui::ColorButton(id, ImVec4(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f), ImGuiColorEditFlags_NoTooltip,
                       ImVec2(ImGui::GetTextLineHeight() * 1.6f, ImGui::GetTextLineHeight()));
}
}  // namespace

void drawFragmentInspectorPanel(const InspectorInputsUi& in, Selection& sel) {
    if (!in.havePick || !in.view || !in.view->havePixel) {
        textAtSpacesf("Click a pixel in the scene view: every fragment that reached it is listed here, with "
                           "the shading equation written out with its values.");
        return;
    }
    const InspectorView& v = *in.view;
    ImGui::Text("pixel (%d, %d) in GL window coordinates;", v.windowX, v.windowY);
    char rgb[48];
    std::snprintf(rgb, sizeof rgb, "(%d %d %d)", v.modelColor[0], v.modelColor[1], v.modelColor[2]);
    const float swatchW = ImGui::GetTextLineHeight() * 1.6f + ImGui::GetStyle().ItemSpacing.x;
    sameLineIfFits(ImGui::CalcTextSize("model").x + swatchW + ImGui::CalcTextSize(rgb).x);
    ImGui::Text("model");
    ImGui::SameLine();
    colorSwatch("##m", v.modelColor);
    ImGui::SameLine();
    ImGui::TextUnformatted(rgb);
    if (v.haveGl) {
        // The GL colour on a line of its own: beside the model's it runs past a 1280-wide window.
        ImGui::Text("GL");
        ImGui::SameLine();
        colorSwatch("##g", v.glColor);
        ImGui::SameLine();
        ImGui::Text("(%d %d %d)  Δ (%d %d %d)", v.glColor[0], v.glColor[1], v.glColor[2], v.glColor[0] - v.modelColor[0],
                    v.glColor[1] - v.modelColor[1], v.glColor[2] - v.modelColor[2]);
    }
    if (v.fragments.empty()) {
        textAtSpacesf("No fragment reached this pixel: it shows the clear colour.");
        return;
    }
    ImGui::Text("%zu fragment(s) reached it, in arrival order.", v.fragments.size());
    ImGui::TextDisabled("colours:");
    for (const char* role : {"uniform", "varying", "shader", "gl"}) {
        const char* text = std::string(role) == "shader" ? "computed in the shader"
                           : std::string(role) == "gl"   ? "GL engine"
                                                         : role;
        sameLineIfFits(ImGui::CalcTextSize(text).x);
        ImGui::TextColored(roleColor(role, in.style), "%s", text);
    }

    for (size_t k = 0; k < v.fragments.size(); ++k) {
        const InspectorFragment& f = v.fragments[k];
        // The header's label cannot wrap: the long form while it fits, else the short one.
        char title[160];
        std::snprintf(title, sizeof title, "fragment %d: primitive %u (mesh %u, triangle %u), depth test %s###frag%zu",
                      f.order, f.primitive, f.mesh, f.triangle, f.depthTest.c_str(), k);
        const float headerRoom = ImGui::GetContentRegionAvail().x - ImGui::GetFontSize() - 3 * ImGui::GetStyle().FramePadding.x;
        if (ImGui::CalcTextSize(title, nullptr, true).x > headerRoom)
            std::snprintf(title, sizeof title, "fragment %d: prim. %u, %s###frag%zu", f.order, f.primitive,
                          f.depthTest.c_str(), k);
        ImGui::SetNextItemOpen(int(k) == sel.fragmentAtPick, ImGuiCond_Always);
        if (!ImGui::CollapsingHeader(title)) continue;
        sel.fragmentAtPick = int(k);
        // The label and kind columns as wide as their longest entry (every section alike),
        // so "normalWorld (noperspective)  ✓" is never clipped; values and equations wrap.
        float labelW = 0, roleW = ImGui::CalcTextSize("kind").x, labelWordW = 0;
        for (const InspectorRow& r : f.rows) {
            labelW = std::max(labelW, ImGui::CalcTextSize((r.label + (r.marked ? "  ✓" : "")).c_str()).x);
            labelWordW = std::max(labelWordW, widestWord(r.label));
            roleW = std::max(roleW, ImGui::CalcTextSize(r.role.c_str()).x);
        }
        // Narrow (large type): two columns, the value above its explanation; the
        // label's colour still says what kind of value it is.
        const bool narrow = ImGui::GetContentRegionAvail().x < 30.0f * ImGui::GetFontSize();
        // A label wraps at its spaces only, never inside a name ("gl_FragCoord." / "xyz").
        labelW = std::max(std::min(labelW, ImGui::GetContentRegionAvail().x * (narrow ? 0.3f : 0.4f)), labelWordW);
        std::string section;
        bool open = false;
        for (size_t i = 0; i <= f.rows.size(); ++i) {
            if (i == f.rows.size() || f.rows[i].section != section) {
                if (open) ImGui::EndTable();
                open = false;
                if (i == f.rows.size()) break;
                section = f.rows[i].section;
                ImGui::TextColored(ImVec4(1, 0.8f, 0.4f, 1), "%s", section.c_str());
                open = ImGui::BeginTable(section.c_str(), narrow ? 2 : 4,
                                         ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp);
                if (open && narrow) {
                    ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthFixed, labelW);
                    ImGui::TableSetupColumn("value, how", ImGuiTableColumnFlags_WidthStretch, 1.0f);
                } else if (open) {
                    ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthFixed, labelW);
                    ImGui::TableSetupColumn("kind", ImGuiTableColumnFlags_WidthFixed, roleW);
                    ImGui::TableSetupColumn("value", ImGuiTableColumnFlags_WidthStretch, 2.0f);
                    ImGui::TableSetupColumn("how", ImGuiTableColumnFlags_WidthStretch, 3.0f);
                }
            }
            if (!open) continue;
            const InspectorRow& r = f.rows[i];
            ImGui::TableNextRow();
            if (r.marked) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, IM_COL32(40, 90, 40, 255));
            ImGui::TableSetColumnIndex(0);
            const ImVec4 labelColor = roleColor(r.role, in.style);
            textAtSpaces(r.label + (r.marked ? "  ✓" : ""), &labelColor);
            if (narrow) {
                ImGui::TableSetColumnIndex(1);
                if (!r.values.empty()) textAtSpaces(formatValues(r.values));
                if (!r.text.empty()) textAtSpaces(r.text, &ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
                continue;
            }
            ImGui::TableSetColumnIndex(1);
            ImGui::TextDisabled("%s", r.role.c_str());
            ImGui::TableSetColumnIndex(2);
            if (!r.values.empty()) textAtSpaces(formatValues(r.values));
            ImGui::TableSetColumnIndex(3);
            if (!r.text.empty()) textAtSpaces(r.text);
        }
    }
    for (const std::string& n : v.notes) ImGui::TextDisabled("%s", n.c_str());
}

}  // namespace pl::gui
