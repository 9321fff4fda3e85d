// The C++ twin of shaders/lit.vert + lit.frag (stage1_vertex, stage6_fragment)
// as a ShaderExecutor, so that the built-in shaders can go through
// drawWithShaders like any shader pair. Its varyings are render_settings.h's
// (Varying, kVaryingOffset: 15 floats) with the RenderSettings' qualifiers;
// its vertex inputs are lit.vert's locations 0–3 (position, normal, colour, uv).
#pragma once
#include "model/shader_draw.h"
#include "scene/scene.h"
#include "texture/sampler.h"
#include "uniforms.h"

namespace pl {

class LitShaders final : public ShaderExecutor {
public:
    LitShaders(const RenderSettings& settings, const FrameUniforms& frame);
    // The mesh's uniforms (model matrices, material) and its base colour
    // texture (null: none, or Gouraud shading, where lit.frag samples nothing).
    void setMesh(const MeshUniforms& mesh, const Texture* baseColorTexture = nullptr) {
        mesh_ = mesh;
        texture_ = baseColorTexture;
    }

    const VaryingLayout& varyingLayout() const override { return layout_; }
    uint32_t attributesRead() const override { return 0xFu; }
    uint32_t colorOutputsWritten() const override { return 1u; }
    bool writesFragDepth() const override { return false; }
    // lit.frag discards only for a MASK material (its alpha test).
    bool usesDiscard() const override { return mesh_.material.alphaMode == Material::AlphaMode::Mask; }
    void runVertices(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out) override;
    void runFragments(const ShaderFragmentInput& in, ShaderFragmentOutput& out) override;

private:
    RenderSettings settings_;
    FrameUniforms frame_;
    MeshUniforms mesh_{};
    const Texture* texture_ = nullptr;
    VaryingLayout layout_;
};

// A mesh as a draw call with lit.vert's attribute locations (vertexInputOf's
// defaults for attributes the mesh lacks) and its index buffer.
ShaderDrawCall litDrawCallOf(const Mesh& mesh);

// A frame of the settings' size as glClear leaves it: the scene's clear colour, depth 1.
Frame clearedFrame(const Scene& scene, const RenderSettings& settings);

// The scene drawn mesh by mesh through drawWithShaders with LitShaders, into a
// frame cleared to the scene's clear colour and depth 1: what renderModel draws.
Frame drawSceneWithLitShaders(const Scene& scene, const RenderSettings& settings);

}  // namespace pl
