// The model engine: the pipeline on the CPU, every stage a function of
// (inputs, state) in pipeline order, recording into a Trace as asked.
// This file's .cpp is the one place that orders the stages:
//   1 vertex → 2 clip → 3 divide + viewport → 4 raster → 5 interpolate
//   → 6 fragment → 7 depth test + output.
#pragma once
#include "engine.h"
#include "render_settings.h"
#include "scene/scene.h"
#include "util/error.h"

namespace pl {

// The largest frame either engine is asked for (a bad --size is an error, not a crash).
constexpr int kMaxFrameSide = 8192;

Status validateSettings(const RenderSettings& settings);

Expected<RenderResult> renderModel(const Scene& scene, const RenderSettings& settings, const TraceRequest& request);

}  // namespace pl
