// The model's pipeline for any shader pair: stages 2–5 and 7 around a
// ShaderExecutor (core/shader/shader_executor.h) that stands for stages 1 and 6.
// Used for piglit's shader tests and for scenes drawn with a student's shaders;
// the built-in lit shaders go through the same stages (their C++ twin is one
// ShaderExecutor).
#pragma once
#include <cstdint>
#include <vector>

#include "render_settings.h"
#include "shader/shader_executor.h"
#include "trace/trace.h"

namespace pl {

// The GL state a draw call sets beyond what RenderSettings holds (size, depth
// test and range, cull mode, provoking vertex; its qualifiers and shading
// options are the built-in shaders' and are ignored here: the executor's
// VaryingLayout carries each varying's qualifier).
struct ShaderDrawState {
    bool depthWrite = true;          // glDepthMask
    bool frontFaceCcw = true;        // glFrontFace(GL_CCW)
};

struct ShaderDrawCall {
    std::vector<ShaderVertexInput> vertices;  // already per-vertex (indices resolved by the caller or below)
    std::vector<uint32_t> indices;            // triangles (three per triangle); empty: 0, 1, 2, …
};

// Draws `call` into `target` (which keeps its earlier contents: a clear is the
// caller's; its size is the framebuffer's). Colour output 0 goes to rgba8 with
// llvmpipe's unorm8 rounding; depth as stages 5 and 7 do it.
void drawWithShaders(const ShaderDrawCall& call, ShaderExecutor& shaders, const ShaderDrawState& state,
                     const RenderSettings& settings, Frame& target);

}  // namespace pl
