#include "compare/frame_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace pl {

uint64_t FrameComparison::within(int steps) const {
    uint64_t n = 0;
    for (int d = 0; d <= steps && d < int(deltaHistogram.size()); ++d) n += deltaHistogram[d];
    return n;
}

namespace {

// At a pixel whose stored depths differ: which of A's fragments A kept, and
// which of them B's depth points to.
struct DepthWitness {
    uint32_t depthB = 0;
    int64_t keptByA = -1;       // primitive index of A's last passing fragment
    int64_t nearestToB = -1;    // primitive index of A's fragment nearest B's depth
    uint32_t nearestSteps = std::numeric_limits<uint32_t>::max();
};

uint64_t sourceTriangleKey(const Trace& trace, int64_t primitive) {
    const PrimitiveOrigin p = trace.primitiveOrigin(size_t(primitive));
    return (uint64_t(p.mesh) << 32) | p.triangle;
}

// Counts flips among the pixels listed in `slotOfPixel` and marks them in the image.
uint64_t countFlips(const Trace& trace, const Frame& a, std::vector<int32_t>& slotOfPixel,
                    std::vector<DepthWitness>& witnesses, std::vector<uint8_t>& diffImage) {
    for (const FragmentSummary& f : trace.frameFragments) {
        if (f.x >= a.width || f.y >= a.height || f.primitive >= trace.primitiveCount()) continue;
        const size_t i = size_t(f.y) * a.width + f.x;
        if (slotOfPixel[i] < 0) continue;
        DepthWitness& w = witnesses[size_t(slotOfPixel[i])];
        if (reachedColorBuffer(f.depthTest)) w.keptByA = f.primitive;
        const uint32_t steps = f.depth24 > w.depthB ? f.depth24 - w.depthB : w.depthB - f.depth24;
        if (steps < w.nearestSteps) {  // strictly nearer: the earliest wins a tie, as GL_LESS keeps it
            w.nearestSteps = steps;
            w.nearestToB = f.primitive;
        }
    }
    uint64_t flips = 0;
    for (size_t i = 0; i < slotOfPixel.size(); ++i) {
        if (slotOfPixel[i] < 0) continue;
        const DepthWitness& w = witnesses[size_t(slotOfPixel[i])];
        if (w.keptByA < 0 || w.nearestToB < 0) continue;
        if (sourceTriangleKey(trace, w.keptByA) == sourceTriangleKey(trace, w.nearestToB)) continue;
        ++flips;
        uint8_t* out = &diffImage[i * 4];
        out[0] = 255;
        out[1] = 0;
        out[2] = 255;
    }
    return flips;
}

}  // namespace

FrameComparison compareFrames(const Frame& a, const Frame& b, const Trace* aFrameTrace) {
    FrameComparison c;
    c.width = a.width;
    c.height = a.height;
    c.deltaHistogram.assign(256, 0);
    if (a.width != b.width || a.height != b.height) return c;
    const size_t n = size_t(a.width) * a.height;
    c.diffImage.assign(n * 4, 0);
    const bool checkFlips = aFrameTrace && aFrameTrace->request.wantsFrame();
    std::vector<int32_t> slotOfPixel;
    std::vector<DepthWitness> witnesses;
    if (checkFlips) slotOfPixel.assign(n, -1);
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) {
        uint8_t* out = &c.diffImage[i * 4];
        out[3] = 255;
        bool ca = a.coverage[i] != 0, cb = b.coverage[i] != 0;
        if (ca != cb) {
            ++(ca ? c.coveredOnlyA : c.coveredOnlyB);
            out[0] = ca ? 255 : 0;
            out[2] = cb ? 255 : 0;
            continue;
        }
        if (!ca) continue;
        ++c.coveredBoth;
        int d = 0;
        for (int k = 0; k < 4; ++k) d = std::max(d, std::abs(int(a.rgba8[i * 4 + k]) - int(b.rgba8[i * 4 + k])));
        ++c.deltaHistogram[d];
        c.maxDelta = std::max(c.maxDelta, d);
        sum += d;
        const uint32_t za = a.depth24[i], zb = b.depth24[i];
        const uint32_t depthSteps = za > zb ? za - zb : zb - za;
        if (depthSteps != 0) {
            ++c.depthMismatches;
            c.maxDepthSteps = std::max(c.maxDepthSteps, depthSteps);
            if (checkFlips) {
                slotOfPixel[i] = int32_t(witnesses.size());
                witnesses.push_back(DepthWitness{zb});
            }
        }
        if (d != 0) {
            uint8_t v = uint8_t(std::min(255, 64 + d * 16));
            out[0] = v;
            out[1] = v;
        } else if (depthSteps != 0) {
            out[1] = 160;
            out[2] = 160;
        } else {
            out[0] = out[1] = out[2] = 64;
        }
    }
    c.meanDelta = c.coveredBoth ? sum / double(c.coveredBoth) : 0.0;
    if (checkFlips) {
        c.flipsKnown = true;
        if (!witnesses.empty()) c.depthFlips = countFlips(*aFrameTrace, a, slotOfPixel, witnesses, c.diffImage);
    }
    return c;
}

std::string describeComparison(const FrameComparison& c, const std::string& nameA, const std::string& nameB) {
    char text[1024];
    double share1 = c.coveredBoth ? 100.0 * double(c.within(1)) / double(c.coveredBoth) : 100.0;
    char flips[160];
    if (c.flipsKnown)
        std::snprintf(flips, sizeof flips, "%llu", (unsigned long long)c.depthFlips);
    else
        std::snprintf(flips, sizeof flips, "not counted (needs %s's frame trace)", nameA.c_str());
    std::snprintf(text, sizeof text,
                  "covered by both: %llu px; only %s: %llu; only %s: %llu\n"
                  "colour |delta| (1/255 steps) over pixels covered by both: max %d, mean %.4f, <=1 on %.4f%%\n"
                  "depth24 over pixels covered by both: %llu differ, max %u steps\n"
                  "depth-test verdict flips (a different triangle won the pixel): %s\n",
                  (unsigned long long)c.coveredBoth, nameA.c_str(), (unsigned long long)c.coveredOnlyA, nameB.c_str(),
                  (unsigned long long)c.coveredOnlyB, c.maxDelta, c.meanDelta, share1,
                  (unsigned long long)c.depthMismatches, c.maxDepthSteps, flips);
    return text;
}

}  // namespace pl
