// What a SCENE argument names, and the commands that list and check them.
#pragma once
#include <optional>
#include <utility>

#include "cli_options.h"
#include "scene/scene.h"
#include "shader_pair.h"

namespace pl::cli {

struct ResolvedScene {
    Scene scene;
    RenderSettings settings;                   // the lesson's (or the defaults), with the flags applied
    std::optional<std::pair<int, int>> pick;   // a lesson's picked pixel, image coordinates
    // --vertex/--fragment, or a lesson's own shader files: drawn instead of the lit shaders.
    std::optional<ShaderPairFiles> shaders;
};

// SCENE is a built-in id, a lesson id (lessons/NN-slug, or a lesson folder), or a .gltf/.glb path.
// --vertex and --fragment (both or neither) are read here, through the file fence.
Expected<ResolvedScene> resolveScene(const std::string& sceneArg, const Options& o);

int runList(const Options& o);

// pipelens check LESSON: validate the lesson, its text's equations and quoted
// numbers, and run every task's check with the model engine.
int runCheck(const Options& o);
}  // namespace pl::cli
