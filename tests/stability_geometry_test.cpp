// Where methods fail (issue 5): fixed seeds, bounded counts; nothing may crash,
// no record or output may be NaN/Inf, and coverage must stay watertight.
// The camera sits at the origin looking down −z with up +y, so view space is
// world space exactly (lookAt's basis is ±1/0) and w_clip = −z_world.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "scene/procedural.h"
#include "study/readout.h"
#include "study/reference.h"

#include <glm/gtc/matrix_transform.hpp>

using namespace pl;

namespace {
constexpr float kPi = 3.14159265358979f;

Mesh meshOf(const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& idx, glm::vec3 cd = glm::vec3(0.8f)) {
    Mesh m = makeTriangles(pos, idx);
    m.material.Cd = cd;
    return m;
}

Scene sceneOf(std::vector<Mesh> meshes, float zNear = 0.1f, float zFar = 100.0f) {
    Scene s;
    s.meshes = std::move(meshes);
    s.camera.eyeWorld = {0, 0, 0};
    s.camera.targetWorld = {0, 0, -1};
    s.camera.upWorld = {0, 1, 0};
    s.camera.fovYRadians = kPi / 2;  // 64×64: x_window = 32 + 32·x/w
    s.camera.zNear = zNear;
    s.camera.zFar = zFar;
    Light l;
    l.positionWorld = {0, 0, 0};
    l.intensity = 200.0f;
    s.lights.push_back(l);
    return s;
}

RenderSettings frame64(int bits = 8) {
    RenderSettings s;
    s.width = s.height = 64;
    s.depthTest = false;
    s.subpixelBits = bits;
    s.threads = 1;
    return s;
}

bool finite(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// Every recorded value of a rasterized primitive and every picked fragment is finite.
void expectFiniteTrace(const Trace& t) {
    for (size_t i_ = 0; i_ < t.primitiveCount(); ++i_) {
        const PrimitiveRecord p = t.primitive(i_);
        if (p.fate != PrimitiveFate::Rasterized) continue;
        for (const ClippedVertex& v : p.v) {
            ASSERT_TRUE(finite(v.posWindow) && std::isfinite(v.invW));
            for (float x : v.varyings) ASSERT_TRUE(std::isfinite(x));
        }
    }
    for (const FragmentRecord& f : t.fragments) {
        for (float x : f.varyings) ASSERT_TRUE(std::isfinite(x));
        ASSERT_TRUE(std::isfinite(f.fragCoord.z) && std::isfinite(f.fragCoord.w));
        ASSERT_TRUE(finite(glm::vec3(f.shading.color)));
    }
}

// Fragments per pixel over the whole frame (depth test off: every fragment lands).
std::vector<int> hits(const Trace& t, int w, int h) {
    std::vector<int> n(size_t(w) * h, 0);
    for (const FragmentSummary& f : t.frameFragments) ++n[size_t(f.y) * w + f.x];
    return n;
}

}  // namespace

TEST(StabilityGeometry, CrossingTheNearPlaneAndWZero) {
    std::mt19937 rng(1234);
    std::uniform_real_distribution<float> xy(-2.0f, 2.0f), z(-3.0f, 1.0f);
    std::vector<glm::vec3> pos;
    std::vector<uint32_t> idx;
    for (int t = 0; t < 200; ++t)
        for (int k = 0; k < 3; ++k) {
            // One vertex in four exactly on the eye plane: w = −z = 0.
            pos.push_back({xy(rng), xy(rng), (t + k) % 4 == 0 ? 0.0f : z(rng)});
            idx.push_back(uint32_t(idx.size()));
        }
    Scene scene = sceneOf({meshOf(pos, idx)});
    auto r = renderModel(scene, frame64(), TraceRequest::frame(32, 32));
    ASSERT_TRUE(r);
    expectFiniteTrace(r->trace);
    EXPECT_EQ(r->trace.counts.trianglesSubmitted, 200u);
    EXPECT_EQ(r->trace.counts.nonFinite, 0u);  // w = 0 with x, y ≠ 0 is clipped, not dropped (REFERENCE.md)
}

TEST(StabilityGeometry, NonFinitePositionsAreDroppedAndSaySo) {
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::vector<glm::vec3> pos{{nan, 0, -2}, {1, 0, -2}, {0, 1, -2},   {inf, 0, -2}, {1, 0, -2},
                               {0, 1, -2},   {0, 0, -inf}, {1, 0, -2}, {0, 1, -2}};
    Scene scene = sceneOf({meshOf(pos, {0, 1, 2, 3, 4, 5, 6, 7, 8})});
    auto r = renderModel(scene, frame64(), TraceRequest::frame());
    ASSERT_TRUE(r);
    int nonFinite = 0;
    for (size_t i_ = 0; i_ < r->trace.primitiveCount(); ++i_) {
        const PrimitiveRecord p = r->trace.primitive(i_);
        nonFinite += p.fate == PrimitiveFate::NonFinite;
    }
    EXPECT_EQ(nonFinite, 3);
    EXPECT_EQ(r->trace.counts.nonFinite, 3u);
    for (uint8_t c : r->frame.coverage) EXPECT_EQ(c, 0);
}

TEST(StabilityGeometry, ClosedFansAreWatertightAtEverySubpixelPrecision) {
    std::mt19937 rng(99);
    for (int bits : {4, 8, 16}) {
        for (int fan = 0; fan < 12; ++fan) {
            // Rim of K points at radius 1.5 around (0, 0, −2), random angular steps with
            // no gap over 0.9π, so the polygon holds its centre. Window radius 1.5·16 = 24 px.
            int K = 3 + int(rng() % 22);
            std::vector<float> angle;
            float a0 = float(rng() % 1000) * 1e-3f;
            do {
                angle.clear();
                std::uniform_real_distribution<float> u(0.0f, 1.0f);
                std::vector<float> steps(K);
                float sum = 0;
                for (float& s : steps) sum += (s = 0.2f + u(rng));
                float a = a0, maxStep = 0;
                for (float s : steps) {
                    angle.push_back(a);
                    a += 2 * kPi * s / sum;
                    maxStep = std::max(maxStep, 2 * kPi * s / sum);
                }
                if (maxStep < 0.9f * kPi) break;
            } while (true);
            std::vector<glm::vec3> pos{{0, 0, -2}};
            for (float a : angle) pos.push_back({1.5f * std::cos(a), 1.5f * std::sin(a), -2});
            std::vector<uint32_t> idx;
            for (int k = 0; k < K; ++k) idx.insert(idx.end(), {0u, uint32_t(1 + k), uint32_t(1 + (k + 1) % K)});
            auto r = renderModel(sceneOf({meshOf(pos, idx)}), frame64(bits), TraceRequest::frame());
            ASSERT_TRUE(r);
            std::vector<int> n = hits(r->trace, 64, 64);
            // Inradius of the rim polygon: 24 · cos(half the widest gap).
            float maxGap = 0;
            for (int k = 0; k < K; ++k)
                maxGap = std::max(maxGap, std::fmod(angle[(k + 1) % K] - angle[k] + 4 * kPi, 2 * kPi));
            double inner = 24.0 * std::cos(maxGap / 2) - 1.0;
            for (int y = 0; y < 64; ++y)
                for (int x = 0; x < 64; ++x) {
                    int c = n[size_t(y) * 64 + x];
                    ASSERT_LE(c, 1) << "double hit at " << x << "," << y << " bits " << bits << " fan " << fan;
                    if (std::hypot(x + 0.5 - 32, y + 0.5 - 32) < inner) {
                        ASSERT_EQ(c, 1) << "hole at " << x << "," << y << " bits " << bits << " fan " << fan;
                    }
                }
        }
    }
}

TEST(StabilityGeometry, FanCrossingTheNearPlaneHasNoDoubleHit) {
    // A floor fan y = −0.5 around (0, −0.5, −1), radius 1.5: the rim reaches z = +0.5,
    // behind the eye, so the near plane (and w = 0) cut through it.
    const int K = 16;
    std::vector<glm::vec3> pos{{0, -0.5f, -1}};
    for (int k = 0; k < K; ++k) {
        float a = 2 * kPi * k / K + 0.1f;
        pos.push_back({1.5f * std::cos(a), -0.5f, -1 + 1.5f * std::sin(a)});
    }
    std::vector<uint32_t> idx;
    for (int k = 0; k < K; ++k) idx.insert(idx.end(), {0u, uint32_t(1 + (k + 1) % K), uint32_t(1 + k)});
    for (int bits : {4, 8, 16}) {
        auto r = renderModel(sceneOf({meshOf(pos, idx)}), frame64(bits), TraceRequest::frame(32, 10));
        ASSERT_TRUE(r);
        expectFiniteTrace(r->trace);
        std::vector<int> n = hits(r->trace, 64, 64);
        int covered = 0;
        for (int c : n) {
            ASSERT_LE(c, 1);
            covered += c;
        }
        EXPECT_GT(covered, 0);
    }
}

TEST(StabilityGeometry, ZeroAreaSliversHugeAndTiny) {
    std::vector<glm::vec3> pos{
        {0, 0, -2}, {1, 1, -2}, {2, 2, -2},             // collinear: zero area
        {-1, 0, -2}, {1, 0, -2}, {1, 1e-5f, -2},         // sliver 1.6e−4 px high
        {-1e6f, -1e6f, -3}, {1e6f, -1e6f, -3}, {0, 1e6f, -3},  // huge: covers the frame, clipped
        {0.1f, 0.1f, -2}, {0.1f + 1e-6f, 0.1f, -2}, {0.1f, 0.1f + 1e-6f, -2},  // tiny
    };
    Scene scene = sceneOf({meshOf(pos, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11})});
    auto r = renderModel(scene, frame64(), TraceRequest::frame(32, 32));
    ASSERT_TRUE(r);
    expectFiniteTrace(r->trace);
    EXPECT_EQ(r->trace.primitive(0).fate, PrimitiveFate::ZeroArea);
    // The huge triangle's plane is z = −3 everywhere: every pixel exactly once from it.
    std::vector<int> n(64 * 64, 0);
    for (const FragmentSummary& f : r->trace.frameFragments)
        if (r->trace.primitive(f.primitive).triangle == 2) ++n[size_t(f.y) * 64 + f.x];
    for (int c : n) ASSERT_EQ(c, 1);
}

TEST(StabilityGeometry, FarFromTheOriginErrorGrowsButStaysFinite) {
    // The checker-plane moved with its camera and light by (D, 0, D). Float positions
    // near D carry a rounding of ulp(D)/2 = 2^(⌊log2 D⌋−24): 3e−5 units at 10^3, so uv
    // (4 units per uv) moves by < 1e−5 · 256 texels from that alone; the bound 0.05 texels
    // leaves room for the transform's own rounding. At 10^7 (ulp 1 unit) only finiteness holds.
    auto base = loadScene("checker-plane");
    ASSERT_TRUE(base);
    double previous = 0;
    for (double d : {1e3, 1e5, 1e7}) {
        Scene s = *base;
        translateScene(s, glm::vec3(float(d), 0, float(d)));
        RenderSettings rs;
        rs.width = 160;
        rs.height = 120;
        study::VaryingImage img = study::readVaryings(s, rs);
        study::ReferenceImage ref = study::planeUvReference(s, rs.width, rs.height);
        double worst = 0;
        for (int y = 0; y < rs.height; ++y)
            for (int x = 0; x < rs.width; ++x) {
                if (!img.coveredAt(x, y)) continue;
                glm::vec2 uv(img.at(x, y)[10], img.at(x, y)[11]);
                ASSERT_TRUE(std::isfinite(uv.x) && std::isfinite(uv.y));
                if (ref.coveredAt(x, y)) worst = std::max(worst, 256.0 * glm::length(glm::dvec2(uv) - glm::dvec2(ref.at(x, y).x, ref.at(x, y).y)));
            }
        std::printf("far from origin: D = %g, max uv error %.4g texels\n", d, worst);
        if (d == 1e3) {
            EXPECT_LT(worst, 0.05);
        }
        EXPECT_GE(worst, previous * 0.5);  // it grows (allowing noise), never turns NaN
        previous = worst;
    }
}

TEST(StabilityGeometry, ZFightingOnsetAsNearGoesToZero) {
    // Two squares facing the eye at d = 5 (green, drawn second) and d + g = 5.01 (red,
    // drawn first), far = 100, depth test LESS, 24 bits. z_w(d) = (f+n)/(2(f−n)) − fn/((f−n)d) + ½,
    // so the two depths differ by 2^24 · f n g / ((f − n) d²) steps: one step at
    //   n* = d² (f − n) / (2^24 f g) ≈ 25 / (2^24 · 0.01) = 1.5e−4.
    // Well above n* the front always wins; well below, ties leave the back one showing.
    auto square = [](float z, glm::vec3 cd) {
        return meshOf({{-10, -10, z}, {10, -10, z}, {10, 10, z}, {-10, 10, z}}, {0, 1, 2, 0, 2, 3}, cd);
    };
    const double nStar = 25.0 / (16777216.0 * 0.01);
    std::printf("z-fighting (d = 5, gap 0.01, far 100, predicted onset n* = %.3g):\n", nStar);
    for (double n : {1e-1, 1e-2, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5, 1e-6}) {
        Scene s = sceneOf({square(-5.01f, {1, 0, 0}), square(-5.0f, {0, 1, 0})}, float(n), 100.0f);
        RenderSettings rs = frame64();
        rs.depthTest = true;
        auto r = renderModel(s, rs, TraceRequest::off());
        ASSERT_TRUE(r);
        int wrong = 0;
        for (int p = 0; p < 64 * 64; ++p) wrong += r->frame.rgba8[p * 4 + 0] > r->frame.rgba8[p * 4 + 1];
        double fraction = wrong / 4096.0;
        std::printf("  near %-8g back surface shows on %5.1f%% of pixels\n", n, 100 * fraction);
        if (n >= 10 * nStar) {
            EXPECT_EQ(wrong, 0) << n;
        }
        if (n <= nStar / 10) {
            EXPECT_GT(fraction, 0.5) << n;
        }
    }
}
