// The model against OpenGL (llvmpipe through OSMesa) on whole scenes: the model
// is only worth showing if it is what the GPU does. Bounds from the core issue:
//   - zero coverage mismatches;
//   - colour |Δ| ≤ 1/255 on ≥ 99.9% of covered pixels, ≤ 2/255 on all;
//   - probed values (varyings, β per light, shading terms) within 1e-5
//     absolute for values of order one, 1e-5 relative for larger ones.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "compare/frame_compare.h"
#include "data_paths.h"
#include "gl/gl_engine.h"
#include "shared_gl_engine.h"
#include "model/model_engine.h"
#include "model/stage1_vertex.h"
#include "scene/builtin_scenes.h"
#include "scene/procedural.h"
#include "scene/gltf_loader.h"
#include "gltf_writer.h"

#include <filesystem>
#include <unistd.h>

using namespace pl;

namespace {

using testing_support::sharedGl;

struct Case {
    std::string name;
    std::string scene;
    RenderSettings settings;
    // A camera override to force clipping (eye moved into or beside the object).
    bool moveCameraClose = false;
};

std::vector<Case> cases() {
    std::vector<Case> out;
    for (const char* scene : {"sphere", "checker-plane"}) {
        Case c{scene, scene, RenderSettings{}};
        out.push_back(c);
        c.name = std::string(scene) + "_noperspective";
        c.settings.setAllQualifiers(Qualifier::NoPerspective);
        out.push_back(c);
        c.name = std::string(scene) + "_flat";
        c.settings.setAllQualifiers(Qualifier::Flat);
        out.push_back(c);
        c.name = std::string(scene) + "_gouraud";
        c.settings = RenderSettings{};
        c.settings.shadingRate = ShadingRate::PerVertex;
        out.push_back(c);
        c.name = std::string(scene) + "_phong_cullback";
        c.settings = RenderSettings{};
        c.settings.brdf = Brdf::Phong;
        c.settings.cull = CullMode::Back;
        out.push_back(c);
        c.name = std::string(scene) + "_notes_firstvertex";
        c.settings = RenderSettings{};
        c.settings.brdf = Brdf::BlinnPhongNotes;
        c.settings.provoking = ProvokingVertex::First;
        c.settings.setAllQualifiers(Qualifier::Flat);
        out.push_back(c);
    }
    Case clipped{"sphere_clipped_by_near_and_sides", "sphere", RenderSettings{}, true};
    out.push_back(clipped);
    Case clippedNoPersp = clipped;
    clippedNoPersp.name = "sphere_clipped_noperspective";
    clippedNoPersp.settings.setAllQualifiers(Qualifier::NoPerspective);
    out.push_back(clippedNoPersp);
    // KHR_lights_punctual's spot (cone falloff), directional and ranged point light,
    // and the exposure (docs/lights.md): per fragment, per vertex, and scaled.
    Case lights{"spot_lights", "spot-lights", RenderSettings{}};
    out.push_back(lights);
    lights.name = "spot_lights_gouraud";
    lights.settings.shadingRate = ShadingRate::PerVertex;
    out.push_back(lights);
    lights.name = "spot_lights_phong_exposure";
    lights.settings = RenderSettings{};
    lights.settings.brdf = Brdf::Phong;
    lights.settings.exposure = 0.37f;
    out.push_back(lights);
    return out;
}

Scene sceneFor(const Case& c) {
    auto scene = loadScene(c.scene);
    EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message());
    Scene s = scene.ok() ? *scene : Scene{};
    if (c.moveCameraClose && !s.meshes.empty()) {
        // Put the eye just outside the bounds, off-centre, with a near plane that cuts
        // into the object: triangles cross the near, left and bottom planes.
        Bounds b = worldBounds(s);
        glm::vec3 centre = 0.5f * (b.min + b.max);
        float radius = 0.5f * glm::length(b.max - b.min);
        s.camera.targetWorld = centre + glm::vec3(0.3f * radius, 0.2f * radius, 0.0f);
        s.camera.eyeWorld = centre + glm::vec3(0.0f, 0.0f, 0.75f * radius);
        s.camera.zNear = 0.4f * radius;
        s.camera.zFar = 10.0f * radius;
    }
    return s;
}

// |a − b| within 1e-5, relative when the values are larger than one.
bool close(double a, double b) {
    double scale = std::max({1.0, std::abs(a), std::abs(b)});
    return std::abs(a - b) <= 1e-5 * scale;
}

class Agreement : public ::testing::TestWithParam<Case> {};

// Issue 10: a glTF with NaN, +Inf and 3e38 positions drew an all-black frame in
// both engines. Loaded, its bad triangles are dropped and the rest framed; both
// engines must draw the same non-blank picture.
TEST(AgreementNonFinite, GridWithBadCornersIsDrawnAlike) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    namespace fs = std::filesystem;
    const fs::path path = fs::temp_directory_path() / ("pipelens_nonfinite_" + std::to_string(::getpid()) + ".gltf");
    pl::testing::GltfWriter::write(path.string(), pl::testing::gridWithBadCorners().gltfText());
    Expected<Scene> scene = loadGltf(path.string());
    fs::remove(path);
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    testing_support::expectFramesAgree("grid_with_bad_corners", *scene, RenderSettings{}, *gl);
}

TEST_P(Agreement, FramesMatch) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    const Case& c = GetParam();
    Scene scene = sceneFor(c);
    testing_support::expectFramesAgree(c.name, scene, c.settings, *gl);
}

TEST_P(Agreement, ProbedValuesMatch) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    const Case& c = GetParam();
    Scene scene = sceneFor(c);
    auto model = renderModel(scene, c.settings, TraceRequest::off());
    ASSERT_TRUE(model.ok());
    // Probe a spread of covered pixels: a 7×7 grid, keeping those the model covered.
    int probed = 0;
    for (int gy = 1; gy <= 7; ++gy)
        for (int gx = 1; gx <= 7; ++gx) {
            int x = c.settings.width * gx / 8, y = c.settings.height * gy / 8;
            if (!model->frame.coverage[size_t(y) * c.settings.width + x]) continue;
            auto m = renderModel(scene, c.settings, TraceRequest::pixel(x, y));
            auto g = gl->render(scene, c.settings, TraceRequest::pixel(x, y));
            ASSERT_TRUE(m.ok() && g.ok());
            auto fm = m->trace.fragmentsAt(x, y);
            auto fg = g->trace.fragmentsAt(x, y);
            ASSERT_EQ(fm.size(), fg.size()) << "fragments at " << x << "," << y;
            for (size_t i = 0; i < fm.size(); ++i) {
                const FragmentRecord& a = *fm[i];
                const FragmentRecord& b = *fg[i];
                EXPECT_EQ(a.depthTest, b.depthTest) << x << "," << y;
                for (int k = 0; k < kVaryingFloats; ++k)
                    EXPECT_TRUE(close(a.varyings[k], b.varyings[k]))
                        << "varying float " << k << " at " << x << "," << y << ": " << a.varyings[k] << " vs " << b.varyings[k];
                for (int k = 0; k < 4; ++k) EXPECT_TRUE(close(a.shading.color[k], b.shading.color[k])) << x << "," << y;
                EXPECT_EQ(a.shading.exposure, b.shading.exposure);
                EXPECT_EQ(a.shading.emissive, b.shading.emissive);
                ASSERT_EQ(a.shading.lightCount, b.shading.lightCount);
                for (uint32_t l = 0; l < a.shading.lightCount; ++l) {
                    const LightTermRecord& la = m->trace.lightTerms[a.shading.lightBegin + l];
                    const LightTermRecord& lb = g->trace.lightTerms[b.shading.lightBegin + l];
                    for (int k = 0; k < 3; ++k) {
                        EXPECT_TRUE(close(la.beta[k], lb.beta[k])) << "beta " << la.beta[k] << " vs " << lb.beta[k];
                        EXPECT_TRUE(close(la.l[k], lb.l[k]));
                        EXPECT_TRUE(close(la.diffuse[k], lb.diffuse[k])) << la.diffuse[k] << " vs " << lb.diffuse[k];
                        EXPECT_TRUE(close(la.specular[k], lb.specular[k])) << la.specular[k] << " vs " << lb.specular[k];
                    }
                    EXPECT_TRUE(close(la.distance, lb.distance));
                    EXPECT_TRUE(close(la.nDotL, lb.nDotL));
                    EXPECT_EQ(la.type, lb.type);
                    EXPECT_TRUE(close(la.spotFactor, lb.spotFactor)) << la.spotFactor << " vs " << lb.spotFactor;
                    EXPECT_TRUE(close(la.rangeWindow, lb.rangeWindow)) << la.rangeWindow << " vs " << lb.rangeWindow;
                }
                ++probed;
            }
        }
    EXPECT_GT(probed, 5);
}

INSTANTIATE_TEST_SUITE_P(StarterScenes, Agreement, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                             std::string n = info.param.name;
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

// The vertex stage: transform feedback's gl_Position against the model's, to the bit
// where possible — the snapped positions depend on it.
TEST(AgreementVertices, ClipPositionsMatchTransformFeedback) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    for (const char* id : {"sphere", "checker-plane", "cube"}) {
        auto scene = loadScene(id);
        ASSERT_TRUE(scene.ok());
        RenderSettings settings;
        auto m = renderModel(*scene, settings, TraceRequest::frame());
        auto g = gl->render(*scene, settings, TraceRequest::frame());
        ASSERT_TRUE(m.ok() && g.ok());
        ASSERT_EQ(m->trace.vertexCount(), g->trace.vertexCount());
        size_t bitExact = 0;
        double worst = 0.0;
        for (size_t i = 0; i < m->trace.vertexCount(); ++i) {
            glm::vec4 a = m->trace.vertex(i).posClip, b = g->trace.vertex(i).posClip;
            if (a == b) ++bitExact;
            for (int k = 0; k < 4; ++k) worst = std::max(worst, double(std::abs(a[k] - b[k])) / std::max(1.0f, std::abs(b[k])));
        }
        std::printf("%s: %zu of %zu clip positions bit-exact, worst relative difference %.3g\n", id, bitExact,
                    m->trace.vertexCount(), worst);
        // The snapped positions, hence coverage, depend on these bits.
        EXPECT_EQ(bitExact, m->trace.vertexCount()) << "worst relative difference " << worst;
    }
}

}  // namespace

// Tiny triangles in two layers, one mesh, interleaved in submission order: in
// even cells the near (green) triangle comes first and the far (red) one must
// fail the depth test; in odd cells the far comes first and the near must
// overwrite it. The model shades small triangles' passing lanes together
// (model_engine.cpp, PendingLanes), so a cell's two fragments at one pixel can
// sit in one group: llvmpipe, drawing them in order, is the reference.
TEST(AgreementSmallTriangles, OverlappingTinyTrianglesKeepSubmissionOrder) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    std::optional<Scene> scene = makeBuiltinScene("sphere");
    ASSERT_TRUE(scene);
    const int cells = 96;          // a cell is ~2 pixels wide at 320×240
    const float side = 2.0f / cells;
    std::vector<glm::vec3> pos;
    std::vector<glm::vec4> colour;
    std::vector<uint32_t> indices;
    auto quad = [&](float x0, float y0, float z, glm::vec4 c) {
        const uint32_t base = uint32_t(pos.size());
        for (glm::vec2 corner : {glm::vec2(0, 0), glm::vec2(1, 0), glm::vec2(1, 1), glm::vec2(0, 1)}) {
            pos.push_back({x0 + corner.x * side, y0 + corner.y * side, z});
            colour.push_back(c);
        }
        for (uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(base + k);
    };
    const glm::vec4 near(0.1f, 0.9f, 0.2f, 1.0f), far(0.9f, 0.1f, 0.1f, 1.0f);
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const float x0 = -1.0f + side * float(i), y0 = -1.0f + side * float(j);
            if ((i + j) % 2 == 0) {
                quad(x0, y0, 0.05f, near);
                quad(x0, y0, -0.05f, far);
            } else {
                quad(x0, y0, -0.05f, far);
                quad(x0, y0, 0.05f, near);
            }
        }
    Mesh grid = makeTriangles(pos, indices);
    grid.color = colour;
    scene->meshes = {grid};
    scene->camera.eyeWorld = {0.0f, 0.0f, 3.0f};
    scene->camera.targetWorld = {0.0f, 0.0f, 0.0f};
    RenderSettings settings;
    settings.width = 320;
    settings.height = 240;
    testing_support::expectFramesAgree("overlapping_tiny_triangles", *scene, settings, *gl);
    // Not one red pixel: every far fragment lies under a near one.
    auto model = renderModel(*scene, settings, TraceRequest::off());
    ASSERT_TRUE(model.ok());
    size_t red = 0;
    for (size_t p = 0; p + 3 < model->frame.rgba8.size(); p += 4)
        red += model->frame.rgba8[p] > 2 * model->frame.rgba8[p + 1] && model->frame.rgba8[p] > 40;
    EXPECT_EQ(red, 0u);
}
