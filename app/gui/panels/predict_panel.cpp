// Predict, then reveal: the lesson's questions about the picked fragment, above
// the fragment inspector. The state (guesses, scores, what is hidden) is
// core's PredictSession; this draws it and reports the buttons.
#include "gui/panels/panels.h"

#include <algorithm>

#include "gui/inspector_view.h"

namespace pl::gui {

PredictAction drawPredictSection(const PredictInputs& in) {
    PredictAction action;
    if (!in.predictions || in.predictions->entries().empty() || !in.inputs) return action;
    ImGui::TextColored(ImVec4(1, 0.8f, 0.4f, 1), "Predict, then reveal");
    if (!in.havePick) {
        textAtSpacesf("Pick a pixel: the lesson asks you to predict values of its fragment.");
        ImGui::Separator();
        return action;
    }
    const auto& entries = in.predictions->entries();
    in.inputs->resize(entries.size());
    for (size_t i = 0; i < entries.size(); ++i) {
        const PredictSession::Entry& e = entries[i];
        ImGui::PushID(int(i));
        textAtSpaces(e.prediction.prompt);
        if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", e.prediction.quantity.c_str());
        const float spacing = ImGui::GetStyle().ItemSpacing.x;
        const float buttons = buttonWidth("guess") + buttonWidth("reveal") + 2 * spacing;
        const float field = std::max(4.0f * ImGui::GetFontSize(), ImGui::GetContentRegionAvail().x - buttons);
        ImGui::SetNextItemWidth(std::min(field, ImGui::GetContentRegionAvail().x));
        const bool entered = ImGui::InputText("##guess", (*in.inputs)[i].data(), (*in.inputs)[i].size(),
                                              ImGuiInputTextFlags_EnterReturnsTrue);
        sameLineIfFits(buttonWidth("guess"));
        if (ImGui::Button("guess") || entered) action.submit = int(i);
        sameLineIfFits(buttonWidth("reveal"));
        ImGui::BeginDisabled(e.revealed);
        if (ImGui::Button("reveal")) action.reveal = int(i);
        ImGui::EndDisabled();
        if (!e.error.empty()) {
            const ImVec4 red(1.0f, 0.45f, 0.4f, 1.0f);
            textAtSpaces(e.error, &red);
        }
        if (e.score && e.guess) {
            const ImVec4 c = e.score->close ? ImVec4(0.5f, 0.9f, 0.5f, 1.0f) : ImVec4(1.0f, 0.6f, 0.35f, 1.0f);
            textAtSpaces("your guess " + formatValues(*e.guess) + ": " + e.score->text, &c);
        } else if (!e.revealed) {
            textAtSpaces("hidden in the inspector until you guess", &ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
        }
        ImGui::PopID();
    }
    ImGui::Separator();
    return action;
}

}  // namespace pl::gui
