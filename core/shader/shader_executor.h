// The programmable stages as the model's fixed-function stages see them.
//
// The model's stages 2–5 and 7 (clip, viewport, raster, interpolation, output)
// do not care what the shaders compute, only what goes in and comes out: a
// vertex shader turns a vertex's attributes into gl_Position and a block of
// varyings; a fragment shader turns eight fragments' interpolated varyings
// into colours, a discard mask and maybe gl_FragDepth. A ShaderExecutor is
// that contract. Two implementations: the C++ twin of shaders/lit.{vert,frag}
// (core/model) and the GLSL interpreter (core/shader), so any shader pair goes
// through the same stages the course's does.
//
// Varyings are flattened to 32-bit slots, one per scalar component, in the
// order the fragment shader's inputs are declared (GL 4.6 §11.1.2.1: outputs
// match inputs by name or location). Integer and bool varyings (which GLSL
// requires to be flat, §4.5) travel as their bits in a float slot and are
// copied, never interpolated; a double varying (flat too) as its bits in two
// slots, low word first.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "model/lanes.h"
#include "render_settings.h"

namespace pl {

// GL_MAX_VERTEX_ATTRIBS is 16 on llvmpipe (and the spec's minimum).
constexpr int kMaxVertexAttributes = 16;
// GL_MAX_DRAW_BUFFERS is 8 on llvmpipe.
constexpr int kMaxColorOutputs = 8;

struct VaryingSlot {
    std::string name;          // the GLSL name (an array element or struct member: "v[2]", "s.a")
    int offset = 0;            // first float slot
    int components = 1;        // 1..4 (a matrix column, an array element: one slot each); 2..8 for doubles
    Qualifier qualifier = Qualifier::Smooth;
    bool isInteger = false;    // int/uint/bool/double: bits in the slot, flat
    // False when the fragment shader never reads it (an inactive input): stage 5
    // skips it and the fragment shader sees 0 there.
    bool readByFragmentShader = true;
};
struct VaryingLayout {
    std::vector<VaryingSlot> slots;
    int floatCount = 0;        // total slots
};

// One vertex's inputs: each attribute location as four 32-bit values (GL's
// current attribute value (0, 0, 0, 1) where no array is bound). Integer
// attributes (glVertexAttribIPointer) hold their bits. A double attribute
// (glVertexAttribLPointer) holds each double's bits in two consecutive slots,
// low word first, so a dvec2 fills one location and a dvec3/dvec4 runs on into
// the next — GL 4.6 §11.1.1 counts them as two locations; each column of a
// dmatCx3/dmatCx4 likewise takes two.
struct ShaderVertexInput {
    std::array<glm::vec4, kMaxVertexAttributes> attributes{};
    int32_t vertexId = 0;      // gl_VertexID
    int32_t instanceId = 0;    // gl_InstanceID
};
struct ShaderVertexOutput {
    glm::vec4 position{0.0f};  // gl_Position, clip space
    float pointSize = 1.0f;    // gl_PointSize (points are not drawn by the model)
    std::vector<float> varyings;  // VaryingLayout::floatCount slots
};

// Eight fragments, one per lane (lanes.h). Lanes are laid out as two 2×2
// quads, lanes 0–3 the first quad (0 = (x, y), 1 = (x+1, y), 2 = (x, y+1),
// 3 = (x+1, y+1)) and 4–7 the second, so that dFdx/dFdy are differences inside
// a quad as on GL implementations; `covered` is false for helper lanes, which
// run the shader (their derivatives are needed) but write nothing.
struct ShaderFragmentInput {
    IntLanes x{}, y{};               // GL window coordinates of the pixel
    FloatLanes fragCoordZ{}, fragCoordW{};  // gl_FragCoord.z, .w (= 1/w_clip)
    IntLanes frontFacing{};          // −1 front, 0 back (a lane mask)
    IntLanes covered{};              // −1 where the pixel is covered, 0 for a helper lane
    const FloatLanes* varyings = nullptr;  // VaryingLayout::floatCount entries, slot k in every lane
};
struct ShaderFragmentOutput {
    std::array<std::array<FloatLanes, 4>, kMaxColorOutputs> color{};  // by output location; int outputs as bits
    IntLanes discarded{};            // −1 where the fragment was discarded
    FloatLanes fragDepth{};          // valid only if writesFragDepth()
};

class ShaderExecutor {
public:
    virtual ~ShaderExecutor() = default;
    virtual const VaryingLayout& varyingLayout() const = 0;
    virtual uint32_t attributesRead() const = 0;   // bit per location the vertex shader reads
    virtual uint32_t colorOutputsWritten() const = 0;  // bit per output location
    virtual bool writesFragDepth() const = 0;
    virtual bool usesDiscard() const = 0;          // the early depth test is allowed only without it
    // drawWithShaders calls these from several threads at once (parallel.h's
    // workers, each on its own inputs and outputs): an implementation keeps no
    // per-call state in the object. Fragment lanes that failed the early depth
    // test (allowed without discard and gl_FragDepth) arrive as helper lanes.
    // `out` has room for `count` outputs; varyings are resized by the executor.
    virtual void runVertices(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out) = 0;
    virtual void runFragments(const ShaderFragmentInput& in, ShaderFragmentOutput& out) = 0;
};

}  // namespace pl
