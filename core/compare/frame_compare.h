// Holding one frame against another (model against GL): which pixels one engine
// covered and the other did not, and how far apart the colours are, in 1/255 steps.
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
    // An RGBA8 picture of the differences (row 0 at the bottom): grey = same,
    // red = only A covered, blue = only B covered, yellow ramp = |Δ| scaled ×16.
    std::vector<uint8_t> diffImage;
};

FrameComparison compareFrames(const Frame& a, const Frame& b);
std::string describeComparison(const FrameComparison& c, const std::string& nameA, const std::string& nameB);

}  // namespace pl
