// renderModelPixel (the front end's one-pixel runs, issue 13) against the whole
// frame's Pixel trace, on every built-in scene and lesson: the same primitive,
// fragment, light-term and texture records bit for bit, the same vertex-record
// numbering, and the same colour at the pixel. The frame's trace is the reference:
// it runs every stage for every triangle; the pixel run skips most of them.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "data_paths.h"
#include "lesson/lesson.h"
#include "model/model_engine.h"
#include "model/pixel_candidates.h"
#include "model/stage1_vertex.h"
#include "scene/builtin_scenes.h"
#include "trace_records_equal.h"

using namespace pl;

namespace {

using test::same;
using test::sameVertex;

struct Seen {
    int fragments = 0, clippedPrimitives = 0, losers = 0, textured = 0;
};

void expectSameRecords(const Scene& scene, const RenderSettings& s, int x, int y, const std::string& what, Seen& seen) {
    auto full = renderModel(scene, s, TraceRequest::pixel(x, y));
    auto only = renderModelPixel(scene, s, x, y);
    ASSERT_TRUE(full.ok() && only.ok()) << what;
    const Trace &a = full->trace, &b = only->trace;
    const std::string at = what + " at " + std::to_string(x) + "," + std::to_string(y);
    EXPECT_EQ(b.vertexCount(), 0u) << at;
    EXPECT_EQ(a.meshVertexBase, b.meshVertexBase) << at;
    EXPECT_EQ(a.notes, b.notes) << at;
    ASSERT_EQ(a.primitiveCount(), b.primitiveCount()) << at;
    for (size_t p = 0; p < a.primitiveCount(); ++p) {
        const PrimitiveRecord f = a.primitive(p), g = b.primitive(p);
        EXPECT_TRUE(test::samePrimitiveFields(f, g)) << at << " primitive " << p;
        for (int k = 0; k < 3; ++k) EXPECT_TRUE(sameVertex(f.v[k], g.v[k])) << at << " primitive " << p << " v" << k;
        seen.clippedPrimitives += f.clipPlanesCrossed != 0;
    }
    ASSERT_EQ(a.fragments.size(), b.fragments.size()) << at;
    for (size_t i = 0; i < a.fragments.size(); ++i) {
        const FragmentRecord &f = a.fragments[i], &g = b.fragments[i];
        EXPECT_TRUE(f.primitive == g.primitive && f.x == g.x && f.y == g.y && same(f.fragCoord, g.fragCoord) &&
                    same(f.baryScreen, g.baryScreen) && same(f.baryPerspective, g.baryPerspective) &&
                    same(f.varyings, g.varyings) && f.depth24 == g.depth24 && f.depth24Before == g.depth24Before &&
                    f.depthTest == g.depthTest && f.rgba8 == g.rgba8)
            << at << " fragment " << i;
        const ShadingRecord &sf = f.shading, &sg = g.shading;
        EXPECT_TRUE(same(sf.positionWorld, sg.positionWorld) && same(sf.normal, sg.normal) && same(sf.view, sg.view) &&
                    same(sf.albedo, sg.albedo) && same(sf.ambient, sg.ambient) && sf.lightCount == sg.lightCount &&
                    same(sf.color, sg.color) && same(sf.emissive, sg.emissive) && same(sf.exposure, sg.exposure))
            << at << " fragment " << i << " shading";
        for (uint32_t l = 0; l < sf.lightCount && sf.lightBegin + l < a.lightTerms.size() &&
                             sg.lightBegin + l < b.lightTerms.size();
             ++l)
            EXPECT_TRUE(same(a.lightTerms[sf.lightBegin + l], b.lightTerms[sg.lightBegin + l])) << at << " light " << l;
        const TextureRecord &tf = f.texture, &tg = g.texture;
        EXPECT_TRUE(tf.sampled == tg.sampled && same(tf.quadUv, tg.quadUv) && same(tf.uv, tg.uv) &&
                    same(tf.rhoSquared, tg.rhoSquared) && same(tf.lambda, tg.lambda) &&
                    tf.texels.size() == tg.texels.size() && same(tf.result, tg.result))
            << at << " fragment " << i << " texture";
        const OutputRecord &of = f.output, &og = g.output;
        EXPECT_TRUE(same(of.alpha, og.alpha) && of.discarded == og.discarded && of.blended == og.blended &&
                    same(of.src, og.src) && of.dst == og.dst && same(of.result, og.result))
            << at << " fragment " << i << " output";
        ++seen.fragments;
        seen.losers += f.depthTest == DepthResult::Failed;
        seen.textured += tf.sampled;
    }
    EXPECT_EQ(a.lightTerms.size(), b.lightTerms.size()) << at;
    EXPECT_EQ(0, std::memcmp(full->frame.pixel(x, y), only->frame.pixel(x, y), 4)) << at;
}

// The pixels tried in a w×h frame: centre, corners, and a spread between.
std::vector<std::pair<int, int>> pixelsOf(int w, int h) {
    std::vector<std::pair<int, int>> out{{w / 2, h / 2}, {0, 0}, {w - 1, h - 1}, {0, h - 1}};
    for (int k = 1; k <= 5; ++k) out.push_back({(w * (2 * k + 1)) / 13, (h * (3 * k + 2)) / 19});
    return out;
}

TEST(PixelTrace, PixelRunEqualsTheFramesPixelTraceOnEveryBuiltinScene) {
    Seen seen;
    for (const BuiltinSceneInfo& info : builtinScenes()) {
        auto scene = makeBuiltinScene(info.id);
        ASSERT_TRUE(scene) << info.id;
        RenderSettings s;
        s.width = 200;
        s.height = 150;
        for (auto [x, y] : pixelsOf(s.width, s.height)) expectSameRecords(*scene, s, x, y, info.id, seen);
    }
    EXPECT_GT(seen.fragments, 30);
    EXPECT_GT(seen.losers, 0);
    EXPECT_GT(seen.textured, 0);
}

TEST(PixelTrace, PixelRunEqualsTheFramesPixelTraceOnEveryLesson) {
    Seen seen;
    int lessons = 0;
    for (const std::string& folder : lessonFolders(lessonDir())) {
        const std::string id = std::filesystem::path(folder).filename().string();
        auto lesson = loadLesson(id, lessonDir());
        ASSERT_TRUE(lesson) << id;
        ++lessons;
        RenderSettings s = lesson->settings;
        std::vector<std::pair<int, int>> pixels = pixelsOf(s.width, s.height);
        // The lesson's own pick (image coordinates, top-left origin).
        if (lesson->pick) pixels.push_back({lesson->pick->first, s.height - 1 - lesson->pick->second});
        for (auto [x, y] : pixels) expectSameRecords(lesson->scene, s, x, y, id, seen);
    }
    EXPECT_GT(lessons, 10);
    EXPECT_GT(seen.fragments, 50);
}

// The frame looks for the picked pixel group by group (eight covered pixels of a
// triangle at a time, in raster order): every place a pixel can have in a group
// — a run's first and last pixels, lanes 0–7, a group spanning two rows — must
// still give its record. The triangle scene's one triangle covers long runs;
// every pixel of a 41×3 block inside it is picked in turn, each giving exactly
// one fragment record, equal to the one-pixel run's.
TEST(PixelTrace, ThePickIsFoundInEveryLaneOfALargeTriangle) {
    auto scene = makeBuiltinScene("triangle");
    ASSERT_TRUE(scene);
    RenderSettings s;
    s.width = 200;
    s.height = 150;
    Seen seen;
    int picks = 0, covered = 0;
    auto off = renderModel(*scene, s, TraceRequest::off());
    ASSERT_TRUE(off);
    for (int y = 60; y < 63; ++y)
        for (int x = 80; x < 121; ++x) {
            const int before = seen.fragments;
            expectSameRecords(*scene, s, x, y, "triangle", seen);
            ++picks;
            const bool isCovered = off->frame.coverage[size_t(y) * s.width + x] != 0;
            covered += isCovered;
            EXPECT_EQ(seen.fragments - before, isCovered ? 1 : 0) << x << "," << y;
        }
    EXPECT_EQ(picks, 123);
    EXPECT_GT(covered, 100);  // the block lies inside the triangle, bar a few pixels
}

// Triangles the clipper cuts go through the frame's general path in both runs:
// the plane scenes with the eye just above the plane, looking along it, so the
// near plane and the sides cut the triangles around the eye.
TEST(PixelTrace, PixelRunEqualsTheFramesPixelTraceOnClippedTriangles) {
    Seen seen;
    for (const char* id : {"checker-plane", "textured-plane"}) {
        auto scene = makeBuiltinScene(id);
        ASSERT_TRUE(scene) << id;
        scene->camera.eyeWorld = {0.3f, 0.4f, 1.0f};
        scene->camera.targetWorld = {0.0f, 0.0f, -2.0f};
        RenderSettings s;
        s.width = 160;
        s.height = 120;
        for (int y = 0; y < s.height; y += 7)
            for (int x = 0; x < s.width; x += 23) expectSameRecords(*scene, s, x, y, id, seen);
    }
    EXPECT_GT(seen.clippedPrimitives, 10);
    EXPECT_GT(seen.fragments, 10);
}

// The one-pixel run's first pass computes gl_Position eight vertices at a time:
// it must be runVertexShader's to the bit, or its pixel-bounds test could drop a
// triangle the frame keeps (the test has a pixel of margin: the record comparison
// above would not notice a last-bit difference).
TEST(PixelTrace, ClipPositionsInLanesEqualTheVertexShadersBitForBit) {
    size_t compared = 0;
    for (const char* id : {"sphere-10k", "textured-plane", "cube"}) {
        auto scene = makeBuiltinScene(id);
        ASSERT_TRUE(scene) << id;
        RenderSettings s;
        const FrameUniforms frame = makeFrameUniforms(*scene, s);
        for (const Mesh& mesh : scene->meshes) {
            const MeshUniforms uniforms = makeMeshUniforms(mesh);
            // From vertex 3: lanes that start off the multiple of eight, and a partial last group.
            const size_t begin = std::min<size_t>(3, mesh.vertexCount());
            std::vector<glm::vec4> lanes(mesh.vertexCount() - begin);
            clipPositionsOf(mesh, frame, uniforms, begin, mesh.vertexCount(), lanes.data());
            for (size_t i = begin; i < mesh.vertexCount(); ++i) {
                const VertexOutput out = runVertexShader(vertexInputOf(mesh, i), frame, uniforms, s);
                ASSERT_TRUE(same(out.gl_Position, lanes[i - begin])) << id << " vertex " << i;
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 5000u);
}

}  // namespace
