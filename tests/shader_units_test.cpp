// Several compilation units in one stage (GL 4.6 §7.3: shader objects of one
// stage attached to a program are linked together), and the fixed-function
// stage standing in for a stage a compatibility test leaves out: piglit's
// repeated [vertex shader] sections (glsl-1.20/linker/link-order-*, the
// glsl-1.10 function-chain16 tests) and its fragment-only tests.
#include "shader_test_util.h"

#include "shader_test/model_seam_link.h"
#include "shader_test/model_shader_test.h"
#include "shader_test/shader_test.h"

using namespace shadertest;
using namespace pl::shader;

namespace {

// Unit A sizes nothing and defines set_position; unit B declares the array
// with its size and only the prototype: in one unit that would be a
// redeclaration and an undefined function, linked it is one array and one call.
const char* kUnitB = "#version 120\n"
                     "vec4 vals[2];\n"
                     "void set_position();\n"
                     "void main() { vals[1] = gl_Vertex; set_position(); }\n";
const char* kUnitA = "// unit A: a comment before #version is allowed (GLSL 1.20 §3.3)\n"
                     "#version 120\n"
                     "vec4 vals[];\n"
                     "void set_position() { gl_Position = vals[1] * 2.0; }\n";
const char* kGreen = "#version 120\nvoid main() { gl_FragColor = vec4(0.0, 1.0, 0.0, 1.0); }\n";

// gl_Position of one vertex whose gl_Vertex is `vertex`.
glm::vec4 positionOf(GlslInterpreter& shader, const glm::vec4& vertex) {
    const int at = shader.attributeLocation("gl_Vertex");
    if (at < 0) {
        ADD_FAILURE() << "gl_Vertex has no location";
        return glm::vec4(0.0f);
    }
    pl::ShaderVertexInput in;
    in.attributes[size_t(at)] = {vertex.x, vertex.y, vertex.z, vertex.w};
    pl::ShaderVertexOutput out;
    shader.runVertices(&in, 1, &out);
    return out.position;
}

pl::shadertest::RunResult runOnModel(const std::string& text) {
    auto test = pl::shadertest::parseShaderTest(text, "units.shader_test");
    if (!test) return {pl::shadertest::Verdict::Error, test.error().message()};
    pl::shadertest::ModelShaderTestEngine model{pl::shadertest::linkedModelSeam(),
                                                pl::shadertest::modelCapabilities()};
    return pl::shadertest::runShaderTest(*test, model);
}

}  // namespace

TEST(ShaderUnits, TwoVertexUnitsShareAGlobalAndCallAcross) {
    for (bool bFirst : {true, false}) {  // attachment order does not matter (link-order-a-b / b-a)
        std::vector<SourcePiece> vertex = bFirst ? std::vector<SourcePiece>{{"b.vert", kUnitB}, {"a.vert", kUnitA, true}}
                                                 : std::vector<SourcePiece>{{"a.vert", kUnitA}, {"b.vert", kUnitB, true}};
        auto made = GlslInterpreter::create(vertex, {{"g.frag", kGreen}});
        ASSERT_TRUE(made) << made.error().message();
        // set_position (unit A) reads the vals[1] main (unit B) wrote: 2 · gl_Vertex.
        EXPECT_EQ(positionOf(**made, {0.5f, -0.25f, 0.0f, 1.0f}), glm::vec4(1.0f, -0.5f, 0.0f, 2.0f))
            << "b first: " << bFirst;
    }
}

TEST(ShaderUnits, PiecesOfOneUnitStayOneUnit) {
    // Without newUnit the second piece continues the first (lit.frag + shading.glsl):
    // it may use what the first declared, and its #version-less text is fine.
    auto made = GlslInterpreter::create({{"v.vert", "#version 120\nfloat half_of(float x);\n"},
                                         {"h.glsl", "float half_of(float x) { return x * 0.5; }\n"
                                                    "void main() { gl_Position = gl_Vertex * half_of(4.0); }\n"}},
                                        {{"g.frag", kGreen}});
    ASSERT_TRUE(made) << made.error().message();
    pl::ShaderVertexInput in;
    in.attributes[size_t((*made)->attributeLocation("gl_Vertex"))] = {1.0f, 0.0f, 0.0f, 1.0f};
    pl::ShaderVertexOutput out;
    (*made)->runVertices(&in, 1, &out);
    EXPECT_EQ(out.position, glm::vec4(2.0f, 0.0f, 0.0f, 2.0f));
}

TEST(ShaderUnits, AnErrorInTheSecondUnitNamesItsPieceAndLine) {
    // The second unit's own #version on line 2 and the error on its line 4,
    // below 3.30 (where "#line L" meant the next line is L + 1) and from 3.30 on.
    for (const char* version : {"#version 120\n", "#version 330\n"}) {
        const std::string second = std::string("// second unit\n") + version + "\nfloat f() { return undeclared; }\n";
        const std::string first = std::string(version) + "void main() { gl_Position = vec4(0.0); }\n";
        auto made = GlslInterpreter::create({{"one.vert", first}, {"two.vert", second, true}}, {{"g.frag", kGreen}});
        ASSERT_FALSE(made);
        EXPECT_EQ(made.error().where, "two.vert:4") << version << made.error().message();
    }
}

TEST(ShaderUnits, FixedFunctionVertexStageForAFragmentOnlyTest) {
    // No [vertex shader]: gl_Vertex through the current matrices. `ortho` makes
    // the projection glOrtho(0, 250, 0, 250), so the rect (0,0)-(125,250) in
    // window units covers the left half only; clear colour on the right.
    auto r = runOnModel("[require]\nGLSL >= 1.10\n"
                        "[fragment shader]\nvoid main() { gl_FragColor = vec4(0.25, 0.5, 0.75, 1.0); }\n"
                        "[test]\nclear color 1.0 0.0 0.0 1.0\nclear\northo\ndraw rect 0 0 125 250\n"
                        "probe rect rgba (0, 0, 125, 250) (0.25, 0.5, 0.75, 1.0)\n"
                        "probe rect rgba (125, 0, 125, 250) (1.0, 0.0, 0.0, 1.0)\n");
    EXPECT_EQ(r.verdict, pl::shadertest::Verdict::Pass) << r.reason;
}

TEST(ShaderUnits, FixedFunctionFragmentStageWritesTheColour) {
    // No [fragment shader]: the fixed-function stage writes gl_Color, here the
    // vertex shader's gl_FrontColor = half the current colour, which without a
    // colour array is GL's initial (1, 1, 1, 1): 0.5 = byte 128 = 0.502.
    auto r = runOnModel("[require]\nGLSL >= 1.10\n"
                        "[vertex shader]\nvoid main() { gl_Position = gl_Vertex; gl_FrontColor = gl_Color * 0.5; }\n"
                        "[test]\ndraw rect -1 -1 2 2\nprobe all rgba 0.5 0.5 0.5 0.5\n");
    EXPECT_EQ(r.verdict, pl::shadertest::Verdict::Pass) << r.reason;
    // And it is not a stage that passes anything: a wrong expectation fails.
    auto wrong = runOnModel("[require]\nGLSL >= 1.10\n"
                            "[vertex shader]\nvoid main() { gl_Position = gl_Vertex; gl_FrontColor = gl_Color * 0.5; }\n"
                            "[test]\ndraw rect -1 -1 2 2\nprobe all rgba 1.0 1.0 1.0 1.0\n");
    EXPECT_EQ(wrong.verdict, pl::shadertest::Verdict::Fail) << wrong.reason;
}

TEST(ShaderUnits, ACompileErrorNamesTheLineOfItsOwnSection) {
    // Both vertex sections come from one file; the error is on file line 7, in
    // the second section (the first would put it at line 5 or below).
    auto r = runOnModel("[require]\nGLSL >= 1.10\n"
                        "[vertex shader]\nvoid main() { gl_Position = gl_Vertex; }\n"
                        "[vertex shader]\nfloat f() {\n    return undeclared;\n}\n"
                        "[test]\ndraw rect -1 -1 2 2\n");
    EXPECT_EQ(r.verdict, pl::shadertest::Verdict::Fail);
    EXPECT_NE(r.reason.find("units.shader_test:7:"), std::string::npos) << r.reason;
    EXPECT_EQ(r.reason.find('@'), std::string::npos) << r.reason;
}

// A uniform belongs to the program: an initializer written in the vertex stage
// sets the uniform the fragment stage declares without one (GLSL 4.50 §4.3.5;
// piglit's uniform-initializer/fs-*-set-by-other-stage), whichever stage reads it.
TEST(ShaderUnits, AUniformInitializerInOneStageSetsTheOther) {
    const char* vertex = "#version 120\nuniform float uf = 5.75;\nuniform vec2 uv = vec2(-2.5, 0.125);\n"
                         "void main() { gl_Position = gl_Vertex; }\n";
    const char* fragment = "#version 120\nuniform float uf;\nuniform vec2 uv;\n"
                           "void main() { gl_FragColor = vec4(uf, uv, 1.0); }\n";
    auto made = GlslInterpreter::create({{"i.vert", vertex}}, {{"i.frag", fragment}});
    ASSERT_TRUE(made) << made.error().message();
    shadertest::Fragments f(1);
    f.run(**made);
    for (int l = 0; l < pl::kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), 5.75f) << l;
        EXPECT_EQ(f.color(1, l), -2.5f) << l;
        EXPECT_EQ(f.color(2, l), 0.125f) << l;
    }
}

// ftransform() is gl_ModelViewProjectionMatrix · gl_Vertex (GLSL 1.10 §8.5); glslang
// declares it without a body, and the interpreter once gave (0, 0, 0, 0) for it.
TEST(ShaderUnits, FtransformIsTheMatrixTimesTheVertex) {
    auto made = GlslInterpreter::create({{"f.vert", "#version 110\nvoid main() { gl_Position = ftransform(); }\n"}},
                                        {{"g.frag", kGreen}});
    ASSERT_TRUE(made) << made.error().message();
    // Column-major: x scaled by 2, y by 3, and a translation of (0.25, 0, 0).
    const float mvp[16] = {2, 0, 0, 0, 0, 3, 0, 0, 0, 0, 1, 0, 0.25f, 0, 0, 1};
    ASSERT_TRUE((*made)->setUniform("gl_ModelViewProjectionMatrix", mvp, 16));
    EXPECT_EQ(positionOf(**made, {0.5f, -0.25f, 0.0f, 1.0f}), glm::vec4(1.25f, -0.75f, 0.0f, 1.0f));
}

// The compatibility state uniforms start as a GL context starts them (gl_LightSource,
// gl_FrontMaterial, gl_Fog, gl_Point, gl_DepthRange …): the file's header works the
// expected values out from the GL 2.1 spec's initial state; gl_shader_test_test runs
// the same file on llvmpipe (piglit's glsl-fs-statevar-call, gl_lightsource_indirect
// and gl_DepthRangeParameters read them).
// (vertex_color_clamp.shader_test: the colours a vertex shader writes are clamped
// before they are interpolated; piglit's glsl-clamp-vertex-color.)
TEST(ShaderUnits, CompatibilityStateStartsAsAContextStartsIt) {
    for (const char* name : {"compatibility_state.shader_test", "vertex_color_clamp.shader_test"}) {
        auto test = pl::shadertest::loadShaderTest(std::string(PIPELENS_TEST_DATA) + "/shader_test/" + name);
        ASSERT_TRUE(test.ok()) << test.error().message();
        pl::shadertest::ModelShaderTestEngine model{pl::shadertest::linkedModelSeam(),
                                                    pl::shadertest::modelCapabilities()};
        pl::shadertest::RunResult r = pl::shadertest::runShaderTest(*test, model);
        EXPECT_EQ(r.verdict, pl::shadertest::Verdict::Pass) << name << ": " << r.reason;
    }
}

