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

// The polygon as triangles: triangle k of count−2 (§13.7: "as if" a fan).
// Keeps the provoking vertex where GL expects it: last for
// LAST_VERTEX_CONVENTION, first for FIRST_VERTEX_CONVENTION.
std::array<int, 3> fanTriangle(int k, ProvokingVertex provoking);

}  // namespace pl
