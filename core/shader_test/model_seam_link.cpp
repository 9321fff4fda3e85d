#include "shader_test/model_seam_link.h"

namespace pl::shadertest {

ModelShaderSeam linkedModelSeam() {
    ModelShaderSeam seam;
    // After the interpreter (core/shader) and drawWithShaders are merged:
    //   seam.compile = <the interpreter's compile-for-model function>;
    //   seam.draw = drawWithShaders;
    return seam;
}

EngineCapabilities modelCapabilities() {
    EngineCapabilities caps;
    caps.glVersion = 45;
    caps.glslVersion = 450;
    caps.limits["GL_MAX_VERTEX_ATTRIBS"] = kMaxVertexAttributes;
    caps.limits["GL_MAX_DRAW_BUFFERS"] = kMaxColorOutputs;
    return caps;
}

}  // namespace pl::shadertest
