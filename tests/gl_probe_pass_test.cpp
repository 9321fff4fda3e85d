// The GL engine's probe in a pass of its own and its mesh buffers kept between
// renders (issue 13's latency work): held to the model engine, which counts
// every fragment it rasterizes in a frame trace (depth-test losers included) —
// independent of GL, and bit-exact with llvmpipe's coverage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "shared_gl_engine.h"
#include "trace_records_equal.h"

namespace pl {
namespace {

using testing_support::sharedGl;

RenderSettings smallSettings() {
    RenderSettings s;
    s.width = 160;
    s.height = 120;
    return s;
}

// Fragments the model rasterized per source triangle (its fan pieces summed).
std::map<std::pair<uint32_t, uint32_t>, uint64_t> modelFragmentsPerTriangle(const Trace& frame) {
    std::map<std::pair<uint32_t, uint32_t>, uint64_t> n;
    for (size_t i = 0; i < frame.primitiveCount(); ++i) {
        const PrimitiveRecord p = frame.primitive(i);
        n[{p.mesh, p.triangle}] += p.fragmentCount;
    }
    return n;
}

// The probe counts each triangle's fragments over the whole frame (not only at
// the pixel it records) and sees every fragment at the pixel, in draw order.
// depth-stress has four plates over one another: most fragments lose the depth test.
TEST(GlProbePass, CountsEveryFragmentOfTheFrameAndRecordsThePixelsOwn) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no GL context";
    for (const char* id : {"depth-stress", "sphere", "textured-plane", "spot-lights", "cube"}) {
        auto scene = loadScene(id);
        ASSERT_TRUE(scene) << scene.error().message();
        const RenderSettings settings = smallSettings();
        for (auto [x, y] : {std::pair{80, 60}, std::pair{81, 61}, std::pair{40, 90}, std::pair{120, 30}}) {
            auto model = renderModel(*scene, settings, TraceRequest::frame(x, y));
            auto probed = gl->render(*scene, settings, TraceRequest::pixel(x, y));
            ASSERT_TRUE(model && probed);
            const Trace& m = model->trace;
            const Trace& g = probed->trace;
            EXPECT_EQ(g.counts.fragmentsShaded, m.frameFragments.size()) << id << " at " << x << "," << y;
            const auto perTriangle = modelFragmentsPerTriangle(m);
            for (size_t i_ = 0; i_ < g.primitiveCount(); ++i_) {
                const PrimitiveRecord p = g.primitive(i_);
                auto it = perTriangle.find({p.mesh, p.triangle});
                ASSERT_NE(it, perTriangle.end()) << id << ": GL saw a triangle the model did not rasterize";
                EXPECT_EQ(uint64_t(p.fragmentCount), it->second) << id << " mesh " << p.mesh << " triangle " << p.triangle;
            }
            const auto modelAt = m.fragmentsAt(x, y);
            ASSERT_EQ(g.fragments.size(), modelAt.size()) << id << " at " << x << "," << y;
            for (size_t i = 0; i < modelAt.size(); ++i) {
                EXPECT_EQ(g.fragments[i].depth24, modelAt[i]->depth24) << id << " fragment " << i;
                EXPECT_EQ(g.fragments[i].depthTest, modelAt[i]->depthTest) << id << " fragment " << i;
                EXPECT_EQ(g.primitive(g.fragments[i].primitive).triangle, m.primitive(modelAt[i]->primitive).triangle);
            }
        }
    }
}

// The frame's fragment total (an occlusion query over the probe's pass, no depth
// test) and each picked triangle's count (a draw of that triangle alone) on every
// built-in scene, with culling on and off and with Gouraud + flat: the model's rasterizer counts, the
// independent number (issue 13: the probe no longer counts per triangle of the scene).
TEST(GlProbePass, FrameTotalAndPickedTriangleCountsOnEveryBuiltinScene) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no GL context";
    for (const BuiltinSceneInfo& info : builtinScenes()) {
        auto scene = loadScene(info.id);
        ASSERT_TRUE(scene) << info.id;
        for (int variant = 0; variant < 3; ++variant) {
            // Culling on and off; Gouraud and flat varyings (the count-only
            // program is one for every variant: its gl_Position must be theirs).
            RenderSettings settings = smallSettings();
            settings.cull = variant == 1 ? CullMode::None : CullMode::Back;
            if (variant == 2) {
                settings.shadingRate = ShadingRate::PerVertex;
                settings.setAllQualifiers(Qualifier::Flat);
            }
            for (auto [x, y] : {std::pair{80, 60}, std::pair{33, 47}}) {
                auto model = renderModel(*scene, settings, TraceRequest::frame(x, y));
                auto probed = gl->render(*scene, settings, TraceRequest::pixel(x, y));
                ASSERT_TRUE(model && probed) << info.id;
                EXPECT_EQ(probed->trace.counts.fragmentsShaded, model->trace.frameFragments.size()) << info.id;
                const auto perTriangle = modelFragmentsPerTriangle(model->trace);
                std::map<std::pair<uint32_t, uint32_t>, int> trianglesAtPixel;
                for (const FragmentRecord* f : model->trace.fragmentsAt(x, y)) {
                    const PrimitiveOrigin p = model->trace.primitiveOrigin(f->primitive);
                    trianglesAtPixel[{p.mesh, p.triangle}] = 1;
                }
                EXPECT_EQ(probed->trace.primitiveCount(), trianglesAtPixel.size()) << info.id << " at " << x << "," << y;
                for (size_t i = 0; i < probed->trace.primitiveCount(); ++i) {
                    const PrimitiveRecord p = probed->trace.primitive(i);
                    auto it = perTriangle.find({p.mesh, p.triangle});
                    ASSERT_NE(it, perTriangle.end()) << info.id;
                    EXPECT_EQ(uint64_t(p.fragmentCount), it->second) << info.id << " triangle " << p.triangle;
                }
            }
        }
    }
}

// Built-in scenes seen from above so that they fill the frame to its edges:
// depth-stress's four nearly coplanar plates made 40 wide (their tilts then
// cross them: depth-test losers everywhere), textured-plane's runway (mip
// levels from the quad's derivatives) and checker-plane's two big triangles
// (clipped at the frame's sides), the near plane moved in to keep them whole.
std::vector<std::pair<std::string, Scene>> framesFilledToTheEdges() {
    std::vector<std::pair<std::string, Scene>> scenes;
    auto add = [&](const char* id, glm::vec3 eye, glm::vec3 target, float plateScale) {
        auto scene = loadScene(id);
        if (!scene) return;
        for (Mesh& m : scene->meshes)
            m.worldFromObject = m.worldFromObject * glm::scale(glm::mat4(1.0f), glm::vec3(plateScale, 1.0f, plateScale));
        scene->camera.eyeWorld = eye;
        scene->camera.targetWorld = target;
        scene->camera.zNear = std::min(scene->camera.zNear, 0.1f);  // the near corners are ~1 away
        scenes.emplace_back(id, std::move(*scene));
    };
    add("depth-stress", {0.0f, 3.0f, 0.4f}, {0.0f, 0.0f, 0.0f}, 20.0f);
    add("textured-plane", {0.0f, 2.5f, 10.5f}, {0.0f, 0.0f, 9.5f}, 1.0f);
    add("checker-plane", {0.0f, 1.0f, 0.2f}, {0.0f, 0.0f, 0.0f}, 1.0f);
    return scenes;
}

// The record pass is scissored to the pick's 2×2 quad (x and y rounded down to
// even). At the last column and row of an odd-sized frame that quad reaches past
// the frame (x = 161 of a 161-wide one), and at the first it starts on the edge:
// there the records are held to the model's (the same fragments in draw order,
// triangles, depth24 and verdicts; the visible colour within 1/255), to
// llvmpipe's own records with the pass over the whole frame (bit for bit), and
// the visible fragment to llvmpipe's framebuffer (exactly).
TEST(GlProbePass, ScissoredRecordPassAtTheLastRowAndColumnOfAnOddFrame) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no GL context";
    struct WholeFrameProbe {  // the shared engine is left scissored, whatever fails
        GlEngine* gl;
        ~WholeFrameProbe() { gl->setProbeWholeFrame(false); }
    } restore{gl};
    RenderSettings settings;
    settings.width = 161;
    settings.height = 121;
    int covered = 0, losers = 0;
    for (const auto& [id, scene] : framesFilledToTheEdges()) {
        for (auto [x, y] : {std::pair{160, 120}, std::pair{0, 120}, std::pair{160, 0}, std::pair{0, 0},
                            std::pair{159, 119}, std::pair{160, 61}, std::pair{81, 120}, std::pair{80, 60}}) {
            const std::string at = id + " at " + std::to_string(x) + "," + std::to_string(y);
            auto model = renderModel(scene, settings, TraceRequest::frame(x, y));
            gl->setProbeWholeFrame(false);
            auto scissored = gl->render(scene, settings, TraceRequest::pixel(x, y));
            gl->setProbeWholeFrame(true);
            auto whole = gl->render(scene, settings, TraceRequest::pixel(x, y));
            ASSERT_TRUE(model && scissored && whole) << at;
            const Trace &m = model->trace, &g = scissored->trace, &w = whole->trace;
            const std::vector<const FragmentRecord*> modelAt = m.fragmentsAt(x, y);
            const size_t pixel = size_t(y) * size_t(settings.width) + size_t(x);
            ASSERT_EQ(scissored->frame.coverage[pixel], model->frame.coverage[pixel]) << at;
            if (modelAt.empty()) continue;
            ++covered;

            // Scissored against the whole frame: llvmpipe's same fragments, bit for bit.
            ASSERT_EQ(g.fragments.size(), w.fragments.size()) << at;
            EXPECT_EQ(g.counts.fragmentsShaded, w.counts.fragmentsShaded) << at;
            for (size_t i = 0; i < g.fragments.size(); ++i) {
                const FragmentRecord &a = g.fragments[i], &b = w.fragments[i];
                const PrimitiveRecord pa = g.primitive(a.primitive), pb = w.primitive(b.primitive);
                EXPECT_TRUE(pa.mesh == pb.mesh && pa.triangle == pb.triangle && pa.fragmentCount == pb.fragmentCount)
                    << at << " fragment " << i;
                EXPECT_TRUE(a.x == b.x && a.y == b.y && test::same(a.fragCoord, b.fragCoord) &&
                            test::same(a.baryScreen, b.baryScreen) && test::same(a.baryPerspective, b.baryPerspective) &&
                            test::same(a.varyings, b.varyings) && a.depth24 == b.depth24 &&
                            a.depth24Before == b.depth24Before && a.depthTest == b.depthTest && a.rgba8 == b.rgba8 &&
                            test::same(a.shading.color, b.shading.color))
                    << at << " fragment " << i;
            }

            // Against the model: the same fragments, in draw order.
            ASSERT_EQ(g.fragments.size(), modelAt.size()) << at;
            const FragmentRecord* visible = nullptr;
            for (size_t i = 0; i < modelAt.size(); ++i) {
                const FragmentRecord &f = g.fragments[i], &e = *modelAt[i];
                EXPECT_TRUE(f.x == x && f.y == y) << at;
                EXPECT_EQ(g.primitive(f.primitive).triangle, m.primitive(e.primitive).triangle) << at << " fragment " << i;
                EXPECT_EQ(g.primitive(f.primitive).mesh, m.primitive(e.primitive).mesh) << at << " fragment " << i;
                EXPECT_EQ(f.depth24, e.depth24) << at << " fragment " << i;
                EXPECT_EQ(f.depthTest, e.depthTest) << at << " fragment " << i;
                losers += f.depthTest == DepthResult::Failed;
                if (f.depthTest == DepthResult::Passed) {
                    visible = &f;
                    for (int c = 0; c < 4; ++c) EXPECT_LE(std::abs(int(f.rgba8[c]) - int(e.rgba8[c])), 1) << at << " " << c;
                }
            }
            // The visible fragment is what llvmpipe's frame holds there.
            ASSERT_TRUE(visible) << at;
            for (int c = 0; c < 4; ++c) EXPECT_EQ(visible->rgba8[c], scissored->frame.rgba8[pixel * 4 + c]) << at << " " << c;
            EXPECT_EQ(visible->depth24, scissored->frame.depth24[pixel]) << at;
        }
    }
    EXPECT_EQ(covered, 24) << "the scenes must cover the frame's corners for this test to test them";
    EXPECT_GT(losers, 0) << "no depth-test loser at an edge";
}

// The probe's pass writes nothing the frame holds: a probed render's image,
// depth and coverage are the untraced render's, byte for byte.
TEST(GlProbePass, ProbedFrameIsTheUntracedFrame) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no GL context";
    for (const char* id : {"depth-stress", "textured-plane", "spot-lights"}) {
        auto scene = loadScene(id);
        ASSERT_TRUE(scene);
        const RenderSettings settings = smallSettings();
        auto off = gl->render(*scene, settings, TraceRequest::off());
        auto probed = gl->render(*scene, settings, TraceRequest::pixel(80, 60));
        ASSERT_TRUE(off && probed);
        EXPECT_EQ(probed->frame.rgba8, off->frame.rgba8) << id;
        EXPECT_EQ(probed->frame.depth24, off->frame.depth24) << id;
        EXPECT_EQ(probed->frame.coverage, off->frame.coverage) << id;
        EXPECT_EQ(probed->trace.counts.fragmentsPassedDepth, off->trace.counts.fragmentsPassedDepth) << id;
    }
}

// A parameter that leaves the geometry alone uploads nothing; a moved vertex
// (same counts, so a size check would miss it) is uploaded again, and the frame
// follows it: same coverage as the model of the moved scene.
TEST(GlProbePass, MeshBuffersStayWhileTheGeometryDoesAndFollowItWhenItChanges) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no GL context";
    auto scene = loadScene("cube");
    ASSERT_TRUE(scene);
    const RenderSettings settings = smallSettings();
    ASSERT_TRUE(gl->render(*scene, settings, TraceRequest::off()));
    const uint64_t uploads = gl->meshUploads();
    ASSERT_FALSE(scene->lights.empty());
    scene->lights[0].intensity *= 2.0f;
    auto brighter = gl->render(*scene, settings, TraceRequest::pixel(80, 60));
    ASSERT_TRUE(brighter);
    EXPECT_EQ(gl->meshUploads(), uploads) << "a light's intensity changed no mesh";

    Scene moved = *scene;
    for (glm::vec3& p : moved.meshes[0].posObject) p *= 0.5f;  // the cube at half its size
    auto small = gl->render(moved, settings, TraceRequest::off());
    ASSERT_TRUE(small);
    EXPECT_EQ(gl->meshUploads(), uploads + 1);
    auto model = renderModel(moved, settings, TraceRequest::off());
    ASSERT_TRUE(model);
    EXPECT_EQ(small->frame.coverage, model->frame.coverage) << "GL drew the cube's old vertices";
    EXPECT_NE(small->frame.coverage, brighter->frame.coverage);
}

}  // namespace
}  // namespace pl
