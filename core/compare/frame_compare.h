// Holding one frame against another (model against GL): which pixels one engine
// covered and the other did not, how far apart the colours are in 1/255 steps,
// how far apart the stored 24-bit depths are, and where the depth test let a
// different surface win.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "trace/trace.h"

namespace pl {

struct FrameComparison {
    int width = 0, height = 0;
    uint64_t coveredBoth = 0;
    uint64_t coveredOnlyA = 0, coveredOnlyB = 0;  // coverage mismatches
    int maxDelta = 0;               // max over channels and pixels covered by both, in 1/255
    double meanDelta = 0.0;         // mean over those pixels of the max channel |Δ|
    std::vector<uint64_t> deltaHistogram;  // [d] = pixels whose max channel |Δ| is d (0..255)
    uint64_t within(int steps) const;      // covered-by-both pixels with |Δ| ≤ steps

    // Depth over pixels covered by both: how many stored depth24 values differ, by
    // how many steps of 1/(2^24 − 1) at most.
    uint64_t depthMismatches = 0;
    uint32_t maxDepthSteps = 0;
    // Depth-test verdict flips: pixels where the two engines kept fragments of
    // different source triangles. Known only when A's frame trace was given
    // (see compareFrames); flipsKnown says whether they were counted.
    bool flipsKnown = false;
    uint64_t depthFlips = 0;

    // An RGBA8 picture of the differences (row 0 at the bottom): dark grey = same,
    // red = only A covered, blue = only B covered, magenta = a different surface won
    // the depth test, yellow ramp = colour |Δ| scaled ×16, cyan = same colour but
    // depth24 differs.
    std::vector<uint8_t> diffImage;

    // Same coverage, same stored depth and colour everywhere, no flip.
    bool identical() const {
        return coveredOnlyA == 0 && coveredOnlyB == 0 && maxDelta == 0 && depthMismatches == 0 && depthFlips == 0;
    }
};

// `aFrameTrace` (optional) is A's trace at Frame granularity: every fragment of
// A's frame with its primitive and depth. With it, a pixel whose depths differ
// is checked for a flip: B's stored depth is matched to the nearest of A's
// fragments there (the earliest on a tie, as GL_LESS keeps it), and a flip is
// counted when that fragment's source triangle is not the one A kept.
FrameComparison compareFrames(const Frame& a, const Frame& b, const Trace* aFrameTrace = nullptr);
std::string describeComparison(const FrameComparison& c, const std::string& nameA, const std::string& nameB);

}  // namespace pl
