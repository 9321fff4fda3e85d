#include "model/stage5_interpolate.h"

#include <algorithm>

namespace pl {

int provokingIndex(ProvokingVertex provoking) { return provoking == ProvokingVertex::First ? 0 : 2; }

InterpolatedFragment interpolateFragment(const std::array<ClippedVertex, 3>& v, const glm::dvec3& baryScreen,
                                         const RenderSettings& settings) {
    InterpolatedFragment out;
    // Eq. 14.9's weights: a/w_a, b/w_b, c/w_c over their sum.
    glm::dvec3 overW(baryScreen[0] * v[0].invW, baryScreen[1] * v[1].invW, baryScreen[2] * v[2].invW);
    double invW = overW[0] + overW[1] + overW[2];
    glm::dvec3 perspective = overW / invW;
    out.baryPerspective = glm::vec3(perspective);
    out.invW = float(invW);

    // Depth is linear in window space (eq. 14.10), then clamped to the depth range.
    double z = baryScreen[0] * v[0].posWindow.z + baryScreen[1] * v[1].posWindow.z + baryScreen[2] * v[2].posWindow.z;
    double zLow = std::min(settings.depthRangeNear, settings.depthRangeFar);
    double zHigh = std::max(settings.depthRangeNear, settings.depthRangeFar);
    out.zWindow = float(std::clamp(z, zLow, zHigh));

    const int provoking = provokingIndex(settings.provoking);
    for (int vi = 0; vi < kVaryingCount; ++vi) {
        Qualifier q = settings.qualifiers[vi];
        const glm::dvec3& weights = q == Qualifier::Smooth ? perspective : baryScreen;
        for (int c = 0; c < kVaryingComponents[vi]; ++c) {
            int k = kVaryingOffset[vi] + c;
            if (q == Qualifier::Flat) {
                out.varyings[k] = v[provoking].varyings[k];
            } else {
                out.varyings[k] = float(weights[0] * v[0].varyings[k] + weights[1] * v[1].varyings[k] +
                                        weights[2] * v[2].varyings[k]);
            }
        }
    }
    return out;
}

}  // namespace pl
