// Pass 3 of the glTF loader: KHR_lights_punctual point lights and the first
// perspective camera (glTF 2.0 §3.10), with its target and infinite far plane
// settled once the meshes are known.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/gltf_internal.h"

namespace pl::gltf {

// KHR_lights_punctual: nodes[i].extensions.KHR_lights_punctual.light names a light
// of the file's light list. Its intensity is in candela (lm/sr). An isotropic point
// source of intensity I emits the power φ = 4π·I (the solid angle of the sphere),
// and then our β = φ/(4π d²) = I/d², exactly the irradiance the glTF light gives
// at distance d. Spot lights are drawn as point lights (no cone); directional
// lights, having no position, are skipped.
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
    if (source.type == "directional") {
        scene_.notes.push_back(field + ": directional light skipped (only point lights are modelled)");
        return;
    }
    if (source.type == "spot") noteOnce("lights: spot lights drawn as point lights (cone ignored)");
    if (scene_.lights.size() >= kMaxLights) {
        scene_.notes.push_back(field + ": more than " + std::to_string(kMaxLights) + " lights; skipped");
        return;
    }
    PointLight light;
    const std::string lightField = "extensions.KHR_lights_punctual." + indexed("lights", size_t(lightIndex));
    light.name = source.name.empty() ? indexed("lights", size_t(lightIndex)) : nameOf(source.name, lightField + ".name");
    light.positionWorld = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (source.color.size() >= 3)
        light.color = glm::vec3(toStoredFloat(source.color[0]), toStoredFloat(source.color[1]),
                                toStoredFloat(source.color[2]));
    light.intensity = 4.0f * kPi * toStoredFloat(source.intensity);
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
    if (!(std::isfinite(light.intensity) && light.intensity >= 0.0f)) {
        scene_.notes.push_back(lightField + ".intensity: " + number(source.intensity) +
                               " is not a finite float ≥ 0 (times 4π); light skipped");
        return;
    }
    scene_.lights.push_back(light);
    noteOnce("lights: KHR_lights_punctual intensity I (candela) taken as power φ = 4π·I, so β = I/d²");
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
