#include "trace/trace.h"

#include <algorithm>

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

PrimitiveRecord Trace::primitive(size_t index) const {
    if (!recordSource) return primitives_.at(index);
    PrimitiveRecord p = recordSource->primitive(index);
    // frameFragments are in primitive order: this primitive's are one run.
    auto less = [](const FragmentSummary& f, uint32_t i) { return f.primitive < i; };
    auto begin = std::lower_bound(frameFragments.begin(), frameFragments.end(), uint32_t(index), less);
    auto end = std::lower_bound(begin, frameFragments.end(), uint32_t(index) + 1, less);
    p.fragmentCount = uint32_t(end - begin);
    return p;
}

VertexRecord Trace::vertex(size_t index) const {
    if (recordSource) return recordSource->vertex(index);
    if (vertexSource) return vertexSource->vertex(index);
    return vertices_.at(index);
}

PrimitiveOrigin Trace::primitiveOrigin(size_t index) const {
    if (recordSource) return recordSource->origin(index);
    const PrimitiveRecord& p = primitives_.at(index);
    return {p.mesh, p.triangle, p.fanIndex};
}

std::optional<uint32_t> Trace::findPrimitive(const PrimitiveOrigin& o) const {
    if (recordSource) return recordSource->find(o);
    for (size_t i = 0; i < primitives_.size(); ++i)
        if (primitives_[i].mesh == o.mesh && primitives_[i].triangle == o.triangle && primitives_[i].fanIndex == o.fanIndex)
            return uint32_t(i);
    return std::nullopt;
}

std::vector<uint32_t> Trace::primitivesNear(int x, int y) const {
    if (recordSource) return recordSource->primitivesNear(x, y);
    std::vector<uint32_t> all(primitives_.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = uint32_t(i);
    return all;
}

size_t Trace::recordBytes() const {
    return (recordSource ? recordSource->bytes() : 0) + (vertexSource ? vertexSource->bytes() : 0) +
           meshVertexBase.size() * sizeof(uint32_t) +
           vertices_.size() * sizeof(VertexRecord) + primitives_.size() * sizeof(PrimitiveRecord) +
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
