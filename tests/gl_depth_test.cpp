// The model's 24-bit depth against llvmpipe's, fragment by fragment, on random
// clip-space triangles drawn raw (core/gl/gl_raw_draw.h): stages 2–5 and 7 of
// the model (clip, divide + viewport, setup with llvmpipe's depth plane, its
// evaluation at the pixel, the conversion to 24 bits) must give the depth
// buffer's value bit for bit — GL_LESS then gives the same verdict everywhere.
// Clipped triangles (beyond the frame, the near and far planes, behind the eye)
// and culling are included. Each draw holds several overlapping triangles; with GL_LESS from a buffer
// cleared to 1.0 the buffer ends with the least depth of each pixel's
// fragments whatever their order, which is what the model side computes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "framebuffer_formats.h"
#include "gl/gl_raw_draw.h"
#include "model/stage2_clip.h"
#include "model/stage3_viewport.h"
#include "model/stage4_raster.h"
#include "model/stage5_interpolate.h"
#include "scene/builtin_scenes.h"
#include "shared_gl_engine.h"

using namespace pl;

namespace {

// The least 24-bit depth of the model's fragments at each pixel (kDepth24Max
// where none), and how many fragments there were.
struct ModelDepth {
    std::vector<uint32_t> depth24;
    std::vector<int> fragments;
};

void drawModel(const std::array<glm::vec4, 3>& posClip, const RenderSettings& settings, ModelDepth& out) {
    std::array<ClippedVertex, 3> source;
    for (int i = 0; i < 3; ++i) source[i] = sourceVertexOf(posClip[i], VaryingValues{}, i);
    ClippedPolygon polygon;
    const ClipOutcome outcome = clipTriangle(source, settings, polygon);
    if (outcome == ClipOutcome::Outside || outcome == ClipOutcome::NonFinite) return;
    const Viewport viewport = makeViewport(settings);
    for (int i = 0; i < polygon.count; ++i)
        if (!placeInWindow(polygon.v[i], viewport)) return;
    for (int k = 0; k + 2 < polygon.count; ++k) {
        const std::array<int, 3> c =
            outcome == ClipOutcome::Inside ? std::array<int, 3>{0, 1, 2} : fanTriangle(k, settings.provoking);
        const TriangleSetup setup =
            setupTriangle({polygon.v[c[0]].posWindow, polygon.v[c[1]].posWindow, polygon.v[c[2]].posWindow}, settings);
        rasterizeTriangle(setup, [&](int x, int y) {
            const size_t p = size_t(y) * settings.width + x;
            out.depth24[p] = std::min(out.depth24[p], depth24FromWindowZ(windowDepthAt(setup, x, y)));
            ++out.fragments[p];
        });
    }
}

struct Config {
    const char* name;
    int width, height;
    float extent;  // triangle size, in NDC units (the frame is 2 across)
    float depthNear, depthFar;
    ProvokingVertex provoking;
    bool nearlyCoplanar;  // each draw: layers of one plane 1e-4 apart in clip z
    CullMode cull = CullMode::None;
    bool behindEye = false;  // every fourth triangle has a vertex with w < 0
};

// Fragments compared and mismatched, over every draw of a configuration.
struct Tally {
    long long fragments = 0, mismatches = 0, coverageDiffers = 0;
    int worstSteps = 0;
};

Tally run(GlRawDrawer& drawer, const Config& cfg, int draws, int trianglesPerDraw, uint32_t seed) {
    RenderSettings settings;
    settings.width = cfg.width;
    settings.height = cfg.height;
    settings.depthRangeNear = cfg.depthNear;
    settings.depthRangeFar = cfg.depthFar;
    settings.provoking = cfg.provoking;
    settings.cull = cfg.cull;
    RawDrawOptions options;
    options.cull = cfg.cull;
    options.width = cfg.width;
    options.height = cfg.height;
    options.depthTest = true;
    options.depthRangeNear = cfg.depthNear;
    options.depthRangeFar = cfg.depthFar;
    options.provoking = cfg.provoking;
    std::mt19937 rng(seed);
    // Centres beyond the frame and z beyond [−w, w], so triangles are clipped too.
    std::uniform_real_distribution<float> centre(-1.2f, 1.2f), offset(-1.0f, 1.0f), z(-1.15f, 1.15f), w(0.3f, 2.0f);
    Tally tally;
    for (int d = 0; d < draws; ++d) {
        RawTriangles tris;
        ModelDepth model{std::vector<uint32_t>(size_t(cfg.width) * cfg.height, kDepth24Max),
                         std::vector<int>(size_t(cfg.width) * cfg.height, 0)};
        for (int t = 0; t < trianglesPerDraw; ++t) {
            std::array<glm::vec4, 3> p;
            const float cx = centre(rng), cy = centre(rng);
            if (cfg.nearlyCoplanar) {
                // The same triangle, shifted 1e-4 in clip z per layer (w = 1): the
                // layers' depths are a few 24-bit steps apart.
                static std::array<glm::vec4, 3> base;
                if (t == 0)
                    for (glm::vec4& v : base) v = {cx + cfg.extent * offset(rng), cy + cfg.extent * offset(rng), 0.8f * z(rng), 1.0f};
                for (int i = 0; i < 3; ++i) p[i] = base[i] + glm::vec4(0.0f, 0.0f, 1e-4f * float(t), 0.0f);
            } else {
                for (glm::vec4& v : p) {
                    const float vw = w(rng);
                    v = {(cx + cfg.extent * offset(rng)) * vw, (cy + cfg.extent * offset(rng)) * vw, z(rng) * vw, vw};
                }
                if (cfg.behindEye && t % 4 == 0) p[1].w = -p[1].w;
            }
            tris.posClip.insert(tris.posClip.end(), p.begin(), p.end());
            drawModel(p, settings, model);
        }
        auto image = drawer.draw(tris, options);
        EXPECT_TRUE(image) << image.error().message();
        if (!image) return tally;
        for (size_t i = 0; i < model.depth24.size(); ++i) {
            // The stencil counts only fragments that passed the depth test: not
            // one at depth 1.0 (2^24 − 1 is not less than the cleared buffer).
            const bool modelPassed = model.fragments[i] > 0 && model.depth24[i] < kDepth24Max;
            if ((image->fragments[i] > 0) != modelPassed) ++tally.coverageDiffers;
            if (image->fragments[i] == 0 || model.fragments[i] == 0) continue;
            ++tally.fragments;
            const int steps = std::abs(int(image->depth24[i]) - int(model.depth24[i]));
            tally.mismatches += steps != 0;
            tally.worstSteps = std::max(tally.worstSteps, steps);
        }
    }
    return tally;
}

}  // namespace

TEST(DepthAgainstGl, EveryFragmentOfRandomTrianglesIsBitExact) {
    auto drawer = GlRawDrawer::createHeadless();
    if (!drawer) GTEST_SKIP() << drawer.error().message();
    const Config configs[] = {
        {"large, last vertex", 320, 240, 1.0f, 0.0f, 1.0f, ProvokingVertex::Last, false},
        {"large, first vertex", 320, 240, 1.0f, 0.0f, 1.0f, ProvokingVertex::First, false},
        {"small, far from the origin of a 2048 frame", 2048, 2048, 0.01f, 0.0f, 1.0f, ProvokingVertex::Last, false},
        {"odd frame 641x479", 641, 479, 0.6f, 0.0f, 1.0f, ProvokingVertex::Last, false},
        {"depth range 0.9..0.1", 320, 240, 0.5f, 0.9f, 0.1f, ProvokingVertex::Last, false},
        {"depth range 0.2..0.6, first vertex", 320, 240, 0.5f, 0.2f, 0.6f, ProvokingVertex::First, false},
        {"nearly coplanar layers 1e-4 apart", 320, 240, 0.8f, 0.0f, 1.0f, ProvokingVertex::Last, true},
        {"back faces culled, vertices behind the eye", 320, 240, 1.0f, 0.0f, 1.0f, ProvokingVertex::Last, false,
         CullMode::Back, true},
        {"front faces culled, first vertex, behind the eye", 320, 240, 1.0f, 0.0f, 1.0f, ProvokingVertex::First,
         false, CullMode::Front, true},
    };
    uint32_t seed = 20261215;
    for (const Config& cfg : configs) {
        const bool big = cfg.width > 1000;
        const Tally t = run(**drawer, cfg, big ? 3 : 25, big ? 1500 : 8, seed++);
        std::printf("%s: %lld fragments, %lld depth24 mismatches (worst %d steps), %lld pixels of differing coverage\n",
                    cfg.name, t.fragments, t.mismatches, t.worstSteps, t.coverageDiffers);
        EXPECT_GT(t.fragments, 10000) << cfg.name;
        EXPECT_EQ(t.mismatches, 0) << cfg.name << ": worst " << t.worstSteps << " steps";
        EXPECT_EQ(t.coverageDiffers, 0) << cfg.name;
    }
}

// gl_FragCoord.z as the fragment shader sees it (the GL probe records it) and
// the depth each fragment brings to the test, for every fragment at a grid of
// pixels: the model's trace and GL's, bit for bit. Occluded fragments count too.
TEST(DepthAgainstGl, FragCoordZOfEveryProbedFragmentIsBitExact) {
    GlEngine* gl = testing_support::sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    int fragments = 0;
    for (const char* id : {"sphere", "cube", "depth-stress"}) {
        auto scene = loadScene(id);
        ASSERT_TRUE(scene.ok()) << scene.error().message();
        RenderSettings settings;
        for (int gy = 1; gy < 8; ++gy)
            for (int gx = 1; gx < 8; ++gx) {
                const int x = settings.width * gx / 8, y = settings.height * gy / 8;
                auto m = renderModel(*scene, settings, TraceRequest::pixel(x, y));
                auto g = gl->render(*scene, settings, TraceRequest::pixel(x, y));
                ASSERT_TRUE(m.ok() && g.ok());
                const auto fm = m->trace.fragmentsAt(x, y), fg = g->trace.fragmentsAt(x, y);
                ASSERT_EQ(fm.size(), fg.size()) << id << " at " << x << "," << y;
                for (size_t i = 0; i < fm.size(); ++i, ++fragments) {
                    EXPECT_EQ(fm[i]->fragCoord.z, fg[i]->fragCoord.z) << id << " at " << x << "," << y;
                    EXPECT_EQ(fm[i]->depth24, fg[i]->depth24) << id << " at " << x << "," << y;
                    EXPECT_EQ(fm[i]->depthTest, fg[i]->depthTest) << id << " at " << x << "," << y;
                }
            }
    }
    std::printf("%d probed fragments\n", fragments);
    EXPECT_GT(fragments, 60);  // 82 when written: the scenes cover about a third of the grid
}

// Slivers whose three vertices are collinear in float but not once snapped to
// the 1/256 grid: (0, 0), (d/512) and (2d/512) from a pixel centre. Their float
// area is exactly 0, so llvmpipe's plane is NaN; they still cover the pixel
// centre at their first vertex (measured with the depth test off), and that
// fragment fails GL_LESS even against the cleared buffer (its min(z, 1) gives
// 1). The model must cover the same pixels and reject the same fragments.
TEST(DepthAgainstGl, SliversWithZeroFloatAreaFailTheDepthTestAsOnLlvmpipe) {
    auto drawer = GlRawDrawer::createHeadless();
    if (!drawer) GTEST_SKIP() << drawer.error().message();
    RenderSettings settings;
    settings.width = settings.height = 64;
    const Viewport viewport = makeViewport(settings);
    const int directions[][2] = {{3, 1}, {1, 3}, {-3, 1}, {3, -1}, {-1, -3}, {5, 1}, {1, 5}, {-5, 3}};
    const int orders[][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    int nanPlanes = 0, modelFragments = 0;
    for (const auto& d : directions)
        for (const auto& order : orders)
            for (float z : {0.3f, 0.7f}) {
                const glm::vec3 corner[3] = {{20.5f, 30.5f, z},
                                             {20.5f + d[0] / 512.0f, 30.5f + d[1] / 512.0f, z + 0.1f},
                                             {20.5f + 2 * d[0] / 512.0f, 30.5f + 2 * d[1] / 512.0f, z + 0.2f}};
                RawTriangles tris;
                std::array<glm::vec3, 3> posWindow;
                for (int i = 0; i < 3; ++i) {
                    const glm::vec3& c = corner[order[i]];
                    tris.posClip.push_back(windowToClip(c.x, c.y, 64, 64, 2.0f * c.z - 1.0f));
                    posWindow[i] = windowFromClip(tris.posClip.back(), viewport).posWindow;
                }
                const TriangleSetup setup = setupTriangle(posWindow, settings);
                nanPlanes += std::isnan(setup.depthPlane.dzdx);
                std::vector<int> covered(64 * 64, 0), passes(64 * 64, 0);
                rasterizeTriangle(setup, [&](int x, int y) {
                    ++covered[size_t(y) * 64 + x];
                    passes[size_t(y) * 64 + x] += depth24FromWindowZ(windowDepthAt(setup, x, y)) < kDepth24Max;
                    ++modelFragments;
                });
                RawDrawOptions options;
                options.width = options.height = 64;
                for (bool depthTest : {false, true}) {
                    options.depthTest = depthTest;
                    auto image = (*drawer)->draw(tris, options);
                    ASSERT_TRUE(image) << image.error().message();
                    for (size_t p = 0; p < covered.size(); ++p)
                        ASSERT_EQ(int(image->fragments[p]), depthTest ? passes[p] : covered[p])
                            << "direction " << d[0] << "," << d[1] << ", depth test " << depthTest;
                }
            }
    EXPECT_EQ(nanPlanes, 96);  // every one is such a sliver
    EXPECT_GT(modelFragments, 0);
}
