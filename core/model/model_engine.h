// The model engine: the pipeline on the CPU, every stage a function of
// (inputs, state) in pipeline order, recording into a Trace as asked.
// This file's .cpp is the one place that orders the stages:
//   1 vertex → 2 clip → 3 divide + viewport → 4 raster → 5 interpolate
//   → 6 fragment → 7 depth test + output.
#pragma once
#include <memory>

#include "engine.h"
#include "render_settings.h"
#include "scene/scene.h"
#include "util/error.h"

namespace pl {

// The largest frame either engine is asked for (a bad --size is an error, not a crash).
constexpr int kMaxFrameSide = 8192;

Status validateSettings(const RenderSettings& settings);

Expected<RenderResult> renderModel(const Scene& scene, const RenderSettings& settings, const TraceRequest& request);
// The same, with the scene shared: a frame trace (TraceRequest::frame) makes its
// primitive and vertex records on demand from the scene it was drawn from
// (Trace::recordSource), which the other form copies for it; a one-pixel trace
// (TraceRequest::pixel) makes its vertex records on demand (Trace::vertexSource),
// which the other form keeps.
Expected<RenderResult> renderModel(std::shared_ptr<const Scene> scene, const RenderSettings& settings,
                                   const TraceRequest& request);

// One pixel's fragments only (window coordinates, origin bottom-left): stages 1–3
// for the whole scene, but stages 4–7 only for the triangles whose bounds hold
// the pixel, at that pixel (a triangle far from it is not even set up). The
// trace holds renderModel's Pixel trace's primitive and fragment records at
// (x, y), bit for bit, but no vertex records, and counts of what it did; the
// frame holds that one pixel, the rest stays zero. For the inspector's what-ifs.
Expected<RenderResult> renderModelPixel(const Scene& scene, const RenderSettings& settings, int x, int y);

}  // namespace pl
