// The .shader_test parser and the engine-independent run: each command read
// back with the values written in the file, errors naming file:line, the
// context shader_runner would ask for, the #version rule, the probe rules of
// piglit-util-gl.c on hand-made images, and the model side's translation of a
// test into draw calls (through a seam whose draw function records the call).
#include <gtest/gtest.h>

#include <cstring>

#include "shader_test/model_shader_test.h"
#include "shader_test/shader_test.h"
#include "shader_test/shader_test_run.h"

using namespace pl::shadertest;

namespace {

ShaderTest parseOk(const std::string& text) {
    auto t = parseShaderTest(text, "t.shader_test");
    EXPECT_TRUE(t.ok()) << (t.ok() ? "" : t.error().message());
    return t.ok() ? *t : ShaderTest{};
}
std::string parseError(const std::string& text) {
    auto t = parseShaderTest(text, "t.shader_test");
    EXPECT_FALSE(t.ok());
    return t.ok() ? "" : t.error().message();
}
const std::string kHead = "[require]\nGLSL >= 1.10\n[vertex shader passthrough]\n[fragment shader]\nvoid main() {}\n[test]\n";

}  // namespace

TEST(ShaderTestParse, SectionsAndSourceLines) {
    ShaderTest t = parseOk(
        "[require]\n"                    // 1
        "GLSL >= 1.30\n"                 // 2
        "GL >= 3.0\n"                    // 3
        "GL_ARB_explicit_attrib_location\n"  // 4
        "!GL_ARB_foo\n"                  // 5
        "GL_MAX_VERTEX_ATTRIBS >= 12\n"  // 6
        "SIZE 64 32\n"                   // 7
        "depthbuffer\n"                  // 8
        "\n"                             // 9
        "[vertex shader]\n"              // 10
        "#version 130\n"                 // 11
        "void main() {}\n"               // 12
        "[fragment shader]\n"            // 13
        "void main() {}\n"               // 14
        "[test]\n"                       // 15
        "draw rect -1 -1 2 2\n");        // 16
    ASSERT_TRUE(t.require.glsl.has_value());
    EXPECT_EQ(t.require.glsl->number, 130);
    ASSERT_TRUE(t.require.gl.has_value());
    EXPECT_EQ(t.require.gl->number, 30);
    EXPECT_EQ(t.require.extensions, std::vector<std::string>{"GL_ARB_explicit_attrib_location"});
    EXPECT_EQ(t.require.absentExtensions, std::vector<std::string>{"GL_ARB_foo"});
    ASSERT_EQ(t.require.limits.size(), 1u);
    EXPECT_EQ(t.require.limits[0].name, "GL_MAX_VERTEX_ATTRIBS");
    EXPECT_EQ(t.require.limits[0].value, 12);
    EXPECT_EQ(t.require.width, 64);
    EXPECT_EQ(t.require.height, 32);
    EXPECT_TRUE(t.require.depthBuffer);
    ASSERT_EQ(t.vertex.size(), 1u);
    EXPECT_EQ(t.vertex[0].firstLine, 11);
    EXPECT_EQ(t.vertex[0].text, "#version 130\nvoid main() {}\n");
    ASSERT_EQ(t.fragment.size(), 1u);
    EXPECT_EQ(t.fragment[0].firstLine, 14);
    ASSERT_EQ(t.commands.size(), 1u);
    EXPECT_EQ(t.commands[0].line, 16);
    EXPECT_TRUE(t.unsupported.empty());
}

TEST(ShaderTestParse, SectionHeaderOnTheLastLineWithoutNewline) {
    // Found by fuzz_shader_test: the section's text started past the end (std::out_of_range).
    ShaderTest t = parseOk("[require]\nGLSL >= 1.10\n[vertex shader]");
    ASSERT_EQ(t.vertex.size(), 1u);
    EXPECT_EQ(t.vertex[0].text, "");
}

TEST(ShaderTestParse, VersionIsPutInFrontOnlyWithout) {
    ShaderTest t = parseOk(
        "[require]\nGLSL >= 1.20\n[vertex shader]\nvoid main() {}\n[fragment shader]\n#version 120\nvoid main() {}\n");
    auto vs = stageSources(t, true), fs = stageSources(t, false);
    ASSERT_EQ(vs.size(), 1u);
    EXPECT_EQ(vs[0].text, "#version 120\nvoid main() {}\n");
    EXPECT_EQ(vs[0].prependedLines, 1);
    EXPECT_EQ(fs[0].text, "#version 120\nvoid main() {}\n");
    EXPECT_EQ(fs[0].prependedLines, 0);
}

TEST(ShaderTestParse, ContextChoiceFollowsShaderRunner) {
    // get_required_config: GL ≥ 3.1 (raised from the GLSL version) is core unless COMPAT.
    auto req = [](const std::string& lines) { return parseOk("[require]\n" + lines + "\n").require; };
    EXPECT_FALSE(wantsCoreProfile(req("GLSL >= 1.10")));
    EXPECT_FALSE(wantsCoreProfile(req("GLSL >= 1.30")));   // GL 3.0
    EXPECT_TRUE(wantsCoreProfile(req("GLSL >= 1.40")));    // GL 3.1
    EXPECT_TRUE(wantsCoreProfile(req("GLSL >= 1.10\nGL >= 3.2")));
    EXPECT_FALSE(wantsCoreProfile(req("GLSL >= 1.50\nGL COMPAT >= 3.2")));
    EXPECT_EQ(requiredGlVersion(req("GLSL >= 4.00")), 40);
}

TEST(ShaderTestParse, EveryCommand) {
    ShaderTest t = parseOk(kHead +
                           "clear color 0.25 0.5 0.75 1\n"
                           "clear depth 0.5\n"
                           "clear\n"
                           "draw rect ortho 0 0 10 20\n"
                           "draw arrays GL_TRIANGLE_STRIP 1 3\n"
                           "probe rgba 1 2 0.1 0.2 0.3 0.4\n"
                           "probe rgb 3 4 0.1 0.2 0.3\n"
                           "probe all rgba 1 0 0 1\n"
                           "probe all rgb 1 0 0\n"
                           "probe rect rgba (1, 2, 3, 4) (0.5, 0.5, 0.5, 0.5)\n"
                           "relative probe rgb (0.25, 0.75) (0, 1, 0)\n"
                           "relative probe rect rgba (0.0, 0.0, 0.5, 0.5) (0, 1, 0, 1)\n"
                           "tolerance 0.02 0.03 0.04 0.05\n"
                           "enable GL_DEPTH_TEST\n"
                           "disable GL_DEPTH_TEST\n"
                           "ortho\n"
                           "ortho 0 1 0 1\n"
                           "link success\n"
                           "# a comment\n"
                           "uniform vec4 u 1 2 3 4 # trailing comment\n"
                           "[vertex data]\nv/float/vec4\n0 0 0 1\n1 0 0 1\n2 0 0 1\n3 0 0 1\n");
    ASSERT_EQ(t.commands.size(), 19u);
    const auto& c = t.commands;
    EXPECT_EQ(c[0].kind, CommandKind::ClearColor);
    EXPECT_EQ(c[0].numbers[2], 0.75);
    EXPECT_EQ(c[1].kind, CommandKind::ClearDepth);
    EXPECT_EQ(c[1].numbers[0], 0.5);
    EXPECT_EQ(c[2].kind, CommandKind::Clear);
    EXPECT_EQ(c[3].kind, CommandKind::DrawRect);
    EXPECT_TRUE(c[3].orthoRect);
    EXPECT_EQ(c[3].numbers[3], 20.0);
    EXPECT_EQ(c[4].kind, CommandKind::DrawArrays);
    EXPECT_EQ(c[4].mode, DrawMode::TriangleStrip);
    EXPECT_EQ(c[4].first, 1);
    EXPECT_EQ(c[4].count, 3);
    EXPECT_EQ(c[5].probe.components, 4);
    EXPECT_EQ(c[5].probe.area[1], 2.0);
    EXPECT_EQ(c[5].probe.expected[3], 0.4f);
    EXPECT_EQ(c[6].probe.components, 3);
    EXPECT_TRUE(c[7].probe.all);
    EXPECT_EQ(c[8].probe.components, 3);
    EXPECT_TRUE(c[8].probe.all);
    EXPECT_TRUE(c[9].probe.rect);
    EXPECT_EQ(c[9].probe.area[3], 4.0);
    EXPECT_TRUE(c[10].probe.relative);
    EXPECT_FALSE(c[10].probe.rect);
    EXPECT_EQ(c[10].probe.area[1], 0.75);
    EXPECT_TRUE(c[11].probe.relative && c[11].probe.rect);
    EXPECT_EQ(c[12].kind, CommandKind::Tolerance);
    EXPECT_EQ(c[12].numberCount, 4);
    EXPECT_EQ(c[13].kind, CommandKind::Enable);
    EXPECT_TRUE(c[13].enable);
    EXPECT_FALSE(c[14].enable);
    EXPECT_EQ(c[15].numberCount, 0);
    EXPECT_EQ(c[16].numberCount, 4);
    EXPECT_EQ(c[17].kind, CommandKind::LinkSuccess);
    EXPECT_EQ(c[18].uniform.floats, (std::vector<float>{1, 2, 3, 4}));
    ASSERT_TRUE(t.vertexData.has_value());
    EXPECT_EQ(t.vertexData->values.size(), 4u);
}

TEST(ShaderTestParse, UniformTypesAndBitPatterns) {
    ShaderTest t = parseOk(kHead +
                           "uniform float f 0x3f800000\n"          // 1.0f by its bits
                           "uniform int i -7\n"
                           "uniform int h 0xffffffff\n"            // −1 by its bits
                           "uniform uint u 4294967295\n"
                           "uniform double d 0x3ff8000000000000\n" // 1.5 by its bits
                           "uniform ivec3 iv 1 2 3\n"
                           "uniform mat2x3 m 1 2 3 4 5 6\n"
                           "uniform dmat4x2 dm 1 2 3 4 5 6 7 8\n"
                           "uniform vec2 a[3] 0.5 0.25\n");
    const auto& c = t.commands;
    ASSERT_EQ(c.size(), 9u);
    EXPECT_EQ(c[0].uniform.base, UniformBase::Float);
    EXPECT_EQ(c[0].uniform.floats[0], 1.0f);
    EXPECT_EQ(c[1].uniform.ints[0], -7);
    EXPECT_EQ(c[2].uniform.ints[0], -1);
    EXPECT_EQ(c[3].uniform.uints[0], 4294967295u);
    EXPECT_EQ(c[4].uniform.doubles[0], 1.5);
    EXPECT_EQ(c[5].uniform.rows, 3);
    EXPECT_EQ(c[5].uniform.columns, 1);
    EXPECT_EQ(c[6].uniform.columns, 2);  // mat2x3: two columns of three rows
    EXPECT_EQ(c[6].uniform.rows, 3);
    EXPECT_EQ(c[7].uniform.base, UniformBase::Double);
    EXPECT_EQ(c[7].uniform.columns, 4);
    EXPECT_EQ(c[7].uniform.rows, 2);
    EXPECT_EQ(c[8].uniformName, "a[3]");
}

TEST(ShaderTestParse, VertexDataColumns) {
    ShaderTest t = parseOk(kHead + "draw arrays GL_TRIANGLES 0 3\n"
                           "[vertex data]\n"
                           "pos/float/vec2 idx/int/int m/float/mat2x3/1 arr[2]/ubyte/uint old/float/3\n"
                           "0.5 -0.5  -3  1 2 3  255  7 8 9\n"
                           "0 0 0 0 0 0 0 0 0 0\n"
                           "0 0 0 0 0 0 0 0 0 0\n");
    const VertexData& d = *t.vertexData;
    ASSERT_EQ(d.columns.size(), 5u);
    EXPECT_EQ(d.columns[0].rows, 2);
    EXPECT_EQ(d.columns[1].glslBase, UniformBase::Int);
    EXPECT_EQ(d.columns[2].cols, 2);
    EXPECT_EQ(d.columns[2].rows, 3);
    EXPECT_EQ(d.columns[2].matrixColumn, 1);
    EXPECT_EQ(d.columns[3].arrayIndex, 2);
    EXPECT_EQ(d.columns[3].glslBase, UniformBase::Uint);
    EXPECT_EQ(d.columns[4].rows, 3);
    EXPECT_EQ(d.values[0], (std::vector<double>{0.5, -0.5, -3, 1, 2, 3, 255, 7, 8, 9}));
}

TEST(ShaderTestParse, UnsupportedIsSkipNamingTheLine) {
    auto t = parseOk("[require]\nGLSL >= 1.50\n[geometry shader]\nvoid main() {}\n");
    EXPECT_EQ(t.unsupported, "line 3: section [geometry shader]");
    t = parseOk(kHead + "draw rect -1 -1 2 2\ntexture rgbw 0 (8, 8)\n");
    EXPECT_EQ(t.unsupported, "line 8: command 'texture rgbw 0 (8, 8)'");
    t = parseOk(kHead + "draw arrays GL_POINTS 0 1\n[vertex data]\nv/float/vec4\n0 0 0 1\n");
    EXPECT_NE(t.unsupported.find("line 7: command 'draw arrays GL_POINTS 0 1'"), std::string::npos);
    t = parseOk(kHead + "enable GL_CLIP_PLANE0\n");
    EXPECT_NE(t.unsupported.find("line 7"), std::string::npos);
    ModelShaderSeam seam;  // an engine that must not be asked to build anything
    seam.compile = [](const ShaderPairSource&) {
        ADD_FAILURE() << "an unsupported test reached the engine";
        return ModelCompileResult{};
    };
    seam.draw = [](const pl::ShaderDrawCall&, pl::ShaderExecutor&, const pl::ShaderDrawState&,
                   const pl::RenderSettings&, pl::Frame&) {};
    ModelShaderTestEngine engine{seam};
    RunResult r = runShaderTest(t, engine);
    EXPECT_EQ(r.verdict, Verdict::Skip);
    EXPECT_EQ(r.reason, t.unsupported);
}

TEST(ShaderTestParse, ErrorsNameFileAndLine) {
    EXPECT_EQ(parseError(kHead + "probe rgba 1 2 0.5\n"),
              "t.shader_test:7: this probe needs 2 coordinates and 4 colour values (e.g. probe rgba 10 10 1.0 0.0 0.0 1.0)");
    EXPECT_NE(parseError(kHead + "clear color 1 0 x 1\n").find("t.shader_test:7: 'x' is not a number"), std::string::npos);
    EXPECT_NE(parseError(kHead + "uniform vec3 v 1 2\n").find("t.shader_test:7: uniform vec3 needs 3 values"),
              std::string::npos);
    EXPECT_NE(parseError(kHead + "uniform uint u -1\n").find("t.shader_test:7:"), std::string::npos);
    EXPECT_NE(parseError("[require]\nGLSL >= 1.10\n[vertex data\n").find("t.shader_test:3: a section name without"),
              std::string::npos);
    EXPECT_NE(parseError("[require]\nGLSL 1.10\n").find("t.shader_test:2:"), std::string::npos);
    EXPECT_NE(parseError("[require]\nGLSL >= 1.10\nSIZE 0 10\n").find("t.shader_test:3: SIZE"), std::string::npos);
    EXPECT_NE(parseError(kHead + "draw arrays GL_TRIANGLES 0 6\n[vertex data]\nv/float/vec2\n0 0\n")
                  .find("t.shader_test:7: draw arrays reaches past the 1 rows"),
              std::string::npos);
    EXPECT_NE(parseError(kHead + "draw arrays GL_TRIANGLES 0 1\n[vertex data]\nv/float/vec2\n0\n")
                  .find("t.shader_test:10: a vertex data row with too few numbers"),
              std::string::npos);
    EXPECT_NE(parseError(kHead + "draw arrays GL_TRIANGLES 0 1\n[vertex data]\nv/quad/vec2\n")
                  .find("t.shader_test:9: vertex data column 'v/quad/vec2'"),
              std::string::npos);
    EXPECT_NE(parseError("[vertex shader]\nvoid main() {}\n").find("no [require] section"), std::string::npos);
    EXPECT_NE(parseError(std::string("[require]\nGLSL >= 1.10\n") + std::string(1, '\0')).find("NUL"), std::string::npos);
    EXPECT_NE(parseError(std::string(kMaxFileBytes + 1, ' ')).find("larger than"), std::string::npos);
}

namespace {
ColorImage image2x2(std::array<uint8_t, 4> fill) {
    ColorImage im{2, 2, {}};
    for (int i = 0; i < 4; ++i) im.rgba8.insert(im.rgba8.end(), fill.begin(), fill.end());
    return im;
}
ProbeRegion pixelProbe(float r, float g, float b, float a) {
    ProbeRegion p;
    p.area = {1, 0, 0, 0};
    p.expected = {r, g, b, a};
    return p;
}
}  // namespace

TEST(ShaderTestProbe, OnePixelIsAFloatCompareWithinTolerance) {
    const std::array<float, 4> tol{0.01f, 0.01f, 0.01f, 0.01f};
    ColorImage im = image2x2({128, 0, 255, 255});  // 128/255 = 0.50196
    EXPECT_EQ(probeImage(im, pixelProbe(0.5f, 0, 1, 1), tol), "");
    EXPECT_EQ(probeImage(im, pixelProbe(0.51f, 0, 1, 1), tol), "");       // |0.50196 − 0.51| = 0.008
    EXPECT_EQ(probeImage(im, pixelProbe(0.49f, 0, 1, 1), tol),
              "probe at (1,0): expected 0.49 0 1 1, observed 0.501961 0 1 1");  // 0.012 > 0.01
    ProbeRegion rgb = pixelProbe(0.5f, 0, 1, 0);
    rgb.components = 3;  // alpha not compared
    EXPECT_EQ(probeImage(im, rgb, tol), "");
}

TEST(ShaderTestProbe, RectanglesCompareBytesTruncatedWithTheToleranceRoundedUp) {
    const std::array<float, 4> tol{0.01f, 0.01f, 0.01f, 0.01f};  // ceil(2.55) = 3 steps
    ProbeRegion all;
    all.all = true;
    all.expected = {0.5f, 0, 1, 1};  // 0.5 · 255 = 127.5 → 127
    EXPECT_EQ(probeImage(image2x2({130, 0, 255, 255}), all, tol), "");   // 3 steps
    EXPECT_EQ(probeImage(image2x2({131, 0, 255, 255}), all, tol),
              "probe at (0,0): expected 127 0 255 255, observed 131 0 255 255 (bytes)");
    EXPECT_EQ(probeImage(image2x2({124, 0, 255, 255}), all, tol), "");   // 3 steps below
    ProbeRegion rect;
    rect.rect = true;
    rect.area = {0, 1, 2, 1};  // the top row
    rect.expected = {0, 0, 0, 0};
    ColorImage im = image2x2({0, 0, 0, 0});
    im.rgba8[(1 * 2 + 1) * 4] = 200;  // pixel (1,1)
    EXPECT_EQ(probeImage(im, rect, tol), "probe at (1,1): expected 0 0 0 0, observed 200 0 0 0 (bytes)");
    rect.area = {0, 0, 2, 1};
    EXPECT_EQ(probeImage(im, rect, tol), "");
    rect.area = {1, 1, 2, 1};
    EXPECT_NE(probeImage(im, rect, tol).find("outside the 2x2 window"), std::string::npos);
}

TEST(ShaderTestProbe, RelativeCoordinatesAreHeldInsideTheWindow) {
    const std::array<float, 4> tol{0.01f, 0.01f, 0.01f, 0.01f};
    ColorImage im = image2x2({0, 0, 0, 255});
    im.rgba8[(1 * 2 + 1) * 4] = 255;  // (1,1) red
    ProbeRegion p;
    p.relative = true;
    p.area = {1.0, 1.0, 0, 0};  // x = 1.0 · 2 = 2 → held to 1
    p.expected = {1, 0, 0, 1};
    EXPECT_EQ(probeImage(im, p, tol), "");
    p.area = {0.49, 0.0, 0, 0};  // (int)(0.98) = 0
    EXPECT_NE(probeImage(im, p, tol), "");
}

TEST(ShaderTestModelSide, DrawCallIndicesFollowTheModes) {
    EXPECT_EQ(triangleIndices(DrawMode::Triangles, 7), (std::vector<uint32_t>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(triangleIndices(DrawMode::TriangleStrip, 5), (std::vector<uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4}));
    EXPECT_EQ(triangleIndices(DrawMode::TriangleFan, 5), (std::vector<uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
    EXPECT_TRUE(triangleIndices(DrawMode::TriangleFan, 2).empty());
}

TEST(ShaderTestModelSide, WithoutTheInterpreterEveryTestIsSkip) {
    ModelShaderTestEngine model{ModelShaderSeam{}};
    ShaderTest t = parseOk(kHead + "draw rect -1 -1 2 2\nprobe all rgba 0 1 0 1\n");
    RunResult r = runShaderTest(t, model);
    EXPECT_EQ(r.verdict, Verdict::Skip);
    EXPECT_EQ(r.reason, kModelNotLinkedReason);
}

namespace {
// A program for the translation test: attribute locations by name, uniforms
// recorded; its shaders never run (the seam's draw records the call instead).
class RecordingProgram : public ModelShaderProgram {
public:
    std::vector<std::pair<std::string, UniformValue>>* uniforms = nullptr;
    const pl::VaryingLayout& varyingLayout() const override { return layout_; }
    uint32_t attributesRead() const override { return 0b1010; }
    uint32_t colorOutputsWritten() const override { return 1; }
    bool writesFragDepth() const override { return false; }
    bool usesDiscard() const override { return false; }
    void runVertices(const pl::ShaderVertexInput*, size_t, pl::ShaderVertexOutput*) override {}
    void runFragments(const pl::ShaderFragmentInput&, pl::ShaderFragmentOutput&) override {}
    pl::Status setUniform(const std::string& name, const UniformValue& v) override {
        uniforms->emplace_back(name, v);
        return pl::Status::success();
    }
    int attributeLocation(const std::string& name) const override {
        return name == "pos" ? 3 : name == "id" ? 1 : -1;
    }

private:
    pl::VaryingLayout layout_;
};
}  // namespace

TEST(ShaderTestModelSide, VertexDataGoesToTheAttributeLocations) {
    std::vector<pl::ShaderDrawCall> calls;
    std::vector<bool> depthTests;
    std::vector<std::pair<std::string, UniformValue>> uniforms;
    ModelShaderSeam seam;
    seam.compile = [&](const ShaderPairSource& source) {
        EXPECT_EQ(source.attributeBindings.front(), (std::pair<std::string, int>{"piglit_vertex", 0}));
        ModelCompileResult r;
        auto p = std::make_unique<RecordingProgram>();
        p->uniforms = &uniforms;
        r.program = std::move(p);
        return r;
    };
    seam.draw = [&](const pl::ShaderDrawCall& call, pl::ShaderExecutor&, const pl::ShaderDrawState&,
                    const pl::RenderSettings& settings, pl::Frame& frame) {
        calls.push_back(call);
        depthTests.push_back(settings.depthTest);
        EXPECT_EQ(frame.width, 250);
    };
    ModelShaderTestEngine model{seam};
    ShaderTest t = parseOk(kHead + "uniform int k 5\ndraw arrays GL_TRIANGLE_FAN 1 4\n"
                           "[vertex data]\npos/float/vec2 id/int/int\n"
                           "9 9 9\n0.5 -0.5 7\n1 0 8\n2 0 9\n3 0 -1\n");
    RunResult r = runShaderTest(t, model);
    EXPECT_EQ(r.verdict, Verdict::Pass) << r.reason;
    ASSERT_EQ(calls.size(), 1u);
    const pl::ShaderDrawCall& call = calls[0];
    ASSERT_EQ(call.vertices.size(), 4u);  // rows 1..4
    EXPECT_EQ(call.vertices[0].attributes[3], glm::vec4(0.5f, -0.5f, 0.0f, 1.0f));  // vec2: z, w default 0, 1
    int32_t id;
    std::memcpy(&id, &call.vertices[3].attributes[1].x, 4);
    EXPECT_EQ(id, -1);  // an int attribute holds its bits
    EXPECT_EQ(call.vertices[0].attributes[0], glm::vec4(0, 0, 0, 1));  // unbound: GL's current value
    EXPECT_EQ(call.vertices[2].vertexId, 3);
    EXPECT_EQ(call.indices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
    EXPECT_FALSE(depthTests[0]);
    ASSERT_FALSE(uniforms.empty());
    EXPECT_EQ(uniforms.back().first, "k");
    EXPECT_EQ(uniforms.back().second.ints, std::vector<int32_t>{5});
    // the compatibility matrices start as identities (GLSL 1.10: a compatibility context)
    EXPECT_EQ(uniforms.front().first, "gl_ModelViewMatrix");
}

TEST(ShaderTestRequire, ComparedAsShaderRunnerDoes) {
    EngineCapabilities caps;  // GL 4.5, GLSL 4.50
    caps.limits["GL_MAX_VERTEX_ATTRIBS"] = 16;
    caps.extensions = {"GL_ARB_a"};
    auto unmet = [&](const std::string& lines) {
        return unmetRequirement(parseOk("[require]\n" + lines + "\n").require, caps);
    };
    EXPECT_EQ(unmet("GL_MAX_VERTEX_ATTRIBS >= 16"), "");   // 16 ≥ 16
    EXPECT_EQ(unmet("GL_MAX_VERTEX_ATTRIBS >= 5"), "");    // the driver's 16 ≥ 5
    EXPECT_EQ(unmet("GL_MAX_VERTEX_ATTRIBS >= 19"), "needs GL_MAX_VERTEX_ATTRIBS >= 19, the engine has 16");
    EXPECT_EQ(unmet("GL_MAX_VERTEX_ATTRIBS < 8"), "needs GL_MAX_VERTEX_ATTRIBS < 8, the engine has 16");
    EXPECT_NE(unmet("GL_MAX_VARYING_COMPONENTS >= 4"), "");  // a limit the engine does not state
    EXPECT_EQ(unmet("GL >= 4.5"), "");
    EXPECT_EQ(unmet("GL >= 4.6"), "needs GL >= 4.6, the engine offers 4.5");
    EXPECT_EQ(unmet("GL < 3.0"), "needs GL < 3.0, the engine offers 4.5");
    EXPECT_EQ(unmet("GLSL >= 4.50"), "");
    EXPECT_EQ(unmet("GL_ARB_a"), "");
    EXPECT_EQ(unmet("GL_ARB_b"), "needs GL_ARB_b");
    EXPECT_EQ(unmet("!GL_ARB_a"), "needs GL_ARB_a to be absent");
}
