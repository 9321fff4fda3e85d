// Stage 2, clipping in homogeneous clip space (GL 4.6 §13.7). Every new vertex
// below is worked out by hand on the segment c = c_out + t (c_in − c_out).
#include <gtest/gtest.h>

#include <cmath>

#include "model/stage2_clip.h"
#include "model/stage1_vertex.h"

using namespace pl;

namespace {
std::array<ClippedVertex, 3> triangle(glm::vec4 a, glm::vec4 b, glm::vec4 c) {
    std::array<ClippedVertex, 3> v;
    glm::vec4 p[3] = {a, b, c};
    for (int i = 0; i < 3; ++i) {
        v[i] = sourceVertexOf(p[i], VaryingValues{}, i);
        // uv.x carries a marker: 0, 1, 2 by vertex.
        setVarying<2>(v[i].varyings, Varying::Uv, glm::vec2(float(i), 0.0f));
    }
    return v;
}
bool near(glm::vec4 a, glm::vec4 b, float eps = 1e-6f) {
    for (int i = 0; i < 4; ++i)
        if (std::abs(a[i] - b[i]) > eps) return false;
    return true;
}
}  // namespace

TEST(ClipStage, OutcodesNameThePlanes) {
    EXPECT_EQ(clipMask({0, 0, 0, 1}), 0u);
    EXPECT_EQ(clipMask({2, 0, 0, 1}), 1u << kClipRight);
    EXPECT_EQ(clipMask({0, -2, 0, 1}), 1u << kClipBottom);
    EXPECT_EQ(clipMask({0, 0, -3, 1}), 1u << kClipNear);
    EXPECT_EQ(clipMask({0, 0, 3, 1}), 1u << kClipFar);
    // A point behind the eye (w < 0) is outside several planes at once.
    EXPECT_NE(clipMask({0, 0, 0, -1}), 0u);
    // On a plane counts as inside (−w ≤ x ≤ w is closed).
    EXPECT_EQ(clipMask({1, -1, 1, 1}), 0u);
}

TEST(ClipStage, InsideTrianglePassesUnchanged) {
    ClippedPolygon poly;
    auto tri = triangle({0, 0, 0, 1}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1});
    EXPECT_EQ(clipTriangle(tri, RenderSettings{}, poly), ClipOutcome::Inside);
    ASSERT_EQ(poly.count, 3);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(poly.v[i].posClip, tri[i].posClip);
}

TEST(ClipStage, WhollyOutsideOnePlaneIsDropped) {
    ClippedPolygon poly;
    auto tri = triangle({2, 0, 0, 1}, {3, 1, 0, 1}, {2, -1, 0, 1});
    EXPECT_EQ(clipTriangle(tri, RenderSettings{}, poly), ClipOutcome::Outside);
}

TEST(ClipStage, NonFiniteIsDropped) {
    ClippedPolygon poly;
    auto tri = triangle({NAN, 0, 0, 1}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1});
    EXPECT_EQ(clipTriangle(tri, RenderSettings{}, poly), ClipOutcome::NonFinite);
    tri = triangle({INFINITY, 0, 0, 1}, {0.5f, 0, 0, 1}, {0, 0.5f, 0, 1});
    EXPECT_EQ(clipTriangle(tri, RenderSettings{}, poly), ClipOutcome::NonFinite);
}

TEST(ClipStage, NearPlaneCutsOffOneCorner) {
    // A = (0,0,0,1), B = (0.5,0,0,1) inside; C = (0,0,−3,1) behind the near plane
    // (z + w = −2). On B→C, z + w = 1 − 3s is 0 at s = 1/3: (1/3, 0, −1, 1) = ⅔B + ⅓C.
    // On C→A likewise: (0, 0, −1, 1) = ⅓C + ⅔A. The quad A, B, P, Q is a fan of two.
    ClippedPolygon poly;
    auto tri = triangle({0, 0, 0, 1}, {0.5f, 0, 0, 1}, {0, 0, -3, 1});
    ASSERT_EQ(clipTriangle(tri, RenderSettings{}, poly), ClipOutcome::Clipped);
    EXPECT_EQ(poly.planesCrossed, 1u << kClipNear);
    ASSERT_EQ(poly.count, 4);
    EXPECT_TRUE(near(poly.v[0].posClip, {0, 0, 0, 1}));
    EXPECT_TRUE(near(poly.v[1].posClip, {0.5f, 0, 0, 1}));
    EXPECT_TRUE(near(poly.v[2].posClip, {1.0f / 3.0f, 0, -1, 1}));
    EXPECT_TRUE(near(poly.v[3].posClip, {0, 0, -1, 1}));
    EXPECT_NEAR(poly.v[2].clipWeights[1], 2.0f / 3.0f, 1e-6);
    EXPECT_NEAR(poly.v[2].clipWeights[2], 1.0f / 3.0f, 1e-6);
    EXPECT_EQ(poly.v[2].sourceVertex, -1);
    // Smooth varyings follow the same weights: uv.x = ⅔·1 + ⅓·2 = 4/3.
    EXPECT_NEAR(getVarying<2>(poly.v[2].varyings, Varying::Uv).x, 4.0f / 3.0f, 1e-6);
}

TEST(ClipStage, NoperspectiveVaryingsUseTheScreenSpaceParameter) {
    // P = (0,0,0,1) inside, Q = (4,0,0,2) outside the right plane (x/w = 2).
    // In clip space −x + w = 1 − 3s is 0 at s = 1/3: (4/3, 0, 0, 4/3), x_ndc = 1.
    // On screen x_ndc runs 0 → 2, so the crossing is halfway: t_screen = 1/2.
    // A smooth varying 0 → 1 is 1/3 there; a noperspective one is 1/2 (§13.7.1).
    auto tri = triangle({0, 0, 0, 1}, {4, 0, 0, 2}, {0, 0.5f, 0, 1});
    setVarying<2>(tri[0].varyings, Varying::Uv, glm::vec2(0.0f));
    setVarying<2>(tri[1].varyings, Varying::Uv, glm::vec2(1.0f));
    setVarying<2>(tri[2].varyings, Varying::Uv, glm::vec2(0.0f));
    for (Qualifier q : {Qualifier::Smooth, Qualifier::NoPerspective}) {
        RenderSettings settings;
        settings.setAllQualifiers(q);
        ClippedPolygon poly;
        ASSERT_EQ(clipTriangle(tri, settings, poly), ClipOutcome::Clipped);
        bool found = false;
        for (int i = 0; i < poly.count; ++i) {
            if (poly.v[i].sourceVertex >= 0 || std::abs(poly.v[i].posClip.y) > 1e-6f) continue;
            EXPECT_TRUE(near(poly.v[i].posClip, {4.0f / 3.0f, 0, 0, 4.0f / 3.0f}));
            float u = getVarying<2>(poly.v[i].varyings, Varying::Uv).x;
            EXPECT_NEAR(u, q == Qualifier::Smooth ? 1.0f / 3.0f : 0.5f, 1e-6);
            found = true;
        }
        EXPECT_TRUE(found);
    }
}

TEST(ClipStage, VertexBehindTheEyeIsClippedNotDropped) {
    // w < 0 at one vertex: the near plane removes it and every output has w > 0.
    ClippedPolygon poly;
    auto tri = triangle({0, 0, 0.5f, 1}, {0.5f, 0, 0.5f, 1}, {0, 0.5f, 0, -1});
    ASSERT_EQ(clipTriangle(tri, RenderSettings{}, poly), ClipOutcome::Clipped);
    ASSERT_GE(poly.count, 3);
    for (int i = 0; i < poly.count; ++i) EXPECT_GT(poly.v[i].posClip.w, 0.0f);
}

TEST(ClipStage, FlatVaryingsComeFromTheProvokingVertexOnEveryNewVertex) {
    RenderSettings settings;
    settings.setAllQualifiers(Qualifier::Flat);
    ClippedPolygon poly;
    auto tri = triangle({0, 0, 0, 1}, {0.5f, 0, 0, 1}, {0, 0, -3, 1});
    ASSERT_EQ(clipTriangle(tri, settings, poly), ClipOutcome::Clipped);
    // GL's default provoking vertex is the last, vertex 2 (uv.x = 2).
    for (int i = 0; i < poly.count; ++i) EXPECT_EQ(getVarying<2>(poly.v[i].varyings, Varying::Uv).x, 2.0f);
}

TEST(ClipStage, FanKeepsTheProvokingCornerInPlace) {
    // Last-vertex convention: triangle k is (k+1, k+2, 0), so polygon vertex 0 is
    // each triangle's last vertex; first-vertex convention: (0, k+1, k+2).
    EXPECT_EQ(fanTriangle(0, ProvokingVertex::Last), (std::array<int, 3>{1, 2, 0}));
    EXPECT_EQ(fanTriangle(1, ProvokingVertex::Last), (std::array<int, 3>{2, 3, 0}));
    EXPECT_EQ(fanTriangle(1, ProvokingVertex::First), (std::array<int, 3>{0, 2, 3}));
}

TEST(ClipStage, NoperspectiveOnAnEdgeAlongAClipPlaneIsFlaggedAsLlvmpipeDoesIt) {
    // The right plane (−x + w ≥ 0) cuts A→B at t = 1/3: (4/3, 0, 0, 4/3), and C→A
    // at t = 1/5: (1.6, 3.2, 0, 1.6) — both exactly x/w = 1 in float. The top plane
    // then cuts the edge between them, whose clip-space x changes but whose screen
    // x does not. Mesa's clipper measures the screen-space t in x there: 0/0.
    // The model keeps that rule (it is what the GPU draws: tests/gl_engine_test.cpp
    // measured NaN there) and flags it.
    RenderSettings settings;
    settings.setAllQualifiers(Qualifier::NoPerspective);
    auto tri = triangle({0, 0, 0, 1}, {4, 0, 0, 2}, {8, 16, 0, 4});
    ClippedPolygon poly;
    ASSERT_EQ(clipTriangle(tri, settings, poly), ClipOutcome::Clipped);
    EXPECT_TRUE(poly.noperspectiveDivideByZero);
    bool nonFinite = false;
    for (int i = 0; i < poly.count; ++i)
        for (float value : poly.v[i].varyings) nonFinite |= !std::isfinite(value);
    EXPECT_TRUE(nonFinite);
    // Smooth varyings use the clip-space t and stay finite on the same triangle.
    settings.setAllQualifiers(Qualifier::Smooth);
    ASSERT_EQ(clipTriangle(tri, settings, poly), ClipOutcome::Clipped);
    EXPECT_FALSE(poly.noperspectiveDivideByZero);
    for (int i = 0; i < poly.count; ++i)
        for (float value : poly.v[i].varyings) EXPECT_TRUE(std::isfinite(value));
}
