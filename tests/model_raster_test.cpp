// Stage 4, rasterization: snapping to 1/256 px, the signed area, culling, and
// coverage by the fill rule (left and bottom edges included). Coverage sets
// below are counted by hand from the pixel centres (i + ½, j + ½).
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "model/stage4_raster.h"

using namespace pl;

namespace {
RenderSettings frame(int w, int h) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    return s;
}
std::set<std::pair<int, int>> covered(const std::array<glm::vec3, 3>& p, const RenderSettings& s) {
    std::set<std::pair<int, int>> out;
    TriangleSetup setup = setupTriangle(p, s);
    rasterizeTriangle(setup, [&](int x, int y) { out.insert({x, y}); });
    return out;
}
}  // namespace

TEST(RasterStage, SnapsToTheSubpixelGridFromThePixelCentre) {
    // X = round_half_even((x − 0.5)·256)
    EXPECT_EQ(snapToSubpixel(0.5f), 0);
    EXPECT_EQ(snapToSubpixel(1.5f), 256);
    EXPECT_EQ(snapToSubpixel(0.0f), -128);
    // 1/512 px past a centre is exactly half a subpixel: rounds to even (0).
    EXPECT_EQ(snapToSubpixel(0.5f + 1.0f / 512.0f), 0);
    // 3/512 px past it is 1.5 subpixels: rounds to even (2).
    EXPECT_EQ(snapToSubpixel(0.5f + 3.0f / 512.0f), 2);
    EXPECT_EQ(snapToSubpixel(10.5f + 1.0f / 256.0f), 2561);
}

TEST(RasterStage, RightTriangleOnPixelCentres) {
    // (0.5,0.5), (4.5,0.5), (0.5,4.5), counter-clockwise. Centres with i + j < 4
    // are inside; those on the left edge (i = 0) and the bottom edge (j = 0) count;
    // those on the hypotenuse (i + j = 4, a right/top edge) do not: 4+3+2+1 = 10.
    auto got = covered({glm::vec3(0.5f, 0.5f, 0), glm::vec3(4.5f, 0.5f, 0), glm::vec3(0.5f, 4.5f, 0)}, frame(8, 8));
    std::set<std::pair<int, int>> expected;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i + j < 4; ++i) expected.insert({i, j});
    EXPECT_EQ(got, expected);
}

TEST(RasterStage, WindingDoesNotChangeCoverage) {
    auto ccw = covered({glm::vec3(0.5f, 0.5f, 0), glm::vec3(4.5f, 0.5f, 0), glm::vec3(0.5f, 4.5f, 0)}, frame(8, 8));
    auto cw = covered({glm::vec3(0.5f, 0.5f, 0), glm::vec3(0.5f, 4.5f, 0), glm::vec3(4.5f, 0.5f, 0)}, frame(8, 8));
    EXPECT_EQ(ccw, cw);
}

TEST(RasterStage, SharedEdgeGivesEachPixelToExactlyOneTriangle) {
    // A 6×6 square split along its diagonal through pixel centres.
    RenderSettings s = frame(8, 8);
    auto lower = covered({glm::vec3(1.5f, 1.5f, 0), glm::vec3(7.5f, 1.5f, 0), glm::vec3(7.5f, 7.5f, 0)}, s);
    auto upper = covered({glm::vec3(1.5f, 1.5f, 0), glm::vec3(7.5f, 7.5f, 0), glm::vec3(1.5f, 7.5f, 0)}, s);
    for (const auto& p : lower) EXPECT_EQ(upper.count(p), 0u) << p.first << "," << p.second;
    // Together: the centres with 1 ≤ i, j < 7 (left/bottom edges in, right/top out).
    EXPECT_EQ(lower.size() + upper.size(), 36u);
}

TEST(RasterStage, VertexOnACentreIsCoveredOnlyAtALeftBottomCorner) {
    RenderSettings s = frame(8, 8);
    // The corner (2.5,2.5) joins a left edge and a bottom edge: covered.
    auto a = covered({glm::vec3(2.5f, 2.5f, 0), glm::vec3(5.5f, 2.5f, 0), glm::vec3(2.5f, 5.5f, 0)}, s);
    EXPECT_EQ(a.count({2, 2}), 1u);
    // Its far corners (5.5,2.5) and (2.5,5.5) touch the hypotenuse: not covered.
    EXPECT_EQ(a.count({5, 2}), 0u);
    EXPECT_EQ(a.count({2, 5}), 0u);
}

TEST(RasterStage, AreaSignAndCulling) {
    RenderSettings s = frame(8, 8);
    TriangleSetup ccw = setupTriangle({glm::vec3(0.5f, 0.5f, 0), glm::vec3(4.5f, 0.5f, 0), glm::vec3(0.5f, 4.5f, 0)}, s);
    // 2·area = 4 px · 4 px · 256² subpixels²
    EXPECT_EQ(ccw.doubleArea, 16 * 256 * 256);
    EXPECT_TRUE(ccw.frontFacing);
    s.cull = CullMode::Back;
    TriangleSetup cw = setupTriangle({glm::vec3(0.5f, 0.5f, 0), glm::vec3(0.5f, 4.5f, 0), glm::vec3(4.5f, 0.5f, 0)}, s);
    EXPECT_FALSE(cw.frontFacing);
    EXPECT_EQ(cw.fate, PrimitiveFate::CulledBack);
}

TEST(RasterStage, ZeroAreaAfterSnappingIsDropped) {
    // The third vertex is 1/1024 px off the line y = 0.5: a quarter subpixel,
    // which snaps onto it — collinear, zero area.
    TriangleSetup s = setupTriangle({glm::vec3(0.5f, 0.5f, 0), glm::vec3(1.5f, 0.5f, 0),
                                     glm::vec3(2.5f, 0.5f + 1.0f / 1024.0f, 0)}, frame(8, 8));
    EXPECT_EQ(s.fate, PrimitiveFate::ZeroArea);
}

TEST(RasterStage, BarycentricsAtTheCentroid) {
    // Centroid of (0,0), (6,0), (0,6) is (2,2): the centre of pixel (1.5→1, 1.5→1).
    TriangleSetup s = setupTriangle({glm::vec3(0, 0, 0), glm::vec3(6, 0, 0), glm::vec3(0, 6, 0)}, frame(8, 8));
    glm::dvec3 b = screenBarycentrics(s, 1, 1);  // centre (1.5, 1.5)
    // (1.5,1.5) = a·(0,0) + b·(6,0) + c·(0,6): b = 1.5/6, c = 1.5/6, a = 1 − ½.
    EXPECT_NEAR(b[0], 0.5, 1e-12);
    EXPECT_NEAR(b[1], 0.25, 1e-12);
    EXPECT_NEAR(b[2], 0.25, 1e-12);
}

TEST(RasterStage, BoundsAreClampedToTheFrame) {
    RenderSettings s = frame(4, 4);
    auto got = covered({glm::vec3(-10, -10, 0), glm::vec3(30, -10, 0), glm::vec3(-10, 30, 0)}, s);
    EXPECT_EQ(got.size(), 16u);
}

// The covered set straight from the definition (eq. 14.8's edge functions at
// each pixel centre in the bounds, a centre on an edge counted for a left or
// bottom edge of the counter-clockwise order), against the rasterizer's runs:
// narrow triangles (walked pixel by pixel) and wider ones (run start by
// division), on the 1/256 grid, small enough that many cover nothing.
TEST(RasterStage, RunsMatchTheEdgeFunctionsAtEveryCentre) {
    const RenderSettings s = frame(64, 64);
    uint32_t seed = 12345;
    auto next = [&] { seed = seed * 1664525u + 1013904223u; return seed >> 8; };
    int triangles = 0, coveringNone = 0, narrow = 0, wide = 0;
    for (int n = 0; n < 4000; ++n) {
        // Vertices within 0.3..8 px of a point: subpixel slivers up to 8-px triangles.
        const float cx = 4.0f + float(next() % 5600) / 100.0f, cy = 4.0f + float(next() % 5600) / 100.0f;
        const float spread = n % 2 ? 0.3f + float(next() % 100) / 100.0f : 1.0f + float(next() % 700) / 100.0f;
        std::array<glm::vec3, 3> p;
        for (auto& v : p)
            v = glm::vec3(cx + spread * (float(next() % 2001) / 1000.0f - 1.0f),
                          cy + spread * (float(next() % 2001) / 1000.0f - 1.0f), 0.0f);
        const TriangleSetup setup = setupTriangle(p, s);
        std::array<std::array<int64_t, 2>, 3> snapped;
        for (int i = 0; i < 3; ++i) snapped[i] = {snapToSubpixel(p[i].x), snapToSubpixel(p[i].y)};
        // coverageBounds gives what setupCoverage decides.
        const CoverageBounds b = coverageBounds(snapped, s);
        EXPECT_EQ(b.fate, setup.fate);
        EXPECT_EQ(b.doubleArea, setup.doubleArea);
        if (setup.fate != PrimitiveFate::Rasterized) continue;
        EXPECT_EQ(b.xMin, setup.xMin); EXPECT_EQ(b.xMax, setup.xMax);
        EXPECT_EQ(b.yMin, setup.yMin); EXPECT_EQ(b.yMax, setup.yMax);
        ++triangles;
        // Counter-clockwise order of the snapped vertices, and the definition's test.
        std::array<std::array<int64_t, 2>, 3> v = snapped;
        if (setup.doubleArea < 0) std::swap(v[1], v[2]);
        std::vector<std::pair<int, int>> expected;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x) {
                bool inside = true;
                for (int k = 0; k < 3; ++k) {
                    const auto &a = v[k], &c = v[(k + 1) % 3];
                    const int64_t dx = c[0] - a[0], dy = c[1] - a[1];
                    const int64_t e = dx * (int64_t(y) * 256 - a[1]) - dy * (int64_t(x) * 256 - a[0]);
                    const bool leftOrBottom = dy < 0 || (dy == 0 && dx > 0);
                    inside &= e > 0 || (e == 0 && leftOrBottom);
                }
                if (inside) expected.push_back({x, y});  // rows bottom to top, left to right
            }
        std::vector<std::pair<int, int>> got;
        rasterizeTriangle(setup, [&](int x, int y) { got.push_back({x, y}); });
        EXPECT_EQ(got, expected) << "triangle " << n;
        EXPECT_EQ(coversAnyPixel(setup), !expected.empty()) << "triangle " << n;
        coveringNone += expected.empty();
        (setup.xMax - setup.xMin < kNarrowSpan ? narrow : wide) += !expected.empty();
    }
    // Both walks and the empty case were exercised.
    EXPECT_GT(triangles, 2000);
    EXPECT_GT(coveringNone, 200);
    EXPECT_GT(narrow, 200);
    EXPECT_GT(wide, 200);
}
