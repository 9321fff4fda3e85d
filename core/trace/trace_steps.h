// Stepping through a recorded frame: the pipeline's stages in order and, within
// a stage, its elements one by one (vertex k, primitive k, fragment k); the
// picture the frame had reached at a step; and the rasterizer's edge test at one
// pixel, read from a primitive's snapped positions.
//
// All of it is read from a Frame-granularity Trace: nothing here runs a stage.
// No GL and no ImGui: the front end's stepper and close-ups draw what this says.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "trace/trace.h"

namespace pl {

// The stages as the stepper walks them (model_engine.h orders the same seven).
enum class PipelineStage : uint8_t { Vertex, Clip, Viewport, Raster, Interpolate, Fragment, Output };
constexpr int kPipelineStageCount = 7;
const char* pipelineStageName(PipelineStage stage);   // "vertex shader", "clip", … for people
const char* pipelineStageId(PipelineStage stage);     // "vertex", "clip", "viewport", … for options
// Accepts the ids, and "divide" for viewport, "depth" for output.
std::optional<PipelineStage> parsePipelineStage(const std::string& text);

// What a stage steps over: vertices (Vertex), primitives (Clip, Viewport, Raster)
// or fragments (Interpolate, Fragment, Output) — the frame's FragmentSummaries.
enum class StepElement : uint8_t { Vertex, Primitive, Fragment };
StepElement stepElementOf(PipelineStage stage);
const char* stepElementName(StepElement element);  // "vertex", "primitive", "fragment"

// One step: element `element` (an index into Trace::vertices, ::primitives or
// ::frameFragments) of `stage`. A stage with no elements has one step, element −1.
struct Step {
    PipelineStage stage = PipelineStage::Vertex;
    int element = 0;
    bool operator==(const Step& o) const { return stage == o.stage && element == o.element; }
    bool operator!=(const Step& o) const { return !(*this == o); }
};

// The ordered list of steps of a trace: every element of the vertex stage, then
// of clip, … then of output. It is not stored; steps are counted.
int elementCount(const Trace& trace, PipelineStage stage);
size_t stepCount(const Trace& trace);
size_t stepIndex(const Trace& trace, Step step);
Step stepAt(const Trace& trace, size_t index);  // index clamped to the list
Step firstStep(const Trace& trace, PipelineStage stage);
Step lastStep(const Trace& trace);
Step nextStep(const Trace& trace, Step step);      // the last step stays
Step previousStep(const Trace& trace, Step step);  // the first step stays
Step clampStep(const Trace& trace, Step step);     // a valid step of the same stage

// The primitive a step is about, if any: primitive k, or fragment k's primitive.
std::optional<uint32_t> stepPrimitive(const Trace& trace, Step step);
// The first of the frame's fragments (Trace::frameFragments) at pixel (x, y), GL window coordinates.
std::optional<uint32_t> firstFragmentAt(const Trace& trace, int x, int y);

// The image as the frame stood after `step` (row 0 at the bottom, as Frame),
// from Trace::frameFragments:
//   vertex, clip, viewport: the clear colour (nothing is rasterized yet);
//   raster k: the pixels covered by primitives 0..k — grey, primitive k orange;
//   interpolate k: fragments 0..k shaded by their interpolated depth z_w
//                  (near light, far dark, scaled to the frame's depth range);
//   fragment k: fragments 0..k that were shaded, with their colour, in the
//               order produced (fragments that failed the early depth test
//               were not shaded and are left out);
//   output k: fragments 0..k that passed the depth test write their colour —
//             after the last step this is the finished frame.
// coverage is 1 where a fragment wrote the pixel.
Frame partialFrame(const Trace& trace, Step step, std::array<uint8_t, 4> clearRgba8);

// The coverage test of one pixel centre against one rasterized primitive, from
// PrimitiveRecord::snapped (1/2^subpixelBits pixel, measured from pixel (0,0)'s
// centre), as stage 4 does it (core/model/stage4_raster.h):
//   edges run counter-clockwise, edge k from vertex ccw[k] to ccw[k+1];
//   E_k(p) = (X_b − X_a)(Y_p − Y_a) − (Y_b − Y_a)(X_p − X_a), exact integers;
//   inside edge k when E_k > 0, or E_k = 0 and edge k is a left edge (dy < 0)
//   or a bottom edge (dy = 0, dx > 0) — the fill rule llvmpipe shows.
struct EdgeTest {
    std::array<int, 3> ccw{0, 1, 2};     // vertex order walked counter-clockwise
    std::array<int64_t, 3> value{};      // E_k at the pixel centre, in subpixel² units
    std::array<bool, 3> inclusive{};     // a left or bottom edge: E = 0 counts as inside
    std::array<bool, 3> inside{};
    std::array<const char*, 3> kind{};   // "left", "right", "top", "bottom"
    std::array<int64_t, 2> centre{};     // the pixel centre in subpixel units
    bool covered = false;
    std::string reason;  // in words: why it is or is not covered
};
// nullopt when the primitive was not rasterized (culled, zero area, clipped away).
std::optional<EdgeTest> edgeTestAt(const PrimitiveRecord& primitive, int x, int y);

}  // namespace pl
