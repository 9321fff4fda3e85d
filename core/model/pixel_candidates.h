// renderModelPixel's first pass (issue 13: a one-pixel trace costs O(triangles),
// not a frame): which triangles can hold one pixel centre, found from the
// vertices' clip positions alone. Only those triangles' vertices then run the
// whole vertex shader, and only those triangles go through stages 2–7.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "model/stage3_viewport.h"
#include "scene/scene.h"
#include "uniforms.h"

namespace pl {

// All three window positions more than a pixel left, right, below or above pixel
// (x, y): the triangle cannot hold that pixel's centre (snapping to the subpixel
// grid moves a vertex by at most half a subpixel).
bool farFromPixel(const std::array<glm::vec3, 3>& posWindow, int x, int y);

// gl_Position of vertices [begin, end) of the mesh, eight at a time: bit for bit
// lit.vert's twin (runVertexShader's mulColumns, the same products in the same
// order, in each lane), none of its shading.
void clipPositionsOf(const Mesh& mesh, const FrameUniforms& frame, const MeshUniforms& uniforms, size_t begin,
                     size_t end, glm::vec4* posClip);

struct PixelCandidates {
    struct Triangle {
        uint32_t mesh, triangle;
    };
    std::vector<Triangle> triangles;             // in submission order
    std::vector<std::vector<uint32_t>> vertices;  // per mesh: the vertices those triangles use, ascending
    std::vector<std::string> notes;              // indices out of range (the frame notes them the same way)
    uint64_t trianglesSubmitted = 0;
};

// Every triangle that is not certainly empty at pixel (x, y): dropped are those
// with a non-finite clip coordinate, those outside one clip plane, and those
// inside every plane whose window positions are farFromPixel. A triangle the
// clipper would cut is kept (its pieces are set up as the frame does). gl_Position
// is computed as lit.vert's twin does (stage1_vertex: mulColumns, no FMA), so the
// kept triangles are exactly those whose setup the frame would test at the pixel.
PixelCandidates findPixelCandidates(const Scene& scene, const FrameUniforms& frame,
                                    const std::vector<MeshUniforms>& meshes, const Viewport& viewport, int x, int y,
                                    int threads);

}  // namespace pl
