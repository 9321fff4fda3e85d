// The uniforms of one draw, worked out once from the scene and settings and
// handed to both engines, so the CPU shaders and the GLSL see the same values.
// Names match the uniform names in shaders/*.glsl.
#pragma once
#include <array>
#include <string>

#include <glm/glm.hpp>

#include "render_settings.h"
#include "scene/scene.h"

namespace pl {

constexpr int kMaxLights = 8;

// The vertex attributes a scene's meshes feed, by lit.vert's names at locations
// 0–3 (glBindAttribLocation in the GL engine, bindAttributeLocation in the
// interpreter; a shader's own layout(location) wins, as in GL): position
// (vec3, object space), normal (vec3, object space), colour (vec4), uv (vec2).
// A mesh without one leaves GL's current value (0, 0, 0, 1) there.
constexpr const char* kAttributeNames[4] = {"inPosObject", "inNormalObject", "inColor", "inUv"};

struct FrameUniforms {
    glm::mat4 viewFromWorld{1.0f};
    glm::mat4 clipFromView{1.0f};
    glm::vec3 eyeWorld{0.0f};
    glm::vec3 ambient{0.0f};  // A
    int lightCount = 0;
    std::array<glm::vec3, kMaxLights> lightPositionWorld{};
    // φ of a point or spot light (colour · intensity, or 4π · colour · I for
    // candela); the irradiance E = colour · intensity of a directional light.
    std::array<glm::vec3, kMaxLights> lightPhi{};
    // The rest of KHR_lights_punctual (scene.h's Light): LIGHT_POINT/SPOT/DIRECTIONAL
    // of shading.glsl = Light::Type's values; the spot's axis or the directional
    // light's direction of travel; range (0 = none); the spot's falloff as the
    // spec's scale and offset, worked out once here:
    //   scale = 1 / max(0.001, cos(inner) − cos(outer)), offset = −cos(outer) · scale.
    std::array<int, kMaxLights> lightType{};
    std::array<glm::vec3, kMaxLights> lightDirectionWorld{};
    std::array<float, kMaxLights> lightRange{};
    std::array<float, kMaxLights> lightSpotScale{};
    std::array<float, kMaxLights> lightSpotOffset{};
    float exposure = 1.0f;  // RenderSettings::exposure: fragColor.rgb = exposure · L_o
    Brdf brdf = Brdf::BlinnPhong;
};

struct MeshUniforms {
    glm::mat4 worldFromObject{1.0f};
    glm::mat3 normalWorldFromObject{1.0f};  // inverse-transpose of the upper 3×3
    Material material;
};

// Whether the program sets this uniform from the scene (docs/shader-uniforms.md:
// the names above, per frame and per mesh, and baseColorTexture /
// hasBaseColorTexture). `leafName` is reflection's: "lightPhi[3]" counts.
bool isDocumentedUniform(const std::string& leafName);

FrameUniforms makeFrameUniforms(const Scene& scene, const RenderSettings& settings);
MeshUniforms makeMeshUniforms(const Mesh& mesh);

}  // namespace pl
