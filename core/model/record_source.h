// A model frame trace's primitive and vertex records, made on demand
// (Trace::recordSource): internal to core/model, see record_source.cpp.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "model/frame_state.h"
#include "scene/scene.h"

namespace pl {

// Stage 1's record of vertex i of mesh m, from its vertex shader outputs.
VertexRecord makeVertexRecord(const Mesh& mesh, uint32_t m, size_t i, const VertexOutput& out, const Viewport& viewport);

// The record source of a frame drawn from `scene` with `from`'s settings and
// uniforms: `primitiveCount` records numbered by source triangle except for
// `fanRuns`, vertex records numbered from each mesh's `meshVertexBase`.
std::shared_ptr<const RecordSource> makeModelRecordSource(std::shared_ptr<const Scene> scene, const FrameState& from,
                                                          uint32_t primitiveCount, std::vector<FanRun> fanRuns,
                                                          std::vector<uint32_t> meshVertexBase);

}  // namespace pl
