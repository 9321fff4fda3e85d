// Pipeline stepper: the seven stages in order and, within each, its elements
// one by one — forward, back, play at a chosen speed. It walks the model's
// Frame-granularity trace (trace_steps.h); nothing is re-run while stepping.
#include "gui/panels/panels.h"

#include <cmath>

namespace pl::gui {

namespace {
const PipelineStage kStages[] = {PipelineStage::Vertex,      PipelineStage::Clip,     PipelineStage::Viewport,
                                 PipelineStage::Raster,      PipelineStage::Interpolate, PipelineStage::Fragment,
                                 PipelineStage::Output};

// "1 vertex", "4 vertices", "2 primitives".
const char* elementNoun(StepElement e, int count) {
    if (count == 1) return stepElementName(e);
    switch (e) {
        case StepElement::Vertex: return "vertices";
        case StepElement::Primitive: return "primitives";
        case StepElement::Fragment: return "fragments";
    }
    return "";
}

void describeStep(const Trace& t, Step s) {
    if (s.element < 0) {
        ImGui::TextDisabled("this stage has nothing to step over in this frame");
        return;
    }
    switch (stepElementOf(s.stage)) {
        case StepElement::Vertex: {
            const VertexRecord& v = t.vertex(size_t(s.element));
            textAtSpacesf("vertex %d (mesh %u, index %u):  object (%.3f, %.3f, %.3f) → clip (%.3f, %.3f, %.3f, %.3f)",
                        s.element, v.mesh, v.index, v.posObject.x, v.posObject.y, v.posObject.z, v.posClip.x,
                        v.posClip.y, v.posClip.z, v.posClip.w);
            break;
        }
        case StepElement::Primitive: {
            const PrimitiveRecord& p = t.primitive(size_t(s.element));
            textAtSpacesf("primitive %d (mesh %u, triangle %u, fan %u/%u): %s, %u fragments", s.element, p.mesh,
                        p.triangle, unsigned(p.fanIndex) + 1, unsigned(p.fanCount), primitiveFateName(p.fate),
                        p.fragmentCount);
            if (s.stage == PipelineStage::Clip)
                ImGui::Text("clip planes crossed: %s", p.clipPlanesCrossed ? "yes (a new polygon, cut into a fan)" : "none");
            else if (s.stage == PipelineStage::Viewport)
                textAtSpacesf("window: (%.2f, %.2f)  (%.2f, %.2f)  (%.2f, %.2f)", p.v[0].posWindow.x, p.v[0].posWindow.y,
                            p.v[1].posWindow.x, p.v[1].posWindow.y, p.v[2].posWindow.x, p.v[2].posWindow.y);
            else
                textAtSpacesf("2·area %lld subpixel², %s", (long long)p.doubleAreaSnapped,
                            p.frontFacing ? "front-facing" : "back-facing");
            break;
        }
        case StepElement::Fragment: {
            const FragmentSummary& f = t.frameFragments[size_t(s.element)];
            const char* depth = f.depthTest == DepthResult::Disabled ? "off" : depthResultName(f.depthTest);
            ImGui::Text("fragment %d: pixel (%d, %d) from the top-left, primitive %u, depth24 %u: depth test %s%s",
                        s.element, f.x, t.height - 1 - f.y, f.primitive, f.depth24, depth,
                        f.shaded ? "" : " (early, so not shaded)");
            if (f.shaded) ImGui::Text("colour (%d %d %d)", f.rgba8[0], f.rgba8[1], f.rgba8[2]);
            break;
        }
    }
}
}  // namespace

void drawStepperPanel(const StepperInputs& in, Selection& sel) {
    if (!sel.stepping) {
        if (ImGui::Button("Step through this frame (S)")) sel.stepping = true;
        textAtSpacesf("records every vertex, primitive and fragment of the model's frame; the scene view then "
                           "shows the frame as it stood after each step.");
        ImGui::TextDisabled("vertex → clip → divide + viewport → rasterize → interpolate → fragment → depth test + output");
        return;
    }
    if (!in.trace || !in.haveFrameTrace) {
        ImGui::TextUnformatted("recording the whole frame…");
        return;
    }
    const Trace& t = *in.trace;
    // The stages in order, the current one highlighted, each with its element count.
    // The chain wraps before an arrow and its stage when they would not fit.
    const float arrowW = ImGui::CalcTextSize("→").x + 4;
    for (int i = 0; i < kPipelineStageCount; ++i) {
        PipelineStage st = kStages[i];
        if (i) {
            sameLineIfFits(arrowW + buttonWidth(pipelineStageName(st)));
            ImGui::TextUnformatted("→");
            ImGui::SameLine(0, 2);
        }
        const bool current = sel.step.stage == st;
        if (current) ImGui::PushStyleColor(ImGuiCol_Button, ImVec4(0.85f, 0.55f, 0.1f, 1));
        char label[64];
        std::snprintf(label, sizeof label, "%s##stage%d", pipelineStageName(st), i);
        if (pressButton(label)) sel.step = firstStep(t, st);
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%d %s", elementCount(t, st), elementNoun(stepElementOf(st), elementCount(t, st)));
        if (current) ImGui::PopStyleColor();
    }
    if (pressButton("|<")) sel.step = stepAt(t, 0);
    sameLineIfFits(ImGui::GetFrameHeight());
    if (pressArrowButton("##back", ImGuiDir_Left, true)) sel.step = previousStep(t, sel.step);
    sameLineIfFits(buttonWidth("pause"));
    if (pressButton(sel.playing ? "pause" : "play ")) sel.playing = !sel.playing;
    sameLineIfFits(ImGui::GetFrameHeight());
    if (pressArrowButton("##fwd", ImGuiDir_Right, true)) sel.step = nextStep(t, sel.step);
    sameLineIfFits(buttonWidth(">|"));
    if (pressButton(">|")) sel.step = lastStep(t);
    const float sliderW = 160 * in.style.scale;
    sameLineIfFits(sliderW + ImGui::GetStyle().ItemInnerSpacing.x + ImGui::CalcTextSize("steps/s").x);
    ImGui::SetNextItemWidth(sliderW);
    ImGui::SliderFloat("steps/s", &sel.stepsPerSecond, 1.0f, 20000.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
    sameLineIfFits(buttonWidth("stop stepping"));
    if (ImGui::Button("stop stepping")) {
        sel.stepping = false;
        sel.playing = false;
    }
    const int n = elementCount(t, sel.step.stage);
    if (n > 0) {
        int e = sel.step.element;
        char fmt[64];
        std::snprintf(fmt, sizeof fmt, "%s %%d of %d", stepElementName(stepElementOf(sel.step.stage)), n);
        ImGui::SetNextItemWidth(-1);
        if (ImGui::SliderInt("##element", &e, 0, n - 1, fmt)) sel.step.element = e;
    }
    describeStep(t, sel.step);
    ImGui::TextDisabled("step %zu of %zu", stepIndex(t, sel.step) + 1, stepCount(t));
}

}  // namespace pl::gui
