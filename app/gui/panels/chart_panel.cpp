// Chart: what each method costs and how wrong it is (issue 5). The study itself
// runs in the session (core/study) when the button is pressed — it times whole
// frames, so it never runs every frame; the chart is core's own (study/chart.h)
// drawn into a texture, the budget's answer is core's cheapestWithin.
#include <algorithm>
#include <cstdio>

#include "gui/panels/panels.h"

namespace pl::gui {

bool drawChartPanel(const ChartInputs& in) {
    bool run = ImGui::Button("run the study for this scene");
    ImGui::SameLine();
    ImGui::TextDisabled("%dx%d, %d timed runs per method after a warm-up: a few seconds", kStudyWidth, kStudyHeight,
                        kStudyRuns);
    if (!in.run) {
        textAtSpacesf(
            "Every method (a setting of the model engine, a tessellation, and the GL engine) renders the scene; "
            "each is timed and measured against an exact reference computed in double precision. The chart puts "
            "error (log) against time per frame: the ringed points are the Pareto front, the methods no other "
            "method beats in both.");
        return run;
    }
    const StudyRun& r = *in.run;
    if (!r.error.empty()) {
        ImGui::TextColored(ImVec4(1, 0.5f, 0.4f, 1), "%s", r.error.c_str());
        return run;
    }
    if (in.stale)
        ImGui::TextColored(ImVec4(1, 0.75f, 0.3f, 1), "the scene or settings changed since this study ran: run it again");
    textAtSpacesf("study took %.1f s (reference: %s)", r.seconds, r.kind.c_str());
    if (r.results.empty()) return run;
    int& index = *in.studyIndex;
    if (r.results.size() > 1) {
        for (int i = 0; i < int(r.results.size()); ++i) {
            std::string label = r.results[size_t(i)].study + " on " + r.results[size_t(i)].scene;
            if (i) sameLineIfFits(checkboxWidth(label.c_str()));
            if (ImGui::RadioButton(label.c_str(), index == i)) index = i;
        }
    }
    const study::StudyResult& result = r.results[size_t(index)];

    if (in.chart && in.chart->valid()) {
        // Fit the chart's width; keep its aspect.
        float w = ImGui::GetContentRegionAvail().x;
        float h = w * float(in.chart->height()) / float(in.chart->width());
        ImGui::Image(in.chart->id(), ImVec2(w, h), ImVec2(0, 1), ImVec2(1, 0));
    }

    ImGui::SetNextItemWidth(std::min(260 * in.style.scale, ImGui::GetContentRegionAvail().x * 0.5f));
    ImGui::SliderFloat("error budget", in.budget, 0.1f, 255.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    sameLineIfFits(ImGui::CalcTextSize(("(" + result.errorName + ")").c_str()).x);
    ImGui::TextDisabled("(%s)", result.errorName.c_str());
    const study::BudgetChoice& c = *in.choice;
    if (c.choice) {
        ImGui::PushStyleColor(ImGuiCol_Text, roleColor("result", in.style));
        textAtSpacesf("cheapest within %.2f: %s — %.2f ms, error %.3g", c.budget, c.choice->method.name.c_str(),
                      c.choice->time.medianMs, c.choice->error);
        ImGui::PopStyleColor();
    } else {
        ImGui::TextColored(ImVec4(1, 0.75f, 0.3f, 1), "no model method keeps the error within %.2f", c.budget);
    }

    // Columns share the width; a long method name wraps in its cell.
    const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp;
    if (ImGui::BeginTable("methods", 6, flags)) {
        ImGui::TableSetupColumn("method");
        ImGui::TableSetupColumn("median ms");
        ImGui::TableSetupColumn("min–max ms");
        ImGui::TableSetupColumn(("× " + result.peer).c_str());
        ImGui::TableSetupColumn("error");
        ImGui::TableSetupColumn("Pareto");
        ImGui::TableHeadersRow();
        for (const study::StudyPoint& p : result.points) {
            ImGui::TableNextRow();
            const bool chosen = c.choice && c.choice->method.name == p.method.name;
            if (chosen) ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg0, ImGui::GetColorU32(ImVec4(0.2f, 0.45f, 0.2f, 1)));
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(p.method.name.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%.2f", p.time.medianMs);
            ImGui::TableNextColumn();
            ImGui::Text("%.2f–%.2f", p.time.minMs, p.time.maxMs);
            ImGui::TableNextColumn();
            ImGui::Text("%.2f", p.ratioToPeer);
            ImGui::TableNextColumn();
            ImGui::Text("%.4g", p.error);
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(p.pareto ? "front" : "");
        }
        ImGui::EndTable();
    }
    for (const std::string& n : result.notes) textAtSpacesf("note: %s", n.c_str());
    return run;
}

}  // namespace pl::gui
