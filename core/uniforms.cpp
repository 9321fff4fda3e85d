#include "uniforms.h"

#include <algorithm>
#include <cmath>

namespace pl {

FrameUniforms makeFrameUniforms(const Scene& scene, const RenderSettings& settings) {
    FrameUniforms u;
    u.viewFromWorld = scene.camera.viewFromWorld();
    u.clipFromView = scene.camera.clipFromView(float(settings.width) / float(settings.height));
    u.eyeWorld = scene.camera.eyeWorld;
    u.ambient = scene.ambient;
    u.lightCount = std::min<int>(int(scene.lights.size()), kMaxLights);
    for (int i = 0; i < u.lightCount; ++i) {
        u.lightPositionWorld[i] = scene.lights[i].positionWorld;
        const Light& light = scene.lights[i];
        // Candela: φ = 4π·I (the solid angle of the sphere), so β = φ/(4π d²) = I/d².
        const float toPower = light.unit == Light::Unit::Candela ? 4.0f * 3.14159265358979f : 1.0f;
        u.lightPhi[i] = light.color * (light.intensity * toPower);
        u.lightType[i] = int(light.type);
        u.lightDirectionWorld[i] = light.directionWorld;
        u.lightRange[i] = light.range;
        if (light.type == Light::Type::Spot) {
            const float cosOuter = std::cos(light.outerConeAngle);
            u.lightSpotScale[i] = 1.0f / std::max(0.001f, std::cos(light.innerConeAngle) - cosOuter);
            u.lightSpotOffset[i] = -cosOuter * u.lightSpotScale[i];
        }
    }
    u.exposure = settings.exposure;
    u.brdf = settings.brdf;
    return u;
}

MeshUniforms makeMeshUniforms(const Mesh& mesh) {
    MeshUniforms u;
    u.worldFromObject = mesh.worldFromObject;
    // Normals transform by the inverse-transpose so they stay perpendicular to
    // surfaces under non-uniform scale.
    u.normalWorldFromObject = glm::transpose(glm::inverse(glm::mat3(mesh.worldFromObject)));
    u.material = mesh.material;
    return u;
}

bool isDocumentedUniform(const std::string& leafName) {
    static const char* const kNames[] = {"viewFromWorld", "clipFromView", "eyeWorld", "ambient", "lightCount",
                                         "lightPositionWorld", "lightPhi", "brdf", "worldFromObject",
                                         "normalWorldFromObject", "Cd", "Cs", "rho", "alpha", "checkerCount",
                                         "checkerCd2", "hasBaseColorTexture", "baseColorTexture"};
    const std::string base = leafName.substr(0, leafName.find_first_of("[."));
    for (const char* name : kNames)
        if (base == name) return true;
    return false;
}

}  // namespace pl
