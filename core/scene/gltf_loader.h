// glTF 2.0 files through tinygltf, checked: every index and accessor is bounds-
// checked here (tinygltf 2.7 accepts some out-of-range ones silently), every file
// goes through the file fence (util/file_fence.h: regular, size-capped, external
// buffers inside the file's own folder), the JSON's depth and the scene's totals
// are checked before anything is built. Messages are safe to print.
#pragma once
#include <string>

#include "scene/scene.h"
#include "util/error.h"

namespace pl {

// Meshes (triangles with POSITION, optional NORMAL, COLOR_0, TEXCOORD_0), node
// transforms of the default scene, the first camera if any, KHR_lights_punctual
// point lights if any. No camera: framed from the bounds; no lights: a default
// rig. Both are said in Scene::notes.
Expected<Scene> loadGltf(const std::string& path);

// The same, the file itself also held to `allowedFolder` (after links are
// resolved): a lesson's scene file must stay inside the lesson's folder.
Expected<Scene> loadGltf(const std::string& path, const std::string& allowedFolder);

}  // namespace pl
