#include "model/stage2_clip.h"

#include <cmath>

namespace pl {

namespace {

// dot(plane_i, c) for the six view-volume planes, as a sum of w and ±coordinate.
float planeDistance(const glm::vec4& c, int plane) {
    switch (plane) {
        case kClipRight: return -c.x + c.w;
        case kClipLeft: return c.x + c.w;
        case kClipTop: return -c.y + c.w;
        case kClipBottom: return c.y + c.w;
        case kClipNear: return c.z + c.w;
        case kClipFar: return -c.z + c.w;
    }
    return 0.0f;
}

bool isFinite(const glm::vec4& c) {
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w);
}

float lerp(float t, float out, float in) { return out + t * (in - out); }

// The new vertex on the segment from `out` towards `in` at parameter t.
ClippedVertex interpolate(float t, const ClippedVertex& out, const ClippedVertex& in, const RenderSettings& settings,
                          bool& degenerate) {
    ClippedVertex dst;
    for (int i = 0; i < 4; ++i) dst.posClip[i] = lerp(t, out.posClip[i], in.posClip[i]);
    for (int i = 0; i < 3; ++i) dst.clipWeights[i] = lerp(t, out.clipWeights[i], in.clipWeights[i]);
    dst.sourceVertex = -1;

    // §13.7.1: noperspective outputs must be linear in window space, so their t
    // is measured along the projected segment, in x (or in y when clip-space x
    // does not change). This is Mesa 22.3's rule, kept as it is: on an edge lying
    // along an x clip plane both ends have x/w = ±1 although clip-space x differs,
    // the divide is 0/0, and llvmpipe's varying becomes NaN — so does the model's,
    // and `degenerate` says it happened (the spec would measure t in y there).
    float tScreen = t;
    for (int k = 0; k < 2; ++k) {
        if (in.posClip[k] != out.posClip[k]) {
            float inCoord = in.posClip[k] / in.posClip.w;
            float outCoord = out.posClip[k] / out.posClip.w;
            float dstCoord = dst.posClip[k] / dst.posClip.w;
            if (inCoord == outCoord) degenerate = true;
            tScreen = (dstCoord - outCoord) / (inCoord - outCoord);
            break;
        }
    }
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
    std::array<ClippedVertex, kMaxClippedVertices + 1> bufA{}, bufB{};
    for (int i = 0; i < 3; ++i) {
        bufA[i] = v[i];
        for (int vi = 0; vi < kVaryingCount; ++vi)
            if (settings.qualifiers[vi] == Qualifier::Flat)
                for (int c = 0; c < kVaryingComponents[vi]; ++c)
                    bufA[i].varyings[kVaryingOffset[vi] + c] = v[provoking].varyings[kVaryingOffset[vi] + c];
    }
    bool degenerateT = false;
    ClippedVertex* in = bufA.data();
    ClippedVertex* outList = bufB.data();
    int n = 3;

    for (uint32_t planes = out.planesCrossed; planes != 0 && n >= 3;) {
        int plane = __builtin_ctz(planes);
        planes &= planes - 1;
        in[n] = in[0];  // close the loop without rotating the vertex order
        float dPrev = planeDistance(in[0].posClip, plane);
        int outCount = 0;
        for (int i = 1; i <= n; ++i) {
            float d = planeDistance(in[i].posClip, plane);
            const ClippedVertex& prev = in[i - 1];
            bool differentSign;
            if (dPrev >= 0.0f) {
                outList[outCount++] = prev;
                differentSign = d < 0.0f;
            } else {
                differentSign = !(d < 0.0f);
            }
            if (differentSign) {
                // t is measured from the vertex nearer the plane, so that it is
                // small and the new vertex lands on the plane as exactly as float allows.
                float denom = d - dPrev;
                if (d < 0.0f) {  // leaving the half-space
                    outList[outCount++] = -d < dPrev ? interpolate(d / denom, in[i], prev, settings, degenerateT)
                                                     : interpolate(-dPrev / denom, prev, in[i], settings, degenerateT);
                } else {         // coming back in
                    outList[outCount++] = -dPrev < d ? interpolate(-dPrev / denom, prev, in[i], settings, degenerateT)
                                                     : interpolate(d / denom, in[i], prev, settings, degenerateT);
                }
            }
            dPrev = d;
        }
        std::swap(in, outList);
        n = outCount;
    }
    if (n < 3) return ClipOutcome::Outside;
    // Only noperspective varyings use the screen-space t.
    for (Qualifier q : settings.qualifiers) out.noperspectiveDivideByZero |= degenerateT && q == Qualifier::NoPerspective;
    out.count = n;
    for (int i = 0; i < n; ++i) out.v[i] = in[i];
    return ClipOutcome::Clipped;
}

}  // namespace pl
