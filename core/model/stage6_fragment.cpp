#include "model/stage6_fragment.h"

#include "model/shading.h"
#include "model/stage1_vertex.h"

namespace pl {

glm::vec4 runFragmentShader(const VaryingValues& in, const FrameUniforms& frame, const Material& material,
                            const RenderSettings& settings, ShadingRecord* record, LightTermRecord* lights) {
    if (settings.shadingRate == ShadingRate::PerVertex) {
        glm::vec3 radiance = getVarying<3>(in, Varying::ShadedColor);
        if (record) record->color = glm::vec4(radiance, 1.0f);
        return glm::vec4(radiance, 1.0f);
    }
    glm::vec3 posWorld = getVarying<3>(in, Varying::PosWorld);
    glm::vec3 normalWorld = getVarying<3>(in, Varying::NormalWorld);
    glm::vec4 color = getVarying<4>(in, Varying::Color);
    glm::vec2 uv = getVarying<2>(in, Varying::Uv);

    // n, v and C_d at X, as lit.frag computes them.
    glm::vec3 v0 = frame.eyeWorld - posWorld;
    glm::vec3 n = shading::safeNormalize(normalWorld, shading::safeNormalize(v0, glm::vec3(0.0f, 0.0f, 1.0f)));
    glm::vec3 v = shading::safeNormalize(v0, n);
    glm::vec3 albedo = shading::albedoAt(material, uv, glm::vec3(color));
    glm::vec3 radiance = shading::shadePoint(frame, material, posWorld, n, v, albedo, record ? lights : nullptr);
    glm::vec4 fragColor(radiance, 1.0f);
    if (record) {
        record->positionWorld = posWorld;
        record->normal = n;
        record->view = v;
        record->albedo = albedo;
        record->ambient = frame.ambient;
        record->lightCount = uint32_t(frame.lightCount);
        record->color = fragColor;
    }
    return fragColor;
}

}  // namespace pl
