// The frame runs stages 4–7 on eight fragments at once (core/model/lanes.h);
// the picked pixel's trace runs them one at a time. The two must agree to the
// bit, or the inspector would explain a colour the frame does not show. Each
// test feeds both the same random inputs, edge cases included, and compares
// the bits. The coverage run of stage 4 is held to the definition it replaces:
// every pixel of the bounds tested against the three edge functions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <set>

#include "model/shading.h"
#include "model/stage4_raster.h"
#include "model/stage5_interpolate.h"
#include "model/stage6_fragment.h"
#include "model/stage7_output.h"

using namespace pl;

namespace {

// The bits of x; every NaN counts as one value. Which NaN an operation on two
// NaNs returns depends on operand order, which the compiler may swap for + and ×
// (GL gives NaN payloads no meaning; unorm8 turns every NaN into 0).
uint32_t bits(float x) {
    if (std::isnan(x)) return 0x7FC00000u;
    uint32_t b;
    std::memcpy(&b, &x, 4);
    return b;
}

// Awkward values mixed into the random ones: zero, −0, tiny, huge, NaN.
float awkward(std::mt19937& rng, float usual) {
    static const float special[] = {0.0f, -0.0f, 1e-30f, -1e-30f, 1e30f, NAN, 1.0f, -1.0f};
    return rng() % 8 == 0 ? special[rng() % 8] : usual;
}

}  // namespace

TEST(Lanes, CoverageRunIsEveryPixelInsideTheThreeEdges) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> coord(-8.0f, 72.0f);
    RenderSettings settings;
    settings.width = settings.height = 64;
    int covered = 0;
    for (int t = 0; t < 3000; ++t) {
        std::array<glm::vec3, 3> win;
        for (auto& p : win) p = {coord(rng), coord(rng), 0.5f};
        // Some triangles with vertices on pixel centres and shared x or y, where ties decide.
        if (t % 3 == 0)
            for (auto& p : win) p = {std::floor(p.x) + 0.5f, std::floor(p.y) + 0.5f, 0.5f};
        if (t % 7 == 0) win[1].y = win[0].y;
        TriangleSetup s = setupTriangle(win, settings);
        if (s.fate != PrimitiveFate::Rasterized) continue;
        std::set<std::pair<int, int>> expected, got;
        const int64_t step = int64_t(1) << s.subpixelBits;
        for (int y = s.yMin; y <= s.yMax; ++y)
            for (int x = s.xMin; x <= s.xMax; ++x) {
                bool inside = true;
                for (int k = 0; k < 3; ++k) {
                    const auto& a = s.snapped[s.ccw[k]];
                    const auto& b = s.snapped[s.ccw[(k + 1) % 3]];
                    int64_t e = (b[0] - a[0]) * (y * step - a[1]) - (b[1] - a[1]) * (x * step - a[0]);
                    inside &= e + s.edgeBias[k] > 0;
                }
                if (inside) expected.insert({x, y});
            }
        // Through 16×16 tiles, as the engine (with 64×64) visits them.
        for (int ty = 0; ty < 64; ty += 16)
            for (int tx = 0; tx < 64; tx += 16)
                rasterizeTriangle(s, PixelRect{tx, ty, tx + 15, ty + 15}, [&](int x, int y) {
                    EXPECT_TRUE(got.insert({x, y}).second) << "pixel visited twice";
                });
        ASSERT_EQ(got, expected) << "triangle " << t;
        // The engine drops a triangle for which coversAnyPixel is false.
        ASSERT_EQ(coversAnyPixel(s), !expected.empty()) << "triangle " << t;
        covered += int(got.size());
    }
    EXPECT_GT(covered, 100000);  // the cases are not all empty
}

// The runs rasterizeTriangleSpans hands out, over the whole 64-pixel-wide
// frame (rows wider than the narrow span, where each run's ends are divided
// for): each is a row's covered pixels, all of them, from the three edge
// functions at every centre, and nothing next to a run is covered.
TEST(Lanes, CoverageSpansAreEachRowsCoveredPixels) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> coord(-8.0f, 72.0f);
    RenderSettings settings;
    settings.width = settings.height = 64;
    int spans = 0;
    for (int t = 0; t < 2000; ++t) {
        std::array<glm::vec3, 3> win;
        for (auto& p : win) p = {coord(rng), coord(rng), 0.5f};
        if (t % 3 == 0)
            for (auto& p : win) p = {std::floor(p.x) + 0.5f, std::floor(p.y) + 0.5f, 0.5f};
        if (t % 5 == 0) win[2].x = win[1].x;  // a vertical edge: stepX = 0
        TriangleSetup s = setupTriangle(win, settings);
        if (s.fate != PrimitiveFate::Rasterized) continue;
        const int64_t step = int64_t(1) << s.subpixelBits;
        auto inside = [&](int x, int y) {
            bool in = true;
            for (int k = 0; k < 3; ++k) {
                const auto& a = s.snapped[s.ccw[k]];
                const auto& b = s.snapped[s.ccw[(k + 1) % 3]];
                int64_t e = (b[0] - a[0]) * (y * step - a[1]) - (b[1] - a[1]) * (x * step - a[0]);
                in &= e + s.edgeBias[k] > 0;
            }
            return in;
        };
        std::set<std::pair<int, int>> expected, got;
        for (int y = 0; y < 64; ++y)
            for (int x = 0; x < 64; ++x)
                if (inside(x, y)) expected.insert({x, y});
        int lastRow = -1;
        rasterizeTriangleSpans(s, PixelRect{0, 0, 63, 63}, [&](int y, int xBegin, int xEnd) {
            ASSERT_LE(xBegin, xEnd);
            EXPECT_GT(y, lastRow) << "one run a row, rows bottom to top";
            lastRow = y;
            EXPECT_FALSE(xBegin > 0 && inside(xBegin - 1, y)) << "the run starts later than its row's first pixel";
            EXPECT_FALSE(xEnd < 63 && inside(xEnd + 1, y)) << "the run ends before its row's last pixel";
            for (int x = xBegin; x <= xEnd; ++x) got.insert({x, y});
            ++spans;
        });
        ASSERT_EQ(got, expected) << "triangle " << t;
    }
    EXPECT_GT(spans, 10000);  // the cases are not all empty
}

// Triangles smaller than a pixel, most of them between pixel centres: whether
// one covers a centre, from the edge functions at the few centres near it.
TEST(Lanes, CoversAnyPixelOnlyWhenACentreIsInside) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> corner(4.0f, 12.0f), offset(-0.9f, 0.9f);
    RenderSettings settings;
    settings.width = settings.height = 16;
    settings.cull = CullMode::None;
    int coveringOne = 0, coveringNone = 0;
    for (int t = 0; t < 20000; ++t) {
        const float x = corner(rng), y = corner(rng);
        std::array<glm::vec3, 3> win{glm::vec3(x, y, 0.5f), glm::vec3(x + offset(rng), y + offset(rng), 0.5f),
                                     glm::vec3(x + offset(rng), y + offset(rng), 0.5f)};
        TriangleSetup s = setupTriangle(win, settings);
        if (s.fate != PrimitiveFate::Rasterized) continue;
        const int64_t step = int64_t(1) << s.subpixelBits;
        bool any = false;
        for (int py = 0; py < 16; ++py)
            for (int px = 0; px < 16; ++px) {
                bool inside = true;
                for (int k = 0; k < 3; ++k) {
                    const auto& a = s.snapped[s.ccw[k]];
                    const auto& b = s.snapped[s.ccw[(k + 1) % 3]];
                    int64_t e = (b[0] - a[0]) * (py * step - a[1]) - (b[1] - a[1]) * (px * step - a[0]);
                    inside &= e + s.edgeBias[k] > 0;
                }
                any |= inside;
            }
        ASSERT_EQ(coversAnyPixel(s), any) << "triangle " << t;
        (any ? coveringOne : coveringNone) += 1;
    }
    EXPECT_GT(coveringOne, 1000);   // both answers occur
    EXPECT_GT(coveringNone, 1000);
}

TEST(Lanes, Conversions) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> value(-0.5f, 1.5f);
    for (int round = 0; round < 4000; ++round) {
        FloatLanes c;
        for (int i = 0; i < kLanes; ++i) c[i] = awkward(rng, value(rng));
        // Exact halves of the unorm8 and depth24 grids, where rounding to even decides.
        if (round % 5 == 0) c[0] = 127.5f / 255.0f, c[1] = 0.5f, c[2] = 1.0f - 1e-7f, c[3] = INFINITY;
        IntLanes unorm = unorm8Lanes(c), depth = depth24Lanes(c);
        for (int i = 0; i < kLanes; ++i) {
            EXPECT_EQ(unorm[i], unorm8FromFloat(c[i])) << c[i];
            EXPECT_EQ(uint32_t(depth[i]), depth24FromWindowZ(c[i])) << c[i];
        }
    }
}

TEST(Lanes, FragmentShaderMatchesOneFragmentAtATime) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-2.0f, 2.0f);
    const Brdf brdfs[] = {Brdf::Lambert, Brdf::Phong, Brdf::BlinnPhong, Brdf::BlinnPhongNotes};
    int lit = 0;
    for (int round = 0; round < 3000; ++round) {
        FrameUniforms frame;
        frame.brdf = brdfs[round % 4];
        frame.lightCount = 1 + round % 3;
        frame.eyeWorld = {u(rng), u(rng), 3.0f};
        frame.ambient = glm::vec3(0.03f);
        for (int l = 0; l < frame.lightCount; ++l) {
            frame.lightPositionWorld[l] = {u(rng), u(rng), u(rng) + 1.0f};
            frame.lightPhi[l] = glm::vec3(10.0f * (l + 1));
        }
        Material material;
        material.alpha = round % 11 == 0 ? 0.0f : (round % 13 == 0 ? 1e4f : 8.0f);
        material.checkerCount = round % 2 ? 8.0f : 0.0f;
        RenderSettings settings;
        settings.shadingRate = round % 9 == 0 ? ShadingRate::PerVertex : ShadingRate::PerFragment;

        VaryingLanes in;
        std::array<VaryingValues, kLanes> one;
        for (int i = 0; i < kLanes; ++i)
            for (int k = 0; k < kVaryingFloats; ++k) {
                float x = k >= 6 && k < 10 ? std::abs(u(rng)) : u(rng);  // colours ≥ 0
                // A zero normal (between opposite ones) or a point on the eye, now and then.
                if (round % 17 == 0 && k >= 3 && k < 6) x = 0.0f;
                one[i][k] = in[k][i] = awkward(rng, x);
            }
        Vec3<FloatLanes> radiance;
        runFragmentShaderLanes(in, frame, material, settings, radiance);
        // With some lanes not wanted (past a triangle's last pixel, or failed the
        // depth test), the wanted ones come out the same.
        FloatMask wanted{};
        for (int i = 0; i < kLanes; ++i) wanted[i] = (round >> (i % 4)) % 3 == 0 ? 0 : -1;
        Vec3<FloatLanes> some;
        runFragmentShaderLanes(in, frame, material, settings, some, wanted);
        for (int i = 0; i < kLanes; ++i) {
            if (!wanted[i]) continue;
            ASSERT_EQ(bits(some.x[i]), bits(radiance.x[i])) << "round " << round << " lane " << i;
            ASSERT_EQ(bits(some.y[i]), bits(radiance.y[i]));
            ASSERT_EQ(bits(some.z[i]), bits(radiance.z[i]));
        }
        for (int i = 0; i < kLanes; ++i) {
            ShadingRecord record;
            std::array<LightTermRecord, kMaxLights> lights;
            glm::vec4 expected = runFragmentShader(one[i], frame, material, settings, &record, lights.data());
            ASSERT_EQ(bits(radiance.x[i]), bits(expected.r)) << "round " << round << " lane " << i;
            ASSERT_EQ(bits(radiance.y[i]), bits(expected.g));
            ASSERT_EQ(bits(radiance.z[i]), bits(expected.b));
            lit += expected.r > frame.ambient.r;
        }
    }
    EXPECT_GT(lit, 1000);  // the lights do reach many of the points
}

TEST(Lanes, InterpolationMatchesOneFragmentAtATime) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> coord(0.0f, 48.0f), w(0.2f, 5.0f), value(-3.0f, 3.0f);
    const Qualifier qualifiers[] = {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat};
    for (int t = 0; t < 600; ++t) {
        RenderSettings settings;
        settings.width = settings.height = 48;
        settings.interpolation = t % 3 == 0 ? InterpolationMethod::Affine
                                 : t % 3 == 1 ? InterpolationMethod::PerspectiveCorrect
                                              : InterpolationMethod::SpanSubdivided;
        settings.spanLength = 1 + t % 9;
        settings.precision = t % 4 == 0 ? Precision::Float : Precision::Double;
        settings.provoking = t % 2 ? ProvokingVertex::First : ProvokingVertex::Last;
        for (int q = 0; q < kVaryingCount; ++q) settings.qualifiers[q] = qualifiers[(t + q) % 3];
        if (t % 5 == 0) settings.depthRangeNear = 0.9f, settings.depthRangeFar = 0.1f;
        std::array<ClippedVertex, 3> v;
        std::array<glm::vec3, 3> win;
        for (int i = 0; i < 3; ++i) {
            win[i] = {coord(rng), coord(rng), value(rng) / 2.0f};
            v[i].posWindow = win[i];
            v[i].invW = 1.0f / w(rng);
            for (float& x : v[i].varyings) x = value(rng);
        }
        TriangleSetup setup = setupTriangle(win, settings);
        if (setup.fate != PrimitiveFate::Rasterized) continue;
        // Pixels of the bounds in order, eight at a time (the last group partly filled).
        std::vector<std::pair<int, int>> pixels;
        rasterizeTriangle(setup, [&](int x, int y) { pixels.push_back({x, y}); });
        for (size_t first = 0; first < pixels.size(); first += kLanes) {
            FragmentLanes f;
            f.count = int(std::min<size_t>(kLanes, pixels.size() - first));
            for (int i = 0; i < f.count; ++i) f.x[i] = pixels[first + i].first, f.y[i] = pixels[first + i].second;
            // The frame keeps only what interpolation reads of each vertex.
            const TriangleVertices compact = interpolationVertices(v);
            interpolateDepthLanes(setup, f);
            interpolateVaryingsLanes(compact, setup, settings, kAllVaryings, f);
            for (int i = 0; i < f.count; ++i) {
                InterpolatedFragment one = interpolateFragment(v, setup, f.x[i], f.y[i], settings);
                ASSERT_EQ(bits(f.zWindow[i]), bits(one.zWindow)) << "triangle " << t;
                ASSERT_EQ(bits(windowDepthAt(setup, f.x[i], f.y[i])), bits(one.zWindow));
                for (int k = 0; k < kVaryingFloats; ++k)
                    ASSERT_EQ(bits(f.varyings[k][i]), bits(one.varyings[k])) << "triangle " << t << " component " << k;
            }
            // uv alone (the texture's quad pixels, stage6_texture.cpp), at these pixels and at
            // their quad neighbours on the other row, often outside the triangle (helper pixels),
            // with this triangle's settings and with the defaults (double, perspective-correct,
            // smooth uv: interpolateVec2Lanes' own four-lane path).
            const int uv = kVaryingOffset[int(Varying::Uv)];
            RenderSettings defaults = settings;
            defaults.precision = Precision::Double;
            defaults.interpolation = InterpolationMethod::PerspectiveCorrect;
            defaults.qualifiers[int(Varying::Uv)] = Qualifier::Smooth;
            for (const int dy : {0, 1, 2, 3}) {
                const RenderSettings& s = dy < 2 ? defaults : settings;
                const IntLanes y = dy % 2 ? f.y ^ 1 : f.y;
                FragmentLanes scratch;
                scratch.count = kLanes;
                FloatLanes u, w;
                interpolateVec2Lanes(compact, setup, s, uv, f.x, y, u, w, scratch);
                for (int i = 0; i < kLanes; ++i) {
                    InterpolatedFragment one = interpolateFragment(v, setup, f.x[i], y[i], s);
                    ASSERT_EQ(bits(u[i]), bits(one.varyings[uv])) << "triangle " << t << " lane " << i;
                    ASSERT_EQ(bits(w[i]), bits(one.varyings[uv + 1])) << "triangle " << t << " lane " << i;
                }
            }
        }
    }
}
