// The GL engine's probe in a pass of its own and its mesh buffers kept between
// renders (issue 13's latency work): held to the model engine, which counts
// every fragment it rasterizes in a frame trace (depth-test losers included) —
// independent of GL, and bit-exact with llvmpipe's coverage.
#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "shared_gl_engine.h"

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
                EXPECT_EQ(probed->trace.primitives.size(), trianglesAtPixel.size()) << info.id << " at " << x << "," << y;
                for (const PrimitiveRecord& p : probed->trace.primitives) {
                    auto it = perTriangle.find({p.mesh, p.triangle});
                    ASSERT_NE(it, perTriangle.end()) << info.id;
                    EXPECT_EQ(uint64_t(p.fragmentCount), it->second) << info.id << " triangle " << p.triangle;
                }
            }
        }
    }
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
