// The scenes pipelens knows without a file, by id.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "util/error.h"

namespace pl {

struct BuiltinSceneInfo {
    std::string id;
    std::string description;
};
std::vector<BuiltinSceneInfo> builtinScenes();
std::optional<Scene> makeBuiltinScene(const std::string& id);

// The textured-plane's texture: a 256×256 sRGB checker with its mip chain,
// sampled LINEAR_MIPMAP_LINEAR with REPEAT (a lesson's procedural scene can
// ask for it: "texture": "checker").
std::shared_ptr<const Texture> proceduralCheckerTexture();

// An id from builtinScenes(), or a path to a .gltf/.glb file.
Expected<Scene> loadScene(const std::string& idOrPath);

// The settings a scene opened by id or path starts from: the defaults, with
// sRGB output encoding on for a .gltf/.glb file (glTF's colours are linear and
// its viewers encode for the screen); built-in scenes keep linear output.
RenderSettings defaultSettingsFor(const std::string& idOrPath);

}  // namespace pl
