#include "model/stage2_clip.h"

#include <cmath>

namespace pl {

namespace {

bool isFinite(const glm::vec4& c) {
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
}

float lerp(float t, float out, float in) { return out + t * (in - out); }

// The varyings of the new vertex between `out` and `in` (its position is the core's).
ClippedVertex interpolate(float t, float tScreen, const ClippedVertex& out, const ClippedVertex& in,
                          const glm::vec4& posClip, const RenderSettings& settings) {
    ClippedVertex dst;
    dst.posClip = posClip;
    for (int i = 0; i < 3; ++i) dst.clipWeights[i] = lerp(t, out.clipWeights[i], in.clipWeights[i]);
    dst.sourceVertex = -1;
    for (int vi = 0; vi < kVaryingCount; ++vi) {
        Qualifier q = settings.qualifiers[vi];
        float tv = q == Qualifier::NoPerspective ? tScreen : t;
        for (int c = 0; c < kVaryingComponents[vi]; ++c) {
            int k = kVaryingOffset[vi] + c;
            // Flat values are the provoking vertex's on every vertex (see clipTriangle).
            dst.varyings[k] = q == Qualifier::Flat ? out.varyings[k] : lerp(tv, out.varyings[k], in.varyings[k]);
        }
    }
    return dst;
}

}  // namespace

float screenSpaceT(float t, const glm::vec4& out, const glm::vec4& in, const glm::vec4& dst, bool& degenerate) {
    for (int k = 0; k < 2; ++k) {
        if (in[k] != out[k]) {
            float inCoord = in[k] / in.w;
            float outCoord = out[k] / out.w;
            float dstCoord = dst[k] / dst.w;
            if (inCoord == outCoord) degenerate = true;
            return (dstCoord - outCoord) / (inCoord - outCoord);
        }
    }
    return t;
}

const char* clipPlaneName(int plane) {
    static const char* const names[] = {"right (x = w)", "left (x = −w)", "top (y = w)",
                                        "bottom (y = −w)", "near (z = −w)", "far (z = w)"};
    return plane >= 0 && plane < 6 ? names[plane] : "?";
}

uint32_t clipMask(const glm::vec4& c) {
    uint32_t mask = 0;
    for (int p = 0; p < 6; ++p)
        if (planeDistance(c, p) < 0.0f) mask |= 1u << p;
    return mask;
}

std::array<int, 3> fanTriangle(int k, ProvokingVertex provoking) {
    int i = k + 2;
    if (provoking == ProvokingVertex::First) return {0, i - 1, i};
    return {i - 1, i, 0};
}

ClippedVertex sourceVertexOf(const glm::vec4& posClip, const VaryingValues& varyings, int index) {
    ClippedVertex cv;
    cv.posClip = posClip;
    cv.varyings = varyings;
    cv.clipWeights[index] = 1.0f;
    cv.sourceVertex = index;
    return cv;
}

ClipOutcome classifyTriangle(const glm::vec4& c0, const glm::vec4& c1, const glm::vec4& c2, uint32_t& planesCrossed) {
    planesCrossed = 0;
    // llvmpipe drops a triangle with a NaN or Inf coordinate (REFERENCE.md, measured).
    if (!isFinite(c0) || !isFinite(c1) || !isFinite(c2)) return ClipOutcome::NonFinite;
    uint32_t m0 = clipMask(c0), m1 = clipMask(c1), m2 = clipMask(c2);
    planesCrossed = m0 | m1 | m2;
    if (planesCrossed == 0) return ClipOutcome::Inside;
    // Every vertex outside one same plane: nothing of it can be inside.
    if ((m0 & m1 & m2) != 0) return ClipOutcome::Outside;
    return ClipOutcome::Clipped;
}

ClipOutcome clipTriangle(const std::array<ClippedVertex, 3>& v, const RenderSettings& settings, ClippedPolygon& out) {
    out.count = 0;
    out.noperspectiveDivideByZero = false;
    const ClipOutcome outcome = classifyTriangle(v[0].posClip, v[1].posClip, v[2].posClip, out.planesCrossed);
    if (outcome == ClipOutcome::Inside) {
        out.count = 3;
        for (int i = 0; i < 3; ++i) out.v[i] = v[i];
    }
    if (outcome != ClipOutcome::Clipped) return outcome;

    // Give every vertex the provoking vertex's flat values first, so new vertices
    // inherit them whichever end they are interpolated from.
    int provoking = settings.provoking == ProvokingVertex::First ? 0 : 2;
    std::array<ClippedVertex, kMaxClipVertexPool> pool;
    for (int i = 0; i < 3; ++i) {
        pool[i] = v[i];
        for (int vi = 0; vi < kVaryingCount; ++vi)
            if (settings.qualifiers[vi] == Qualifier::Flat)
                for (int c = 0; c < kVaryingComponents[vi]; ++c)
                    pool[i].varyings[kVaryingOffset[vi] + c] = v[provoking].varyings[kVaryingOffset[vi] + c];
    }
    int poolCount = 3;
    bool degenerateT = false;
    std::array<int, kMaxClipListLength> list{0, 1, 2};
    const int n = clipPolygonIndices(
        list, 3, out.planesCrossed, [&](int i) -> const glm::vec4& { return pool[i].posClip; },
        [&](float t, float tScreen, int from, int to, const glm::vec4& posClip) {
            pool[poolCount] = interpolate(t, tScreen, pool[from], pool[to], posClip, settings);
            return poolCount++;
        },
        degenerateT);
    if (n < 3) return ClipOutcome::Outside;
    // Only noperspective varyings use the screen-space t.
    for (Qualifier q : settings.qualifiers) out.noperspectiveDivideByZero |= degenerateT && q == Qualifier::NoPerspective;
    out.count = n;
    for (int i = 0; i < n; ++i) out.v[i] = pool[list[i]];
    return ClipOutcome::Clipped;
}

}  // namespace pl
