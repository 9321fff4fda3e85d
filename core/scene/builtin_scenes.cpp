// The scenes pipelens knows by name. Every number here is chosen for a lesson:
// lights are placed and powered for β = φ/(4π d²) of order 1 at the surface
// (DESIGN.md), and each camera keeps the whole object inside the view frustum of
// a 640×480 (4:3) frame, so that what a lesson shows is not an artefact of
// clipping unless the lesson is about clipping.
#include "scene/builtin_scenes.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/gltf_loader.h"
#include "scene/procedural.h"
#include "texture/mipmap.h"

namespace pl {

namespace {

constexpr float kPi = 3.14159265358979f;

Light light(const char* name, glm::vec3 positionWorld, glm::vec3 color, float intensity) {
    Light result;
    result.name = name;
    result.positionWorld = positionWorld;
    result.color = color;
    result.intensity = intensity;
    return result;
}

Scene startScene(const std::string& id) {
    Scene scene;
    scene.id = id;
    scene.source = "builtin:" + id;
    scene.ambient = glm::vec3(0.03f);
    return scene;
}

// A smooth sphere under a warm key and a cool fill: the Blinn-Phong lesson.
Scene sphereScene() {
    Scene scene = startScene("sphere");
    Mesh sphere = makeUvSphere(1.0f, 64);  // 65 × 33 vertices, 64 · 62 = 3968 triangles
    sphere.name = "sphere";
    sphere.material.Cd = glm::vec3(0.8f, 0.8f, 0.8f);
    sphere.material.Cs = glm::vec3(0.4f, 0.4f, 0.4f);
    sphere.material.rho = 1.0f;
    sphere.material.alpha = 16.0f;  // Blinn-Phong exponent 4α = 64: a tight highlight
    scene.meshes.push_back(std::move(sphere));

    // Key at (3, 3, 3): 3√3 − 1 ≈ 4.20 from the nearest surface point, d² ≈ 17.6;
    //   φ = 550 gives β = 550 / (4π · 17.6) ≈ 2.5 there (times the warm colour).
    // Fill at (−3.5, 1, 2): |Y| ≈ 4.15, d ≈ 3.15, d² ≈ 9.9; φ = 150 gives β ≈ 1.2.
    scene.lights.push_back(light("warm key", {3.0f, 3.0f, 3.0f}, {1.0f, 0.8f, 0.6f}, 550.0f));
    scene.lights.push_back(light("cool fill", {-3.5f, 1.0f, 2.0f}, {0.5f, 0.7f, 1.0f}, 150.0f));

    // Eye 3.64 from the centre: the sphere subtends asin(1/3.64) ≈ 16° of the 25°
    // half-angle, about 64% of the frame's height. Every surface point is between
    // 2.64 and 4.64 from the eye, inside [near, far] = [1, 10].
    scene.camera.eyeWorld = {0.0f, 1.0f, 3.5f};
    scene.camera.targetWorld = {0.0f, 0.0f, 0.0f};
    scene.camera.fovYRadians = 50.0f * kPi / 180.0f;
    scene.camera.zNear = 1.0f;
    scene.camera.zFar = 10.0f;
    return scene;
}

// A textured runway seen from just above its near end: uv from about one texel
// per pixel near the eye to hundreds far away, so every mip level is chosen
// somewhere and the quads' derivatives are far from square (a grazing angle).
// The whole strip is in view (no clipping), like every built-in.
Scene texturedPlaneScene() {
    Scene scene = startScene("textured-plane");
    scene.textures.push_back(proceduralCheckerTexture());
    // 16 × 16 cells so no triangle is huge, squeezed to 2 wide × 60 deep; the
    // texture repeats 12 times along it, and u is squeezed with x so its
    // squares stay square.
    Mesh plane = makePlane(60.0f, 16, 12.0f);
    for (glm::vec2& uv : plane.uv) uv.x *= 2.0f / 60.0f;
    plane.worldFromObject = glm::scale(glm::mat4(1.0f), glm::vec3(2.0f / 60.0f, 1.0f, 1.0f));
    plane.name = "textured runway";
    plane.material.Cd = glm::vec3(1.0f);
    plane.material.Cs = glm::vec3(0.02f);
    plane.material.alpha = 4.0f;
    plane.material.baseColorTexture = 0;
    scene.meshes.push_back(std::move(plane));
    // Eye 0.8 above the runway, 4 behind its near end (z = 30), a 24° field of
    // view aimed 6° down: the near corners (±1, 0, 30) are 11.3° below the eye
    // and 14° aside (the frame's half-angles are 12° and 15.8°), the far end,
    // 64 away, 0.7° below it.
    scene.camera.eyeWorld = {0.0f, 0.8f, 34.0f};
    scene.camera.targetWorld = {0.0f, -3.61f, -8.0f};
    scene.camera.fovYRadians = 24.0f * kPi / 180.0f;
    scene.camera.zNear = 0.5f;
    scene.camera.zFar = 100.0f;
    scene.ambient = glm::vec3(0.2f);
    scene.lights.push_back(light("overhead near", {0.0f, 4.0f, 26.0f}, {1.0f, 1.0f, 0.95f}, 600.0f));
    scene.lights.push_back(light("overhead far", {0.0f, 10.0f, -10.0f}, {1.0f, 1.0f, 0.95f}, 3000.0f));
    return scene;
}

// A checkerboard seen at a grazing angle: where linear (noperspective) and
// perspective-correct (smooth) interpolation of uv visibly disagree.
Scene checkerPlaneScene() {
    Scene scene = startScene("checker-plane");
    // One cell: two big triangles, so the affine error is as large as it gets.
    Mesh plane = makePlane(4.0f, 1, 1.0f);
    plane.name = "checker plane";
    // checkerCount squares per uv unit (shading.glsl, checkerSign): an 8 × 8 board
    // over uv 0..1, squares of 0.5 × 0.5 world units.
    plane.material.checkerCount = 8.0f;
    plane.material.Cd = glm::vec3(0.9f);
    plane.material.checkerCd2 = glm::vec3(0.1f);
    plane.material.Cs = glm::vec3(0.05f);  // a faint highlight that does not hide the pattern
    plane.material.alpha = 8.0f;
    // Turned 45° about y, a corner points at the eye: the diamond fills a 4:3
    // frame better than a square would and spans a depth ratio of about 3.5
    // (w from 2.19 at the near corner to 7.55 at the far one).
    plane.worldFromObject = glm::rotate(glm::mat4(1.0f), 0.25f * kPi, glm::vec3(0.0f, 1.0f, 0.0f));
    scene.meshes.push_back(std::move(plane));

    // Eye 1.6 above the plane, 4.6 in front: looks down about 18° at the centre.
    // The corners (0, 0, ±2.83) and (±2.83, 0, 0) land at NDC y = −0.94 and 0.24,
    // x = ±0.93, all within ±0.95: no part of the plane needs clipping.
    scene.camera.eyeWorld = {0.0f, 1.6f, 4.6f};
    scene.camera.targetWorld = {0.0f, 0.0f, -0.2f};
    scene.camera.fovYRadians = 50.0f * kPi / 180.0f;
    scene.camera.zNear = 1.0f;   // the nearest corner is at w = 2.19
    scene.camera.zFar = 12.0f;   // the farthest at w = 7.55

    // One light 3 above the plane, a little towards the eye: β = φ/(4π d²) with
    // φ = 300 is 2.65 below it (d = 3) and 1.19 at the far corner (d² = 20.1).
    scene.lights.push_back(light("overhead", {0.0f, 3.0f, 0.5f}, {1.0f, 1.0f, 0.95f}, 300.0f));
    return scene;
}

// A flat-shaded cube turned to show three faces: one normal per face.
Scene cubeScene() {
    Scene scene = startScene("cube");
    Mesh cube = makeCube(1.5f);
    cube.material.Cd = glm::vec3(0.8f, 0.5f, 0.3f);
    cube.material.Cs = glm::vec3(0.3f);
    cube.material.alpha = 16.0f;
    cube.worldFromObject = glm::rotate(glm::mat4(1.0f), 30.0f * kPi / 180.0f, glm::vec3(0.0f, 1.0f, 0.0f));
    scene.meshes.push_back(std::move(cube));

    // Key at (3, 4, 3): |Y| ≈ 5.83, about 4.8 from the nearest face, d² ≈ 23;
    //   φ = 700 gives β ≈ 2.4. Fill at (−4, 1, 2): d ≈ 3.6, d² ≈ 13; φ = 200, β ≈ 1.2.
    scene.lights.push_back(light("warm key", {3.0f, 4.0f, 3.0f}, {1.0f, 0.85f, 0.7f}, 700.0f));
    scene.lights.push_back(light("cool fill", {-4.0f, 1.0f, 2.0f}, {0.6f, 0.75f, 1.0f}, 200.0f));

    // The cube's corners are within 0.75√3 ≈ 1.30 of the centre; the eye is 4.74
    // away, so the cube subtends asin(1.30/4.74) ≈ 16° of the 25° half-angle,
    // and every point is between 3.44 and 6.04 from the eye, inside [1, 10].
    scene.camera.eyeWorld = {0.0f, 1.5f, 4.5f};
    scene.camera.targetWorld = {0.0f, 0.0f, 0.0f};
    scene.camera.fovYRadians = 50.0f * kPi / 180.0f;
    scene.camera.zNear = 1.0f;
    scene.camera.zFar = 10.0f;
    return scene;
}

// One big triangle with red, green and blue corners: interpolation at its plainest.
Scene triangleScene() {
    Scene scene = startScene("triangle");
    Mesh triangle;
    triangle.name = "triangle";
    // CCW seen from +z: (b − a) × (c − a) = (3, 0, 0) × (1.5, 2.7, 0) = (0, 0, 8.1).
    triangle.posObject = {{-1.5f, -1.2f, 0.0f}, {1.5f, -1.2f, 0.0f}, {0.0f, 1.5f, 0.0f}};
    triangle.normalObject.assign(3, glm::vec3(0.0f, 0.0f, 1.0f));
    triangle.color = {{1.0f, 0.0f, 0.0f, 1.0f}, {0.0f, 1.0f, 0.0f, 1.0f}, {0.0f, 0.0f, 1.0f, 1.0f}};
    triangle.uv = {{0.0f, 0.0f}, {1.0f, 0.0f}, {0.5f, 1.0f}};
    triangle.indices = {0, 1, 2};
    // White C_d and no specular, so the albedo C_d · colour is the vertex colour itself.
    triangle.material.Cd = glm::vec3(1.0f);
    triangle.material.Cs = glm::vec3(0.0f);
    triangle.material.rho = 1.0f;
    scene.meshes.push_back(std::move(triangle));

    // A light at the eye, 3.5 in front: φ = 4π² · 3.5² ≈ 484 makes β = π at the
    // centre, so β · ρ/π · (l·n) = 1 there and the corners show nearly pure R, G, B.
    scene.lights.push_back(light("headlight", {0.0f, 0.0f, 3.5f}, {1.0f, 1.0f, 1.0f}, 484.0f));

    // At z = 0 the view is 3.5 · tan 25° = 1.63 high (half) and 2.18 wide (half,
    // 4:3): the triangle (|x| ≤ 1.5, −1.2 ≤ y ≤ 1.5) fits whole.
    scene.camera.eyeWorld = {0.0f, 0.0f, 3.5f};
    scene.camera.targetWorld = {0.0f, 0.0f, 0.0f};
    scene.camera.fovYRadians = 50.0f * kPi / 180.0f;
    scene.camera.zNear = 1.0f;
    scene.camera.zFar = 10.0f;
    return scene;
}

// The sphere scene tessellated to ~10k triangles: the performance yardstick
// (102 segments × 100 ring triangles = 10 200 triangles).
Scene sphere10kScene() {
    Scene scene = sphereScene();
    scene.id = "sphere-10k";
    scene.source = "builtin:sphere-10k";
    Mesh fine = makeUvSphere(1.0f, 102);
    fine.name = "sphere";
    fine.material = scene.meshes[0].material;
    scene.meshes[0] = std::move(fine);
    return scene;
}

// The depth test at its limit (issue 10): four nearly coplanar plates, 1e-4
// apart along their normal and each turned ±1e-4 rad the other way, so they
// cross one another along lines — z-fighting everywhere, decided by single
// 24-bit steps. A different colour per plate makes a flipped verdict visible
// (a full colour step, where the engines disagree). far/near = 10^6, as in a
// CAD model; tests move the near plane for ratios 10^2 … 10^7 (with n = 10^-5
// at distance ≈ 3, neighbouring plates are ~10^-3 steps apart: ties).
Scene depthStressScene() {
    Scene scene = startScene("depth-stress");
    const glm::vec3 colours[4] = {{0.9f, 0.2f, 0.2f}, {0.2f, 0.8f, 0.3f}, {0.25f, 0.35f, 0.9f}, {0.9f, 0.8f, 0.2f}};
    for (int k = 0; k < 4; ++k) {
        Mesh plate = makePlane(2.0f, 8);  // 128 triangles in the xz-plane, normal +y
        plate.name = "plate " + std::to_string(k);
        plate.material.Cd = colours[k];
        plate.material.Cs = glm::vec3(0.1f);
        plate.material.alpha = 8.0f;
        const float turn = (k % 2 ? 1.0f : -1.0f) * 1e-4f * float(k + 1);
        const glm::vec3 axis = k < 2 ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
        plate.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1e-4f * float(k), 0.0f)) *
                                glm::rotate(glm::mat4(1.0f), turn, axis);
        scene.meshes.push_back(std::move(plate));
    }
    // One light 2 above the centre: φ = 150 gives β = 150 / (4π · 4) ≈ 3 there.
    scene.lights.push_back(light("overhead", {0.3f, 2.0f, 0.5f}, {1.0f, 1.0f, 1.0f}, 150.0f));
    // Looking down 22° from 3.2 away: the 2 × 2 plates span about half the frame's
    // height (3.2 · tan 25° = 1.5 half-height) and their depth varies across it.
    scene.camera.eyeWorld = {0.0f, 1.2f, 3.0f};
    scene.camera.targetWorld = {0.0f, 0.0f, 0.0f};
    scene.camera.fovYRadians = 50.0f * kPi / 180.0f;
    scene.camera.zFar = 10.0f;
    scene.camera.zNear = 1e-5f;
    return scene;
}

// KHR_lights_punctual's three kinds (docs/lights.md) on a floor and a ball: a
// warm spot whose cone edge crosses the floor, a cool directional light from
// above-left (no falloff), and a point light whose range window ends its pool.
Scene spotLightsScene() {
    Scene scene = startScene("spot-lights");
    Mesh floor = makePlane(4.0f, 16);  // 512 triangles in the xz-plane, normal +y
    floor.name = "floor";
    floor.material.Cd = glm::vec3(0.8f);
    floor.material.Cs = glm::vec3(0.1f);
    floor.material.alpha = 8.0f;
    scene.meshes.push_back(std::move(floor));
    Mesh ball = makeUvSphere(0.6f, 32);
    ball.name = "ball";
    ball.worldFromObject = glm::translate(glm::mat4(1.0f), glm::vec3(0.8f, 0.6f, -0.3f));
    ball.material.Cd = glm::vec3(0.7f, 0.3f, 0.25f);
    ball.material.Cs = glm::vec3(0.4f);
    ball.material.alpha = 16.0f;
    scene.meshes.push_back(std::move(ball));

    // The spot 3 above the floor aimed at (−0.5, 0, 0): full inside 15°, none beyond
    // 25°, so its pool on the floor has a soft rim about 0.6 wide. φ = 340 gives
    // β = 340 / (4π · 9) ≈ 3 at the pool's centre.
    Light spot = light("warm spot", {-0.8f, 3.0f, 0.5f}, {1.0f, 0.85f, 0.6f}, 340.0f);
    spot.type = Light::Type::Spot;
    spot.directionWorld = glm::normalize(glm::vec3(0.3f, -3.0f, -0.5f));
    spot.innerConeAngle = 15.0f * kPi / 180.0f;
    spot.outerConeAngle = 25.0f * kPi / 180.0f;
    scene.lights.push_back(spot);
    // Sunlight from above-left: E = 0.5 (times the cool colour) on a surface facing it.
    Light sun = light("cool sun", {0.0f, 0.0f, 0.0f}, {0.5f, 0.6f, 1.0f}, 0.5f);
    sun.type = Light::Type::Directional;
    sun.unit = Light::Unit::Lux;
    sun.directionWorld = glm::normalize(glm::vec3(0.4f, -1.0f, -0.3f));
    scene.lights.push_back(sun);
    // A point light 0.8 above the floor with range 2.5: β = 40 / (4π d²) · clamp(1 − (d/2.5)⁴, 0, 1),
    // about 4 below it and 0 from 2.5 on.
    Light lamp = light("green lamp, range 2.5", {1.8f, 0.8f, 1.2f}, {0.6f, 1.0f, 0.6f}, 40.0f);
    lamp.range = 2.5f;
    scene.lights.push_back(lamp);

    // From 7.3 away and 27° above: the floor's nearest corners are 0.36 of the way
    // to the frame's side (tan 25° · 4/3 = 0.62 is the edge), so all of it is in view.
    scene.camera.eyeWorld = {0.0f, 3.5f, 6.5f};
    scene.camera.targetWorld = {0.0f, 0.2f, 0.0f};
    scene.camera.fovYRadians = 50.0f * kPi / 180.0f;
    scene.camera.zNear = 0.5f;
    scene.camera.zFar = 20.0f;
    return scene;
}

struct BuiltinEntry {
    BuiltinSceneInfo info;
    std::function<Scene()> make;
};

const std::vector<BuiltinEntry>& registry() {
    static const std::vector<BuiltinEntry> entries = {
        {{"sphere", "UV sphere (64 segments) under a warm key and a cool fill light, Blinn-Phong"},
         sphereScene},
        {{"checker-plane", "checkerboard plane at a grazing angle: linear vs perspective-correct"},
         checkerPlaneScene},
        {{"textured-plane", "a mipmapped procedural texture on a floor out to the horizon: quads, λ, mip levels"},
         texturedPlaneScene},
        {{"sphere-10k", "the sphere scene with 10 200 triangles (the performance yardstick)"}, sphere10kScene},
        {{"cube", "flat-shaded cube showing three faces, two lights"}, cubeScene},
        {{"triangle", "one triangle with red, green and blue vertices"}, triangleScene},
        {{"depth-stress", "four nearly coplanar plates 1e-4 apart, far/near 10^6: the depth test at its limit"},
         depthStressScene},
        {{"spot-lights", "a floor and a ball under a spot, a directional and a point light with a range"},
         spotLightsScene},
    };
    return entries;
}

bool endsWithNoCase(const std::string& text, const std::string& suffix) {
    if (text.size() < suffix.size()) return false;
    return std::equal(suffix.rbegin(), suffix.rend(), text.rbegin(), [](char a, char b) {
        return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
    });
}

}  // namespace

// A 256×256 sRGB texture made by the program: an 8 × 8 checker of a warm and a
// cool colour, each square with a thin dark border, so that every mip level
// differs from the next (the borders fade out level by level) and the level a
// pixel chose shows.
std::shared_ptr<const Texture> proceduralCheckerTexture() {
    TextureImage image;
    image.width = image.height = 256;
    image.rgba8.resize(256 * 256 * 4);
    for (int y = 0; y < 256; ++y)
        for (int x = 0; x < 256; ++x) {
            const bool warm = ((x / 32) + (y / 32)) % 2 == 0;
            const bool border = x % 32 < 2 || y % 32 < 2;
            uint8_t* t = &image.rgba8[(size_t(y) * 256 + size_t(x)) * 4];
            const uint8_t rgb[3] = {uint8_t(warm ? 230 : 40), uint8_t(warm ? 160 : 120), uint8_t(warm ? 60 : 210)};
            for (int c = 0; c < 3; ++c) t[c] = border ? uint8_t(rgb[c] / 6) : rgb[c];
            t[3] = 255;
        }
    auto texture = std::make_shared<Texture>();
    texture->name = "procedural checker 256×256";
    texture->srgb = true;
    texture->levels = buildMipChain(std::move(image), true);  // LINEAR_MIPMAP_LINEAR, REPEAT: the defaults
    return texture;
}

std::vector<BuiltinSceneInfo> builtinScenes() {
    std::vector<BuiltinSceneInfo> infos;
    for (const BuiltinEntry& entry : registry()) infos.push_back(entry.info);
    return infos;
}

std::optional<Scene> makeBuiltinScene(const std::string& id) {
    for (const BuiltinEntry& entry : registry())
        if (entry.info.id == id) return entry.make();
    return std::nullopt;
}

Expected<Scene> loadScene(const std::string& idOrPath) {
    if (std::optional<Scene> builtin = makeBuiltinScene(idOrPath)) return std::move(*builtin);
    if (endsWithNoCase(idOrPath, ".gltf") || endsWithNoCase(idOrPath, ".glb")) return loadGltf(idOrPath);

    std::string ids;
    for (const BuiltinEntry& entry : registry()) ids += (ids.empty() ? "" : ", ") + entry.info.id;
    return Error{idOrPath, "unknown scene: neither a built-in scene id nor a .gltf/.glb file",
                 "built-in scenes: " + ids + "; or give the path of a .gltf or .glb file"};
}

RenderSettings defaultSettingsFor(const std::string& idOrPath) {
    RenderSettings settings;
    settings.srgbOutput = endsWithNoCase(idOrPath, ".gltf") || endsWithNoCase(idOrPath, ".glb");
    return settings;
}

}  // namespace pl
