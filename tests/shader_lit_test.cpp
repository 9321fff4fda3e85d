// shaders/lit.vert + lit.frag run by the interpreter against their C++ twin
// (core/model stage1_vertex, stage6_fragment, shading.h): the same bits at
// random fragments and vertices, for every BRDF, with and without the checker.
#include <cstring>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "data_paths.h"
#include "model/stage1_vertex.h"
#include "model/stage6_fragment.h"
#include "shader/lit_program.h"
#include "shader_test_util.h"

using namespace pl;
using namespace pl::shader;
using shadertest::Fragments;

namespace {

uint32_t bitsOf(float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

struct LitUniforms {
    FrameUniforms frame;
    MeshUniforms mesh;
};

LitUniforms randomSetup(std::mt19937& rng, Brdf brdf, bool checker) {
    std::uniform_real_distribution<float> u(-3.0f, 3.0f), pos(0.1f, 1.0f);
    LitUniforms s;
    s.frame.eyeWorld = {u(rng), u(rng), 4.0f};
    s.frame.ambient = {0.02f, 0.03f, 0.04f};
    s.frame.lightCount = 3;
    for (int i = 0; i < 3; ++i) {
        s.frame.lightPositionWorld[size_t(i)] = {u(rng), u(rng), 2.0f + pos(rng)};
        s.frame.lightPhi[size_t(i)] = glm::vec3(20.0f * pos(rng), 15.0f * pos(rng), 10.0f);
    }
    s.frame.brdf = brdf;
    s.frame.viewFromWorld = glm::lookAt(s.frame.eyeWorld, glm::vec3(0.0f), glm::vec3(0, 1, 0));
    s.frame.clipFromView = glm::perspective(0.8f, 1.5f, 0.1f, 100.0f);
    s.mesh.worldFromObject = glm::rotate(glm::mat4(1.0f), 0.3f, glm::vec3(0.2f, 1.0f, 0.1f));
    s.mesh.normalWorldFromObject = glm::mat3(s.mesh.worldFromObject);
    s.mesh.material.Cd = {0.7f, 0.5f, 0.3f};
    s.mesh.material.Cs = {0.4f, 0.4f, 0.45f};
    s.mesh.material.rho = 0.9f;
    s.mesh.material.alpha = 12.5f;
    s.mesh.material.checkerCount = checker ? 6.0f : 0.0f;
    return s;
}

class LitAgainstTwin : public ::testing::TestWithParam<std::tuple<Brdf, bool>> {};

}  // namespace

TEST_P(LitAgainstTwin, FragmentsEqualTheTwinBitForBit) {
    auto [brdf, checker] = GetParam();
    RenderSettings settings;
    auto made = makeLitInterpreter(shaderDir(), settings);
    ASSERT_TRUE(made) << made.error().message();
    GlslInterpreter& lit = **made;
    ASSERT_EQ(lit.varyingLayout().floatCount, kVaryingFloats);  // the twin's layout: posWorld, normalWorld, color, uv, shadedColor

    std::mt19937 rng(1234u + unsigned(brdf) * 7u + (checker ? 1u : 0u));
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), uv(0.0f, 1.0f);
    int compared = 0;
    for (int batch = 0; batch < 64; ++batch) {
        LitUniforms s = randomSetup(rng, brdf, checker);
        ASSERT_TRUE(setLitUniforms(lit, s.frame, s.mesh));
        VaryingLanes in{};
        for (int l = 0; l < kLanes; ++l) {
            for (int k = 0; k < 3; ++k) in[size_t(k)][l] = u(rng);           // posWorld
            for (int k = 3; k < 6; ++k) in[size_t(k)][l] = u(rng);           // normalWorld (not unit)
            for (int k = 6; k < 10; ++k) in[size_t(k)][l] = uv(rng);         // color
            for (int k = 10; k < 12; ++k) in[size_t(k)][l] = 3.0f * uv(rng); // uv
        }
        if (batch == 0) in[3][0] = in[4][0] = in[5][0] = 0.0f;  // a zero normal: safeNormalize's fallback
        Fragments f(kVaryingFloats);
        for (int k = 0; k < kVaryingFloats; ++k) f.slots[size_t(k)] = in[size_t(k)];
        f.run(lit);
        Vec3<FloatLanes> twin;
        runFragmentShaderLanes(in, s.frame, s.mesh.material, settings, twin);
        for (int l = 0; l < kLanes; ++l) {
            EXPECT_EQ(bitsOf(f.color(0, l)), bitsOf(twin.x[l])) << "batch " << batch << " lane " << l;
            EXPECT_EQ(bitsOf(f.color(1, l)), bitsOf(twin.y[l])) << "batch " << batch << " lane " << l;
            EXPECT_EQ(bitsOf(f.color(2, l)), bitsOf(twin.z[l])) << "batch " << batch << " lane " << l;
            EXPECT_EQ(f.color(3, l), 1.0f);
            ++compared;
        }
    }
    EXPECT_EQ(compared, 64 * kLanes);
}

TEST_P(LitAgainstTwin, VerticesEqualTheTwinBitForBit) {
    auto [brdf, checker] = GetParam();
    RenderSettings settings;
    settings.shadingRate = checker ? ShadingRate::PerVertex : ShadingRate::PerFragment;  // Gouraud too
    auto made = makeLitInterpreter(shaderDir(), settings);
    ASSERT_TRUE(made) << made.error().message();
    GlslInterpreter& lit = **made;
    std::mt19937 rng(99u + unsigned(brdf));
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    LitUniforms s = randomSetup(rng, brdf, checker);
    ASSERT_TRUE(setLitUniforms(lit, s.frame, s.mesh));
    constexpr int kCount = 21;  // not a multiple of eight: a partial batch
    std::vector<ShaderVertexInput> in(kCount);
    std::vector<VertexInput> twinIn(kCount);
    for (int i = 0; i < kCount; ++i) {
        VertexInput& t = twinIn[size_t(i)];
        t.posObject = {u(rng), u(rng), u(rng)};
        t.normalObject = {u(rng), u(rng), u(rng)};
        t.color = {0.5f + 0.5f * u(rng), 0.5f, 0.25f, 1.0f};
        t.uv = {u(rng), u(rng)};
        in[size_t(i)].attributes[0] = glm::vec4(t.posObject, 1.0f);
        in[size_t(i)].attributes[1] = glm::vec4(t.normalObject, 1.0f);
        in[size_t(i)].attributes[2] = t.color;
        in[size_t(i)].attributes[3] = glm::vec4(t.uv, 0.0f, 1.0f);
    }
    std::vector<ShaderVertexOutput> out(kCount);
    lit.runVertices(in.data(), in.size(), out.data());
    for (int i = 0; i < kCount; ++i) {
        VertexOutput t = runVertexShader(twinIn[size_t(i)], s.frame, s.mesh, settings);
        for (int c = 0; c < 4; ++c) EXPECT_EQ(bitsOf(out[size_t(i)].position[c]), bitsOf(t.gl_Position[c])) << i;
        ASSERT_EQ(out[size_t(i)].varyings.size(), size_t(kVaryingFloats));
        for (int k = 0; k < kVaryingFloats; ++k)
            EXPECT_EQ(bitsOf(out[size_t(i)].varyings[size_t(k)]), bitsOf(t.varyings[size_t(k)]))
                << "vertex " << i << " slot " << k;
    }
}

INSTANTIATE_TEST_SUITE_P(AllBrdfs, LitAgainstTwin,
                         ::testing::Combine(::testing::Values(Brdf::Lambert, Brdf::Phong, Brdf::BlinnPhong,
                                                              Brdf::BlinnPhongNotes),
                                            ::testing::Bool()));

TEST(LitProgram, ReflectsTheDocumentedNamesAndLocations) {
    auto made = makeLitInterpreter(shaderDir(), RenderSettings{});
    ASSERT_TRUE(made) << made.error().message();
    GlslInterpreter& lit = **made;
    EXPECT_EQ(lit.attributeLocation("inPosObject"), 0);
    EXPECT_EQ(lit.attributeLocation("inNormalObject"), 1);
    EXPECT_EQ(lit.attributeLocation("inColor"), 2);
    EXPECT_EQ(lit.attributeLocation("inUv"), 3);
    EXPECT_EQ(lit.attributesRead(), 0xfu);
    EXPECT_EQ(lit.colorOutputsWritten(), 1u);
    EXPECT_TRUE(lit.usesDiscard());  // a MASK material's alpha test (docs/materials.md)
    EXPECT_FALSE(lit.writesFragDepth());
    EXPECT_TRUE(lit.hasUniform("lightPositionWorld"));
    EXPECT_TRUE(lit.hasUniform("lightPositionWorld[7]"));
    EXPECT_TRUE(lit.hasUniform("normalWorldFromObject"));
    const VaryingLayout& v = lit.varyingLayout();
    ASSERT_EQ(v.slots.size(), 5u);
    const char* names[] = {"posWorld", "normalWorld", "color", "uv", "shadedColor"};
    for (int i = 0; i < 5; ++i) {
        EXPECT_EQ(v.slots[size_t(i)].name, names[i]);
        EXPECT_EQ(v.slots[size_t(i)].offset, kVaryingOffset[size_t(i)]);
        EXPECT_EQ(v.slots[size_t(i)].components, kVaryingComponents[size_t(i)]);
    }
}
