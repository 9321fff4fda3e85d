// Two frames pixel by pixel, for tests that hold a path to another bit for bit:
// every pixel's four colour bytes (uncovered ones too: the clear colour counts),
// depth24 and coverage. compareFrames (core/compare) measures colour only where
// both cover, which is right for model against GL but weaker than these tests need.
#pragma once
#include <cstddef>
#include <cstring>

#include "trace/trace.h"

namespace pl::test {

struct FrameDifference {
    size_t colour = 0, depth = 0, coverage = 0;  // pixels that differ in each
    size_t covered = 0;                          // pixels `a` covers (0: the test proves nothing)
};

inline FrameDifference differ(const Frame& a, const Frame& b) {
    FrameDifference d;
    for (size_t p = 0; p < a.depth24.size(); ++p) {
        d.colour += std::memcmp(&a.rgba8[p * 4], &b.rgba8[p * 4], 4) != 0;
        d.depth += a.depth24[p] != b.depth24[p];
        d.coverage += a.coverage[p] != b.coverage[p];
        d.covered += a.coverage[p] != 0;
    }
    return d;
}

}  // namespace pl::test
