#include "cli_scenes.h"

#include <iostream>

#include "scene/builtin_scenes.h"

namespace pl::cli {

Expected<ResolvedScene> resolveScene(const std::string& sceneArg, const Options& o) {
    auto scene = loadScene(sceneArg);
    if (!scene) return scene.error();
    ResolvedScene r{std::move(*scene), RenderSettings{}, std::nullopt};
    if (Status s = applyMethodFlags(r.settings, o.methodFlags); !s) return *s.error;
    return r;
}

int runList(const Options&) {
    for (const BuiltinSceneInfo& s : builtinScenes()) std::cout << s.id << "\tscene\t" << s.description << "\n";
    return 0;
}

}  // namespace pl::cli
