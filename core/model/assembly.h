// Stages 2–4 (setup) of the model engine: clip (stage2_clip), divide + viewport
// (stage3_viewport) and triangle setup (stage4_raster) of each source triangle,
// in submission order. Internal to core/model: model_engine.cpp runs it for a
// frame or a picked pixel, record_source.cpp for one triangle's records.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "model/frame_state.h"
#include "scene/scene.h"

namespace pl {

// Stages 2–4 (setup) for one source triangle: clip, divide + viewport, and
// triangle setup of each triangle of the clipped polygon's fan.
void assembleSourceTriangle(const FrameState& st, uint32_t meshIndex, uint32_t triangle,
                            const std::array<uint32_t, 3>& vertexRecords, const std::array<const VertexOutput*, 3>& vs,
                            const std::array<const VertexInWindow*, 3>& ws, AssemblyOutput& out);

// assembleSourceTriangle, noting a source triangle that made other than one
// record of a frame trace whose records are made on demand.
void assembleTriangle(const FrameState& st, uint32_t meshIndex, uint32_t triangle,
                      const std::array<uint32_t, 3>& vertexRecords, const std::array<const VertexOutput*, 3>& vs,
                      const std::array<const VertexInWindow*, 3>& ws, AssemblyOutput& out);

// Stages 2–4 (setup) for every triangle, in ordered chunks. Fills `outputs` (which
// own the triangles) and `kept`, the triangles to rasterize in submission order
// (both emptied first, keeping their room: FrameScratch); appends records and
// counts to the trace.
void runAssembly(const Scene& scene, const FrameState& st, int threads, const VertexStageOutput& vertexStage,
                 std::vector<AssemblyOutput>& outputs, KeptTriangles& kept, Trace& trace, uint32_t& recordCount,
                 std::vector<FanRun>& fanRuns);

}  // namespace pl
