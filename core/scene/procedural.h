// Meshes made from a formula, for lessons that need no file.
#pragma once
#include "scene/scene.h"

namespace pl {

// A square in the xz-plane (y = 0, normal +y) from −size/2 to +size/2, split into
// cells × cells quads; uv runs 0..uvScale across it.
Mesh makePlane(float size, int cells, float uvScale = 1.0f);
// An axis-aligned cube of edge `size` centred at the origin, flat normals (24 vertices).
Mesh makeCube(float size);
// A UV sphere: `segments` around the axis (longitude), segments/2 rings (latitude),
// smooth normals, uv = (longitude, latitude) in [0,1]. segments >= 3.
Mesh makeUvSphere(float radius, int segments);
// Triangles placed by hand (sweeps, tests): the given positions and indices,
// every vertex with normal +z, colour white and uv (0.5, 0.5); the default material.
Mesh makeTriangles(const std::vector<glm::vec3>& posObject, const std::vector<uint32_t>& indices);

}  // namespace pl
