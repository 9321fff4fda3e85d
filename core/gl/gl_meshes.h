// Internal to core/gl: the scene's meshes as vertex arrays, kept on the GL side
// between renders. The front end renders again for every parameter change; a
// light's intensity leaves the geometry as it was, so its buffers stay and only
// a mesh whose vertices or indices changed (a new scene, a tessellation) is
// uploaded again. The check is exact: the bytes uploaded are kept and compared.
#pragma once
#include <memory>
#include <vector>

#include <glad/gl.h>

#include "gl/gl_objects.h"
#include "scene/scene.h"

namespace pl::gl {

// The vertex arrays of one mesh, at attribute locations 0–3 of lit.vert.
struct MeshArrays {
    VertexArray vao;
    Buffer position, normal, color, uv, elements;
    GLsizei count = 0;     // indices, or vertices when not indexed
    bool indexed = false;
};

// Uploads a mesh: its own vertices plus its index buffer, or (deIndex) the
// vertices its indices list, one after the other — the probe's form
// (probe.glsl: gl_VertexID % 3 names a triangle's corner).
void uploadMesh(MeshArrays& arrays, const Mesh& mesh, bool deIndex);

class MeshCache {
public:
    MeshCache() = default;
    MeshCache(const MeshCache&) = delete;
    MeshCache& operator=(const MeshCache&) = delete;
    // Keeps the buffers of every mesh whose geometry is the one uploaded for
    // that index, uploads the rest, and drops those past the scene's meshes.
    void useScene(const Scene& scene);
    // After useScene: mesh m's indexed arrays, or its de-indexed ones (made on
    // first use and kept with the rest).
    const MeshArrays& indexed(size_t m) const { return entries_[m]->indexed; }
    const MeshArrays& deIndexed(size_t m, const Mesh& mesh);
    // Meshes uploaded since the cache was made (a test and bench counter).
    uint64_t uploads() const { return uploads_; }

private:
    struct Entry {
        // What the buffers hold, to compare the next scene's mesh with.
        std::vector<glm::vec3> posObject, normalObject;
        std::vector<glm::vec4> color;
        std::vector<glm::vec2> uv;
        std::vector<uint32_t> indices;
        MeshArrays indexed;
        std::unique_ptr<MeshArrays> deIndexed;
    };
    std::vector<std::unique_ptr<Entry>> entries_;
    uint64_t uploads_ = 0;
};

}  // namespace pl::gl
