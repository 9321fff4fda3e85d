#include "trace/trace_steps.h"

#include <algorithm>

namespace pl {

namespace {
constexpr PipelineStage kStages[kPipelineStageCount] = {
    PipelineStage::Vertex,      PipelineStage::Clip,     PipelineStage::Viewport, PipelineStage::Raster,
    PipelineStage::Interpolate, PipelineStage::Fragment, PipelineStage::Output};

// A stage with no elements still has one step (element −1), so it can be shown.
size_t stepsIn(const Trace& trace, PipelineStage stage) {
    return size_t(std::max(1, elementCount(trace, stage)));
}
}  // namespace

const char* pipelineStageName(PipelineStage stage) {
    switch (stage) {
        case PipelineStage::Vertex: return "vertex shader";
        case PipelineStage::Clip: return "clip";
        case PipelineStage::Viewport: return "divide + viewport";
        case PipelineStage::Raster: return "rasterize";
        case PipelineStage::Interpolate: return "interpolate";
        case PipelineStage::Fragment: return "fragment shader";
        case PipelineStage::Output: return "depth test + output";
    }
    return "?";
}

const char* pipelineStageId(PipelineStage stage) {
    switch (stage) {
        case PipelineStage::Vertex: return "vertex";
        case PipelineStage::Clip: return "clip";
        case PipelineStage::Viewport: return "viewport";
        case PipelineStage::Raster: return "raster";
        case PipelineStage::Interpolate: return "interpolate";
        case PipelineStage::Fragment: return "fragment";
        case PipelineStage::Output: return "output";
    }
    return "?";
}

std::optional<PipelineStage> parsePipelineStage(const std::string& text) {
    for (PipelineStage s : kStages)
        if (text == pipelineStageId(s)) return s;
    if (text == "divide") return PipelineStage::Viewport;
    if (text == "depth") return PipelineStage::Output;
    return std::nullopt;
}

StepElement stepElementOf(PipelineStage stage) {
    switch (stage) {
        case PipelineStage::Vertex: return StepElement::Vertex;
        case PipelineStage::Clip:
        case PipelineStage::Viewport:
        case PipelineStage::Raster: return StepElement::Primitive;
        default: return StepElement::Fragment;
    }
}

const char* stepElementName(StepElement element) {
    switch (element) {
        case StepElement::Vertex: return "vertex";
        case StepElement::Primitive: return "primitive";
        case StepElement::Fragment: return "fragment";
    }
    return "?";
}

int elementCount(const Trace& trace, PipelineStage stage) {
    switch (stepElementOf(stage)) {
        case StepElement::Vertex: return int(trace.vertexCount());
        case StepElement::Primitive: return int(trace.primitiveCount());
        case StepElement::Fragment: return int(trace.frameFragments.size());
    }
    return 0;
}

size_t stepCount(const Trace& trace) {
    size_t n = 0;
    for (PipelineStage s : kStages) n += stepsIn(trace, s);
    return n;
}

size_t stepIndex(const Trace& trace, Step step) {
    step = clampStep(trace, step);
    size_t index = 0;
    for (PipelineStage s : kStages) {
        if (s == step.stage) return index + size_t(std::max(0, step.element));
        index += stepsIn(trace, s);
    }
    return index;
}

Step stepAt(const Trace& trace, size_t index) {
    for (PipelineStage s : kStages) {
        size_t n = stepsIn(trace, s);
        if (index < n) return clampStep(trace, Step{s, int(index)});
        index -= n;
    }
    return lastStep(trace);
}

Step firstStep(const Trace& trace, PipelineStage stage) { return clampStep(trace, Step{stage, 0}); }

Step lastStep(const Trace& trace) {
    return clampStep(trace, Step{PipelineStage::Output, elementCount(trace, PipelineStage::Output) - 1});
}

Step nextStep(const Trace& trace, Step step) {
    size_t i = stepIndex(trace, step);
    return i + 1 < stepCount(trace) ? stepAt(trace, i + 1) : lastStep(trace);
}

Step previousStep(const Trace& trace, Step step) {
    size_t i = stepIndex(trace, step);
    return i > 0 ? stepAt(trace, i - 1) : stepAt(trace, 0);
}

Step clampStep(const Trace& trace, Step step) {
    int n = elementCount(trace, step.stage);
    step.element = n == 0 ? -1 : std::clamp(step.element, 0, n - 1);
    return step;
}

std::optional<uint32_t> stepPrimitive(const Trace& trace, Step step) {
    step = clampStep(trace, step);
    if (step.element < 0) return std::nullopt;
    switch (stepElementOf(step.stage)) {
        case StepElement::Primitive: return uint32_t(step.element);
        case StepElement::Fragment: return trace.frameFragments[size_t(step.element)].primitive;
        default: return std::nullopt;
    }
}

std::optional<uint32_t> firstFragmentAt(const Trace& trace, int x, int y) {
    for (size_t i = 0; i < trace.frameFragments.size(); ++i)
        if (trace.frameFragments[i].x == x && trace.frameFragments[i].y == y) return uint32_t(i);
    return std::nullopt;
}

Frame partialFrame(const Trace& trace, Step step, std::array<uint8_t, 4> clear) {
    Frame frame;
    frame.resize(trace.width, trace.height);
    for (size_t i = 0; i < frame.rgba8.size(); i += 4)
        for (int c = 0; c < 4; ++c) frame.rgba8[i + c] = clear[c];
    step = clampStep(trace, step);
    auto write = [&](const FragmentSummary& f, std::array<uint8_t, 4> rgba) {
        if (f.x >= frame.width || f.y >= frame.height) return;
        size_t p = size_t(f.y) * frame.width + f.x;
        for (int c = 0; c < 4; ++c) frame.rgba8[p * 4 + c] = rgba[c];
        frame.coverage[p] = 1;
    };

    switch (step.stage) {
        case PipelineStage::Vertex:
        case PipelineStage::Clip:
        case PipelineStage::Viewport:
            break;
        case PipelineStage::Raster: {
            // Fragments are recorded in primitive order, so the covered pixels of
            // primitives 0..k are a prefix of the fragment list.
            const uint32_t k = uint32_t(std::max(0, step.element));
            for (const FragmentSummary& f : trace.frameFragments) {
                if (f.primitive > k) break;
                write(f, f.primitive == k ? std::array<uint8_t, 4>{255, 150, 40, 255}
                                          : std::array<uint8_t, 4>{110, 110, 110, 255});
            }
            break;
        }
        case PipelineStage::Interpolate: {
            // Depth is what every fragment has interpolated (eq. 14.10); scale
            // the frame's range to grey, near light.
            uint32_t lo = ~0u, hi = 0;
            for (const FragmentSummary& f : trace.frameFragments) {
                lo = std::min(lo, f.depth24);
                hi = std::max(hi, f.depth24);
            }
            const double range = hi > lo ? double(hi - lo) : 1.0;
            for (int i = 0; i <= step.element; ++i) {
                const FragmentSummary& f = trace.frameFragments[size_t(i)];
                uint8_t g = uint8_t(60.0 + 195.0 * (1.0 - double(f.depth24 - lo) / range) + 0.5);
                write(f, {g, g, g, 255});
            }
            break;
        }
        case PipelineStage::Fragment:
        case PipelineStage::Output:
            for (int i = 0; i <= step.element; ++i) {
                const FragmentSummary& f = trace.frameFragments[size_t(i)];
                if (step.stage == PipelineStage::Fragment ? f.shaded : reachedColorBuffer(f.depthTest))
                    write(f, f.rgba8);
            }
            break;
    }
    return frame;
}

std::optional<EdgeTest> edgeTestAt(const PrimitiveRecord& prim, int x, int y) {
    if (prim.fate != PrimitiveFate::Rasterized || prim.doubleAreaSnapped == 0) return std::nullopt;
    EdgeTest t;
    // Walk counter-clockwise whatever the winding (stage 4 does the same).
    t.ccw = prim.doubleAreaSnapped > 0 ? std::array<int, 3>{0, 1, 2} : std::array<int, 3>{0, 2, 1};
    // Pixel centres sit at integer multiples of one pixel in subpixel units.
    const int64_t step = int64_t(1) << prim.subpixelBits;
    t.centre = {int64_t(x) * step, int64_t(y) * step};
    t.covered = true;
    std::string outsideOf, onEdges;
    for (int k = 0; k < 3; ++k) {
        const auto& a = prim.snapped[size_t(t.ccw[k])];
        const auto& b = prim.snapped[size_t(t.ccw[(k + 1) % 3])];
        const int64_t dx = b[0] - a[0], dy = b[1] - a[1];
        // E_k(p) = (X_b − X_a)(Y_p − Y_a) − (Y_b − Y_a)(X_p − X_a)
        t.value[k] = dx * (t.centre[1] - a[1]) - dy * (t.centre[0] - a[0]);
        // Interior to the left of a→b: a downward edge is a left edge, a rightward
        // horizontal one a bottom edge.
        t.kind[k] = dy < 0 ? "left" : dy > 0 ? "right" : dx > 0 ? "bottom" : "top";
        t.inclusive[k] = dy < 0 || (dy == 0 && dx > 0);
        t.inside[k] = t.value[k] > 0 || (t.value[k] == 0 && t.inclusive[k]);
        t.covered = t.covered && t.inside[k];
        const std::string name = "edge " + std::to_string(k) + " (" + t.kind[k] + ")";
        if (!t.inside[k]) outsideOf += (outsideOf.empty() ? "" : ", ") + name;
        if (t.value[k] == 0) onEdges += (onEdges.empty() ? "" : ", ") + name;
    }
    if (!t.covered) {
        t.reason = "not covered: the centre is outside " + outsideOf;
        if (!onEdges.empty())
            t.reason += " — it lies exactly on " + onEdges +
                        ", and only left and bottom edges keep such a centre (fill rule)";
    } else if (!onEdges.empty()) {
        t.reason = "covered: the centre lies exactly on " + onEdges +
                   ", a left/bottom edge, which keeps it (fill rule: the neighbour across that edge does not get it)";
    } else {
        t.reason = "covered: the centre is strictly inside all three edges";
    }
    return t;
}

}  // namespace pl
