// The model's stages 2–4 (clip, divide + viewport, setup and coverage) against
// llvmpipe on the same clip-space triangles: every pixel covered by one must be
// covered by the other. Random triangles (fixed seed) with w in [0.3, 2] and
// vertices beyond the view, behind the near plane and behind the eye, so the
// clipper and its fans are exercised too, not only the fill rule.
#include <gtest/gtest.h>

#include <random>

#include "gl/gl_raw_draw.h"
#include "model/stage2_clip.h"
#include "model/stage3_viewport.h"
#include "model/stage4_raster.h"

using namespace pl;

namespace {

// Coverage count per pixel from the model's stages, as model_engine.cpp runs them.
std::vector<int> modelCoverage(const std::array<glm::vec4, 3>& posClip, const RenderSettings& settings) {
    std::vector<int> count(size_t(settings.width) * settings.height, 0);
    std::array<ClippedVertex, 3> source;
    for (int i = 0; i < 3; ++i) source[i] = sourceVertexOf(posClip[i], VaryingValues{}, i);
    ClippedPolygon polygon;
    ClipOutcome outcome = clipTriangle(source, settings, polygon);
    if (outcome == ClipOutcome::Outside || outcome == ClipOutcome::NonFinite) return count;
    Viewport viewport = makeViewport(settings);
    for (int i = 0; i < polygon.count; ++i) placeInWindow(polygon.v[i], viewport);
    for (int k = 0; k + 2 < polygon.count; ++k) {
        std::array<int, 3> c = outcome == ClipOutcome::Inside ? std::array<int, 3>{0, 1, 2}
                                                              : fanTriangle(k, settings.provoking);
        TriangleSetup setup =
            setupTriangle({polygon.v[c[0]].posWindow, polygon.v[c[1]].posWindow, polygon.v[c[2]].posWindow}, settings);
        rasterizeTriangle(setup, [&](int x, int y) { ++count[size_t(y) * settings.width + x]; });
    }
    return count;
}

}  // namespace

TEST(ModelRasterAgainstGl, RandomTrianglesIncludingClippedOnes) {
    auto drawer = GlRawDrawer::createHeadless();
    if (!drawer) GTEST_SKIP() << drawer.error().message();
    RenderSettings settings;
    settings.width = 64;
    settings.height = 48;
    RawDrawOptions options;
    options.width = settings.width;
    options.height = settings.height;
    std::mt19937 rng(20261214);
    std::uniform_real_distribution<float> xy(-1.6f, 1.6f), z(-1.5f, 1.5f), w(0.3f, 2.0f);
    int clipped = 0, mismatchedTriangles = 0, covered = 0;
    for (int t = 0; t < 300; ++t) {
        std::array<glm::vec4, 3> p;
        for (glm::vec4& v : p) {
            float vw = w(rng);
            v = glm::vec4(xy(rng) * vw, xy(rng) * vw, z(rng) * vw, vw);
        }
        // Every tenth triangle has a vertex behind the eye (w < 0).
        if (t % 10 == 0) p[1].w = -p[1].w;
        ClippedPolygon probe;
        std::array<ClippedVertex, 3> src;
        for (int i = 0; i < 3; ++i) src[i].posClip = p[i];
        clipped += clipTriangle(src, settings, probe) == ClipOutcome::Clipped;

        RawTriangles tris;
        tris.posClip.assign(p.begin(), p.end());
        auto image = (*drawer)->draw(tris, options);
        ASSERT_TRUE(image) << image.error().message();
        std::vector<int> model = modelCoverage(p, settings);
        int differ = 0;
        for (int y = 0; y < settings.height; ++y)
            for (int x = 0; x < settings.width; ++x) {
                int gl = image->fragmentCount(x, y), m = model[size_t(y) * settings.width + x];
                differ += gl != m;
                covered += m;
            }
        if (differ) ++mismatchedTriangles;
        EXPECT_EQ(differ, 0) << "triangle " << t << ": " << differ << " pixels differ";
    }
    std::printf("300 random triangles (%d clipped), %d covered pixels, %d triangles differ\n", clipped, covered,
                mismatchedTriangles);
    EXPECT_GT(clipped, 100);
    EXPECT_GT(covered, 10000);
}
