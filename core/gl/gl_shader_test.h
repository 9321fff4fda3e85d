// The GL engine's side of a piglit shader test: llvmpipe through OSMesa, run
// as shader_runner runs it — a fresh context per test (piglit starts a process
// per test), core profile for GL ≥ 3.1 unless the test says COMPAT, otherwise
// compatibility (both GL 4.5 on llvmpipe 22.3); an rgba8 "window" of the
// test's SIZE (250×250 by default), a 24-bit depth buffer only with
// "depthbuffer"; the sources with their own #version (or the GLSL
// requirement's, put in front); piglit_vertex bound to location 0 and
// piglit_texcoord to 1 before linking; `draw rect` to piglit_vertex, or
// through glVertexPointer (gl_Vertex) when the program has no piglit_vertex.
#pragma once
#include <memory>

#include "shader_test/shader_test_run.h"

namespace pl::shadertest {

class GlShaderTestEngine : public ShaderTestEngine {
public:
    GlShaderTestEngine();
    ~GlShaderTestEngine() override;
    const char* name() const override { return "gl"; }
    Build begin(const ShaderTest& test) override;
    const EngineCapabilities& capabilities() const override { return caps_; }
    std::string setUniform(const Command& uniform) override;
    void clear(bool color, const std::array<float, 4>& rgba, bool depth, double z) override;
    std::string drawRect(const std::array<float, 4>& xywhNdc) override;
    std::string drawArrays(DrawMode mode, int first, int count) override;
    void setDepthTest(bool enabled) override;
    std::string ortho(double left, double right, double bottom, double top) override;
    ColorImage readColor() override;
    void end() override;
    std::string renderer() const { return renderer_; }

private:
    struct State;  // the context and the GL objects of one test (gl_shader_test.cpp)
    std::unique_ptr<State> state_;
    std::string setBlockMember(const Command& uniform);  // a uniform-block member, into its buffer
    EngineCapabilities caps_;
    std::string renderer_;
};

}  // namespace pl::shadertest
