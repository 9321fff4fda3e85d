// The model engine's side of a shader test: the parsed test turned into
// ShaderDrawCalls (one per draw command) around a ModelShaderProgram, drawn
// with the seam's draw function (drawWithShaders) into a Frame the probes read.
// Without a linked interpreter (an empty seam) every test is skip, with
// kModelNotLinkedReason.
#pragma once
#include <memory>

#include "shader_test/model_seam.h"
#include "shader_test/shader_test_run.h"

namespace pl::shadertest {

// The index list of `count` vertices drawn as `mode` (GL 4.6 §10.1.2–10.1.4):
// strips and fans as separate triangles whose last vertex stays the provoking
// one (strip triangle i: i, i+1, i+2 for even i, i+1, i, i+2 for odd i, which
// keeps every triangle's winding; fan triangle i: 0, i+1, i+2).
std::vector<uint32_t> triangleIndices(DrawMode mode, int count);

class ModelShaderTestEngine : public ShaderTestEngine {
public:
    explicit ModelShaderTestEngine(ModelShaderSeam seam, EngineCapabilities caps = EngineCapabilities{});
    const char* name() const override { return "model"; }
    Build begin(const ShaderTest& test) override;
    const EngineCapabilities& capabilities() const override { return caps_; }
    std::string setUniform(const Command& uniform) override;
    void clear(bool color, const std::array<float, 4>& rgba, bool depth, double z) override;
    std::string drawRect(const std::array<float, 4>& xywhNdc) override;
    std::string drawArrays(DrawMode mode, int first, int count) override;
    void setDepthTest(bool enabled) override { depthTest_ = enabled; }
    std::string ortho(double left, double right, double bottom, double top) override;
    ColorImage readColor() override;
    void end() override;

private:
    std::string draw(ShaderDrawCall call);

    ModelShaderSeam seam_;
    EngineCapabilities caps_;
    const ShaderTest* test_ = nullptr;
    std::unique_ptr<ModelShaderProgram> program_;
    Frame frame_;
    bool depthTest_ = false;
};

}  // namespace pl::shadertest
