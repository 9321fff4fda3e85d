// Stage 1 — the vertex shader (the CPU twin of shaders/lit.vert).
//   posWorld = worldFromObject · (posObject, 1)
//   gl_Position = clipFromView · (viewFromWorld · posWorld)
//   normalWorld = normalWorldFromObject · normalObject   (inverse-transpose)
// With per-vertex shading (Gouraud) it also evaluates the shading equation.
#pragma once
#include <glm/glm.hpp>

#include "render_settings.h"
#include "scene/scene.h"
#include "trace/trace.h"
#include "uniforms.h"

namespace pl {

struct VertexInput {
    glm::vec3 posObject;
    glm::vec3 normalObject;
    glm::vec4 color;
    glm::vec2 uv;
};

// Vertex i of the mesh as lit.vert's inputs. An attribute the mesh lacks reads
// GL's default for that array, (0, 0, 0, 1), as an unbound vertex attribute does.
VertexInput vertexInputOf(const Mesh& mesh, size_t i);

struct VertexOutput {
    glm::vec4 gl_Position;   // clip space
    glm::vec3 posView;       // for the trace only
    VaryingValues varyings;  // laid out as kVaryingOffset says
};

// mat · vec as llvmpipe evaluates it: column by column, products summed left to
// right, each operation rounded to float — no fused multiply-add. Measured:
// this order gives transform feedback's gl_Position to the bit (agreement_test).
// Written on whole columns (component r of the sum is ((m0r·x + m1r·y) + m2r·z) + m3r·w,
// the same operations as row by row) and inline, so each vertex's four products
// are a few vector instructions rather than calls (profile, 1M triangles).
inline glm::vec4 mulColumns(const glm::mat4& m, const glm::vec4& v) {
    return ((m[0] * v.x + m[1] * v.y) + m[2] * v.z) + m[3] * v.w;
}
inline glm::vec3 mulColumns(const glm::mat3& m, const glm::vec3& v) {
    return (m[0] * v.x + m[1] * v.y) + m[2] * v.z;
}

VertexOutput runVertexShader(const VertexInput& in, const FrameUniforms& frame, const MeshUniforms& mesh,
                             const RenderSettings& settings);

// Readable access to one varying inside a VaryingValues block.
template <int N>
glm::vec<N, float> getVarying(const VaryingValues& values, Varying v) {
    glm::vec<N, float> out;
    for (int i = 0; i < N; ++i) out[i] = values[kVaryingOffset[int(v)] + i];
    return out;
}
template <int N>
void setVarying(VaryingValues& values, Varying v, const glm::vec<N, float>& x) {
    for (int i = 0; i < N; ++i) values[kVaryingOffset[int(v)] + i] = x[i];
}

}  // namespace pl
