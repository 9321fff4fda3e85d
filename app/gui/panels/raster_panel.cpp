// Rasterizer close-up: a zoomed pixel grid around one pixel, the primitive's
// edges on the 1/256-pixel grid the rasterizer snapped them to, every pixel
// centre, and at the chosen pixel the three edge-function values and the fill
// rule's verdict. The values are core's (edgeTestAt over PrimitiveRecord::snapped).
#include "gui/panels/panels.h"

#include <algorithm>

namespace pl::gui {

void drawRasterPanel(const RasterInputs& in) {
    if (!in.trace || !in.primitive || *in.primitive >= in.trace->primitiveCount()) {
        textAtSpacesf("Pick a pixel (or step to a primitive) to see how the rasterizer decided its coverage.");
        return;
    }
    const Trace& t = *in.trace;
    const PrimitiveRecord& prim = t.primitive(*in.primitive);
    Pick centre = in.pixel.value_or(Pick{0, 0});
    const double sub = double(int64_t(1) << prim.subpixelBits);
    if (!in.pixel) {
        // No pixel: the middle of the primitive's snapped vertices.
        double cx = 0, cy = 0;
        for (auto& s : prim.snapped) { cx += double(s[0]) / sub / 3.0; cy += double(s[1]) / sub / 3.0; }
        centre = Pick{int(cx + 0.5), int(cy + 0.5)};
    }
    ImGui::Text("primitive %u (mesh %u, triangle %u): %s", *in.primitive, prim.mesh, prim.triangle,
                primitiveFateName(prim.fate));

    // The grid: (2r+1)² pixels, each a square cell; y grows upwards as in GL.
    const int r = 6;
    const float availW = ImGui::GetContentRegionAvail().x * 0.45f;
    const float cell = std::clamp(availW / float(2 * r + 1), 12.0f, 44.0f);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float side = cell * float(2 * r + 1);
    ImGui::InvisibleButton("grid", ImVec2(side, side));
    ImDrawList* dl = ImGui::GetWindowDrawList();
    // Window coordinates (pixel units, y up) to the screen.
    auto toScreen = [&](double xw, double yw) {
        return ImVec2(origin.x + float(xw - double(centre.x - r)) * cell,
                      origin.y + side - float(yw - double(centre.y - r)) * cell);
    };
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            int x = centre.x + dx, y = centre.y + dy;
            ImVec2 a = toScreen(x, y + 1), b = toScreen(x + 1, y);
            ImU32 fill = IM_COL32(35, 35, 40, 255);
            if (in.frame && x >= 0 && y >= 0 && x < in.frame->width && y < in.frame->height) {
                const uint8_t* p = in.frame->pixel(x, y);
                fill = IM_COL32(p[0] / 3, p[1] / 3, p[2] / 3, 255);
            }
            dl->AddRectFilled(a, b, fill);
            auto test = edgeTestAt(prim, x, y);
            if (test && test->covered) dl->AddRectFilled(a, b, IM_COL32(255, 150, 40, 110));
            dl->AddRect(a, b, IM_COL32(90, 90, 100, 255));
            // The pixel centre (x + 0.5, y + 0.5): where coverage is decided.
            ImVec2 c = toScreen(x + 0.5, y + 0.5);
            dl->AddCircleFilled(c, std::max(2.0f, cell * 0.09f), test && test->covered ? IM_COL32(255, 255, 255, 255) : IM_COL32(120, 120, 130, 255));
        }
    // The edges as snapped: X/2^bits + 0.5 in window pixels.
    ImVec2 pts[3];
    for (int i = 0; i < 3; ++i) pts[i] = toScreen(double(prim.snapped[i][0]) / sub + 0.5, double(prim.snapped[i][1]) / sub + 0.5);
    dl->PushClipRect(origin, ImVec2(origin.x + side, origin.y + side), true);
    auto test = edgeTestAt(prim, centre.x, centre.y);
    const ImU32 edgeColors[3] = {IM_COL32(255, 80, 80, 255), IM_COL32(80, 230, 80, 255), IM_COL32(90, 150, 255, 255)};
    if (test) {
        for (int k = 0; k < 3; ++k) {
            ImVec2 a = pts[test->ccw[k]], b = pts[test->ccw[(k + 1) % 3]];
            dl->AddLine(a, b, edgeColors[k], test->inclusive[k] ? 3.0f : 1.5f);
            ImVec2 m((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
            char label[8];
            std::snprintf(label, sizeof label, "e%d", k);
            dl->AddText(m, edgeColors[k], label);
        }
    } else {
        dl->AddTriangle(pts[0], pts[1], pts[2], IM_COL32(200, 200, 200, 255), 1.5f);
    }
    ImVec2 a = toScreen(centre.x, centre.y + 1), b = toScreen(centre.x + 1, centre.y);
    dl->AddRect(a, b, IM_COL32(255, 60, 200, 255), 0, 0, 3);
    dl->PopClipRect();

    // Beside the grid: the pixel and the verdict, wrapped at the panel's edge. Below
    // it, at the panel's full width: the edge table and the neighbouring triangles.
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::PushTextWrapPos(0.0f);
    textAtSpacesf("pixel (%d, %d) from the top-left, centre (%.1f, %.1f) in GL window coordinates", centre.x,
                t.height - 1 - centre.y, centre.x + 0.5, centre.y + 0.5);
    if (!test) {
        textAtSpacesf("not rasterized: %s", primitiveFateName(prim.fate));
    } else {
        textAtSpacesf("E_k(p) = (X_b − X_a)(Y_p − Y_a) − (Y_b − Y_a)(X_p − X_a), exact integers on the "
                           "1/%d-pixel grid (%d subpixel bits); edges counter-clockwise.",
                           1 << prim.subpixelBits, prim.subpixelBits);
        ImGui::TextColored(test->covered ? ImVec4(0.5f, 1, 0.5f, 1) : ImVec4(1, 0.5f, 0.5f, 1), "%s",
                           test->covered ? "COVERED" : "NOT COVERED");
        textAtSpaces(test->reason);
        ImGui::TextDisabled("snapped vertices (subpixels): (%lld, %lld) (%lld, %lld) (%lld, %lld); 2·area %lld",
                            (long long)prim.snapped[0][0], (long long)prim.snapped[0][1], (long long)prim.snapped[1][0],
                            (long long)prim.snapped[1][1], (long long)prim.snapped[2][0], (long long)prim.snapped[2][1],
                            (long long)prim.doubleAreaSnapped);
    }
    ImGui::PopTextWrapPos();
    ImGui::EndGroup();
    if (test) {
        if (ImGui::BeginTable("edges", 5, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp)) {
            for (const char* h : {"edge", "kind", "E at centre", "E = 0 counts?", "inside"}) ImGui::TableSetupColumn(h);
            ImGui::TableHeadersRow();
            for (int k = 0; k < 3; ++k) {
                ImGui::TableNextRow();
                ImGui::TableSetColumnIndex(0);
                ImGui::TextColored(ImGui::ColorConvertU32ToFloat4(edgeColors[k]), "e%d: v%d → v%d", k, test->ccw[k], test->ccw[(k + 1) % 3]);
                ImGui::TableSetColumnIndex(1); ImGui::TextUnformatted(test->kind[k]);
                ImGui::TableSetColumnIndex(2); ImGui::Text("%lld", (long long)test->value[k]);
                ImGui::TableSetColumnIndex(3); ImGui::TextUnformatted(test->inclusive[k] ? "yes (left/bottom)" : "no");
                ImGui::TableSetColumnIndex(4); ImGui::TextUnformatted(test->inside[k] ? "yes" : "no");
            }
            ImGui::EndTable();
        }
    }
    // Every recorded primitive whose snapped bounds hold this pixel centre: which got it, which did not, and why.
    ImGui::Separator();
    textAtSpacesf("Triangles around this pixel centre (the fill rule gives it to exactly one of two that share an edge):");
    int listed = 0;
    for (uint32_t i : t.primitivesNear(centre.x, centre.y)) {
        if (listed >= 12) break;
        const PrimitiveRecord& p = t.primitive(i);
        if (p.fate != PrimitiveFate::Rasterized) continue;
        int64_t cx = int64_t(centre.x) << p.subpixelBits, cy = int64_t(centre.y) << p.subpixelBits;
        int64_t x0 = std::min({p.snapped[0][0], p.snapped[1][0], p.snapped[2][0]}), x1 = std::max({p.snapped[0][0], p.snapped[1][0], p.snapped[2][0]});
        int64_t y0 = std::min({p.snapped[0][1], p.snapped[1][1], p.snapped[2][1]}), y1 = std::max({p.snapped[0][1], p.snapped[1][1], p.snapped[2][1]});
        if (cx < x0 || cx > x1 || cy < y0 || cy > y1) continue;
        auto e = edgeTestAt(p, centre.x, centre.y);
        if (!e) continue;
        bool touches = e->covered || e->value[0] == 0 || e->value[1] == 0 || e->value[2] == 0;
        if (!touches) continue;
        ++listed;
        ImGui::Bullet();
        textAtSpacesf("primitive %u (triangle %u): %s", i, p.triangle, e->reason.c_str());
    }
    if (listed == 0) ImGui::TextDisabled("(none recorded covers or touches it)");
}

}  // namespace pl::gui
