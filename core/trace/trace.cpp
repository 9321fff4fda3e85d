#include "trace/trace.h"

namespace pl {

const char* primitiveFateName(PrimitiveFate fate) {
    switch (fate) {
        case PrimitiveFate::Rasterized: return "rasterized";
        case PrimitiveFate::ClippedAway: return "clipped away: outside the clip volume";
        case PrimitiveFate::NonFinite: return "dropped: NaN or Inf position";
        case PrimitiveFate::ZeroArea: return "culled: zero area after snapping";
        case PrimitiveFate::CulledBack: return "culled: back-facing";
        case PrimitiveFate::CulledFront: return "culled: front-facing";
    }
    return "?";
}

std::vector<const FragmentRecord*> Trace::fragmentsAt(int x, int y) const {
    std::vector<const FragmentRecord*> out;
    for (const FragmentRecord& f : fragments)
        if (f.x == x && f.y == y) out.push_back(&f);
    return out;
}

size_t Trace::recordBytes() const {
    return vertices.size() * sizeof(VertexRecord) + primitives.size() * sizeof(PrimitiveRecord) +
           fragments.size() * sizeof(FragmentRecord) + frameFragments.size() * sizeof(FragmentSummary) +
           lightTerms.size() * sizeof(LightTermRecord);
}

const char* depthResultName(DepthResult result) {
    switch (result) {
        case DepthResult::Passed: return "passed";
        case DepthResult::Failed: return "failed";
        case DepthResult::Disabled: return "disabled";
        case DepthResult::Discarded: return "discarded";
    }
    return "?";
}

}  // namespace pl
