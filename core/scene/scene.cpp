// The scene's few computations: the camera's two matrices (GL conventions),
// bounds, and the two "decide for the user" helpers — framing the camera and
// adding a light rig — each of which says what it decided in Scene::notes.
#include "scene/scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

namespace pl {

namespace {

std::string formatNumber(float x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", x);
    return text;
}

std::string formatVec3(glm::vec3 v) {
    char text[96];
    std::snprintf(text, sizeof text, "(%.3g, %.3g, %.3g)", v.x, v.y, v.z);
    return text;
}

// The bounding sphere of an axis-aligned box: its centre and half its diagonal.
// A box that is a single point still gets a small radius so the framing below
// never divides by zero.
void boundingSphere(const Bounds& bounds, glm::vec3& centre, float& radius) {
    centre = 0.5f * (bounds.min + bounds.max);
    radius = std::max(0.5f * glm::length(bounds.max - bounds.min), 1e-3f);
}

}  // namespace

glm::mat4 Camera::viewFromWorld() const {
    // Right-handed view space: the eye at the origin looking down −z, y up.
    return glm::lookAtRH(eyeWorld, targetWorld, upWorld);
}

glm::mat4 Camera::clipFromView(float aspect) const {
    // A minimised window reports height 0; an aspect of 1 keeps the matrix finite.
    if (!(aspect > 0.0f) || !std::isfinite(aspect)) aspect = 1.0f;
    // GL's clip space: z_ndc = −1 at zNear, +1 at zFar (the _NO variant, "negative
    // one to one"), spelled out so a GLM_FORCE_DEPTH_ZERO_TO_ONE elsewhere cannot
    // change it. w_clip = −z_view.
    return glm::perspectiveRH_NO(fovYRadians, aspect, zNear, zFar);
}

const char* lightTypeName(Light::Type type) {
    switch (type) {
        case Light::Type::Point: return "point";
        case Light::Type::Spot: return "spot";
        case Light::Type::Directional: return "directional";
    }
    return "?";
}

const char* lightUnitName(Light::Unit unit) {
    switch (unit) {
        case Light::Unit::Power: return "power";
        case Light::Unit::Candela: return "candela";
        case Light::Unit::Lux: return "lux";
    }
    return "?";
}

size_t Scene::triangleCount() const {
    size_t total = 0;
    for (const Mesh& mesh : meshes) total += mesh.triangleCount();
    return total;
}

bool isFramable(glm::vec3 posWorld) {
    for (int k = 0; k < 3; ++k)
        if (!(std::fabs(posWorld[k]) <= kMaxFramedCoordinate)) return false;  // NaN fails too
    return true;
}

Bounds worldBounds(const Scene& scene) {
    Bounds bounds;
    bounds.min = glm::vec3(std::numeric_limits<float>::max());
    bounds.max = glm::vec3(std::numeric_limits<float>::lowest());
    for (const Mesh& mesh : scene.meshes) {
        for (const glm::vec3& posObject : mesh.posObject) {
            // Scene transforms are affine (glTF allows nothing else), so w stays 1.
            glm::vec3 posWorld = glm::vec3(mesh.worldFromObject * glm::vec4(posObject, 1.0f));
            if (!isFramable(posWorld)) continue;
            bounds.min = glm::min(bounds.min, posWorld);
            bounds.max = glm::max(bounds.max, posWorld);
            bounds.empty = false;
        }
    }
    if (bounds.empty) bounds.min = bounds.max = glm::vec3(0.0f);
    return bounds;
}

void frameCameraOnBounds(Scene& scene) {
    Bounds bounds = worldBounds(scene);
    if (bounds.empty) {
        scene.notes.push_back("camera: the scene has no vertices; default camera kept");
        return;
    }
    glm::vec3 centre;
    float radius;
    boundingSphere(bounds, centre, radius);

    // Fit the bounding sphere in the vertical field of view with 15% to spare:
    // a sphere of radius R seen from distance D subtends a half-angle asin(R/D),
    // so D = margin · R / sin(fovY/2). The horizontal field is wider for any
    // frame at least as wide as it is tall (4:3, 16:9), so it fits there too.
    const float margin = 1.15f;
    Camera& camera = scene.camera;
    float halfFov = 0.5f * camera.fovYRadians;
    float distance = margin * radius / std::sin(halfFov);

    // Look from +z and a little above (about 17°), at the centre.
    glm::vec3 direction = glm::normalize(glm::vec3(0.0f, 0.3f, 1.0f));
    camera.eyeWorld = centre + distance * direction;
    camera.targetWorld = centre;
    camera.upWorld = glm::vec3(0.0f, 1.0f, 0.0f);

    // Every point of the scene is between D − R and D + R from the eye. Put the near
    // plane at half the nearest distance (D − R > 0 because D > R), the far plane
    // a radius beyond the farthest: nothing is clipped, and zFar/zNear stays small
    // so depth keeps its precision.
    camera.zNear = 0.5f * (distance - radius);
    camera.zFar = distance + 2.0f * radius;

    scene.notes.push_back("camera: framed on the bounds " + formatVec3(bounds.min) + " – " +
                          formatVec3(bounds.max) + ", eye " + formatVec3(camera.eyeWorld) +
                          ", near " + formatNumber(camera.zNear) + ", far " +
                          formatNumber(camera.zFar));
}

void addDefaultLightRig(Scene& scene) {
    Bounds bounds = worldBounds(scene);
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
    if (!bounds.empty) boundingSphere(bounds, centre, radius);

    // A warm key light above-right-front and a cool, weaker fill light left-front,
    // both 3 radii from the centre (2 radii from the nearest surface). "Front" is
    // the camera's side: the directions are in the camera's frame (right, up,
    // back = towards the eye), so a file camera looking from −z lights the side it
    // sees. The default camera looks down −z with y up: that frame is the world's
    // axes exactly, and the rig is where it was before it followed the camera.
    // Choose the power φ from the β wanted at the centre: β = φ/(4π d²), so
    // φ = β · 4π d², with β = 2 for the key and 1 for the fill — with ρ = 1 the
    // diffuse term β·C_d·ρ/π is then about 0.5 and 0.25 of C_d, a well-lit object.
    const float distance = 3.0f * radius;
    const float fourPiD2 = 4.0f * 3.14159265f * distance * distance;
    const Camera& camera = scene.camera;
    glm::vec3 forward = camera.targetWorld - camera.eyeWorld;
    glm::vec3 right = glm::cross(forward, camera.upWorld);
    if (!(glm::length(forward) > 0.0f) || !(glm::length(right) > 0.0f)) {
        forward = glm::vec3(0.0f, 0.0f, -1.0f);  // a degenerate camera: the default one's frame
        right = glm::vec3(1.0f, 0.0f, 0.0f);
    }
    forward = glm::normalize(forward);
    right = glm::normalize(right);
    const glm::vec3 up = glm::cross(right, forward);
    auto inCameraFrame = [&](glm::vec3 d) { return glm::normalize(d.x * right + d.y * up - d.z * forward); };

    Light key;
    key.name = "key (default rig)";
    key.positionWorld = centre + distance * inCameraFrame(glm::vec3(1.0f, 1.0f, 1.2f));
    key.color = glm::vec3(1.0f, 0.85f, 0.7f);
    key.intensity = 2.0f * fourPiD2;

    Light fill;
    fill.name = "fill (default rig)";
    fill.positionWorld = centre + distance * inCameraFrame(glm::vec3(-1.2f, 0.4f, 1.0f));
    fill.color = glm::vec3(0.6f, 0.75f, 1.0f);
    fill.intensity = 1.0f * fourPiD2;

    scene.lights.push_back(key);
    scene.lights.push_back(fill);
    scene.notes.push_back("lights: default rig added — a warm key at " + formatVec3(key.positionWorld) +
                          " and a cool fill at " + formatVec3(fill.positionWorld) +
                          ", powers chosen for β ≈ 2 and 1 at the centre, on the camera's side");
}

void translateScene(Scene& scene, glm::vec3 offset) {
    for (Mesh& mesh : scene.meshes) mesh.worldFromObject = glm::translate(glm::mat4(1.0f), offset) * mesh.worldFromObject;
    scene.camera.eyeWorld += offset;
    scene.camera.targetWorld += offset;
    for (Light& light : scene.lights) light.positionWorld += offset;
}

}  // namespace pl
