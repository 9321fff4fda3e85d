// The degradation sweeps (core/study/sweeps.h) against values worked out by hand
// or by formula, not against their own output.
#include <gtest/gtest.h>

#include <cmath>

#include "study/chart.h"
#include "study/sweeps.h"

using namespace pl;
using namespace pl::study;

TEST(StudySweeps, ZFightingOnsetIsOneDepthStep) {
    // d = 5, g = 0.01, f = 100: n* = 100·5·5.01 / (2^24·100·0.01 + 5·5.01)
    //                              = 2505 / 16777241.05 = 1.49308e−4, near d²/(2^24 g) = 1.49012e−4.
    double n = zFightingOnset(5, 0.01, 100);
    EXPECT_NEAR(n, 2505.0 / 16777241.05, 1e-12);
    EXPECT_NEAR(n / (25.0 / (16777216.0 * 0.01)), 1.0, 3e-3);
    // By the depth formula itself: there the two surfaces are exactly one 2^−24 step apart.
    EXPECT_NEAR((windowDepth(5.01, n, 100) - windowDepth(5, n, 100)) * 16777216.0, 1.0, 1e-6);
    // The depth range ends: λ = n gives 0, λ = f gives 1.
    EXPECT_NEAR(windowDepth(0.5, 0.5, 100), 0.0, 1e-15);
    EXPECT_NEAR(windowDepth(100, 0.5, 100), 1.0, 1e-15);
}

TEST(StudySweeps, BackSurfaceWinsOnlyBelowTheOnset) {
    // The tilt scales the gap in depth steps by 1 − 0.3 t ∈ [0.7, 1.3] (t = y_ndc), so at
    // 2 n* every pixel has ≥ 1.4 steps between the squares and the front one wins, and
    // at n*/150 every pixel has < 0.01 step: the depths tie and LESS keeps the back
    // square, drawn first. (Between the two, float rounding of z near 1 — its step there
    // is 2^−24, the depth step itself — decides which pixels tie: no hand value.)
    double n = zFightingOnset(5, 0.01, 100);
    for (double above : {2 * n, 10 * n}) {
        auto f = backSurfaceFraction(5, 0.01, above, 100);
        ASSERT_TRUE(f);
        EXPECT_EQ(*f, 0.0) << above;
    }
    auto below = backSurfaceFraction(5, 0.01, n / 150, 100);
    ASSERT_TRUE(below);
    EXPECT_GT(*below, 0.9);
}

TEST(StudySweeps, GouraudIsExactWhenTheHighlightSitsOnAVertex) {
    auto p = gouraudAtDiagonalStep(0);
    ASSERT_TRUE(p);
    EXPECT_EQ(p->error, 0.0);
    // And the colour there is the equation at A = (−0.734375, −0.734375, −1), by hand:
    // r² = 1 + 2·0.734375² = 2.07861, β = 4π/(4π r²) = 0.48109, n·l = 1/r = 0.69361, n·h = 1:
    // L = β n·l (0.2/π + 0.5) = 0.33369 · 0.56366 = 0.18809 → 255 · 0.18809 = 47.96 → 48.
    EXPECT_NEAR(p->perFragment[0], 48, 1);
}

TEST(StudySweeps, GouraudMissesAHighlightAtTheCentroid) {
    // At the centroid G = (−0.234375, −0.234375): the light is at Y = 2G = (−0.46875, −0.46875, 0).
    // Per fragment at G: r² = 1 + 2·0.234375² = 1.10986, β = 1/r² = 0.90101, n·l = 1/r = 0.94922,
    //   n·h = 1: L = β n·l (0.2/π + 0.5) = 0.85526 · 0.56366 = 0.48208 → 122.9 → 123.
    // Gouraud averages the three vertices (barycentrics ⅓ each), where (n·h)^400 < 10^−30
    // (n·h = 0.836 at A, 0.669 at B and C), so only the diffuse 0.2/π · β n·l is left:
    //   A: Y − A = (0.26563, 0.26563, 1), r² = 1.14111, β n·l = r^−3 = 0.82035;
    //   B, C: Y − B = (−1.23438, 0.26563, 1), r² = 2.59424, β n·l = 0.23932;
    //   L = 0.063662 · (0.82035 + 2 · 0.23932) / 3 = 0.027565 → 7.03 → 7.
    // The error is 123 − 7 = 116 steps: nearly the whole specular peak.
    auto p = gouraudAtDiagonalStep(16);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->perFragment[0], 123, 1);
    EXPECT_NEAR(p->perVertex[0], 7, 1);
    EXPECT_NEAR(p->error, 116, 1);
}

TEST(StudySweeps, GouraudErrorGrowsAwayFromTheVertex) {
    auto s = gouraudHighlightSweep();
    ASSERT_TRUE(s);
    const auto& pts = s->series.at(0).points;
    ASSERT_EQ(pts.size(), 17u);
    EXPECT_EQ(pts.front().second, 0.0);
    EXPECT_GT(pts.back().second, 100.0);
    EXPECT_NEAR(pts.back().first, 16 * std::sqrt(2.0), 1e-12);
}

TEST(StudySweeps, ShininessSweepIsFiniteFromZeroToTenThousand) {
    StudyOptions o;
    o.threads = 1;
    auto s = shininessSweep(o);
    ASSERT_TRUE(s);
    const auto& pts = s->series.at(0).points;
    ASSERT_EQ(pts.front().first, 0.0);
    ASSERT_EQ(pts.back().first, 10000.0);
    for (auto [alpha, e] : pts) {
        EXPECT_TRUE(std::isfinite(e)) << alpha;
        EXPECT_GE(e, 0.0) << alpha;
    }
    EXPECT_EQ(s->notes.back(), "NaN/Inf values in the highlight pixel's trace: 0");
}

TEST(StudySweeps, ChartsMarkTheOnsetAndKeepZeroOffTheLogAxis) {
    auto z = zFightingSweep();
    ASSERT_TRUE(z);
    Chart c = sweepChart(*z);
    EXPECT_FALSE(c.logY);  // a fraction, on a linear axis
    ASSERT_EQ(c.series.size(), 2u);  // the data and the onset marker
    EXPECT_EQ(c.series[1].points[0].first, zFightingOnset(5, 0.01, 100));
    EXPECT_EQ(c.series[1].points[0].first, c.series[1].points[1].first);  // a vertical line

    SweepResult a = sweepOf("shininess", "sphere", "alpha", "error", true);
    a.series.push_back({"m", {{0.0, 3.0}, {1.0, 2.0}}});
    Chart ca = sweepChart(a);
    ASSERT_EQ(ca.series[0].points.size(), 1u);  // α = 0 went to the notes
    EXPECT_EQ(ca.notes.back(), "m at alpha = 0: 3");
}
