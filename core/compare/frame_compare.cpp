#include "compare/frame_compare.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace pl {

uint64_t FrameComparison::within(int steps) const {
    uint64_t n = 0;
    for (int d = 0; d <= steps && d < int(deltaHistogram.size()); ++d) n += deltaHistogram[d];
    return n;
}

FrameComparison compareFrames(const Frame& a, const Frame& b) {
    FrameComparison c;
    c.width = a.width;
    c.height = a.height;
    c.deltaHistogram.assign(256, 0);
    if (a.width != b.width || a.height != b.height) return c;
    const size_t n = size_t(a.width) * a.height;
    c.diffImage.assign(n * 4, 0);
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
        if (d == 0) {
            out[0] = out[1] = out[2] = 64;
        } else {
            uint8_t v = uint8_t(std::min(255, 64 + d * 16));
            out[0] = v;
            out[1] = v;
        }
    }
    c.meanDelta = c.coveredBoth ? sum / double(c.coveredBoth) : 0.0;
    return c;
}

std::string describeComparison(const FrameComparison& c, const std::string& nameA, const std::string& nameB) {
    char text[512];
    double share1 = c.coveredBoth ? 100.0 * double(c.within(1)) / double(c.coveredBoth) : 100.0;
    std::snprintf(text, sizeof text,
                  "covered by both: %llu px; only %s: %llu; only %s: %llu\n"
                  "colour |delta| (1/255 steps) over pixels covered by both: max %d, mean %.4f, <=1 on %.4f%%\n",
                  (unsigned long long)c.coveredBoth, nameA.c_str(), (unsigned long long)c.coveredOnlyA, nameB.c_str(),
                  (unsigned long long)c.coveredOnlyB, c.maxDelta, c.meanDelta, share1);
    return text;
}

}  // namespace pl
