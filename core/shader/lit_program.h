// The course's shader pair (shaders/lit.vert + lit.frag) for the interpreter,
// assembled exactly as core/gl/gl_program.cpp assembles it for GL, and its
// uniforms set by the names both engines use (core/uniforms.h).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "render_settings.h"
#include "shader/interpreter.h"
#include "uniforms.h"

namespace pl::shader {

// Each stage: "#version 450 core", the QUALIFIER_<varying> defines (and
// GOURAUD), the stage define, then probe.glsl (its hooks empty: no PROBE),
// shading.glsl and the stage's file, each piece named "shaders/<file>".
Expected<std::vector<SourcePiece>> litPieces(const std::string& shaderDir, const RenderSettings& settings,
                                             bool vertexStage);
Expected<std::unique_ptr<GlslInterpreter>> makeLitInterpreter(const std::string& shaderDir,
                                                              const RenderSettings& settings);

// glUniform* for lit.vert/lit.frag's uniforms, as core/gl/gl_engine.cpp sets them.
Status setLitUniforms(GlslInterpreter& shader, const FrameUniforms& frame, const MeshUniforms& mesh);

}  // namespace pl::shader
