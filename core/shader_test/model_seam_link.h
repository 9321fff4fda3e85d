// The one place the model engine's GLSL interpreter is wired into shader
// tests (the CLI's `shader-test` and the piglit sample test both take their
// seam from here). Until the interpreter is merged it returns an empty seam,
// and the model's verdict is skip with kModelNotLinkedReason.
#pragma once
#include "shader_test/model_seam.h"
#include "shader_test/shader_test_run.h"

namespace pl::shadertest {

ModelShaderSeam linkedModelSeam();

// What the model engine offers for [require]: GL 4.5, GLSL 4.50, and the
// limits the ShaderExecutor contract fixes (GL_MAX_VERTEX_ATTRIBS =
// kMaxVertexAttributes, GL_MAX_DRAW_BUFFERS = kMaxColorOutputs); extensions and
// the other limits are the interpreter's to declare when it is wired in.
EngineCapabilities modelCapabilities();

}  // namespace pl::shadertest
