// Pass 3 of the glTF loader: KHR_lights_punctual point lights and the first
// perspective camera (glTF 2.0 §3.10), with its target and infinite far plane
// settled once the meshes are known.
#include <algorithm>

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
    light.name = source.name.empty() ? "lights[" + std::to_string(lightIndex) + "]" : source.name;
    light.positionWorld = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (source.color.size() >= 3) light.color = glm::vec3(source.color[0], source.color[1], source.color[2]);
    light.intensity = 4.0f * kPi * float(source.intensity);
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
    const tinygltf::PerspectiveCamera& p = source.perspective;
    if (!(p.yfov > 0.0 && p.yfov < double(kPi)))
        return errorAt(field + ".perspective.yfov", "is " + number(p.yfov) + "; it must be in (0, π)");
    if (!(p.znear > 0.0)) return errorAt(field + ".perspective.znear", "must be greater than 0");
    if (p.zfar != 0.0 && !(p.zfar > p.znear))
        return errorAt(field + ".perspective.zfar", "must be greater than znear (or absent, for infinite)");

    Camera& camera = scene_.camera;
    camera.eyeWorld = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    glm::vec3 forward = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
    glm::vec3 up = glm::vec3(worldFromNode * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
    if (!(glm::length(forward) > 0.0f) || !(glm::length(up) > 0.0f))
        return errorAt(indexed("nodes", nodeIndex), "the camera node's transform is singular");
    forward = glm::normalize(forward);
    camera.upWorld = glm::normalize(up);
    camera.targetWorld = camera.eyeWorld + forward;  // refined in finishCamera
    camera.fovYRadians = float(p.yfov);
    camera.zNear = float(p.znear);
    camera.zFar = float(p.zfar);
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
        float farthest = glm::length(centre - camera.eyeWorld) + radius;
        camera.zFar = std::max(2.0f * farthest, 10.0f * camera.zNear);
        scene_.notes.push_back("camera: the file's far plane is infinite; zFar set to " +
                               number(camera.zFar) + ", beyond the whole scene");
    }
}

}  // namespace pl::gltf
