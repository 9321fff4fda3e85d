// A whole-frame trace whose primitive and vertex records are made on demand
// (Trace::recordSource, issue 13: ~420 bytes a triangle were kept) against the
// same frame traced with every record kept (TraceRequest::keepAllRecords, the
// trace as it was made before): on every built-in scene and lesson, with clipped,
// culled and out-of-range triangles, every consumer gets the same values — every
// primitive and vertex record bit for bit, the numbering (origins, findPrimitive),
// the frame's fragment summaries, the picked pixel's records and its JSON, the
// stepper's steps and partial frames, and compare's depth-verdict flips.
// Also a one-pixel trace whose vertex records are made on demand (Trace::vertexSource).
#include <gtest/gtest.h>

#include <filesystem>

#include "compare/frame_compare.h"
#include "data_paths.h"
#include "lesson/lesson.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "trace/trace_json.h"
#include "trace/trace_steps.h"
#include "trace_records_equal.h"

using namespace pl;

namespace {

using test::same;
using test::samePrimitive;

bool sameVertexRecord(const VertexRecord& a, const VertexRecord& b) {
    return a.mesh == b.mesh && a.index == b.index && same(a.posObject, b.posObject) && same(a.posWorld, b.posWorld) &&
           same(a.posView, b.posView) && same(a.posClip, b.posClip) && same(a.posNdc, b.posNdc) &&
           same(a.posWindow, b.posWindow) && same(a.varyings, b.varyings);
}

bool sameSummary(const FragmentSummary& a, const FragmentSummary& b) {
    return a.primitive == b.primitive && a.x == b.x && a.y == b.y && a.depth24 == b.depth24 && a.rgba8 == b.rgba8 &&
           a.depthTest == b.depthTest && a.shaded == b.shaded;
}

struct Seen {
    size_t primitives = 0, clipped = 0, dropped = 0, vertices = 0, flips = 0, fragments = 0;
};

void expectSameFrameTrace(const Scene& scene, const RenderSettings& s, int x, int y, const std::string& what,
                          Seen& seen) {
    TraceRequest kept = TraceRequest::frame(x, y);
    kept.keepAllRecords = true;
    auto eager = renderModel(scene, s, kept);
    auto lazy = renderModel(std::make_shared<const Scene>(scene), s, TraceRequest::frame(x, y));
    ASSERT_TRUE(eager.ok() && lazy.ok()) << what;
    const Trace &a = eager->trace, &b = lazy->trace;
    ASSERT_FALSE(a.recordSource) << what;
    ASSERT_TRUE(b.recordSource) << what;
    EXPECT_TRUE(lazy->trace.keptPrimitives().empty() && lazy->trace.keptVertices().empty()) << what;  // nothing kept per triangle
    EXPECT_EQ(eager->frame.rgba8, lazy->frame.rgba8) << what;
    EXPECT_EQ(eager->frame.depth24, lazy->frame.depth24) << what;
    EXPECT_EQ(a.notes, b.notes) << what;
    EXPECT_EQ(a.meshVertexBase, b.meshVertexBase) << what;
    // Every primitive and vertex record, and the numbering both ways.
    ASSERT_EQ(a.primitiveCount(), b.primitiveCount()) << what;
    for (size_t p = 0; p < a.primitiveCount(); ++p) {
        const PrimitiveRecord f = a.primitive(p);
        ASSERT_TRUE(samePrimitive(f, b.primitive(p))) << what << " primitive " << p;
        const PrimitiveOrigin o = b.primitiveOrigin(p);
        ASSERT_TRUE(o.mesh == f.mesh && o.triangle == f.triangle && o.fanIndex == f.fanIndex) << what << " " << p;
        // The first primitive of that origin in the kept list (a source triangle's pieces are distinct).
        ASSERT_EQ(a.findPrimitive(o), b.findPrimitive(o)) << what << " primitive " << p;
        seen.clipped += f.clipPlanesCrossed != 0;
        seen.dropped += f.fate == PrimitiveFate::ClippedAway || f.fate == PrimitiveFate::NonFinite;
    }
    seen.primitives += a.primitiveCount();
    EXPECT_FALSE(b.findPrimitive({uint32_t(scene.meshes.size()), 0, 0})) << what;
    ASSERT_EQ(a.vertexCount(), b.vertexCount()) << what;
    for (size_t v = 0; v < a.vertexCount(); ++v)
        ASSERT_TRUE(sameVertexRecord(a.vertex(v), b.vertex(v))) << what << " vertex " << v;
    seen.vertices += a.vertexCount();
    // The frame's fragments and the picked pixel's full records (and so its JSON).
    ASSERT_EQ(a.frameFragments.size(), b.frameFragments.size()) << what;
    for (size_t i = 0; i < a.frameFragments.size(); ++i)
        ASSERT_TRUE(sameSummary(a.frameFragments[i], b.frameFragments[i])) << what << " fragment " << i;
    seen.fragments += a.frameFragments.size();
    EXPECT_EQ(a.fragments.size(), b.fragments.size()) << what;
    EXPECT_EQ(pixelHistoryJson(scene, *eager, x, y).dump(), pixelHistoryJson(scene, *lazy, x, y).dump()) << what;
    // The stepper: step counts, each stage's first, middle and last step's primitive and picture.
    ASSERT_EQ(stepCount(a), stepCount(b)) << what;
    const std::array<uint8_t, 4> clear{0, 0, 0, 255};
    for (int stage = 0; stage < kPipelineStageCount; ++stage) {
        const PipelineStage st = PipelineStage(stage);
        const int n = elementCount(a, st);
        for (int e : {0, n / 2, n - 1}) {
            const Step step = clampStep(a, Step{st, e});
            EXPECT_EQ(stepPrimitive(a, step), stepPrimitive(b, step)) << what;
            if (e == n / 2) {
                EXPECT_EQ(partialFrame(a, step, clear).rgba8, partialFrame(b, step, clear).rgba8) << what;
            }
        }
    }
    // compare's flips: against a frame drawn without the depth test (its depth
    // buffer stays clear, which A's farthest fragment at a pixel is nearest to).
    RenderSettings other = s;
    other.depthTest = false;
    auto b2 = renderModel(scene, other, TraceRequest::off());
    ASSERT_TRUE(b2.ok());
    const FrameComparison ca = compareFrames(eager->frame, b2->frame, &a);
    const FrameComparison cb = compareFrames(lazy->frame, b2->frame, &b);
    EXPECT_TRUE(ca.flipsKnown == cb.flipsKnown && ca.depthFlips == cb.depthFlips && ca.diffImage == cb.diffImage)
        << what;
    seen.flips += ca.depthFlips;
}

}  // namespace

TEST(FrameRecords, MadeOnDemandEqualTheKeptOnesOnEveryBuiltinScene) {
    Seen seen;
    for (const BuiltinSceneInfo& info : builtinScenes()) {
        auto scene = makeBuiltinScene(info.id);
        ASSERT_TRUE(scene) << info.id;
        RenderSettings s;
        s.width = 160;
        s.height = 120;
        expectSameFrameTrace(*scene, s, 80, 60, info.id, seen);
        // Culling the other side and a one-thread frame number the records the same way.
        s.cull = s.cull == CullMode::Back ? CullMode::Front : CullMode::Back;
        s.threads = 1;
        expectSameFrameTrace(*scene, s, 30, 70, info.id + " culling changed, 1 thread", seen);
    }
    EXPECT_GT(seen.primitives, 10000u);
    EXPECT_GT(seen.vertices, 5000u);
    EXPECT_GT(seen.flips, 0u);
}

TEST(FrameRecords, MadeOnDemandEqualTheKeptOnesOnEveryLesson) {
    Seen seen;
    int lessons = 0;
    for (const std::string& folder : lessonFolders(lessonDir())) {
        const std::string id = std::filesystem::path(folder).filename().string();
        auto lesson = loadLesson(id, lessonDir());
        ASSERT_TRUE(lesson) << id;
        ++lessons;
        RenderSettings s = lesson->settings;
        int x = s.width / 2, y = s.height / 2;
        if (lesson->pick) x = lesson->pick->first, y = s.height - 1 - lesson->pick->second;
        expectSameFrameTrace(lesson->scene, s, x, y, id, seen);
    }
    EXPECT_GT(lessons, 10);
    EXPECT_GT(seen.fragments, 100000u);
}

// Clipped fans (several records for one source triangle) and a triangle whose
// indices are out of range (none) renumber every primitive after them.
TEST(FrameRecords, MadeOnDemandEqualTheKeptOnesWithFansAndSkippedTriangles) {
    Seen seen;
    for (const char* id : {"checker-plane", "textured-plane"}) {
        auto scene = makeBuiltinScene(id);
        ASSERT_TRUE(scene) << id;
        // The eye just above the plane, looking along it: the near plane and the sides cut triangles.
        scene->camera.eyeWorld = {0.3f, 0.4f, 1.0f};
        scene->camera.targetWorld = {0.0f, 0.0f, -2.0f};
        // A triangle pointing past the mesh's vertices: skipped with a note.
        Mesh& mesh = scene->meshes[0];
        mesh.indices.insert(mesh.indices.begin() + 3, {0u, 1u, uint32_t(mesh.vertexCount() + 5)});
        RenderSettings s;
        s.width = 160;
        s.height = 120;
        expectSameFrameTrace(*scene, s, 80, 40, id, seen);
    }
    EXPECT_GT(seen.clipped, 0u);
}

// A one-pixel trace of a shared scene makes its vertex records on demand
// (Trace::vertexSource: a 1M-triangle mesh's ~500k records were most of what the
// trace cost) and keeps its primitives: against the same trace with every vertex
// record kept (the const Scene& form), on every built-in scene and lesson, every
// vertex record bit for bit, the primitives, fragments and the pixel's JSON.
TEST(FrameRecords, PixelTraceVertexRecordsMadeOnDemandEqualTheKeptOnes) {
    std::vector<std::pair<std::string, std::pair<Scene, RenderSettings>>> cases;
    for (const BuiltinSceneInfo& info : builtinScenes()) {
        auto scene = makeBuiltinScene(info.id);
        ASSERT_TRUE(scene) << info.id;
        RenderSettings s;
        s.width = 160;
        s.height = 120;
        cases.push_back({info.id, {std::move(*scene), s}});
    }
    for (const std::string& folder : lessonFolders(lessonDir())) {
        const std::string id = std::filesystem::path(folder).filename().string();
        auto lesson = loadLesson(id, lessonDir());
        ASSERT_TRUE(lesson) << id;
        cases.push_back({id, {lesson->scene, lesson->settings}});
    }
    size_t vertices = 0, fragments = 0, primitives = 0;
    for (const auto& [what, c] : cases) {
        const Scene& scene = c.first;
        const RenderSettings& s = c.second;
        const int x = s.width / 2, y = s.height / 2;
        auto kept = renderModel(scene, s, TraceRequest::pixel(x, y));
        auto lazy = renderModel(std::make_shared<const Scene>(scene), s, TraceRequest::pixel(x, y));
        ASSERT_TRUE(kept.ok() && lazy.ok()) << what;
        Trace &a = kept->trace, &b = lazy->trace;
        ASSERT_FALSE(a.vertexSource) << what;
        ASSERT_TRUE(b.vertexSource && !b.recordSource) << what;
        EXPECT_TRUE(b.keptVertices().empty()) << what;
        EXPECT_EQ(kept->frame.rgba8, lazy->frame.rgba8) << what;
        EXPECT_EQ(a.meshVertexBase, b.meshVertexBase) << what;
        ASSERT_EQ(a.vertexCount(), b.vertexCount()) << what;
        ASSERT_EQ(a.vertexCount(), a.keptVertices().size()) << what;
        for (size_t v = 0; v < a.vertexCount(); ++v)
            ASSERT_TRUE(sameVertexRecord(a.vertex(v), b.vertex(v))) << what << " vertex " << v;
        ASSERT_EQ(a.primitiveCount(), b.primitiveCount()) << what;
        for (size_t p = 0; p < a.primitiveCount(); ++p)
            ASSERT_TRUE(samePrimitive(a.primitive(p), b.primitive(p))) << what << " primitive " << p;
        EXPECT_EQ(a.fragments.size(), b.fragments.size()) << what;
        EXPECT_EQ(pixelHistoryJson(scene, *kept, x, y).dump(), pixelHistoryJson(scene, *lazy, x, y).dump()) << what;
        // What the records take: the kept ones ~140 bytes a vertex, the source a few kilobytes.
        if (a.vertexCount() > 1000) {
            EXPECT_LT(b.recordBytes(), a.recordBytes()) << what;
        }
        vertices += a.vertexCount();
        fragments += a.fragments.size();
        primitives += a.primitiveCount();
    }
    EXPECT_GT(vertices, 5000u);
    EXPECT_GT(fragments, 10u);
    EXPECT_GT(primitives, 10u);
}
