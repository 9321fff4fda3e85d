// drawWithShaders with the C++ twin of the lit shaders (LitShaders) against
// renderModel: the same stages around the same shader, so every built-in scene
// and every lesson must give the same frame bit for bit — colour, 24-bit depth
// and coverage — under every setting the stages take (qualifiers, Gouraud,
// culling, provoking vertex, the study's methods) and any thread count.
#include <gtest/gtest.h>

#include <filesystem>

#include "frame_difference.h"
#include "data_paths.h"
#include "lesson/lesson.h"
#include "model/lit_shaders.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"

using namespace pl;

namespace {

// `mustDraw` false: a frame that may be empty (front faces culled on a plane).
void expectSameFrame(const std::string& name, const Scene& scene, const RenderSettings& settings,
                     bool mustDraw = true) {
    auto model = renderModel(scene, settings, TraceRequest::off());
    ASSERT_TRUE(model.ok()) << model.error().message();
    const Frame drawn = drawSceneWithLitShaders(scene, settings);
    ASSERT_EQ(drawn.width, model->frame.width);
    ASSERT_EQ(drawn.height, model->frame.height);
    const test::FrameDifference d = test::differ(model->frame, drawn);
    if (mustDraw) EXPECT_GT(d.covered, 0u) << name << ": nothing drawn, the comparison proves nothing";
    EXPECT_EQ(d.colour, 0u) << name << ": pixels whose colour differs";
    EXPECT_EQ(d.depth, 0u) << name << ": pixels whose depth differs";
    EXPECT_EQ(d.coverage, 0u) << name << ": pixels whose coverage differs";
}

TEST(ShaderDrawTwin, EveryBuiltinSceneSameFrame) {
    for (const BuiltinSceneInfo& info : builtinScenes()) {
        std::optional<Scene> scene = makeBuiltinScene(info.id);
        ASSERT_TRUE(scene) << info.id;
        RenderSettings settings;
        settings.width = 320;
        settings.height = 240;
        expectSameFrame(info.id, *scene, settings);
    }
}

TEST(ShaderDrawTwin, EveryLessonSameFrame) {
    const std::vector<std::string> folders = lessonFolders(lessonDir());
    ASSERT_GE(folders.size(), 10u);
    for (const std::string& folder : folders) {
        const std::string id = std::filesystem::path(folder).filename().string();
        auto lesson = loadLesson(id, lessonDir());
        ASSERT_TRUE(lesson.ok()) << lesson.error().message();
        expectSameFrame(id, lesson->scene, lesson->settings);
    }
}

// Every stage option: a clipped sphere close to the camera (new vertices on
// every plane), the cube (culling), the checker plane (uv, the depth plane).
TEST(ShaderDrawTwin, EverySettingSameFrame) {
    const char* ids[] = {"sphere", "cube", "checker-plane", "depth-stress"};
    for (const char* id : ids) {
        std::optional<Scene> scene = makeBuiltinScene(id);
        if (!scene) continue;
        for (int variant = 0; variant < 9; ++variant) {
            RenderSettings s;
            s.width = 200 + 13 * variant;  // odd sizes too: quads past the frame's edge
            s.height = 150 + 7 * variant;
            switch (variant) {
                case 0: s.setAllQualifiers(Qualifier::NoPerspective); break;
                case 1: s.setAllQualifiers(Qualifier::Flat); s.provoking = ProvokingVertex::First; break;
                case 2: s.shadingRate = ShadingRate::PerVertex; s.qualifiers[int(Varying::ShadedColor)] = Qualifier::NoPerspective; break;
                case 3: s.cull = CullMode::Back; break;
                case 4: s.cull = CullMode::Front; s.provoking = ProvokingVertex::First; break;
                case 5: s.precision = Precision::Float; break;
                case 6: s.interpolation = InterpolationMethod::SpanSubdivided; s.spanLength = 8; break;
                case 7: s.interpolation = InterpolationMethod::Affine; s.subpixelBits = 4; break;
                case 8: s.depthTest = false; s.depthRangeNear = 0.25f; s.depthRangeFar = 0.75f; break;
            }
            expectSameFrame(std::string(id) + " variant " + std::to_string(variant), *scene, s, variant != 4);
        }
    }
}

TEST(ShaderDrawTwin, CameraInsideTheSceneClipsAndStillMatches) {
    std::optional<Scene> scene = makeBuiltinScene("sphere");
    ASSERT_TRUE(scene);
    // Move the camera into the sphere's surface: triangles cross near and the sides.
    for (float distance : {0.9f, 1.05f, 1.3f}) {
        Scene s = *scene;
        const glm::vec3 dir = glm::normalize(s.camera.eyeWorld - s.camera.targetWorld);
        s.camera.eyeWorld = s.camera.targetWorld + dir * distance;
        RenderSettings settings;
        settings.width = 257;
        settings.height = 191;
        for (Qualifier q : {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat}) {
            settings.setAllQualifiers(q);
            for (ShadingRate rate : {ShadingRate::PerFragment, ShadingRate::PerVertex}) {
                settings.shadingRate = rate;
                expectSameFrame("sphere at " + std::to_string(distance) + ", " + qualifierName(q) + ", " +
                                    shadingRateName(rate),
                                s, settings);
            }
        }
    }
}

TEST(ShaderDrawTwin, SameFrameForAnyThreadCount) {
    std::optional<Scene> scene = makeBuiltinScene("sphere");
    ASSERT_TRUE(scene);
    RenderSettings settings;
    settings.width = 300;
    settings.height = 200;
    settings.threads = 1;
    const Frame one = drawSceneWithLitShaders(*scene, settings);
    for (int threads : {2, 3, 8}) {
        settings.threads = threads;
        const test::FrameDifference d = test::differ(one, drawSceneWithLitShaders(*scene, settings));
        EXPECT_EQ(d.colour + d.depth + d.coverage, 0u) << threads << " threads";
    }
}

// A minimal executor for the state tests below: gl_Position is attribute 0,
// `slots` flat varyings are attribute 1's x plus the slot number, and colour
// output 0 is (slot `shownSlot`, 0, 0, 1).
class FlatSlots final : public ShaderExecutor {
public:
    FlatSlots(int slots, int shownSlot) : shown_(shownSlot) {
        layout_.floatCount = slots;
        for (int k = 0; k < slots; ++k) layout_.slots.push_back({"v" + std::to_string(k), k, 1, Qualifier::Flat, false});
    }
    const VaryingLayout& varyingLayout() const override { return layout_; }
    uint32_t attributesRead() const override { return 3u; }
    uint32_t colorOutputsWritten() const override { return 1u; }
    bool writesFragDepth() const override { return false; }
    bool usesDiscard() const override { return false; }
    void runVertices(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out) override {
        for (size_t i = 0; i < count; ++i) {
            out[i].position = in[i].attributes[0];
            out[i].varyings.resize(size_t(layout_.floatCount));
            for (int k = 0; k < layout_.floatCount; ++k) out[i].varyings[size_t(k)] = in[i].attributes[1].x + float(k);
        }
    }
    void runFragments(const ShaderFragmentInput& in, ShaderFragmentOutput& out) override {
        out.color[0] = {in.varyings[shown_], FloatLanes{}, FloatLanes{}, splat<FloatLanes>(1.0f)};
    }

private:
    VaryingLayout layout_;
    int shown_;
};

// Two triangles covering the whole viewport at clip z = zClip (window z = (zClip + 1)/2),
// every vertex with attribute 1 = (value, 0, 0, 1).
ShaderDrawCall fullScreen(float zClip, float value) {
    ShaderDrawCall call;
    const glm::vec2 corners[] = {{-1, -1}, {1, -1}, {1, 1}, {-1, -1}, {1, 1}, {-1, 1}};
    for (glm::vec2 c : corners) {
        ShaderVertexInput in;
        in.attributes[0] = glm::vec4(c, zClip, 1.0f);
        in.attributes[1] = glm::vec4(value, 0.0f, 0.0f, 1.0f);
        call.vertices.push_back(in);
    }
    return call;
}

TEST(ShaderDrawState, DepthMaskOffTestsButDoesNotWrite) {
    RenderSettings settings;
    FlatSlots shader(1, 0);
    Frame frame;
    frame.resize(16, 8);  // depth cleared to 2^24 − 1
    ShaderDrawState noWrite;
    noWrite.depthWrite = false;
    // Window z 0.5 passes against the clear but is not stored...
    drawWithShaders(fullScreen(0.0f, 0.2f), shader, noWrite, settings, frame);
    for (uint32_t d : frame.depth24) ASSERT_EQ(d, 0xFFFFFFu);
    // ...so a farther one (window z 0.75) still passes, and this one is stored:
    // round(0.75 · (2^24 − 1)) = 12582911.
    drawWithShaders(fullScreen(0.5f, 0.6f), shader, ShaderDrawState{}, settings, frame);
    for (size_t p = 0; p < frame.depth24.size(); ++p) {
        ASSERT_EQ(frame.depth24[p], 12582911u);
        ASSERT_EQ(frame.rgba8[p * 4], 153);  // unorm8(0.6) = round(153.0)
        ASSERT_EQ(frame.coverage[p], 1);
    }
    // A nearer one (window z 0.5, stored 8388608 ≥ 0.5 · (2^24 − 1)) then passes GL_LESS again.
    drawWithShaders(fullScreen(0.0f, 1.0f), shader, ShaderDrawState{}, settings, frame);
    EXPECT_EQ(frame.rgba8[0], 255);
    EXPECT_EQ(frame.depth24[0], 8388608u);  // round(0.5 · 16777215 = 8388607.5) to even
}

// GL's 128 varying components: the last slot arrives intact (flat: the
// provoking vertex's value, here every vertex's).
TEST(ShaderDrawState, AllOneHundredTwentyEightSlots) {
    RenderSettings settings;
    FlatSlots shader(128, 127);
    Frame frame;
    frame.resize(8, 8);
    drawWithShaders(fullScreen(0.0f, -127.0f + 0.4f), shader, ShaderDrawState{}, settings, frame);
    for (size_t p = 0; p < frame.coverage.size(); ++p) {
        ASSERT_EQ(frame.coverage[p], 1);
        ASSERT_EQ(frame.rgba8[p * 4], 102);  // unorm8(0.4) = round(102.0)
    }
}

// Bad draw calls draw what is whole and valid, and never abort.
TEST(ShaderDrawState, BadIndicesAreSkipped) {
    RenderSettings settings;
    FlatSlots shader(1, 0);
    Frame frame;
    frame.resize(8, 8);
    ShaderDrawCall call = fullScreen(0.0f, 0.5f);
    call.indices = {0, 1, 99, 3, 4, 5, 0, 1};  // one triangle out of range, a trailing partial one
    drawWithShaders(call, shader, ShaderDrawState{}, settings, frame);
    size_t covered = 0;
    for (uint8_t c : frame.coverage) covered += c;
    // Only the upper-left triangle (−1,−1), (1,1), (−1,1): pixels with y > x, 28 of 64
    // (the diagonal's centres lie on its edge, which is not a left or bottom edge of it).
    EXPECT_EQ(covered, 28u);
    Frame empty;
    empty.resize(4, 4);
    drawWithShaders(ShaderDrawCall{}, shader, ShaderDrawState{}, settings, empty);
    for (uint8_t c : empty.coverage) EXPECT_EQ(c, 0);
}

}  // namespace
