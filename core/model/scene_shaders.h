// A scene drawn by the model with any GLSL pair on the interpreter (issue 11,
// item 2): the model's stages 1 and 6 are the GLSL itself. Each mesh is a draw
// call with lit.vert's attribute locations (litDrawCallOf; uniforms.h's
// kAttributeNames are bound to 0–3 unless the shader gives layout(location)),
// and the documented uniforms (docs/shader-uniforms.md) are set per frame and
// per mesh, each only if the pair declares it — as the GL engine does.
#pragma once
#include <memory>

#include "model/shader_draw.h"
#include "scene/scene.h"
#include "shader/interpreter.h"
#include "shader_pair.h"

namespace pl {

// The user's pair compiled for the interpreter: each file one piece with its
// own #version, its name in every message ("toon.frag:12: ..."); the four
// attribute names bound to 0–3.
Expected<std::unique_ptr<shader::GlslInterpreter>> makeSceneInterpreter(const ShaderPairFiles& pair);

// Binds kAttributeNames to locations 0–3 (an attribute with layout(location) keeps its own).
void bindSceneAttributes(shader::GlslInterpreter& shaders);

// One fragment shader invocation at the picked pixel, as the interpreter recorded it.
struct RecordedFragment {
    size_t mesh = 0;
    int x = 0, y = 0;              // GL window coordinates
    float fragCoordZ = 0.0f;       // gl_FragCoord.z
    float fragCoordW = 0.0f;       // gl_FragCoord.w = 1/w_c
    bool frontFacing = true;
    bool discarded = false;
    bool failedEarlyDepth = false;  // the early depth test rejected it before the shader ran (run as a helper)
    glm::vec4 color{0.0f};         // output 0 as the shader wrote it (before unorm8)
    shader::ShaderRecord record;   // every named variable after each assignment
    std::array<uint32_t, 3> vertices{};  // the source triangle's vertices in the mesh
};

// The vertex shader run recorded on one vertex of a mesh (lane 0), with that
// mesh's uniforms: what a picked vertex shows.
Expected<shader::ShaderRecord> recordVertex(const Scene& scene, const RenderSettings& settings, size_t mesh,
                                            uint32_t vertex, shader::GlslInterpreter& shaders);

// The scene mesh by mesh through drawWithShaders with `shaders`, into a frame
// cleared to the scene's clear colour and depth 1. With `picked`, every
// fragment that reaches window pixel (pickX, pickY) — depth-test losers too —
// is run recorded and listed in draw order; the rest of the frame runs
// unrecorded. With `pickedTileOnly` only the pick's tile is drawn
// (ShaderDrawState::pickedTileOnly): the records without the frame.
Expected<Frame> drawSceneWithInterpreter(const Scene& scene, const RenderSettings& settings,
                                         shader::GlslInterpreter& shaders, int pickX = -1, int pickY = -1,
                                         std::vector<RecordedFragment>* picked = nullptr,
                                         bool pickedTileOnly = false);

}  // namespace pl
