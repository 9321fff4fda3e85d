// Internal to core/gl: the fragment probe's buffers (shaders/probe.glsl) and the
// conversion of what they hold into Trace records.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include <glad/gl.h>
#include <glm/glm.hpp>

#include "gl/gl_program.h"
#include "scene/scene.h"
#include "trace/trace.h"

namespace pl::gl {

// C++ mirrors of the std430 structs in probe.glsl. Every member is a vec4 or
// ivec4, so std430 lays them out back to back with no padding.
struct ProbeLightRaw {
    glm::vec4 Y, phi, l, beta, h, r, scalars, diffuse, specular;
    glm::vec4 factors;  // (spot factor, range window, lightType, 0)
};
struct ProbeFragmentRaw {
    glm::vec4 fragCoord;
    glm::ivec4 ids;     // (gl_PrimitiveID, gl_FrontFacing, mesh, surface recorded)
    glm::ivec4 counts;  // (lightCount, 0, 0, 0)
    glm::vec4 varyings[kVaryingCount];
    glm::vec4 baryScreen, baryPerspective;
    glm::vec4 surface[5];  // X, n, v, albedo, ambient
    glm::vec4 color;
    ProbeLightRaw lights[8];
    glm::vec4 emission;  // (emissive, exposure)
};
static_assert(sizeof(ProbeLightRaw) == 10 * 16, "std430 mirror of ProbeLight");
static_assert(sizeof(ProbeFragmentRaw) == 16 * 16 + 8 * 10 * 16 + 16, "std430 mirror of ProbeFragment");

// A triangle that reached the probed pixel: its mesh and index in the mesh.
struct ProbePrimitive {
    int mesh = 0, triangle = 0;
    bool operator<(const ProbePrimitive& o) const { return std::make_pair(mesh, triangle) < std::make_pair(o.mesh, o.triangle); }
    bool operator==(const ProbePrimitive& o) const { return mesh == o.mesh && triangle == o.triangle; }
};

struct ProbeReadback {
    uint32_t reached = 0;  // fragments that reached the pixel (may exceed the slots)
    std::vector<ProbeFragmentRaw> fragments;
    // The triangles seen at the pixel in draw order (primitivesAt), and the
    // fragments each produced over the whole frame (the count draws).
    std::vector<ProbePrimitive> primitives;
    std::vector<uint32_t> fragmentsPerPrimitive;
    uint64_t fragmentsShaded = 0;  // every fragment rasterized in the frame
};

// The distinct triangles of the probe's slots, in draw order.
std::vector<ProbePrimitive> primitivesAt(const std::vector<ProbeFragmentRaw>& fragments);

// The two shader storage buffers of probe.glsl, at bindings 0 and 1.
class ProbeBuffers {
public:
    ProbeBuffers();
    ~ProbeBuffers();
    ProbeBuffers(const ProbeBuffers&) = delete;
    ProbeBuffers& operator=(const ProbeBuffers&) = delete;
    // Zeroes the slots and binds both buffers (the counters as they are: the
    // pixel's pass does not count).
    void resetSlots();
    // Zeroes `primitives` counters, one per count draw, and binds them.
    void resetCounts(size_t primitives);
    // The slots: reached and fragments of a ProbeReadback.
    void readSlots(ProbeReadback& out) const;
    std::vector<uint32_t> readCounts() const;

private:
    GLuint fragments_ = 0, counts_ = 0;
    size_t counters_ = 0;
};


// What the frame drew, for turning probe slots into records.
struct ProbeContext {
    const Scene* scene = nullptr;
    const RenderSettings* settings = nullptr;
    const Frame* frame = nullptr;
    int pixelX = 0, pixelY = 0;
};

// Adds the probed pixel's fragments (in draw order), their primitives and light
// terms to `trace`; trace.keptVertices() must already hold the transform-feedback
// vertices. Also sets counts.fragmentsShaded and per-primitive fragmentCount
// from probe.fragmentsShaded and probe.fragmentsPerPrimitive.
void addProbeRecords(const ProbeReadback& probe, const ProbeContext& context, Trace& trace);

}  // namespace pl::gl
