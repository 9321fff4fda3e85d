#include "model/scene_shaders.h"

#include "model/stage6_texture.h"

#include "model/lit_shaders.h"
#include "shader/lit_program.h"
#include "uniforms.h"

namespace pl {

Expected<std::unique_ptr<shader::GlslInterpreter>> makeSceneInterpreter(const ShaderPairFiles& pair) {
    // One piece per stage: the file exactly as written, so its #version comes
    // first and glslang's line numbers are the file's own.
    auto made = shader::GlslInterpreter::create({{pair.vertexName, pair.vertexText}},
                                                {{pair.fragmentName, pair.fragmentText}});
    if (!made) return made.error();
    bindSceneAttributes(**made);
    return std::move(*made);
}

void bindSceneAttributes(shader::GlslInterpreter& shaders) {
    for (int location = 0; location < 4; ++location)
        shaders.bindAttributeLocation(kAttributeNames[location], location);  // false: the pair does not declare it
}

// The mesh's base colour texture on unit 0 with hasBaseColorTexture, as
// gl_engine's TextureCache::bindForMesh does for GL (lit.frag's binding = 0).
static void bindBaseColorTexture(shader::GlslInterpreter& shaders, const Scene& scene, const Mesh& mesh,
                          const RenderSettings& settings) {
    const Texture* texture = baseColorTextureOf(scene, mesh, settings);
    shaders.bindTexture(0, texture);
    if (shaders.hasUniform("hasBaseColorTexture")) {
        const int32_t on = texture ? 1 : 0;
        (void)shaders.setUniform("hasBaseColorTexture", &on, 1);
    }
}

Expected<Frame> drawSceneWithInterpreter(const Scene& scene, const RenderSettings& settings,
                                         shader::GlslInterpreter& shaders, int pickX, int pickY,
                                         std::vector<RecordedFragment>* picked, bool pickedTileOnly) {
    Frame frame = clearedFrame(scene, settings);
    const FrameUniforms frameUniforms = makeFrameUniforms(scene, settings);
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        // setLitUniforms sets the documented names, each only where the pair
        // declares it (an inactive uniform has no location in GL either).
        if (Status s = shader::setLitUniforms(shaders, frameUniforms, makeMeshUniforms(mesh)); !s) return *s.error;
        bindBaseColorTexture(shaders, scene, mesh, settings);
        ShaderDrawState state;
        state.frontFaceCcw = !mesh.frontFaceClockwise;
        state.cull = mesh.cull;
        state.blend = mesh.material.alphaMode == Material::AlphaMode::Blend;
        if (picked) {
            state.pickedX = pickX;
            state.pickedY = pickY;
            state.pickedTileOnly = pickedTileOnly;
            state.pickedRun = [&shaders, picked, m](const ShaderFragmentInput& in, ShaderFragmentOutput& out, int lane,
                                                    const std::array<uint32_t, 3>& sourceVertices) {
                RecordedFragment f;
                f.mesh = m;
                f.vertices = sourceVertices;
                shaders.runFragmentsRecorded(in, out, lane, f.record);
                f.x = in.x[lane];
                f.y = in.y[lane];
                f.fragCoordZ = in.fragCoordZ[lane];
                f.fragCoordW = in.fragCoordW[lane];
                f.frontFacing = in.frontFacing[lane] != 0;
                f.failedEarlyDepth = in.covered[lane] == 0;
                f.discarded = out.discarded[lane] != 0;
                f.color = {out.color[0][0][lane], out.color[0][1][lane], out.color[0][2][lane], out.color[0][3][lane]};
                picked->push_back(std::move(f));
            };
        }
        drawWithShaders(litDrawCallOf(mesh), shaders, state, settings, frame);
    }
    return frame;
}

Expected<shader::ShaderRecord> recordVertex(const Scene& scene, const RenderSettings& settings, size_t mesh,
                                            uint32_t vertex, shader::GlslInterpreter& shaders) {
    if (mesh >= scene.meshes.size() || vertex >= scene.meshes[mesh].vertexCount())
        return Error{"recordVertex", "no vertex " + std::to_string(vertex) + " in mesh " + std::to_string(mesh), ""};
    if (Status s = shader::setLitUniforms(shaders, makeFrameUniforms(scene, settings), makeMeshUniforms(scene.meshes[mesh]));
        !s)
        return *s.error;
    const ShaderDrawCall call = litDrawCallOf(scene.meshes[mesh]);
    if (vertex >= call.vertices.size()) return Error{"recordVertex", "the mesh draws no triangles", ""};
    ShaderVertexOutput out;
    shader::ShaderRecord record;
    shaders.runVerticesRecorded(&call.vertices[vertex], 1, &out, 0, record);
    return record;
}

}  // namespace pl
