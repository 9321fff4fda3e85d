#include "model/lit_shaders.h"

#include <cstring>

#include "framebuffer_formats.h"
#include "model/stage1_vertex.h"
#include "model/stage5_interpolate.h"
#include "model/stage6_fragment.h"
#include "model/stage6_texture.h"

namespace pl {

LitShaders::LitShaders(const RenderSettings& settings, const FrameUniforms& frame)
    : settings_(settings), frame_(frame) {
    // lit.frag reads shadedColor with Gouraud shading and everything else without.
    const uint32_t read = varyingsReadByFragmentShader(settings);
    for (int v = 0; v < kVaryingCount; ++v)
        layout_.slots.push_back({varyingName(Varying(v)), kVaryingOffset[v], kVaryingComponents[v],
                                 settings.qualifiers[v], false, ((read >> v) & 1) != 0});
    layout_.floatCount = kVaryingFloats;
}

void LitShaders::runVertices(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out) {
    for (size_t i = 0; i < count; ++i) {
        const auto& a = in[i].attributes;
        const VertexInput input{glm::vec3(a[0]), glm::vec3(a[1]), a[2], glm::vec2(a[3])};
        const VertexOutput v = runVertexShader(input, frame_, mesh_, settings_);
        out[i].position = v.gl_Position;
        out[i].varyings.assign(v.varyings.begin(), v.varyings.end());
    }
}

void LitShaders::runFragments(const ShaderFragmentInput& in, ShaderFragmentOutput& out) {
    VaryingLanes varyings;
    for (int k = 0; k < kVaryingFloats; ++k) varyings[k] = in.varyings[k];
    Vec3<FloatLanes> radiance;
    // texture(baseColorTexture, uv): the implicit derivatives are taken from
    // each quad's origin lane (lanes 0 and 4), to its right (1, 5) and above it
    // (2, 6), helper lanes included — stage6_texture's rule, here read straight
    // from the quads drawWithShaders hands over.
    Vec3<FloatLanes> sampled;
    FloatLanes sampledAlpha = splat<FloatLanes>(1.0f);
    if (texture_) {
        const int u = kVaryingOffset[int(Varying::Uv)];
        auto uvAt = [&](int lane) { return glm::vec2(in.varyings[u][lane], in.varyings[u + 1][lane]); };
        for (int lane = 0; lane < kLanes; ++lane) {
            const glm::vec4 c = sampleTexture(*texture_, uvAt(lane), quadUvOfLane(uvAt, lane));
            sampled.x[lane] = c.r, sampled.y[lane] = c.g, sampled.z[lane] = c.b;
            sampledAlpha[lane] = c.a;
        }
    }
    // Only covered lanes are lit (shadePoint's `wanted`): lit.frag's only
    // derivatives are the texture's, taken above. One triangle per call: its
    // facing is every lane's.
    const Material& material = mesh_.material;
    runFragmentShaderLanes(varyings, frame_, material, settings_, radiance, in.covered, texture_ ? &sampled : nullptr,
                           in.frontFacing[0] != 0);
    const FloatLanes alpha = fragmentAlpha(material, varyings[kVaryingOffset[int(Varying::Color)] + 3],
                                           texture_ ? &sampledAlpha : nullptr);
    if (material.alphaMode == Material::AlphaMode::Mask) out.discarded = alpha < material.alphaCutoff;
    const bool blend = material.alphaMode == Material::AlphaMode::Blend;
    out.color[0] = {radiance.x, radiance.y, radiance.z, blend ? alpha : splat<FloatLanes>(1.0f)};
}

ShaderDrawCall litDrawCallOf(const Mesh& mesh) {
    ShaderDrawCall call;
    call.vertices.resize(mesh.vertexCount());
    for (size_t i = 0; i < call.vertices.size(); ++i) {
        const VertexInput v = vertexInputOf(mesh, i);
        ShaderVertexInput& in = call.vertices[i];
        in.attributes[0] = glm::vec4(v.posObject, 1.0f);
        in.attributes[1] = glm::vec4(v.normalObject, 1.0f);
        in.attributes[2] = v.color;
        in.attributes[3] = glm::vec4(v.uv, 0.0f, 1.0f);
        in.vertexId = int32_t(i);
    }
    call.indices = mesh.indices;
    // An empty index buffer would mean 0, 1, 2, … to drawWithShaders; a mesh without triangles draws nothing.
    if (call.indices.empty()) call.vertices.clear();
    return call;
}

Frame clearedFrame(const Scene& scene, const RenderSettings& settings) {
    Frame frame;
    frame.resize(settings.width, settings.height);
    const std::array<uint8_t, 4> clear = clearRgba8(scene.clearColor, settings.srgbOutput);
    // glClear's colour: the first row pixel by pixel, then row by row.
    const size_t row = size_t(settings.width) * 4;
    for (size_t x = 0; x < row; x += 4) std::memcpy(&frame.rgba8[x], clear.data(), 4);
    for (int y = 1; y < settings.height; ++y) std::memcpy(&frame.rgba8[y * row], frame.rgba8.data(), row);
    return frame;
}

Frame drawSceneWithLitShaders(const Scene& scene, const RenderSettings& settings) {
    Frame frame = clearedFrame(scene, settings);
    LitShaders lit(settings, makeFrameUniforms(scene, settings));
    for (const Mesh& mesh : scene.meshes) {
        lit.setMesh(makeMeshUniforms(mesh), baseColorTextureOf(scene, mesh, settings));
        ShaderDrawState state;
        state.frontFaceCcw = !mesh.frontFaceClockwise;
        state.cull = mesh.cull;
        state.blend = mesh.material.alphaMode == Material::AlphaMode::Blend;
        drawWithShaders(litDrawCallOf(mesh), lit, state, settings, frame);
    }
    return frame;
}

}  // namespace pl
