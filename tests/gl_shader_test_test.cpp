// The GL side of shader tests on hand-written files (tests/data/shader_test)
// whose verdicts follow from GL's rules (each file says why), and the CLI's
// verdict lines for them.
#include <gtest/gtest.h>

#include "gl/gl_context.h"
#include "gl/gl_shader_test.h"
#include "shader_test/shader_test_run.h"

using namespace pl::shadertest;

namespace {

RunResult runGl(const std::string& name) {
    auto test = loadShaderTest(std::string(PIPELENS_TEST_DATA) + "/shader_test/" + name);
    EXPECT_TRUE(test.ok()) << (test.ok() ? "" : test.error().message());
    if (!test.ok()) return {Verdict::Error, test.error().message()};
    GlShaderTestEngine gl;
    return runShaderTest(*test, gl);
}

bool haveGl() {
    static bool ok = pl::GlContext::createHeadless().ok();
    return ok;
}

}  // namespace

TEST(GlShaderTest, GreenWindowPasses) {
    if (!haveGl()) GTEST_SKIP() << "no OSMesa context";
    RunResult r = runGl("pass_solid.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Pass) << r.reason;
}

TEST(GlShaderTest, FailNamesTheFirstBadPixel) {
    if (!haveGl()) GTEST_SKIP() << "no OSMesa context";
    RunResult r = runGl("fail_probe.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Fail);
    EXPECT_EQ(r.reason, "line 19: probe at (125,0): expected 0 255 0 255, observed 255 0 0 255 (bytes)");
}

TEST(GlShaderTest, UncoveredSectionAndUnmetVersionSkip) {
    if (!haveGl()) GTEST_SKIP() << "no OSMesa context";
    RunResult r = runGl("skip_geometry.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Skip);
    EXPECT_EQ(r.reason, "line 7: section [geometry shader]");
    r = runGl("skip_version.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Skip);
    EXPECT_EQ(r.reason, "needs GLSL >= 4.60, the engine offers 4.50");
}

TEST(GlShaderTest, ExpectedLinkErrorPasses) {
    if (!haveGl()) GTEST_SKIP() << "no OSMesa context";
    RunResult r = runGl("link_error.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Pass) << r.reason;
}

TEST(GlShaderTest, VertexDataUniformsAndCoreProfile) {
    if (!haveGl()) GTEST_SKIP() << "no OSMesa context";
    RunResult r = runGl("vertex_data_uniforms.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Pass) << r.reason;
}

TEST(GlShaderTest, UniformBlockMembersGoIntoTheirBuffers) {
    // uniform_blocks.shader_test: values by hand in its header (the transposed
    // matrix gives (m * (1,0)).y = 0.3 and fails the probe).
    if (!haveGl()) GTEST_SKIP() << "no OSMesa context";
    RunResult r = runGl("uniform_blocks.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Pass) << r.reason;
}

TEST(GlShaderTest, CompatibilityStateStartsAsTheSpecSays) {
    // compatibility_state.shader_test: the GL 2.1 initial state, worked out in its header.
    if (!haveGl()) GTEST_SKIP() << "no OSMesa context";
    RunResult r = runGl("compatibility_state.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Pass) << r.reason;
    // vertex_color_clamp.shader_test: the vertex colours clamped to [0, 1], by hand in its header.
    r = runGl("vertex_color_clamp.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Pass) << r.reason;
}

TEST(GlShaderTest, DepthBufferAndOrthoRects) {
    if (!haveGl()) GTEST_SKIP() << "no OSMesa context";
    RunResult r = runGl("depth_ortho.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Pass) << r.reason;
}

TEST(GlShaderTest, ToleranceCommandWidensLaterProbes) {
    if (!haveGl()) GTEST_SKIP() << "no OSMesa context";
    RunResult r = runGl("tolerance.shader_test");
    EXPECT_EQ(r.verdict, Verdict::Fail);
    EXPECT_EQ(r.reason, "line 14: probe at (10,10): expected 0.45 0.4 0.4 1, observed 0.4 0.4 0.4 1");
}

TEST(GlShaderTest, CompileErrorIsAFailNamingTheFileLine) {
    if (!haveGl()) GTEST_SKIP() << "no OSMesa context";
    auto test = parseShaderTest(
        "[require]\nGLSL >= 1.10\n[vertex shader passthrough]\n[fragment shader]\n"
        "void main()\n{\n  gl_FragColor = undeclared;\n}\n",
        "bad.shader_test");
    ASSERT_TRUE(test.ok());
    GlShaderTestEngine gl;
    RunResult r = runShaderTest(*test, gl);
    EXPECT_EQ(r.verdict, Verdict::Fail);
    // line 7 of the file: the #version put in front is not counted
    EXPECT_EQ(r.reason.rfind("fragment shader failed to compile: bad.shader_test:7: error:", 0), 0u) << r.reason;
}
