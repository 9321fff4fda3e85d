// glTF 2.0 → Scene, through tinygltf 2.7, checked.
//
// tinygltf parses the JSON and decodes buffers, but it returns true, silently,
// for files whose indices point nowhere (STACK.md): an accessor's bufferView out
// of range, a count larger than its buffer, "accessors" given as an object,
// unknown extensionsRequired. It also does not apply sparse accessors. So the
// loader runs in three passes, each refusing what the next would misread:
//   1. the JSON itself (nlohmann): syntax with a line number, top-level arrays
//      that are arrays, required extensions we implement, and buffer/image URIs
//      that stay inside the file's own folder;
//   2. tinygltf, with file-system callbacks that refuse to read anything outside
//      that folder (a second fence: tinygltf also searches the working directory);
//   3. the scene: every index range-checked before it is followed, every accessor
//      checked to lie inside its bufferView and buffer before a byte is read.
// Each refusal is an Error naming the file and the glTF field ("Box.gltf:
// accessors[3].bufferView"). No exception leaves this file.
//
// What is read (glTF 2.0 spec, §3.5–3.11, and KHR_lights_punctual):
//   - the default scene (or scene 0), its node hierarchy, matrix or TRS per node;
//     one Mesh per primitive per node that draws it, world transform baked in;
//   - triangle primitives (TRIANGLES, and STRIP/FAN turned into TRIANGLES);
//     POSITION (float VEC3), NORMAL (computed if absent), COLOR_0, TEXCOORD_0,
//     morph targets at the node's or mesh's default weights;
//   - the first perspective camera met in the hierarchy;
//   - KHR_lights_punctual point lights (spot lights as point lights);
//   - pbrMetallicRoughness factors, mapped onto C_d, C_s, α (see mapMaterial).
// Skins, animations, other extensions and textures are not drawn; one note a
// feature says so (gltf_unsupported.cpp).
#include "scene/gltf_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "scene/gltf_internal.h"
#include "util/file_fence.h"
#include "util/json_depth.h"
#include "util/safe_text.h"

namespace pl {

namespace gltf {

namespace fs = std::filesystem;

void SceneBuilder::noteOnce(const std::string& note) {
    if (noted_.insert(note).second) scene_.notes.push_back(note);
}

std::string SceneBuilder::nameOf(const std::string& name, const std::string& field) {
    if (name.size() > kMaxNameBytes)
        noteOnce(field + ": " + std::to_string(name.size()) + " bytes long; names are kept to their first " +
                 std::to_string(kMaxNameBytes));
    return escapeForMessage(name, kMaxNameBytes);
}

Status SceneBuilder::build() {
    // The default scene, else scene 0 (§3.4). With no scene at all, the spec leaves
    // the file with nothing to show; drawing its root nodes is the useful reading.
    std::vector<int> roots;
    std::string rootsField;
    if (model_.defaultScene >= 0 || !model_.scenes.empty()) {
        size_t sceneIndex = 0;
        if (model_.defaultScene >= 0) {
            if (size_t(model_.defaultScene) >= model_.scenes.size())
                return errorAt("scene", "scene " + std::to_string(model_.defaultScene) + " does not exist (the file has " +
                                            std::to_string(model_.scenes.size()) + " scenes)");
            sceneIndex = size_t(model_.defaultScene);
        } else {
            scene_.notes.push_back("scene: no default scene given; scenes[0] drawn");
        }
        roots = model_.scenes[sceneIndex].nodes;
        rootsField = indexed("scenes", sceneIndex) + ".nodes";
    } else {
        std::vector<bool> isChild(model_.nodes.size(), false);
        for (const tinygltf::Node& node : model_.nodes)
            for (int child : node.children)
                if (child >= 0 && size_t(child) < isChild.size()) isChild[size_t(child)] = true;
        for (size_t i = 0; i < model_.nodes.size(); ++i)
            if (!isChild[i]) roots.push_back(int(i));
        rootsField = "nodes";
        scene_.notes.push_back("scene: the file has no scenes; every root node drawn");
    }

    // Limits first, from the counts alone; then the build.
    if (Status totals = checkTotals(roots); !totals) return totals;
    Status visited = visitNodes(roots, rootsField);
    if (!visited) return visited;
    if (droppedTriangles_ > 0 && scene_.triangleCount() == 0)
        return errorAt(firstDropped_ + ".attributes.POSITION",
                       "every triangle uses a position that is not finite (or beyond ±1e18) in world space",
                       "the file's positions are corrupt; re-export it");
    if (scene_.meshes.empty() || scene_.triangleCount() == 0)
        return Error{path_, "nothing to draw: the scene has no triangle primitives",
                     "pipelens draws triangle meshes; check the file's default scene"};
    if (droppedVertices_ > 0)
        scene_.notes.push_back("positions: " + std::to_string(droppedVertices_) +
                               " vertices not finite or beyond ±1e18 in world space (first in " + firstDropped_ +
                               ") left out of the bounds, the framing and the default lights; the " +
                               std::to_string(droppedTriangles_) + " triangles using them are not drawn");

    noteUnsupported();

    // glTF 2.0 §3.9.4 / viewers' practice: blended meshes are drawn after the
    // opaque and masked ones, each group in file order (no depth sort).
    std::stable_partition(scene_.meshes.begin(), scene_.meshes.end(), [](const Mesh& mesh) {
        return mesh.material.alphaMode != Material::AlphaMode::Blend;
    });
    if (haveCamera_) {
        finishCamera();
    } else {
        scene_.notes.push_back("camera: the scene has no perspective camera; framed on its bounds");
        frameCameraOnBounds(scene_);
    }
    if (scene_.lights.empty()) {
        scene_.notes.push_back("lights: the file has no KHR_lights_punctual lights");
        addDefaultLightRig(scene_);
    } else {
        chooseExposure();
    }
    return Status::success();
}


namespace {

Expected<Scene> loadGltfChecked(const std::string& path, const std::string& allowedFolder) {
    // Which parser: by extension, as the user named the file.
    std::string extension = fs::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    const bool binary = extension == ".glb";
    if (!binary && extension != ".gltf")
        return Error{path, "not a glTF file name", "the file must end in .gltf or .glb"};

    // Pass 1: the file through the fence, the .glb container's lengths, the JSON's
    // depth (before any recursive parser sees it), syntax and shape.
    Expected<std::string> file = readGltfFile(path, allowedFolder);
    if (!file) return file.error();
    std::string jsonText;
    if (binary) {
        Expected<GlbChunks> chunks = glbChunks(path, *file);
        if (!chunks) return chunks.error();
        jsonText = std::move(chunks->json);
    }
    const std::string& text = binary ? jsonText : *file;
    if (Status depth = checkJsonDepth(text, path); !depth) return *depth.error;

    std::error_code ec;
    fs::path folder = fs::path(path).parent_path();
    if (folder.empty()) folder = ".";
    FolderFence fence;
    fence.folder = resolvedFolder(folder.string());
    if (fence.folder.empty()) return Error{path, "cannot resolve the file's folder " + folder.string(), ""};
    {
        json root;  // scoped: freed before tinygltf builds its own copy
        try {
            root = json::parse(text);
        } catch (const json::parse_error& e) {
            // e.what() is "[json.exception.parse_error.101] parse error at line …": keep
            // the part after the bracket.
            std::string what = e.what();
            if (size_t bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
            return Error{path + ":" + std::to_string(lineOfOffset(text, e.byte == 0 ? 0 : e.byte - 1)),
                         "bad JSON: " + what, "fix the JSON syntax; python3 -m json.tool FILE shows where"};
        }
        Status shape = precheckJson(path, root);
        if (!shape) return *shape.error;
        Status buffers = checkExternalBuffers(path, root, fence.folder);
        if (!buffers) return *buffers.error;
    }

    // Pass 2.
    tinygltf::TinyGLTF parser;
    parser.SetFsCallbacks(fenceCallbacks(fence));
    DecodedImages images;
    parser.SetImageLoader(&decodeGltfImage, &images);
    tinygltf::Model model;
    std::string err, warn;
    bool loaded = binary ? parser.LoadBinaryFromMemory(&model, &err, &warn,
                                                       reinterpret_cast<const unsigned char*>(file->data()),
                                                       static_cast<unsigned int>(file->size()), folder.string())
                         : parser.LoadASCIIFromString(&model, &err, &warn, file->data(),
                                                      static_cast<unsigned int>(file->size()), folder.string());
    if (!loaded) {
        if (!fence.refused.empty()) {
            std::error_code ignored;
            return Error{path, "refused to read " + fence.refused.front() + ": it resolves to " +
                                   fs::weakly_canonical(fence.refused.front(), ignored).string() +
                                   ", outside the glTF file's folder",
                         "keep buffers and images in the glTF file's folder, not behind symbolic links"};
        }
        return Error{path, oneLine(err.empty() ? "tinygltf could not load the file" : err), ""};
    }
    file = Expected<std::string>(std::string());  // the bytes are in the model now

    // Pass 3.
    Scene scene;
    scene.id = path;
    scene.source = path;
    if (!warn.empty()) scene.notes.push_back("tinygltf: " + oneLine(warn));
    SceneBuilder builder(path, model, scene, images);
    Status built = builder.build();
    if (!built) return *built.error;
    // Notes repeated per primitive once each, with a count; file text in them escaped.
    scene.notes = collapseRepeats(scene.notes);
    for (std::string& note : scene.notes) note = escapeForMessage(note);
    return scene;
}

// Every message from a file is escaped once more at the boundary: whatever
// quoted file text (a URI, a name, a parser's "last read") reaches the user
// without control characters.
Error printable(Error error) {
    error.where = escapeForMessage(error.where);
    error.what = escapeForMessage(error.what);
    error.hint = escapeForMessage(error.hint);
    return error;
}

Expected<Scene> loadGltfCaught(const std::string& path, const std::string& allowedFolder) {
    // tinygltf and nlohmann may throw on inputs we did not foresee (and
    // allocation may fail); nothing may cross the module boundary.
    try {
        Expected<Scene> scene = loadGltfChecked(path, allowedFolder);
        if (!scene) return printable(scene.error());
        return scene;
    } catch (const std::exception& e) {
        return printable(Error{path, std::string("could not load the file: ") + e.what(), ""});
    } catch (...) {
        return printable(Error{path, "could not load the file (unknown exception)", ""});
    }
}

}  // namespace

}  // namespace gltf

Expected<Scene> loadGltf(const std::string& path) { return gltf::loadGltfCaught(path, ""); }

Expected<Scene> loadGltf(const std::string& path, const std::string& allowedFolder) {
    return gltf::loadGltfCaught(path, allowedFolder);
}

}  // namespace pl
