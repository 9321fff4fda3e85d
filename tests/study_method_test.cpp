// The study's methods as settings of the model (stages 4–5), against formulas
// worked in the test: affine = eq. 14.10, span anchors = eq. 14.9, in between
// linear; subpixel bits move coverage; Pareto and budget on hand-made points;
// the per-pixel readout equals the engine's own records.
#include <gtest/gtest.h>

#include <cmath>

#include "model/model_engine.h"
#include "model/stage1_vertex.h"
#include "model/stage4_raster.h"
#include "model/stage5_interpolate.h"
#include "scene/builtin_scenes.h"
#include "study/chart.h"
#include "study/readout.h"
#include "study/study.h"

using namespace pl;

namespace {

// A window-space triangle with w = 1, 2, 4 and one smooth scalar f = 0, 1, 0 (in uv.x).
struct Tri {
    std::array<ClippedVertex, 3> v;
    TriangleSetup setup;
    RenderSettings settings;
};
Tri makeTri() {
    Tri t;
    t.settings.width = t.settings.height = 64;
    const glm::vec3 pos[3] = {{0.0f, 0.0f, 0.5f}, {64.0f, 0.0f, 0.5f}, {0.0f, 64.0f, 0.5f}};
    const float w[3] = {1.0f, 2.0f, 4.0f};
    for (int i = 0; i < 3; ++i) {
        t.v[i].posWindow = pos[i];
        t.v[i].invW = 1.0f / w[i];
        t.v[i].varyings[kVaryingOffset[int(Varying::Uv)]] = i == 1 ? 1.0f : 0.0f;
    }
    t.setup = setupTriangle(pos[0] == pos[0] ? std::array<glm::vec3, 3>{pos[0], pos[1], pos[2]} : std::array<glm::vec3, 3>{},
                            t.settings);
    return t;
}
// Screen barycentrics of pixel centre (x+½, y+½) in the triangle (0,0),(64,0),(0,64): b = px/64, c = py/64.
glm::dvec3 bary(int x, int y) {
    double b = (x + 0.5) / 64.0, c = (y + 0.5) / 64.0;
    return {1.0 - b - c, b, c};
}
// Eq. 14.9 for f = (0, 1, 0), w = (1, 2, 4): f = (b/2) / (a + b/2 + c/4).
double perspective(int x, int y) {
    glm::dvec3 k = bary(x, y);
    return (k[1] / 2) / (k[0] + k[1] / 2 + k[2] / 4);
}
float uvX(const InterpolatedFragment& f) { return f.varyings[kVaryingOffset[int(Varying::Uv)]]; }

}  // namespace

TEST(StudyMethods, AffineIsEquation14_10) {
    Tri t = makeTri();
    t.settings.interpolation = InterpolationMethod::Affine;
    for (int x : {3, 17, 40}) {
        InterpolatedFragment f = interpolateFragment(t.v, t.setup, x, 5, t.settings);
        EXPECT_NEAR(uvX(f), bary(x, 5)[1], 1e-6) << x;  // f = b
    }
}

TEST(StudyMethods, SpanAnchorsArePerspectiveCorrectAndLinearBetween) {
    Tri t = makeTri();
    t.settings.interpolation = InterpolationMethod::SpanSubdivided;
    t.settings.spanLength = 8;
    // Pixel 16 is an anchor (16 = 2·8): eq. 14.9 exactly.
    EXPECT_NEAR(uvX(interpolateFragment(t.v, t.setup, 16, 5, t.settings)), perspective(16, 5), 1e-7);
    // Pixel 19: t = 3/8 of the way from anchor 16 to anchor 24.
    double expected = perspective(16, 5) + (perspective(24, 5) - perspective(16, 5)) * 3.0 / 8.0;
    EXPECT_NEAR(uvX(interpolateFragment(t.v, t.setup, 19, 5, t.settings)), expected, 1e-7);
    // …and that is not eq. 14.9 at pixel 19 (the span's error, here ~1e-3).
    EXPECT_GT(std::abs(expected - perspective(19, 5)), 1e-4);
    // Row 20 ends at x = 64 − 20.5: the anchor x0 + N = 48 of pixel 41 lies outside the
    // triangle (b + c = (48.5 + 20.5)/64 > 1) and comes from the plane equations all the same.
    double outside = perspective(40, 20) + (perspective(48, 20) - perspective(40, 20)) * 1.0 / 8.0;
    EXPECT_NEAR(uvX(interpolateFragment(t.v, t.setup, 41, 20, t.settings)), outside, 1e-6);
}

TEST(StudyMethods, SpanOfOneIsPerPixel) {
    Tri t = makeTri();
    RenderSettings span = t.settings;
    span.interpolation = InterpolationMethod::SpanSubdivided;
    span.spanLength = 1;
    for (int x : {0, 9, 33})
        EXPECT_NEAR(uvX(interpolateFragment(t.v, t.setup, x, 7, span)), perspective(x, 7), 1e-7);
}

TEST(StudyMethods, FloatStaysWithinFloatRounding) {
    Tri t = makeTri();
    t.settings.precision = Precision::Float;
    // Float arithmetic: a few ulps of values of order 1 (2^−24 ≈ 6e−8 each).
    for (int x : {2, 31, 50})
        EXPECT_NEAR(uvX(interpolateFragment(t.v, t.setup, x, 3, t.settings)), perspective(x, 3), 2e-6);
}

TEST(StudyMethods, SubpixelBitsMoveAnEdge) {
    // A right edge at x = 2.515625 = 2.5 + 1/64. Pixel (2, 1) has its centre 1/64 px inside it.
    // 8 bits: (2.015625 · 256 = 516) > 512 — covered; 16 bits likewise.
    // 4 bits: 2.015625 · 16 = 32.25 → 32: the edge snaps onto the centre, a right edge — not covered.
    auto covered = [](int bits) {
        RenderSettings s;
        s.width = s.height = 16;
        s.subpixelBits = bits;
        TriangleSetup setup = setupTriangle({glm::vec3(0.5f, 0.5f, 0), glm::vec3(2.515625f, 0.5f, 0),
                                             glm::vec3(2.515625f, 8.5f, 0)}, s);
        bool hit = false;
        rasterizeTriangle(setup, [&](int x, int y) { hit = hit || (x == 2 && y == 1); });
        return hit;
    };
    EXPECT_TRUE(covered(8));
    EXPECT_TRUE(covered(16));
    EXPECT_FALSE(covered(4));
    EXPECT_EQ(snapToSubpixel(10.53f, 4), 160);  // (10.53 − 0.5) · 16 = 160.48
}

TEST(StudyMethods, ParetoAndBudgetOnHandMadePoints) {
    using namespace pl::study;
    auto point = [](const char* name, double ms, double err, int segments = 0) {
        StudyPoint p;
        p.method.name = name;
        p.method.engine = "model";
        p.method.segments = segments;
        p.time.medianMs = ms;
        p.error = err;
        return p;
    };
    // (10 ms, 1) and (20 ms, 0.1) are on the front; (15 ms, 2) is beaten by the first; (30, 0.1) by the second.
    std::vector<StudyPoint> pts{point("a", 10, 1), point("b", 15, 2), point("c", 20, 0.1), point("d", 30, 0.1)};
    markParetoFront(pts);
    EXPECT_TRUE(pts[0].pareto);
    EXPECT_FALSE(pts[1].pareto);
    EXPECT_TRUE(pts[2].pareto);
    EXPECT_FALSE(pts[3].pareto);
    StudyResult r;
    r.study = "shading";
    r.scene = "sphere";
    r.points = pts;
    EXPECT_EQ(cheapestWithin({r}, "sphere", 1.5).choice->method.name, "a");
    EXPECT_EQ(cheapestWithin({r}, "sphere", 0.5).choice->method.name, "c");
    EXPECT_FALSE(cheapestWithin({r}, "sphere", 0.01).choice);
    // A tie in time goes to the coarser tessellation.
    r.points = {point("fine", 5, 0.2, 128), point("coarse", 5, 0.2, 32)};
    EXPECT_EQ(cheapestWithin({r}, "sphere", 1).choice->method.segments, 32);
}

TEST(StudyMethods, ChartsHaveNoNonFinitePoint) {
    using namespace pl::study;
    StudyResult r;
    r.study = "interpolation";
    r.scene = "checker-plane";
    r.errorName = "max uv error";
    r.peer = "p";
    StudyPoint p;
    p.method.name = "p";
    p.time.medianMs = 3;
    p.error = 0;  // an error of 0 goes to the axis floor, not to −∞
    r.points = {p};
    p.method.name = "q";
    p.time.medianMs = 2;
    p.error = 5;
    r.points.push_back(p);
    markParetoFront(r.points);
    std::string svg = chartSvg(studyChart(r));
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_EQ(svg.find("nan"), std::string::npos);
    EXPECT_EQ(svg.find("inf"), std::string::npos);
    std::vector<uint8_t> png = chartPixels(studyChart(r), 300, 200);
    EXPECT_EQ(png.size(), size_t(300 * 200 * 4));
}

TEST(StudyReadout, EqualsTheEngineRecords) {
    // The readout runs the same stages as renderModel: same coverage, and the
    // same uv to the bit where the engine recorded a fragment.
    auto scene = loadScene("checker-plane");
    ASSERT_TRUE(scene);
    for (InterpolationMethod m : {InterpolationMethod::PerspectiveCorrect, InterpolationMethod::SpanSubdivided}) {
        RenderSettings s;
        s.width = 160;
        s.height = 120;
        s.interpolation = m;
        s.spanLength = 8;
        study::VaryingImage image = study::readVaryings(*scene, s);
        auto full = renderModel(*scene, s, TraceRequest::off());
        ASSERT_TRUE(full);
        for (size_t p = 0; p < image.covered.size(); ++p) ASSERT_EQ(image.covered[p], full->frame.coverage[p]) << p;
        int checked = 0;
        for (auto [x, y] : {std::pair{80, 40}, {30, 20}, {120, 25}, {83, 60}, {80, 10}, {60, 15}}) {
            if (!image.coveredAt(x, y)) continue;
            ++checked;
            auto one = renderModel(*scene, s, TraceRequest::pixel(x, y));
            ASSERT_TRUE(one);
            ASSERT_FALSE(one->trace.fragments.empty());
            EXPECT_EQ(getVarying<2>(one->trace.fragments.back().varyings, Varying::Uv),
                      getVarying<2>(image.at(x, y), Varying::Uv));
        }
        EXPECT_GE(checked, 3);
    }
}
