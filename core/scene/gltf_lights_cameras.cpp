// Pass 3 of the glTF loader: KHR_lights_punctual lights and the first
// perspective camera (glTF 2.0 §3.10), with its target and infinite far plane
// settled once the meshes are known.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "render_settings.h"
#include "scene/gltf_internal.h"

namespace pl::gltf {

// KHR_lights_punctual: nodes[i].extensions.KHR_lights_punctual.light names a light
// of the file's light list. A point or spot light's intensity is in candela
// (lm/sr): an isotropic source of intensity I emits φ = 4π·I (the solid angle of
// the sphere), so our β = φ/(4π d²) = I/d², the irradiance the glTF light gives
// at distance d (Light::Unit::Candela; uniforms.cpp multiplies by 4π). A
// directional light's intensity is in lux, the irradiance E itself
// (Light::Unit::Lux). Spot and directional lights point down the node's −Z; a
// spot's cone and a range are kept as the spec defines them (scene.h).
void SceneBuilder::addLight(size_t nodeIndex, const glm::mat4& worldFromNode) {
    const tinygltf::Node& node = model_.nodes[nodeIndex];
    auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext == node.extensions.end()) return;
    const std::string field = indexed("nodes", nodeIndex) + ".extensions.KHR_lights_punctual.light";
    if (!ext->second.IsObject() || !ext->second.Has("light") || !ext->second.Get("light").IsNumber()) {
        scene_.notes.push_back(field + ": missing or not a number; light skipped");
        return;
    }
    int lightIndex = ext->second.Get("light").GetNumberAsInt();
    if (lightIndex < 0 || size_t(lightIndex) >= model_.lights.size()) {
        scene_.notes.push_back(field + ": light " + std::to_string(lightIndex) + " does not exist; skipped");
        return;
    }
    const tinygltf::Light& source = model_.lights[size_t(lightIndex)];
    const std::string lightField = "extensions.KHR_lights_punctual." + indexed("lights", size_t(lightIndex));
    if (source.type != "point" && source.type != "spot" && source.type != "directional") {
        scene_.notes.push_back(lightField + ".type: '" + source.type +
                               "' is not point, spot or directional; light skipped");
        return;
    }
    if (scene_.lights.size() >= kMaxLights) {
        scene_.notes.push_back(field + ": more than " + std::to_string(kMaxLights) + " lights; skipped");
        return;
    }
    Light light;
    light.name = source.name.empty() ? indexed("lights", size_t(lightIndex)) : nameOf(source.name, lightField + ".name");
    light.positionWorld = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (source.color.size() >= 3)
        light.color = glm::vec3(toStoredFloat(source.color[0]), toStoredFloat(source.color[1]),
                                toStoredFloat(source.color[2]));
    light.type = source.type == "spot"          ? Light::Type::Spot
                 : source.type == "directional" ? Light::Type::Directional
                                                : Light::Type::Point;
    light.unit = light.type == Light::Type::Directional ? Light::Unit::Lux : Light::Unit::Candela;
    light.intensity = toStoredFloat(source.intensity);
    // The node's −Z in world space: the spot's axis, the directional light's travel.
    const glm::vec3 minusZ = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
    if (light.type != Light::Type::Point) {
        if (!(glm::length(minusZ) > 0.0f) || !std::isfinite(glm::length(minusZ))) {
            scene_.notes.push_back(field + ": the node's transform gives the light no direction (−Z); light skipped");
            return;
        }
        light.directionWorld = glm::normalize(minusZ);
    }
    if (source.range != 0.0) {
        light.range = toStoredFloat(source.range);
        if (!(std::isfinite(light.range) && light.range > 0.0f)) {
            scene_.notes.push_back(lightField + ".range: " + number(source.range) +
                                   " is not a finite float > 0; light skipped");
            return;
        }
        if (light.type == Light::Type::Directional) {
            noteOnce(lightField + ".range: ignored for a directional light (the spec: it has none)");
            light.range = 0.0f;
        }
    }
    if (light.type == Light::Type::Spot) {
        // The spec: 0 ≤ inner < outer ≤ π/2.
        light.innerConeAngle = toStoredFloat(source.spot.innerConeAngle);
        light.outerConeAngle = toStoredFloat(source.spot.outerConeAngle);
        if (!(light.innerConeAngle >= 0.0f && light.innerConeAngle < light.outerConeAngle &&
              light.outerConeAngle <= 0.5f * kPi + 1e-6f)) {
            scene_.notes.push_back(lightField + ".spot: innerConeAngle " + number(source.spot.innerConeAngle) +
                                   " and outerConeAngle " + number(source.spot.outerConeAngle) +
                                   " are not 0 ≤ inner < outer ≤ π/2; light skipped");
            return;
        }
    }
    // Checked as the floats they are stored in (1e39 is Inf as a float).
    if (!isFramable(light.positionWorld)) {
        scene_.notes.push_back(field + ": the light's position is not finite (or beyond ±1e18); light skipped");
        return;
    }
    if (!(std::isfinite(light.color.r) && std::isfinite(light.color.g) && std::isfinite(light.color.b) &&
          light.color.r >= 0.0f && light.color.g >= 0.0f && light.color.b >= 0.0f)) {
        scene_.notes.push_back(lightField + ".color: not three finite floats ≥ 0; light skipped");
        return;
    }
    // 4π·I must stay finite too (uniforms.cpp).
    if (!(std::isfinite(light.intensity) && light.intensity >= 0.0f && std::isfinite(4.0f * kPi * light.intensity))) {
        scene_.notes.push_back(lightField + ".intensity: " + number(source.intensity) +
                               " is not a finite float ≥ 0 (times 4π); light skipped");
        return;
    }
    scene_.lights.push_back(light);
    if (light.type == Light::Type::Directional)
        noteOnce("lights: KHR_lights_punctual directional intensity (lux) is the irradiance E, β = E · colour");
    else
        noteOnce("lights: KHR_lights_punctual intensity I (candela) taken as power φ = 4π·I, so β = I/d²");
}

// The exposure a file with candela or lux lights starts with (Scene::exposure,
// docs/lights.md). Such lights are physical (a 100 W bulb is ~135 cd: β = 135 at
// 1 m) and the shader has no tone mapping, so at exposure 1 most of the model is
// far beyond white. The exposure makes a white Lambertian surface (C_d = ρ = 1)
// come out white at a typically lit vertex: for every vertex X with normal n
// (a sample of at most ~64k), L(X) = Σ_i β_i(X) · |n·l_i| / π (β with the cone
// and the range window, the brightest colour channel), and the median of L over
// the vertices maps to 1. The median, not the maximum: a light inside the model
// (a bulb in its shade) lights some vertices from a few centimetres. Surfaces
// darker than white then stay below 1, and half the white ones go over.
void SceneBuilder::chooseExposure() {
    if (scene_.lights.empty()) return;
    size_t total = 0;
    for (const Mesh& mesh : scene_.meshes) total += mesh.vertexCount();
    const size_t stride = std::max<size_t>(1, total / 65536);
    std::vector<double> lit;
    for (const Mesh& mesh : scene_.meshes) {
        const glm::mat3 normalWorldFromObject = glm::transpose(glm::inverse(glm::mat3(mesh.worldFromObject)));
        for (size_t v = 0; v < mesh.vertexCount(); v += stride) {
            const glm::dvec3 X = glm::vec3(mesh.worldFromObject * glm::vec4(mesh.posObject[v], 1.0f));
            if (!isFramable(glm::vec3(X))) continue;
            glm::dvec3 n = v < mesh.normalObject.size() ? glm::dvec3(normalWorldFromObject * mesh.normalObject[v])
                                                        : glm::dvec3(0.0);
            const bool hasNormal = glm::length(n) > 0.0 && std::isfinite(glm::length(n));
            if (hasNormal) n = glm::normalize(n);
            double E = 0.0;
            for (const Light& light : scene_.lights) {
                const double colour = std::max({light.color.r, light.color.g, light.color.b});
                glm::dvec3 l = -glm::dvec3(light.directionWorld);
                double beta = double(light.intensity) * colour;  // E of a directional light
                if (light.type != Light::Type::Directional) {
                    const glm::dvec3 toLight = glm::dvec3(light.positionWorld) - X;
                    const double d = std::max(glm::length(toLight), 1e-4);
                    l = toLight / d;
                    beta /= d * d;  // candela: I/d²
                    if (light.range > 0.0f) beta *= std::clamp(1.0 - std::pow(d / light.range, 4.0), 0.0, 1.0);
                    if (light.type == Light::Type::Spot) {
                        const double cosOuter = std::cos(double(light.outerConeAngle));
                        const double scale = 1.0 / std::max(0.001, std::cos(double(light.innerConeAngle)) - cosOuter);
                        const double t = std::clamp(glm::dot(glm::dvec3(light.directionWorld), -l) * scale -
                                                        cosOuter * scale, 0.0, 1.0);
                        beta *= t * t;
                    }
                }
                E += beta * (hasNormal ? std::abs(glm::dot(n, l)) : 1.0);
            }
            lit.push_back(E / 3.14159265358979);
        }
    }
    if (lit.empty()) return;
    const size_t at = std::min(lit.size() - 1, size_t(0.5 * double(lit.size())));
    std::nth_element(lit.begin(), lit.begin() + std::ptrdiff_t(at), lit.end());
    const double bright = lit[at];
    if (!(bright > 0.0) || !std::isfinite(bright)) return;  // the lights reach nothing: exposure 1
    scene_.exposure = float(std::clamp(1.0 / bright, double(kMinExposure), double(kMaxExposure)));
    scene_.notes.push_back("exposure: " + number(scene_.exposure) +
                           ", so a white surface at the median-lit vertex is white (the file's lights are "
                           "physical, in candela/lux); --exposure or settings.exposure changes it");
}

// A glTF camera looks down its node's −z with +y up (§3.10). We keep the first
// perspective one; its target is put at the depth of the scene's centre (after
// the meshes are known, in finishCamera) so an orbit turns about the object.
Status SceneBuilder::takeCamera(size_t nodeIndex, const glm::mat4& worldFromNode) {
    const tinygltf::Node& node = model_.nodes[nodeIndex];
    const std::string nodeField = indexed("nodes", nodeIndex) + ".camera";
    if (size_t(node.camera) >= model_.cameras.size())
        return errorAt(nodeField, "camera " + std::to_string(node.camera) + " does not exist (the file has " +
                                      std::to_string(model_.cameras.size()) + " cameras)");
    if (haveCamera_) return Status::success();
    const tinygltf::Camera& source = model_.cameras[size_t(node.camera)];
    const std::string field = indexed("cameras", size_t(node.camera));
    if (source.type != "perspective") {
        noteOnce(field + ": " + source.type + " camera ignored; pipelens draws perspective views only");
        return Status::success();
    }
    // Checked as stored: Camera holds floats, so 5e-324 is a znear of 0, 1e-50 a
    // yfov of 0, and 3.1415926535 rounds to float π (3.14159274), a tan of −2e7.
    const tinygltf::PerspectiveCamera& p = source.perspective;
    const float yfov = toStoredFloat(p.yfov), znear = toStoredFloat(p.znear), zfar = toStoredFloat(p.zfar);
    auto asFloat = [](double stored, float x) {
        return double(x) == stored ? number(stored) : number(stored) + " (" + number(double(x)) + " as a 32-bit float)";
    };
    if (!(yfov > 0.0f && yfov < kPi))
        return errorAt(field + ".perspective.yfov", "is " + asFloat(p.yfov, yfov) + "; as a float it must be in (0, π)",
                       "the vertical field of view in radians, e.g. 0.8");
    if (!(znear >= std::numeric_limits<float>::min()) || !std::isfinite(znear))
        return errorAt(field + ".perspective.znear", "is " + asFloat(p.znear, znear) +
                                                         "; it must be a positive (normal) 32-bit float",
                       "the near plane's distance, e.g. 0.01");
    if (p.zfar != 0.0 && !(std::isfinite(zfar) && zfar > znear))
        return errorAt(field + ".perspective.zfar", "is " + asFloat(p.zfar, zfar) + "; as a float it must be finite and "
                                                        "greater than znear " + number(znear) + " (or absent, for infinite)");
    // The projection matrix itself (at aspect 1) must be finite, with a non-zero
    // y scale 1/tan(yfov/2) and depth offset −2·zfar·znear/(zfar − znear).
    if (p.zfar != 0.0) {
        glm::mat4 projection = glm::perspectiveRH_NO(yfov, 1.0f, znear, zfar);
        bool finite = true;
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) finite = finite && std::isfinite(projection[c][r]);
        if (!finite || !(projection[1][1] > 0.0f) || projection[3][2] == 0.0f)
            return errorAt(field + ".perspective", "yfov " + number(yfov) + ", znear " + number(znear) + " and zfar " +
                                                       number(zfar) + " give a projection that is not finite in float");
    }

    Camera& camera = scene_.camera;
    camera.eyeWorld = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (!isFramable(camera.eyeWorld))
        return errorAt(indexed("nodes", nodeIndex), "places its camera at (" + number(camera.eyeWorld.x) + ", " +
                                                        number(camera.eyeWorld.y) + ", " + number(camera.eyeWorld.z) +
                                                        "), beyond ±1e18: the view cannot be computed in float");
    glm::vec3 forward = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
    glm::vec3 up = glm::vec3(worldFromNode * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
    if (!(glm::length(forward) > 0.0f) || !(glm::length(up) > 0.0f))
        return errorAt(indexed("nodes", nodeIndex), "the camera node's transform is singular");
    forward = glm::normalize(forward);
    camera.upWorld = glm::normalize(up);
    camera.targetWorld = camera.eyeWorld + forward;  // refined in finishCamera
    camera.fovYRadians = yfov;
    camera.zNear = znear;
    camera.zFar = zfar;
    cameraZFar_ = p.zfar;
    haveCamera_ = true;
    scene_.notes.push_back("camera: " + field + " on " + indexed("nodes", nodeIndex));
    if (p.aspectRatio > 0.0)
        noteOnce("camera: the file's aspectRatio " + number(p.aspectRatio) +
                 " is not used; the viewport's aspect is");
    return Status::success();
}

void SceneBuilder::finishCamera() {
    Bounds bounds = worldBounds(scene_);
    Camera& camera = scene_.camera;
    glm::vec3 forward = glm::normalize(camera.targetWorld - camera.eyeWorld);
    glm::vec3 centre = 0.5f * (bounds.min + bounds.max);
    float radius = 0.5f * glm::length(bounds.max - bounds.min);
    // Target: the point straight ahead at the depth of the scene's centre.
    float depth = glm::dot(centre - camera.eyeWorld, forward);
    if (!bounds.empty && depth > 0.0f) camera.targetWorld = camera.eyeWorld + depth * forward;

    // An infinite far plane (zfar absent) has no finite matrix in our Camera:
    // put it beyond the whole scene, at twice the farthest distance (and at least
    // 10 zNear, for a scene squeezed against the near plane), and say so. Nearer
    // than that would clip; much farther would only waste depth precision.
    if (cameraZFar_ == 0.0) {
        // Eye and bounds are within ±1e18 (isFramable), so these stay finite.
        float farthest = glm::length(centre - camera.eyeWorld) + radius;
        camera.zFar = std::max(2.0f * farthest, 10.0f * camera.zNear);
        scene_.notes.push_back("camera: the file's far plane is infinite; zFar set to " +
                               number(camera.zFar) + ", beyond the whole scene");
    }
}

}  // namespace pl::gltf
