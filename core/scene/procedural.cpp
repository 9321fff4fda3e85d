// Meshes from a formula: a plane, a cube and a UV sphere.
//
// All three follow GL's default front face (glFrontFace(GL_CCW), GL 4.6 §14.6.1):
// each triangle (a, b, c) is counter-clockwise seen from the side its normal
// points to, i.e. (b − a) × (c − a) · n > 0. Normals are unit length, colours
// white (the albedo is C_d · colour, so white leaves C_d alone).
//
// Absurd parameters are clamped, not refused, because these functions return a
// Mesh and lessons pass numbers a learner may have typed:
//   - a size or radius that is not a positive finite number becomes 1;
//   - plane cells are clamped to 1..kMaxPlaneCells;
//   - sphere segments are clamped to 3..kMaxSphereSegments (below 3 there is no
//     solid; the header's "segments >= 3").
#include "scene/procedural.h"

#include <algorithm>
#include <cmath>

namespace pl {

namespace {

// 1024² cells = 1 M vertices, 2 M triangles: already far beyond what a stepped
// CPU pipeline shows, and about 50 MB of attributes.
constexpr int kMaxPlaneCells = 1024;
// 4096 segments = 4097 × 2049 ≈ 8.4 M vertices — bounded, if slow.
constexpr int kMaxSphereSegments = 4096;
constexpr float kPi = 3.14159265358979f;

float positiveOr1(float x) { return (x > 0.0f && std::isfinite(x)) ? x : 1.0f; }

const glm::vec4 kWhite{1.0f, 1.0f, 1.0f, 1.0f};

}  // namespace

Mesh makePlane(float size, int cells, float uvScale) {
    size = positiveOr1(size);
    cells = std::clamp(cells, 1, kMaxPlaneCells);
    if (!std::isfinite(uvScale)) uvScale = 1.0f;

    Mesh mesh;
    mesh.name = "plane";
    const int side = cells + 1;  // vertices along each edge
    const size_t vertexCount = size_t(side) * size_t(side);
    mesh.posObject.reserve(vertexCount);
    mesh.normalObject.reserve(vertexCount);
    mesh.color.reserve(vertexCount);
    mesh.uv.reserve(vertexCount);

    // Vertex (i, j) sits at x = −size/2 + size·i/cells, z = −size/2 + size·j/cells;
    // u runs with x and v with z, 0..uvScale.
    for (int j = 0; j < side; ++j) {
        for (int i = 0; i < side; ++i) {
            float s = float(i) / float(cells);
            float t = float(j) / float(cells);
            mesh.posObject.push_back({size * (s - 0.5f), 0.0f, size * (t - 0.5f)});
            mesh.normalObject.push_back({0.0f, 1.0f, 0.0f});
            mesh.color.push_back(kWhite);
            mesh.uv.push_back({uvScale * s, uvScale * t});
        }
    }

    // Two triangles per cell, split along the diagonal v00–v11. Seen from +y,
    // (v00, v01, v11) is CCW: (v01 − v00) × (v11 − v00) = ẑ × (x̂ + ẑ) = +ŷ.
    mesh.indices.reserve(size_t(cells) * size_t(cells) * 6);
    for (int j = 0; j < cells; ++j) {
        for (int i = 0; i < cells; ++i) {
            uint32_t v00 = uint32_t(j * side + i);
            uint32_t v10 = v00 + 1;                   // one step in +x
            uint32_t v01 = v00 + uint32_t(side);      // one step in +z
            uint32_t v11 = v01 + 1;
            mesh.indices.insert(mesh.indices.end(), {v00, v01, v11, v00, v11, v10});
        }
    }
    return mesh;
}

Mesh makeCube(float size) {
    size = positiveOr1(size);
    const float h = 0.5f * size;

    // Each face: its outward normal n and two edge directions t, b with t × b = n,
    // so the corners −t−b, +t−b, +t+b, −t+b go counter-clockwise around n.
    struct Face {
        glm::vec3 n, t, b;
    };
    const Face faces[6] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},   // +x
        {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},   // −x
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},   // +y
        {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},   // −y
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},    // +z
        {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},  // −z
    };
    const glm::vec2 cornerUv[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};

    Mesh mesh;
    mesh.name = "cube";
    for (const Face& face : faces) {
        uint32_t first = uint32_t(mesh.posObject.size());
        for (const glm::vec2& uv : cornerUv) {
            // uv (0,0) is corner −t−b, (1,1) is +t+b.
            glm::vec3 corner = face.n + (2.0f * uv.x - 1.0f) * face.t + (2.0f * uv.y - 1.0f) * face.b;
            mesh.posObject.push_back(h * corner);
            // Flat shading needs the face normal on each of its own four vertices,
            // hence 24 vertices, not 8.
            mesh.normalObject.push_back(face.n);
            mesh.color.push_back(kWhite);
            mesh.uv.push_back(uv);
        }
        // (v1 − v0) × (v2 − v0) = 2t × (2t + 2b) = 4 (t × b) = 4n: CCW around n.
        mesh.indices.insert(mesh.indices.end(),
                            {first, first + 1, first + 2, first, first + 2, first + 3});
    }
    return mesh;
}

Mesh makeUvSphere(float radius, int segments) {
    radius = positiveOr1(radius);
    segments = std::clamp(segments, 3, kMaxSphereSegments);
    const int rings = std::max(segments / 2, 2);

    Mesh mesh;
    mesh.name = "uv-sphere";
    const int columns = segments + 1;  // the seam column is duplicated for u = 1
    const size_t vertexCount = size_t(rings + 1) * size_t(columns);
    mesh.posObject.reserve(vertexCount);
    mesh.normalObject.reserve(vertexCount);
    mesh.color.reserve(vertexCount);
    mesh.uv.reserve(vertexCount);

    // Vertex (r, s): polar angle θ = π r / rings from +y, azimuth φ = 2π s / segments,
    //   n = (sin θ cos φ, cos θ, −sin θ sin φ),  p = radius · n.
    // φ turns counter-clockwise seen from +y (x̂ towards −ẑ). The poles are
    // repeated once per column so that each pole vertex carries its own u.
    for (int r = 0; r <= rings; ++r) {
        float theta = kPi * float(r) / float(rings);
        for (int s = 0; s <= segments; ++s) {
            float phi = 2.0f * kPi * float(s) / float(segments);
            glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
            // Exact values at the seam and poles, so duplicated vertices coincide
            // bit for bit (sin π is 8.7e-8 in float, not 0).
            if (s == segments) n = mesh.normalObject[size_t(r) * size_t(columns)];
            if (r == 0) n = {0.0f, 1.0f, 0.0f};
            if (r == rings) n = {0.0f, -1.0f, 0.0f};
            mesh.posObject.push_back(radius * n);
            mesh.normalObject.push_back(n);
            mesh.color.push_back(kWhite);
            // u = longitude, v = latitude: 0 at the south pole, 1 at the north.
            mesh.uv.push_back({float(s) / float(segments), 1.0f - float(r) / float(rings)});
        }
    }

    // Each band between rings r and r+1 is a strip of quads a=(r,s), b=(r+1,s),
    // c=(r+1,s+1), d=(r,s+1). With ∂p/∂θ × ∂p/∂φ pointing outward, (a, b, c) and
    // (a, c, d) are CCW from outside. In the top band a and d are both the north
    // pole, so (a, c, d) has zero area and is left out; likewise (a, b, c) in the
    // bottom band. Triangles: segments · (2·rings − 2).
    auto vertex = [columns](int r, int s) { return uint32_t(r * columns + s); };
    mesh.indices.reserve(size_t(segments) * size_t(2 * rings - 2) * 3);
    for (int r = 0; r < rings; ++r) {
        for (int s = 0; s < segments; ++s) {
            uint32_t a = vertex(r, s), b = vertex(r + 1, s), c = vertex(r + 1, s + 1), d = vertex(r, s + 1);
            if (r != rings - 1) mesh.indices.insert(mesh.indices.end(), {a, b, c});
            if (r != 0) mesh.indices.insert(mesh.indices.end(), {a, c, d});
        }
    }
    return mesh;
}

Mesh makeTriangles(const std::vector<glm::vec3>& posObject, const std::vector<uint32_t>& indices) {
    Mesh m;
    m.posObject = posObject;
    m.normalObject.assign(posObject.size(), glm::vec3(0, 0, 1));
    m.color.assign(posObject.size(), glm::vec4(1));
    m.uv.assign(posObject.size(), glm::vec2(0.5f));
    m.indices = indices;
    return m;
}

}  // namespace pl
