#include "model/stage1_vertex.h"

#include <cmath>

#include "model/shading.h"

namespace pl {

VertexOutput runVertexShader(const VertexInput& in, const FrameUniforms& frame, const MeshUniforms& mesh,
                             const RenderSettings& settings) {
    VertexOutput out;
    // Object → world, world → view → clip (the same association as lit.vert).
    glm::vec4 posWorld4 = mulColumns(mesh.worldFromObject, glm::vec4(in.posObject, 1.0f));
    glm::vec4 posView4 = mulColumns(frame.viewFromWorld, posWorld4);
    out.gl_Position = mulColumns(frame.clipFromView, posView4);
    out.posView = glm::vec3(posView4);

    glm::vec3 posWorld = glm::vec3(posWorld4);
    glm::vec3 normalWorld = mulColumns(mesh.normalWorldFromObject, in.normalObject);
    glm::vec3 shadedColor{0.0f};
    if (settings.shadingRate == ShadingRate::PerVertex) {
        glm::vec3 n = shading::safeNormalize(normalWorld, glm::vec3(0.0f, 0.0f, 1.0f));
        glm::vec3 v = shading::safeNormalize(frame.eyeWorld - posWorld, n);
        shadedColor = shading::shadePoint(frame, mesh.material, posWorld, n, v,
                                          shading::albedoAt(mesh.material, in.uv, glm::vec3(in.color)), nullptr);
    }
    setVarying<3>(out.varyings, Varying::PosWorld, posWorld);
    setVarying<3>(out.varyings, Varying::NormalWorld, normalWorld);
    setVarying<4>(out.varyings, Varying::Color, in.color);
    setVarying<2>(out.varyings, Varying::Uv, in.uv);
    setVarying<3>(out.varyings, Varying::ShadedColor, shadedColor);
    return out;
}

VertexInput vertexInputOf(const Mesh& mesh, size_t i) {
    return {mesh.posObject[i], i < mesh.normalObject.size() ? mesh.normalObject[i] : glm::vec3(0.0f),
            i < mesh.color.size() ? mesh.color[i] : glm::vec4(0, 0, 0, 1),
            i < mesh.uv.size() ? mesh.uv[i] : glm::vec2(0.0f)};
}

}  // namespace pl
