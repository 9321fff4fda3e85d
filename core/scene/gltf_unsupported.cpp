// What a glTF file holds that pipelens does not draw, said once per feature
// (not once per node or primitive) and plainly, at the end of pass 3 (issue 12,
// item 4): skins, animations, morph target animation, cameras after the first,
// extensions the loader does not implement (by name), and textures other than
// the base colour. A required extension the loader lacks never gets here: pass 1
// refuses the file (gltf_json_shape.cpp), since drawing it without would be wrong.
#include <algorithm>
#include <set>

#include "scene/gltf_internal.h"

namespace pl::gltf {

namespace {

// Extensions pass 3 reads (or that this session's parallel work implements):
// anything else in extensionsUsed is drawn as if it were absent.
const std::set<std::string> kImplementedExtensions = {
    "KHR_lights_punctual",
    "KHR_materials_emissive_strength",
    "EXT_mesh_gpu_instancing",
};

std::string plural(size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

// "a, b, c" with at most `most` items and "… (N more)" after them.
std::string listed(const std::vector<std::string>& items, size_t most = 6) {
    std::string out;
    for (size_t i = 0; i < items.size() && i < most; ++i) out += (i ? ", " : "") + items[i];
    if (items.size() > most) out += ", … (" + std::to_string(items.size() - most) + " more)";
    return out;
}

}  // namespace

void SceneBuilder::noteUnsupported() {
    if (!model_.skins.empty()) {
        size_t skinnedNodes = 0;
        for (const tinygltf::Node& node : model_.nodes) skinnedNodes += node.mesh >= 0 && node.skin >= 0 ? 1 : 0;
        scene_.notes.push_back("skins: not supported; " + plural(model_.skins.size(), "skin", "skins") + " (on " +
                               plural(skinnedNodes, "node", "nodes") +
                               ") ignored, so skinned meshes are drawn in their bind pose, not moved by their joints");
    }

    bool animatesWeights = false;
    if (!model_.animations.empty()) {
        std::vector<std::string> names;
        for (size_t i = 0; i < model_.animations.size(); ++i) {
            const tinygltf::Animation& a = model_.animations[i];
            names.push_back(a.name.empty() ? indexed("animations", i) : nameOf(a.name, indexed("animations", i)));
            for (const tinygltf::AnimationChannel& c : a.channels) animatesWeights |= c.target_path == "weights";
        }
        scene_.notes.push_back("animations: not supported; " +
                               plural(model_.animations.size(), "animation", "animations") + " (" + listed(names) +
                               ") not played, so the static pose is drawn");
    }

    size_t morphed = 0;
    for (const tinygltf::Mesh& mesh : model_.meshes)
        for (const tinygltf::Primitive& p : mesh.primitives) morphed += p.targets.empty() ? 0 : 1;
    if (morphed > 0)
        scene_.notes.push_back("morph targets: applied at their default weights on " +
                               plural(morphed, "primitive", "primitives") +
                               (animatesWeights ? "; their animation (an animation of weights) is not played"
                                                : "; morph target animation is not supported"));

    size_t cameraNodes = 0;
    for (const tinygltf::Node& node : model_.nodes) cameraNodes += node.camera >= 0 ? 1 : 0;
    if (cameraNodes > 1 || model_.cameras.size() > 1)
        scene_.notes.push_back("cameras: the file has " + plural(model_.cameras.size(), "camera", "cameras") + " on " +
                               plural(cameraNodes, "node", "nodes") +
                               "; only the first perspective camera met in the node hierarchy is used");

    std::vector<std::string> unknown;
    for (const std::string& name : model_.extensionsUsed)
        if (!kImplementedExtensions.count(name) && std::find(unknown.begin(), unknown.end(), name) == unknown.end())
            unknown.push_back(nameOf(name, "extensionsUsed"));
    if (!unknown.empty())
        scene_.notes.push_back("extensions: not implemented, the file is drawn as if they were absent: " +
                               listed(unknown, 16));

    // Textures other than the base colour's, counted per kind over the materials.
    size_t normal = 0, occlusion = 0, emissive = 0, metallicRoughness = 0;
    for (const tinygltf::Material& m : model_.materials) {
        normal += m.normalTexture.index >= 0 ? 1 : 0;
        occlusion += m.occlusionTexture.index >= 0 ? 1 : 0;
        emissive += m.emissiveTexture.index >= 0 ? 1 : 0;
        metallicRoughness += m.pbrMetallicRoughness.metallicRoughnessTexture.index >= 0 ? 1 : 0;
    }
    std::vector<std::string> kinds;
    auto kind = [&](size_t n, const char* name) {
        if (n > 0) kinds.push_back(std::string(name) + " (" + plural(n, "material", "materials") + ")");
    };
    kind(normal, "normalTexture");
    kind(occlusion, "occlusionTexture");
    kind(emissive, "emissiveTexture");
    kind(metallicRoughness, "metallicRoughnessTexture");
    if (!kinds.empty())
        scene_.notes.push_back("textures: not drawn: " + listed(kinds) + "; only baseColorTexture is drawn");
}

}  // namespace pl::gltf
