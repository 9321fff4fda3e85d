// The model's pipeline for any shader pair: stages 2–5 and 7 around a
// ShaderExecutor (core/shader/shader_executor.h) that stands for stages 1 and 6.
// Used for piglit's shader tests and for scenes drawn with a student's shaders;
// the built-in lit shaders go through the same stages (their C++ twin is one
// ShaderExecutor).
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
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
    std::optional<CullMode> cull;    // a mesh's own cull mode (Mesh::cull), else RenderSettings::cull
    bool blend = false;              // glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA) (stage7_output.h)
    // A picked pixel (GL window coordinates, issue 11 item 3): the calls of the
    // fragment shader whose lanes hold it go to `pickedRun` instead of
    // runFragments, with the lane (in.covered 0 there if it failed the early
    // depth test: it runs as a helper, so its values are still there) — e.g.
    // the interpreter's runFragmentsRecorded; with the source triangle's three
    // vertices (indices into the call's). Every other quad runs as usual,
    // so the cost is the recorded calls only (one per triangle at the pixel).
    // One pixel lies in one tile: the calls come from one thread, in draw order.
    int pickedX = -1, pickedY = -1;
    std::function<void(const ShaderFragmentInput&, ShaderFragmentOutput&, int lane,
                       const std::array<uint32_t, 3>& sourceVertices)>
        pickedRun;
    // Only the tile that holds the picked pixel is rasterized and shaded (the
    // target's other pixels keep what they held): what the pixel's records
    // need — its fragments and their depth tests see no other pixel — for the
    // vertex stage and setup, not a frame of fragment shading.
    bool pickedTileOnly = false;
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
