// What a SCENE argument names, and the commands that list and check them.
#pragma once
#include <optional>
#include <utility>

#include "cli_options.h"
#include "scene/scene.h"

namespace pl::cli {

struct ResolvedScene {
    Scene scene;
    RenderSettings settings;                   // the lesson's (or the defaults), with the flags applied
    std::optional<std::pair<int, int>> pick;   // a lesson's picked pixel, image coordinates
};

// SCENE is a built-in id, a lesson id, or a .gltf/.glb path.
Expected<ResolvedScene> resolveScene(const std::string& sceneArg, const Options& o);

int runList(const Options& o);
}  // namespace pl::cli
