// Frame against frame and record against record: every difference is reported,
// with values worked out by hand for small hand-made frames and records.
#include <gtest/gtest.h>

#include "compare/frame_compare.h"
#include "trace/trace_json.h"

namespace pl {
namespace {

// A 2×2 frame, all covered, one colour, cleared depth 1000.
Frame smallFrame() {
    Frame f;
    f.resize(2, 2);
    for (size_t i = 0; i < 4; ++i) {
        f.coverage[i] = 1;
        f.depth24[i] = 1000;
        for (int k = 0; k < 4; ++k) f.rgba8[i * 4 + k] = 100;
    }
    return f;
}

TEST(CompareFrames, CountsCoverageColourAndDepthApart) {
    Frame a = smallFrame(), b = smallFrame();
    b.coverage[0] = 0;         // pixel 0: only A
    b.rgba8[1 * 4 + 2] = 103;  // pixel 1: colour 3 steps apart, same depth
    b.depth24[2] = 1007;       // pixel 2: same colour, depth 7 steps apart
    b.depth24[3] = 998;        // pixel 3: depth 2 steps the other way
    FrameComparison c = compareFrames(a, b);
    EXPECT_EQ(c.coveredOnlyA, 1u);
    EXPECT_EQ(c.coveredOnlyB, 0u);
    EXPECT_EQ(c.coveredBoth, 3u);
    EXPECT_EQ(c.maxDelta, 3);
    EXPECT_EQ(c.depthMismatches, 2u);
    EXPECT_EQ(c.maxDepthSteps, 7u);
    EXPECT_FALSE(c.flipsKnown);
    EXPECT_FALSE(c.identical());
    // Marks: red for only-A, the yellow ramp (64 + 3·16) for colour, cyan for depth alone.
    EXPECT_EQ(c.diffImage[0 * 4 + 0], 255);
    EXPECT_EQ(c.diffImage[1 * 4 + 0], 112);
    EXPECT_EQ(c.diffImage[2 * 4 + 0], 0);
    EXPECT_EQ(c.diffImage[2 * 4 + 1], 160);
    EXPECT_EQ(c.diffImage[2 * 4 + 2], 160);
    const std::string text = describeComparison(c, "model", "gl");
    EXPECT_NE(text.find("depth24 over pixels covered by both: 2 differ, max 7 steps"), std::string::npos) << text;
}

TEST(CompareFrames, IdenticalFramesAreIdentical) {
    Frame a = smallFrame();
    FrameComparison c = compareFrames(a, a);
    EXPECT_TRUE(c.identical());
    EXPECT_EQ(c.depthMismatches, 0u);
}

// Two triangles reach pixel (1, 0): triangle 0 at depth 500, then triangle 1 at
// depth 501, which fails GL_LESS in A. If B stored 502, the fragment nearest
// B's depth is triangle 1's: B kept the other surface, a flip. If B stored 499,
// B's depth is nearest triangle 0's: the same surface, one step apart.
Trace twoSurfaceTrace() {
    Trace t;
    t.request = TraceRequest::frame();
    PrimitiveRecord p0, p1;
    p0.mesh = 0; p0.triangle = 0;
    p1.mesh = 0; p1.triangle = 1;
    t.keptPrimitives() = {p0, p1};
    FragmentSummary f0; f0.primitive = 0; f0.x = 1; f0.y = 0; f0.depth24 = 500; f0.depthTest = DepthResult::Passed;
    FragmentSummary f1; f1.primitive = 1; f1.x = 1; f1.y = 0; f1.depth24 = 501; f1.depthTest = DepthResult::Failed;
    t.frameFragments = {f0, f1};
    return t;
}

TEST(CompareFrames, AFlipIsADifferentTriangleWinning) {
    Frame a = smallFrame(), b = smallFrame();
    a.depth24[1] = 500;
    Trace t = twoSurfaceTrace();
    b.depth24[1] = 502;
    FrameComparison flipped = compareFrames(a, b, &t);
    EXPECT_TRUE(flipped.flipsKnown);
    EXPECT_EQ(flipped.depthFlips, 1u);
    EXPECT_EQ(flipped.diffImage[1 * 4 + 0], 255);  // magenta
    EXPECT_EQ(flipped.diffImage[1 * 4 + 1], 0);
    EXPECT_EQ(flipped.diffImage[1 * 4 + 2], 255);

    b.depth24[1] = 499;
    FrameComparison same = compareFrames(a, b, &t);
    EXPECT_EQ(same.depthFlips, 0u);
    EXPECT_EQ(same.depthMismatches, 1u);
}

TEST(CompareFrames, FanPiecesOfOneTriangleAreOneSurface) {
    Frame a = smallFrame(), b = smallFrame();
    a.depth24[1] = 500;
    b.depth24[1] = 502;
    Trace t = twoSurfaceTrace();
    t.keptPrimitives()[1].triangle = 0;  // both pieces come from source triangle 0
    t.keptPrimitives()[1].fanIndex = 1;
    EXPECT_EQ(compareFrames(a, b, &t).depthFlips, 0u);
}

using nlohmann::json;

json fragment(int triangle, const char* verdict, uint32_t depth, uint32_t before, int red, double x) {
    return {{"primitive", {{"mesh", 0u}, {"triangle", unsigned(triangle)}, {"front_facing", true}}},
            {"window", {x, 0.5, 0.25}},
            {"depth_test", verdict},
            {"depth24", depth},
            {"depth24_before", before},
            {"rgba8", {unsigned(red), 0u, 0u, 255u}}};
}

json history(json fragments, int red, uint32_t depth) {
    return {{"covered", true}, {"color", {unsigned(red), 0u, 0u, 255u}}, {"depth24", depth}, {"fragments", fragments}};
}

TEST(CompareJson, EqualRecordsAgree) {
    json m = history(json::array({fragment(3, "passed", 10, 16777215, 200, 4.5)}), 200, 10);
    json d = compareJson(m, m);
    EXPECT_TRUE(d["agree"].get<bool>());
    EXPECT_TRUE(d["disagreements"].empty());
    EXPECT_EQ(d["format_version"].get<int>(), kInspectFormatVersion);
    // Every field is there: equal non-numbers as null, numbers as 0.
    const json& f = d["difference"]["fragments"][0];
    EXPECT_TRUE(f["depth_test"].is_null());
    EXPECT_EQ(f["depth24"].get<int64_t>(), 0);
}

TEST(CompareJson, AFlippedVerdictAndCodesAreReportedAsIntegers) {
    // The model keeps triangle 1 (depth 40 < 41); GL computes 42 for it and keeps triangle 0.
    json m = history(json::array({fragment(0, "passed", 41, 16777215, 10, 4.5),
                                  fragment(1, "passed", 40, 41, 236, 4.5)}), 236, 40);
    json g = history(json::array({fragment(0, "passed", 41, 16777215, 10, 4.5),
                                  fragment(1, "failed", 42, 41, 236, 4.50024)}), 10, 41);
    json d = compareJson(m, g);
    EXPECT_FALSE(d["agree"].get<bool>());
    const json& f1 = d["difference"]["fragments"][1];
    EXPECT_TRUE(f1["depth24"].is_number_integer());
    EXPECT_EQ(f1["depth24"].get<int64_t>(), 2);
    EXPECT_EQ(f1["depth_test"]["model"], "passed");
    EXPECT_EQ(f1["depth_test"]["gl"], "failed");
    EXPECT_EQ(d["difference"]["color"][0].get<int64_t>(), 10 - 236);
    EXPECT_EQ(d["max_integer_difference"]["pixel_color"].get<int64_t>(), 226);
    EXPECT_EQ(d["max_integer_difference"]["depth24"].get<int64_t>(), 2);
    EXPECT_NEAR(d["max_abs_difference"].get<double>(), 0.00024, 1e-9);
    bool verdictNamed = false;
    for (const json& r : d["disagreements"])
        verdictNamed |= r.get<std::string>().find("fragment 1: depth test passed (model) against failed (gl)") == 0;
    EXPECT_TRUE(verdictNamed) << d["disagreements"].dump();
}

TEST(CompareJson, AFragmentOnlyOneEngineHasDoesNotShiftThePairs) {
    json m = history(json::array({fragment(5, "passed", 30, 16777215, 50, 1.5),
                                  fragment(7, "passed", 20, 30, 60, 1.5)}), 60, 20);
    json g = history(json::array({fragment(7, "passed", 20, 16777215, 60, 1.5)}), 60, 20);
    json d = compareJson(m, g);
    EXPECT_FALSE(d["agree"].get<bool>());
    ASSERT_EQ(d["difference"]["fragments"].size(), 1u);
    EXPECT_EQ(d["difference"]["fragments"][0]["model_index"].get<int>(), 1);
    EXPECT_EQ(d["difference"]["fragments"][0]["gl_index"].get<int>(), 0);
    EXPECT_EQ(d["difference"]["unpaired_fragments"]["model"], json::array({0}));
}

TEST(CompareJson, AFieldOnlyOneSideHasIsShownWithBothValues) {
    json m = history(json::array({fragment(0, "passed", 1, 2, 3, 0.5)}), 3, 1);
    json g = m;
    m["fragments"][0]["primitive"]["double_area_subpixels"] = 4096;
    g["fragments"][0]["primitive"]["double_area_subpixels"] = nullptr;
    json d = compareJson(m, g);
    const json& area = d["difference"]["fragments"][0]["primitive"]["double_area_subpixels"];
    EXPECT_EQ(area["model"].get<int>(), 4096);
    EXPECT_TRUE(area["gl"].is_null());
    EXPECT_TRUE(d["agree"].get<bool>());  // setup that GL cannot see is not a disagreement
}

}  // namespace
}  // namespace pl
