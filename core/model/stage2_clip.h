// Stage 2 — primitive clipping in homogeneous clip space, before the divide
// (GL 4.6 §13.7). The clip volume is −w ≤ x, y, z ≤ w. A triangle wholly inside
// passes unchanged; one wholly outside a plane is dropped; any other is clipped
// plane by plane (Sutherland–Hodgman), each new vertex
//     c = c_out + t · (c_in − c_out)          (§13.7, eq. 13.3 with t ∈ [0,1])
// and the polygon is handed on as a fan of triangles that keeps the provoking
// vertex. Plane order, the choice of which end t is measured from, and the fan
// order follow Mesa's draw module (draw_pipe_clip.c), so the new vertices come
// out bit for bit as llvmpipe makes them.
#pragma once
#include <array>
#include <cmath>
#include <cstdint>

#include "render_settings.h"
#include "trace/trace.h"

namespace pl {

// Planes in the order they are tested; plane i keeps points with dot(p_i, c) ≥ 0.
enum ClipPlane : uint32_t {
    kClipRight = 0,   // x ≤ w :  −x + w ≥ 0
    kClipLeft = 1,    // x ≥ −w:   x + w ≥ 0
    kClipTop = 2,     // y ≤ w
    kClipBottom = 3,  // y ≥ −w
    kClipNear = 4,    // z ≥ −w
    kClipFar = 5,     // z ≤ w
};
const char* clipPlaneName(int plane);

// Each plane adds at most one vertex: 3 + 6.
constexpr int kMaxClippedVertices = 9;

struct ClippedPolygon {
    int count = 0;
    std::array<ClippedVertex, kMaxClippedVertices> v{};
    uint32_t planesCrossed = 0;  // bit per ClipPlane the input straddled or lay outside
    // A new vertex's screen-space t was 0/0 or x/0 (see interpolate in the .cpp):
    // its noperspective varyings are NaN or Inf, as llvmpipe's are.
    bool noperspectiveDivideByZero = false;
};

enum class ClipOutcome : uint8_t { Inside, Clipped, Outside, NonFinite };

// The clip outcode of a vertex: bit i set when it lies outside plane i.
uint32_t clipMask(const glm::vec4& posClip);

// Vertex `index` (0..2) of the triangle to clip: its own clip weight 1 (§13.7).
ClippedVertex sourceVertexOf(const glm::vec4& posClip, const VaryingValues& varyings, int index);

// What clipping will do with a triangle, from its three clip positions alone:
// NonFinite (a NaN or Inf coordinate), Outside (all three outside one plane),
// Inside (inside every plane: passes unchanged), or Clipped (it must be cut).
// `planesCrossed` gets a bit per plane any vertex lies outside. clipTriangle
// starts with this; the engine uses it to pass inside triangles on untouched.
ClipOutcome classifyTriangle(const glm::vec4& c0, const glm::vec4& c1, const glm::vec4& c2, uint32_t& planesCrossed);

// Clip the triangle (v[0], v[1], v[2]) — posClip, varyings and sourceVertex set —
// against the six planes. Varyings of new vertices are interpolated with t for
// smooth, with t measured in screen space for noperspective (§13.7.1), and flat
// ones are copied from the provoking vertex so every output vertex carries them.
ClipOutcome clipTriangle(const std::array<ClippedVertex, 3>& v, const RenderSettings& settings,
                         ClippedPolygon& out);

// The core of clipTriangle, for any vertex type (the built-in shaders'
// ClippedVertex, or a shader draw's vertices with their own varying blocks:
// core/model/shader_draw.cpp). It works on vertex indices: `list[0..n)` is the
// polygon (0, 1, 2 to start), `posClip(i)` the clip position of vertex i, and
// `makeBetween(t, tScreen, out, in, posClip)` makes a new vertex on the segment
// from vertex `out` towards `in` at parameter t — posClip is already
// lerp(t, out, in) — and returns its index; tScreen is noperspective's t,
// measured in screen space (see ClipLerp). Returns the polygon's new count
// (< 3: nothing left); `degenerateT` is set when a screen-space t divided by 0.
constexpr int kMaxClipListLength = kMaxClippedVertices + 1;  // room to close the loop
// A convex polygon crossing a plane gains two vertices there: 3 + 2·6 in all.
constexpr int kMaxClipVertexPool = 3 + 2 * 6;

// t in screen space for the new vertex dst between `out` and `in` (§13.7.1):
// measured along the projected segment in x, or in y when clip-space x does not
// change. Mesa 22.3's rule, kept as it is: on an edge lying along an x clip
// plane both ends have x/w = ±1 although clip-space x differs, the divide is
// 0/0, and llvmpipe's varying becomes NaN — so does the model's, and
// `degenerate` says it happened (the spec would measure t in y there).
float screenSpaceT(float t, const glm::vec4& out, const glm::vec4& in, const glm::vec4& dst, bool& degenerate);

// dot(plane_i, c) for the six view-volume planes, as a sum of w and ±coordinate.
inline float planeDistance(const glm::vec4& c, int plane) {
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

// One vertex's outcode (Cohen–Sutherland's, as llvmpipe's draw module keeps
// one per vertex): clipMask's bit per plane it lies outside, or
// kOutcodeNonFinite for a NaN or Inf coordinate (classifyTriangle drops such a
// triangle before it looks at planes). Stage 1's jobs ask it once per vertex (a
// mesh's vertex is shared by about six triangles): a triangle whose three
// outcodes are 0 is classifyTriangle's Inside, one whose outcodes share a plane
// bit is its Outside.
constexpr uint32_t kOutcodeNonFinite = 0x80;
inline uint32_t clipOutcode(const glm::vec4& c) {
    if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z) && std::isfinite(c.w))) return kOutcodeNonFinite;
    uint32_t mask = 0;
    for (int plane = 0; plane < 6; ++plane) mask |= uint32_t(planeDistance(c, plane) < 0.0f) << plane;
    return mask;
}

template <class PosClip, class MakeBetween>
int clipPolygonIndices(std::array<int, kMaxClipListLength>& list, int n, uint32_t planesCrossed, PosClip&& posClip,
                       MakeBetween&& makeBetween, bool& degenerateT) {
    auto lerp = [](float t, float a, float b) { return a + t * (b - a); };
    // The new vertex on the segment from `out` towards `in` at parameter t.
    auto between = [&](float t, int out, int in) {
        const glm::vec4 a = posClip(out), b = posClip(in);
        glm::vec4 dst;
        for (int i = 0; i < 4; ++i) dst[i] = lerp(t, a[i], b[i]);
        return makeBetween(t, screenSpaceT(t, a, b, dst, degenerateT), out, in, dst);
    };
    std::array<int, kMaxClipListLength> next{};
    for (uint32_t planes = planesCrossed; planes != 0 && n >= 3;) {
        const int plane = __builtin_ctz(planes);
        planes &= planes - 1;
        list[n] = list[0];  // close the loop without rotating the vertex order
        float dPrev = planeDistance(posClip(list[0]), plane);
        int outCount = 0;
        for (int i = 1; i <= n; ++i) {
            const float d = planeDistance(posClip(list[i]), plane);
            const int prev = list[i - 1];
            bool differentSign;
            if (dPrev >= 0.0f) {
                next[outCount++] = prev;
                differentSign = d < 0.0f;
            } else {
                differentSign = !(d < 0.0f);
            }
            if (differentSign) {
                // t is measured from the vertex nearer the plane, so that it is
                // small and the new vertex lands on the plane as exactly as float allows.
                const float denom = d - dPrev;
                if (d < 0.0f) {  // leaving the half-space
                    next[outCount++] = -d < dPrev ? between(d / denom, list[i], prev) : between(-dPrev / denom, prev, list[i]);
                } else {         // coming back in
                    next[outCount++] = -dPrev < d ? between(-dPrev / denom, prev, list[i]) : between(d / denom, list[i], prev);
                }
            }
            dPrev = d;
        }
        for (int i = 0; i < outCount; ++i) list[i] = next[i];
        n = outCount;
    }
    return n;
}

// The polygon as triangles: triangle k of count−2 (§13.7: "as if" a fan).
// Keeps the provoking vertex where GL expects it: last for
// LAST_VERTEX_CONVENTION, first for FIRST_VERTEX_CONVENTION.
std::array<int, 3> fanTriangle(int k, ProvokingVertex provoking);

}  // namespace pl
