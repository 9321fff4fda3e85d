// Interpolation comparison: the frame with every varying noperspective (linear in
// window space) beside the same frame smooth (perspective-correct, eq. 14.9),
// a heat map of their difference in colour steps, and the picked fragment's
// values under both (from the model re-run at that pixel with each qualifier).
#include "gui/panels/panels.h"

#include <algorithm>

namespace pl::gui {

void drawInterpolationPanel(const InterpolationInputs& in, Selection& sel) {
    if (!in.comparison) {
        ImGui::TextUnformatted("rendering linear and perspective-correct frames…");
        return;
    }
    const InterpolationComparison& c = *in.comparison;
    const float w = (ImGui::GetContentRegionAvail().x - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
    const ImVec2 size(w, w * float(c.linear.height) / float(std::max(1, c.linear.width)));
    const GuiTexture* texs[3] = {in.linear, in.perspective, in.heat};
    const char* captions[3] = {"linear (noperspective)", "perspective-correct (smooth)", "|difference| heat map"};
    for (int i = 0; i < 3; ++i) {
        if (i) ImGui::SameLine();
        ImGui::BeginGroup();
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + w);  // the caption wraps at its image's width
        ImGui::TextUnformatted(captions[i]);
        ImGui::PopTextWrapPos();
        ImagePlacement p = drawFrameImage(*texs[i], c.linear.width, c.linear.height, size);
        if (auto pick = clickedPixel(p)) sel.pick = pick;
        if (sel.pick) drawPickMarker(p, *sel.pick);
        ImGui::EndGroup();
    }
    // The colour scale, in physical units: colour steps of 1/255 (the max channel difference).
    const int scaleMax = std::max(1, c.maxSteps);
    ImGui::TextUnformatted("scale, in colour steps (1/255 of full scale, max over R, G, B):");
    ImDrawList* dl = ImGui::GetWindowDrawList();
    ImVec2 o = ImGui::GetCursorScreenPos();
    const float barW = ImGui::GetContentRegionAvail().x * 0.8f, barH = ImGui::GetTextLineHeight();
    const int bins = std::min(scaleMax + 1, 64);
    for (int b = 0; b < bins; ++b) {
        int steps = int(std::lround(double(b) * scaleMax / std::max(1, bins - 1)));
        auto col = heatColor(steps, scaleMax);
        dl->AddRectFilled(ImVec2(o.x + barW * b / bins, o.y), ImVec2(o.x + barW * (b + 1) / bins, o.y + barH),
                          IM_COL32(col[0], col[1], col[2], 255));
    }
    ImGui::Dummy(ImVec2(barW, barH));
    ImGui::Text("0");
    ImGui::SameLine(barW * 0.5f);
    ImGui::Text("%d", scaleMax / 2);
    ImGui::SameLine(barW - 10);
    ImGui::Text("%d steps", scaleMax);
    textAtSpacesf("max %d steps, mean %.3f steps over covered pixels, %llu pixels differ", c.maxSteps, c.meanSteps,
                (unsigned long long)c.pixelsDiffering);

    if (!in.pick || !in.haveRuns || !in.runs) {
        ImGui::TextDisabled("pick a pixel to see its fragment under both qualifiers");
        return;
    }
    const Trace& smooth = (*in.runs)[0].trace;
    const Trace& linear = (*in.runs)[1].trace;
    auto fs = smooth.fragmentsAt(in.pick->x, in.pick->y), fl = linear.fragmentsAt(in.pick->x, in.pick->y);
    if (fs.empty() || fl.empty()) {
        ImGui::TextDisabled("no fragment at the pick");
        return;
    }
    // The fragment that won the depth test (the one the pixel shows), else the first.
    size_t k = 0;
    for (size_t i = 0; i < fs.size(); ++i)
        if (reachedColorBuffer(fs[i]->depthTest)) k = i;
    if (k >= fl.size()) k = 0;
    ImGui::Text("the picked fragment (fragment %zu at the pixel) under both:", k);
    if (ImGui::BeginTable("both", 3, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp)) {
        float nameW = ImGui::CalcTextSize("colour (unorm8)").x;
        for (int vi = 0; vi < kVaryingCount; ++vi) nameW = std::max(nameW, ImGui::CalcTextSize(varyingName(Varying(vi))).x);
        ImGui::TableSetupColumn("varying", ImGuiTableColumnFlags_WidthFixed, nameW);
        ImGui::TableSetupColumn("linear (noperspective)", ImGuiTableColumnFlags_WidthStretch, 1.0f);
        ImGui::TableSetupColumn("perspective-correct (smooth)", ImGuiTableColumnFlags_WidthStretch, 1.0f);
        ImGui::TableHeadersRow();
        for (int vi = 0; vi < kVaryingCount; ++vi) {
            ImGui::TableNextRow();
            ImGui::TableSetColumnIndex(0);
            ImGui::TextColored(roleColor("varying", in.style), "%s", varyingName(Varying(vi)));
            for (int side = 0; side < 2; ++side) {
                const FragmentRecord& f = side == 0 ? *fl[k] : *fs[k];
                std::vector<double> vals;
                for (int cpt = 0; cpt < kVaryingComponents[vi]; ++cpt) vals.push_back(f.varyings[kVaryingOffset[vi] + cpt]);
                ImGui::TableSetColumnIndex(1 + side);
                textAtSpaces(formatValues(vals));
            }
        }
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextColored(roleColor("result", in.style), "colour (unorm8)");
        for (int side = 0; side < 2; ++side) {
            const FragmentRecord& f = side == 0 ? *fl[k] : *fs[k];
            ImGui::TableSetColumnIndex(1 + side);
            ImGui::Text("%d %d %d", f.rgba8[0], f.rgba8[1], f.rgba8[2]);
        }
        ImGui::EndTable();
    }
}

}  // namespace pl::gui
