// Scene view: the GL render and the model render side by side (or one of them,
// or their difference); click to pick a pixel. While stepping, the model side
// shows the frame as it stood after the current step, with the element marked.
#include "gui/panels/panels.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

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
                const VertexRecord& v = trace.vertex(size_t(i));
                if (v.posClip.w <= 0.0f) continue;
                dl->AddRectFilled(image.toScreen(v.posWindow.x, v.posWindow.y),
                                  ImVec2(image.toScreen(v.posWindow.x, v.posWindow.y).x + 2,
                                         image.toScreen(v.posWindow.x, v.posWindow.y).y + 2),
                                  IM_COL32(120, 200, 255, 200));
            }
            const VertexRecord& v = trace.vertex(size_t(step.element));
            if (v.posClip.w > 0.0f) {
                ImVec2 c = image.toScreen(v.posWindow.x, v.posWindow.y);
                dl->AddCircle(c, 8, black, 0, 4);
                dl->AddCircle(c, 8, yellow, 0, 2);
            }
            break;
        }
        case StepElement::Primitive: {
            const PrimitiveRecord& p = trace.primitive(size_t(step.element));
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

// "updating…" over the image's top-left corner, drawn rather than laid out:
// as a line item it wrapped the pick line at 1280×720 and moved the images
// down while the worker ran (issue 13). The image under it is the last good frame.
void drawUpdatingBadge(const ImagePlacement& image) {
    const char* text = "updating…";
    const ImVec2 pad = ImGui::GetStyle().FramePadding;
    const ImVec2 textSize = ImGui::CalcTextSize(text);
    const ImVec2 a(image.topLeft.x + pad.x, image.topLeft.y + pad.y);
    const ImVec2 b(a.x + textSize.x + 2 * pad.x, a.y + textSize.y + 2 * pad.y);
    if (b.x > image.topLeft.x + image.size.x || b.y > image.topLeft.y + image.size.y) return;  // image too small
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(a, b, IM_COL32(0, 0, 0, 200), ImGui::GetStyle().FrameRounding);
    dl->AddText(ImVec2(a.x + pad.x, a.y + pad.y), IM_COL32(255, 217, 77, 255), text);
}

}  // namespace

void drawSceneViewPanel(const SceneViewInputs& in, Selection& sel) {
    const char* views[] = {"GL | model", "GL", "model", "difference"};
    // Radio buttons while they fit on one line, else a drop-down (large type).
    float radiosW = 0;
    for (const char* v : views) radiosW += checkboxWidth(v) + ImGui::GetStyle().ItemSpacing.x;
    if (radiosW <= ImGui::GetContentRegionAvail().x) {
        for (int i = 0; i < 4; ++i) {
            if (i) ImGui::SameLine();
            if (ImGui::RadioButton(views[i], int(sel.view) == i)) sel.view = SceneView(i);
        }
    } else {
        ImGui::SetNextItemWidth(ImGui::CalcTextSize("GL | model").x + ImGui::GetFrameHeight() * 2);
        int view = int(sel.view);
        if (ImGui::Combo("##view", &view, views, 4)) sel.view = SceneView(view);
    }
    char pickText[64];
    if (sel.pick) std::snprintf(pickText, sizeof pickText, "pick (%d, %d) from the top-left", sel.pick->x, in.height - 1 - sel.pick->y);
    else std::snprintf(pickText, sizeof pickText, "click a pixel to inspect it");
    sameLineIfFits(ImGui::CalcTextSize(pickText).x);
    if (sel.pick) {
        ImGui::TextUnformatted(pickText);
        sameLineIfFits(buttonWidth("clear"));
        if (ImGui::SmallButton("clear")) sel.pick.reset();
    } else {
        ImGui::TextDisabled("%s", pickText);
    }
    if (in.width <= 0 || in.height <= 0) return;

    const float avail = ImGui::GetContentRegionAvail().x;
    // Below the images: the comparison line (wrapped: up to two lines at large type),
    // and whatever the caller draws below (a message): the images give way so both show
    // without scrolling (a File ▸ error sat under the fold in presentation mode at 1280×720).
    char comparisonText[256] = "";
    if (in.comparison && in.comparison->width > 0) {
        const FrameComparison& c = *in.comparison;
        std::snprintf(comparisonText, sizeof comparisonText,
                      "model vs GL: %llu px covered by both, %llu only model, %llu only GL; max |Δ| %d/255, mean %.3f",
                      (unsigned long long)c.coveredBoth, (unsigned long long)c.coveredOnlyA,
                      (unsigned long long)c.coveredOnlyB, c.maxDelta, c.meanDelta);
    }
    const float captionH = ImGui::GetTextLineHeightWithSpacing();
    const float comparisonH = comparisonText[0] ? textAtSpacesHeight(comparisonText) : 0.0f;
    const float availH = ImGui::GetContentRegionAvail().y - captionH - ImGui::GetStyle().ItemSpacing.y - comparisonH -
                         in.reservedBelow;
    const float aspect = float(in.height) / float(in.width);
    const bool two = sel.view == SceneView::SideBySide;
    float w = two ? (avail - ImGui::GetStyle().ItemSpacing.x) * 0.5f : avail;
    if (w * aspect > availH) w = std::max(64.0f, availH / aspect);
    const ImVec2 size(w, w * aspect);

    auto one = [&](const GuiTexture* tex, const char* caption, bool overlay) {
        // A caption wider than its image gives way to its first word ("GL", "model").
        std::string shortCaption(caption, std::strcspn(caption, " "));
        if (ImGui::CalcTextSize(caption).x > size.x) caption = shortCaption.c_str();
        ImGui::BeginGroup();
        ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + size.x);  // the caption wraps at its image's width
        ImGui::TextUnformatted(caption);
        ImGui::PopTextWrapPos();
        ImagePlacement p = tex ? drawFrameImage(*tex, in.width, in.height, size) : ImagePlacement{};
        if (tex && in.updating) drawUpdatingBadge(p);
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
    const char* modelCaption = in.partial      ? "model (CPU) — the frame so far"
                               : sel.stepping ? "model (CPU) — finished; step to build it"
                                              : "model (CPU)";
    switch (sel.view) {
        case SceneView::SideBySide:
            if (in.gl && in.gl->valid()) one(in.gl, "GL (the real GLSL)", false);
            else {
                ImGui::BeginGroup();
                ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + size.x);
                ImGui::TextUnformatted(in.glUnavailable.c_str());
                ImGui::PopTextWrapPos();
                ImGui::Dummy(size);
                ImGui::EndGroup();
            }
            ImGui::SameLine();
            one(in.model, modelCaption, true);
            break;
        case SceneView::Gl: one(in.gl, "GL (the real GLSL)", false); break;
        case SceneView::Model: one(in.model, modelCaption, true); break;
        case SceneView::Difference: one(in.difference, "difference: grey equal, yellow colour differs, red only model, blue only GL", false); break;
    }
    if (comparisonText[0]) textAtSpaces(comparisonText);
}

}  // namespace pl::gui
