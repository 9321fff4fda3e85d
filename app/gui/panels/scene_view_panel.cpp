// Scene view: the GL render and the model render side by side (or one of them,
// or their difference); click to pick a pixel. While stepping, the model side
// shows the frame as it stood after the current step, with the element marked.
#include "gui/panels/panels.h"

#include <algorithm>

namespace pl::gui {

namespace {

// Mark what the current step is about, from the positions the trace recorded.
void drawStepOverlay(const ImagePlacement& image, const Trace& trace, Step step) {
    ImDrawList* dl = ImGui::GetWindowDrawList();
    step = clampStep(trace, step);
    if (step.element < 0) return;
    const ImU32 yellow = IM_COL32(255, 230, 40, 255), black = IM_COL32(0, 0, 0, 255);
    switch (stepElementOf(step.stage)) {
        case StepElement::Vertex: {
            // Vertices done so far as dots (those in front of the eye), the current one ringed.
            const int from = std::max(0, step.element - 4000);
            for (int i = from; i <= step.element; ++i) {
                const VertexRecord& v = trace.vertices[size_t(i)];
                if (v.posClip.w <= 0.0f) continue;
                dl->AddRectFilled(image.toScreen(v.posWindow.x, v.posWindow.y),
                                  ImVec2(image.toScreen(v.posWindow.x, v.posWindow.y).x + 2,
                                         image.toScreen(v.posWindow.x, v.posWindow.y).y + 2),
                                  IM_COL32(120, 200, 255, 200));
            }
            const VertexRecord& v = trace.vertices[size_t(step.element)];
            if (v.posClip.w > 0.0f) {
                ImVec2 c = image.toScreen(v.posWindow.x, v.posWindow.y);
                dl->AddCircle(c, 8, black, 0, 4);
                dl->AddCircle(c, 8, yellow, 0, 2);
            }
            break;
        }
        case StepElement::Primitive: {
            const PrimitiveRecord& p = trace.primitives[size_t(step.element)];
            ImVec2 pts[3];
            for (int i = 0; i < 3; ++i) pts[i] = image.toScreen(p.v[i].posWindow.x, p.v[i].posWindow.y);
            if (p.fate == PrimitiveFate::ClippedAway || p.fate == PrimitiveFate::NonFinite) break;
            dl->AddTriangle(pts[0], pts[1], pts[2], black, 4);
            dl->AddTriangle(pts[0], pts[1], pts[2], p.fate == PrimitiveFate::Rasterized ? yellow : IM_COL32(255, 80, 80, 255), 2);
            break;
        }
        case StepElement::Fragment: {
            const FragmentSummary& f = trace.frameFragments[size_t(step.element)];
            ImVec2 a = image.toScreen(float(f.x) - 1.5f, float(f.y) + 2.5f);
            ImVec2 b = image.toScreen(float(f.x) + 2.5f, float(f.y) - 1.5f);
            dl->AddRect(a, b, black, 0, 0, 4);
            dl->AddRect(a, b, yellow, 0, 0, 2);
            break;
        }
    }
}

}  // namespace

void drawSceneViewPanel(const SceneViewInputs& in, Selection& sel) {
    const char* views[] = {"GL | model", "GL", "model", "difference"};
    for (int i = 0; i < 4; ++i) {
        if (i) ImGui::SameLine();
        if (ImGui::RadioButton(views[i], int(sel.view) == i)) sel.view = SceneView(i);
    }
    if (in.updating) {
        ImGui::SameLine();
        ImGui::TextColored(ImVec4(1, 0.85f, 0.3f, 1), "updating…");
    }
    ImGui::SameLine();
    if (sel.pick) {
        ImGui::Text("   pick (%d, %d) from the top-left", sel.pick->x, in.height - 1 - sel.pick->y);
        ImGui::SameLine();
        if (ImGui::SmallButton("clear")) sel.pick.reset();
    } else {
        ImGui::TextDisabled("   click a pixel to inspect it");
    }
    if (in.width <= 0 || in.height <= 0) return;

    const float avail = ImGui::GetContentRegionAvail().x;
    const float availH = ImGui::GetContentRegionAvail().y - ImGui::GetTextLineHeightWithSpacing() * 1.2f;
    const float aspect = float(in.height) / float(in.width);
    const bool two = sel.view == SceneView::SideBySide;
    float w = two ? (avail - ImGui::GetStyle().ItemSpacing.x) * 0.5f : avail;
    if (w * aspect > availH) w = std::max(64.0f, availH / aspect);
    const ImVec2 size(w, w * aspect);

    auto one = [&](const GuiTexture* tex, const char* caption, bool overlay) {
        ImGui::BeginGroup();
        ImGui::TextUnformatted(caption);
        ImagePlacement p = tex ? drawFrameImage(*tex, in.width, in.height, size) : ImagePlacement{};
        if (tex) {
            if (auto pick = clickedPixel(p)) {
                sel.pick = pick;
                sel.fragmentAtPick = 0;
            }
            if (overlay && sel.stepping && in.modelTrace) drawStepOverlay(p, *in.modelTrace, sel.step);
            if (sel.pick) drawPickMarker(p, *sel.pick);
        }
        ImGui::EndGroup();
    };
    const char* modelCaption = sel.stepping ? "model (CPU) — the frame so far" : "model (CPU)";
    switch (sel.view) {
        case SceneView::SideBySide:
            if (in.gl && in.gl->valid()) one(in.gl, "GL (the real GLSL)", false);
            else { ImGui::BeginGroup(); ImGui::TextWrapped("GL: %s", in.glUnavailable.c_str()); ImGui::Dummy(size); ImGui::EndGroup(); }
            ImGui::SameLine();
            one(in.model, modelCaption, true);
            break;
        case SceneView::Gl: one(in.gl, "GL (the real GLSL)", false); break;
        case SceneView::Model: one(in.model, modelCaption, true); break;
        case SceneView::Difference: one(in.difference, "difference: grey equal, yellow colour differs, red only model, blue only GL", false); break;
    }
    if (in.comparison && in.comparison->width > 0) {
        const FrameComparison& c = *in.comparison;
        ImGui::Text("model vs GL: %llu px covered by both, %llu only model, %llu only GL; max |Δ| %d/255, mean %.3f",
                    (unsigned long long)c.coveredBoth, (unsigned long long)c.coveredOnlyA,
                    (unsigned long long)c.coveredOnlyB, c.maxDelta, c.meanDelta);
    }
}

}  // namespace pl::gui
