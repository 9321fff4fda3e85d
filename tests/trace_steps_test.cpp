// The stepper's core: the ordered steps of a Frame trace, the partial frame at a
// step, and the edge test at one pixel read from PrimitiveRecord::snapped —
// checked against the model engine's own output.
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "trace/trace_steps.h"

namespace pl {
namespace {

RenderResult renderFrame(const std::string& id, int w, int h) {
    auto scene = makeBuiltinScene(id);
    EXPECT_TRUE(scene.has_value());
    RenderSettings s;
    s.width = w;
    s.height = h;
    auto r = renderModel(*scene, s, TraceRequest::frame());
    EXPECT_TRUE(r.ok());
    return std::move(*r);
}

TEST(TraceSteps, StagesInOrderElementByElement) {
    RenderResult r = renderFrame("sphere", 160, 120);
    const Trace& t = r.trace;
    ASSERT_GT(t.vertexCount(), 0u);
    ASSERT_GT(t.primitiveCount(), 0u);
    ASSERT_GT(t.frameFragments.size(), 0u);
    // vertices once, primitives three times (clip, viewport, raster), fragments three times.
    EXPECT_EQ(stepCount(t), t.vertexCount() + 3 * t.primitiveCount() + 3 * t.frameFragments.size());
    Step s = stepAt(t, 0);
    EXPECT_EQ(s.stage, PipelineStage::Vertex);
    EXPECT_EQ(s.element, 0);
    EXPECT_EQ(previousStep(t, s), s);  // the first step stays
    Step last = lastStep(t);
    EXPECT_EQ(last.stage, PipelineStage::Output);
    EXPECT_EQ(last.element, int(t.frameFragments.size()) - 1);
    EXPECT_EQ(nextStep(t, last), last);
    // Crossing a stage boundary: the last vertex is followed by clip's primitive 0.
    Step v = Step{PipelineStage::Vertex, int(t.vertexCount()) - 1};
    EXPECT_EQ(nextStep(t, v), (Step{PipelineStage::Clip, 0}));
    EXPECT_EQ(previousStep(t, Step{PipelineStage::Clip, 0}), v);
    for (size_t i : {size_t(0), size_t(17), t.vertexCount(), stepCount(t) / 2, stepCount(t) - 1})
        EXPECT_EQ(stepIndex(t, stepAt(t, i)), i);
    EXPECT_EQ(parsePipelineStage("fragment"), PipelineStage::Fragment);
    EXPECT_EQ(parsePipelineStage("depth"), PipelineStage::Output);
    EXPECT_FALSE(parsePipelineStage("nonsense").has_value());
}

TEST(TraceSteps, LastOutputStepIsTheFinishedFrame) {
    RenderResult r = renderFrame("sphere", 160, 120);
    Frame partial = partialFrame(r.trace, lastStep(r.trace), {0, 0, 0, 255});
    ASSERT_EQ(partial.rgba8.size(), r.frame.rgba8.size());
    size_t differing = 0;
    for (size_t p = 0; p < r.frame.coverage.size(); ++p)
        for (int c = 0; c < 3; ++c) differing += partial.rgba8[p * 4 + c] != r.frame.rgba8[p * 4 + c];
    EXPECT_EQ(differing, 0u);
    EXPECT_EQ(partial.coverage, r.frame.coverage);
    // Before any fragment: nothing covered.
    Frame none = partialFrame(r.trace, Step{PipelineStage::Viewport, 0}, {0, 0, 0, 255});
    for (uint8_t c : none.coverage) EXPECT_EQ(c, 0);
}

TEST(TraceSteps, EdgeTestReproducesTheRasterizersCoverage) {
    // Every pixel in every rasterized primitive's bounds: covered by edgeTestAt
    // exactly where the model produced a fragment of that primitive.
    RenderResult r = renderFrame("cube", 96, 72);
    const Trace& t = r.trace;
    std::set<std::tuple<uint32_t, int, int>> produced;
    for (const FragmentSummary& f : t.frameFragments) produced.insert({f.primitive, f.x, f.y});
    size_t checked = 0;
    for (uint32_t i = 0; i < t.primitiveCount(); ++i) {
        const PrimitiveRecord& p = t.primitive(i);
        if (p.fate != PrimitiveFate::Rasterized) {
            EXPECT_FALSE(edgeTestAt(p, 0, 0).has_value());
            continue;
        }
        int64_t x0 = INT64_MAX, x1 = INT64_MIN, y0 = INT64_MAX, y1 = INT64_MIN;
        for (auto& s : p.snapped) {
            x0 = std::min(x0, s[0]); x1 = std::max(x1, s[0]);
            y0 = std::min(y0, s[1]); y1 = std::max(y1, s[1]);
        }
        const int64_t one = int64_t(1) << p.subpixelBits;
        for (int64_t y = std::max<int64_t>(0, y0 / one - 1); y <= std::min<int64_t>(t.height - 1, y1 / one + 1); ++y)
            for (int64_t x = std::max<int64_t>(0, x0 / one - 1); x <= std::min<int64_t>(t.width - 1, x1 / one + 1); ++x) {
                auto e = edgeTestAt(p, int(x), int(y));
                ASSERT_TRUE(e.has_value());
                EXPECT_EQ(e->covered, produced.count({i, int(x), int(y)}) == 1) << "primitive " << i << " pixel " << x << "," << y;
                ++checked;
            }
    }
    EXPECT_GT(checked, 1000u);
}

TEST(TraceSteps, FillRuleGivesASharedVerticalEdgeToTheRightTriangle) {
    // Pixel (0,0)'s centre is the subpixel origin. Two triangles share the edge
    // x = 0 through it: for the left one it is a right edge (E = 0 does not
    // count), for the right one a left edge (E = 0 counts).
    PrimitiveRecord left, right;
    left.snapped = {{{-512, -512}, {0, -512}, {0, 512}}};
    right.snapped = {{{0, -512}, {512, -512}, {0, 512}}};
    // 2·area = (x1 − x0)(y2 − y0) − (x2 − x0)(y1 − y0) = 512 · 1024 for both.
    left.doubleAreaSnapped = right.doubleAreaSnapped = 512 * 1024;
    auto a = edgeTestAt(left, 0, 0), b = edgeTestAt(right, 0, 0);
    ASSERT_TRUE(a && b);
    EXPECT_FALSE(a->covered);
    EXPECT_TRUE(b->covered);
    // Left triangle, edge 1 runs (0,−512) → (0,512): dy > 0, a right edge, E = 0.
    EXPECT_EQ(a->value[1], 0);
    EXPECT_STREQ(a->kind[1], "right");
    EXPECT_FALSE(a->inclusive[1]);
    // Right triangle, edge 2 runs (0,512) → (0,−512): dy < 0, a left edge, E = 0.
    EXPECT_EQ(b->value[2], 0);
    EXPECT_STREQ(b->kind[2], "left");
    EXPECT_TRUE(b->inclusive[2]);
    // Its edge 0, (0,−512) → (512,−512), is a bottom edge: E = dx · (0 − (−512)) = 512 · 512.
    EXPECT_STREQ(b->kind[0], "bottom");
    EXPECT_EQ(b->value[0], 512 * 512);
}

}  // namespace
}  // namespace pl
