// The scene a lesson draws: meshes, one material per mesh, point lights, the
// ambient term A and a camera. Plain data; both engines read it unchanged.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "render_settings.h"
#include "texture/texture.h"

namespace pl {

// The material of the shading equation (DESIGN.md):
//   L_o = A + Σ β(Y,X) · (l·n) · f(v,l),  f = C_d ρ/π + specular lobe.
// An optional checkerboard replaces C_d by a soft-edged checker of C_d and
// checkerCd2 in uv space (the perspective lessons need a pattern to see).
struct Material {
    glm::vec3 Cd{0.8f, 0.8f, 0.8f};  // diffuse colour C_d
    glm::vec3 Cs{0.5f, 0.5f, 0.5f};  // specular colour C_s
    float rho = 1.0f;                // albedo ρ of the Lambert lobe ρ/π
    float alpha = 16.0f;             // shininess α (Blinn-Phong uses 4α)
    float checkerCount = 0.0f;       // checker squares per uv unit; 0 = no checker
    glm::vec3 checkerCd2{0.1f, 0.1f, 0.1f};
    // glTF's baseColorTexture: C_d is multiplied by its sampled rgb at the
    // fragment's uv (the mesh's uv holds the TEXCOORD_n it names). An index
    // into Scene::textures, or −1 for none.
    int baseColorTexture = -1;

    // glTF 2.0 §3.9 (issue 12, item 3). Emission adds to L_o before exposure:
    // emissive = emissiveFactor · KHR_materials_emissive_strength (× the
    // emissiveTexture's rgb where one is bound).
    glm::vec3 emissive{0.0f};
    // alphaMode: Opaque ignores alpha (written as 1); Mask discards a fragment
    // whose alpha < alphaCutoff (it never reaches the depth test); Blend blends
    // it over the framebuffer in the output stage, drawn after opaque meshes.
    // alpha = baseColorFactor.a · vertex colour a · baseColorTexture a.
    enum class AlphaMode : uint8_t { Opaque, Mask, Blend };
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    float baseAlpha = 1.0f;  // baseColorFactor.a
    // doubleSided: back faces are drawn and lit with the normal flipped;
    // otherwise a glTF file's back faces are culled (the mesh's own culling).
    bool doubleSided = false;
};

// A light of the shading equation (docs/lights.md). `type` says where its light
// comes from, `unit` how `intensity` is read:
//   Point:        from positionWorld in every direction;
//   Spot:         from positionWorld inside a cone about directionWorld, with
//                 KHR_lights_punctual's smooth falloff from innerConeAngle to outerConeAngle;
//   Directional:  along directionWorld from infinitely far (no position, no falloff).
//   Unit::Power   (lessons, built-ins, the default rig): φ = colour · intensity;
//   Unit::Candela (glTF point and spot): intensity I in cd = lm/sr, φ = 4π · I · colour,
//                 so β = φ/(4π d²) = I · colour / d², the spec's irradiance;
//   Unit::Lux     (glTF directional): the irradiance E = colour · intensity on a
//                 surface facing the light, whatever its distance.
// range (point and spot): 0 = none; else β is windowed by the spec's recommended
// clamp(1 − (d/range)⁴, 0, 1).
struct Light {
    enum class Type : uint8_t { Point, Spot, Directional };
    enum class Unit : uint8_t { Power, Candela, Lux };
    std::string name;
    Type type = Type::Point;
    Unit unit = Unit::Power;
    glm::vec3 positionWorld{0.0f};
    glm::vec3 directionWorld{0.0f, 0.0f, -1.0f};  // unit; the way the light travels (a glTF node's −Z)
    glm::vec3 color{1.0f};
    float intensity = 10.0f;
    float range = 0.0f;
    float innerConeAngle = 0.0f;                   // radians, 0 ≤ inner < outer ≤ π/2
    float outerConeAngle = 0.7853981634f;          // π/4, the spec's default
};
const char* lightTypeName(Light::Type type);  // "point", "spot", "directional"
const char* lightUnitName(Light::Unit unit);  // "power", "candela", "lux"

// A triangle mesh in object space with the transform that places it in the world.
// Every attribute array has one entry per vertex; indices are triangles.
struct Mesh {
    std::string name;
    std::vector<glm::vec3> posObject;
    std::vector<glm::vec3> normalObject;
    std::vector<glm::vec4> color;
    std::vector<glm::vec2> uv;
    std::vector<uint32_t> indices;
    glm::mat4 worldFromObject{1.0f};
    Material material;
    // The GL state a glTF file decides per mesh (both engines): its own culling
    // (single-sided: Back, doubleSided: None) in place of RenderSettings::cull,
    // and glFrontFace(GL_CW) under a mirroring transform (det < 0), so that the
    // outer surface stays front-facing. Built-in scenes leave both unset.
    std::optional<CullMode> cull;
    bool frontFaceClockwise = false;

    size_t vertexCount() const { return posObject.size(); }
    size_t triangleCount() const { return indices.size() / 3; }
};

// A perspective camera (GL conventions: looks down −z in view space).
struct Camera {
    glm::vec3 eyeWorld{0.0f, 0.0f, 5.0f};
    glm::vec3 targetWorld{0.0f};
    glm::vec3 upWorld{0.0f, 1.0f, 0.0f};
    float fovYRadians = 0.8726646f;  // 50°
    float zNear = 0.1f;
    float zFar = 100.0f;

    glm::mat4 viewFromWorld() const;
    glm::mat4 clipFromView(float aspect) const;
};

struct Scene {
    std::string id;      // "sphere", "lessons/05-...", or the file path
    std::string source;  // where it came from, for messages
    std::vector<Mesh> meshes;
    std::vector<Light> lights;
    // Textures the materials refer to (Material::baseColorTexture), shared and
    // never changed once loaded: copying a scene does not copy texels.
    std::vector<std::shared_ptr<const Texture>> textures;
    glm::vec3 ambient{0.03f};  // A
    Camera camera;
    glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
    // What RenderSettings::exposure starts at for this scene: 1, except for a glTF
    // file with lights in candela or lux (gltf_lights_cameras.cpp: chosen so its
    // lights give the default rig's β at the scene's centre).
    float exposure = 1.0f;
    // What the loader decided on the user's behalf ("no lights: default rig added").
    std::vector<std::string> notes;

    size_t triangleCount() const;
};

// The positions framing may use: every coordinate finite and within ±1e18 in
// world space. Past that the framing's own arithmetic overflows float (a squared
// diagonal reaches 3·(2·10¹⁸)² ≈ 10³⁷ of float's 3.4·10³⁸), and a vertex at 3e38
// or Inf would put the camera and the default lights at Inf. The glTF loader
// drops the triangles that use other positions, with a note.
constexpr float kMaxFramedCoordinate = 1e18f;
bool isFramable(glm::vec3 posWorld);

// Axis-aligned bounds of every mesh's framable vertices (isFramable), in world space.
struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    bool empty = true;
};
Bounds worldBounds(const Scene& scene);

// Place the camera so the whole scene is in view, looking from +z and a little above.
void frameCameraOnBounds(Scene& scene);

// Two white-ish lights above and to the sides of the bounds, so an unlit glTF
// shows: placed in the camera's frame (right, up, towards the eye), so whichever
// side the camera looks from is the lit side.
void addDefaultLightRig(Scene& scene);

// The whole scene moved by `offset` in world space: every mesh, the camera (eye
// and target) and every light, so the picture stays the same in exact arithmetic.
void translateScene(Scene& scene, glm::vec3 offset);

}  // namespace pl
