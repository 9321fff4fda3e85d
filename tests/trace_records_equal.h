// Bitwise equality of trace records, for tests that hold two ways of making the
// same records against each other (a pixel-only run against the frame's Pixel
// trace, records made on demand against kept ones).
#pragma once

#include <cstring>

#include "trace/trace.h"

namespace pl::test {

// One field by its bits (floats too: -0 and NaN payloads count).
template <class T>
bool same(const T& a, const T& b) {
    return std::memcmp(&a, &b, sizeof(T)) == 0;
}

inline bool sameVertex(const ClippedVertex& a, const ClippedVertex& b) {
    return same(a.posClip, b.posClip) && same(a.posWindow, b.posWindow) && same(a.invW, b.invW) &&
           same(a.clipWeights, b.clipWeights) && a.sourceVertex == b.sourceVertex && same(a.varyings, b.varyings);
}

// Every field but the three clipped vertices (sameVertex each).
inline bool samePrimitiveFields(const PrimitiveRecord& f, const PrimitiveRecord& g) {
    return f.mesh == g.mesh && f.triangle == g.triangle && f.vertexRecords == g.vertexRecords &&
           f.clipPlanesCrossed == g.clipPlanesCrossed && f.fanIndex == g.fanIndex && f.fanCount == g.fanCount &&
           f.snapped == g.snapped && f.subpixelBits == g.subpixelBits && f.doubleAreaSnapped == g.doubleAreaSnapped &&
           f.frontFacing == g.frontFacing && f.fate == g.fate && f.fragmentCount == g.fragmentCount;
}

inline bool samePrimitive(const PrimitiveRecord& f, const PrimitiveRecord& g) {
    bool v = true;
    for (int k = 0; k < 3; ++k) v = v && sameVertex(f.v[k], g.v[k]);
    return v && samePrimitiveFields(f, g);
}

}  // namespace pl::test
