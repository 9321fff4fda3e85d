// Pass 1 of the glTF loader: the JSON's shape, the checks tinygltf does not make
// (it skips a collection that is not an array, reports a bad count without saying
// which accessor, and ignores required extensions it lacks).
#include <set>

#include "scene/gltf_internal.h"

namespace pl::gltf {

namespace {
// The extensions whose absence from this loader would make the file render wrong
// if ignored. Implemented: KHR_lights_punctual (point lights) and EXT_mesh_gpu_instancing.
const std::set<std::string> kSupportedRequiredExtensions = {"KHR_lights_punctual", "EXT_mesh_gpu_instancing"};
}  // namespace

Status precheckJson(const std::string& path, const json& root) {
    if (!root.is_object()) return Error{path, "the top level of a glTF file must be a JSON object", ""};

    // tinygltf skips a top-level collection that is not an array, and the file then
    // loads as if it had none: say so instead.
    static const char* kArrays[] = {"accessors", "animations", "buffers", "bufferViews", "cameras",
                                    "images",    "materials",  "meshes",  "nodes",       "samplers",
                                    "scenes",    "skins",      "textures", "extensionsUsed",
                                    "extensionsRequired"};
    for (const char* name : kArrays) {
        auto it = root.find(name);
        if (it == root.end()) continue;
        if (!it->is_array())
            return Error{path + ": " + name, std::string("must be an array, but is ") + it->type_name(),
                         "write it as [ ... ]"};
        if (std::string(name).rfind("extensions", 0) == 0) continue;
        for (size_t i = 0; i < it->size(); ++i)
            if (!(*it)[i].is_object())
                return Error{path + ": " + indexed(name, i),
                             std::string("must be an object, but is ") + (*it)[i].type_name(), ""};
    }

    // The accessor and bufferView fields whose type tinygltf reports without saying
    // which accessor or view it was ("'count' property is not a positive integer").
    auto requireInteger = [&](const json& object, const std::string& field, const char* key,
                              long long minimum) -> Status {
        auto it = object.find(key);
        if (it == object.end()) return Error{path + ": " + field + "." + key, "is missing", ""};
        if (!it->is_number_integer() || it->get<long long>() < minimum)
            return Error{path + ": " + field + "." + key,
                         "must be an integer of at least " + std::to_string(minimum) + ", not " + it->dump(), ""};
        return Status::success();
    };
    static const std::set<std::string> kAccessorTypes = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
    if (auto it = root.find("accessors"); it != root.end()) {
        for (size_t i = 0; i < it->size(); ++i) {
            const json& accessor = (*it)[i];
            std::string field = indexed("accessors", i);
            for (auto [key, minimum] : {std::pair{"componentType", 5120LL}, std::pair{"count", 1LL}}) {
                Status status = requireInteger(accessor, field, key, minimum);
                if (!status) return status;
            }
            auto type = accessor.find("type");
            if (type == accessor.end() || !type->is_string() || !kAccessorTypes.count(type->get<std::string>()))
                return Error{path + ": " + field + ".type",
                             (type == accessor.end() ? std::string("is missing") : "is " + type->dump()) +
                                 "; it must be one of SCALAR, VEC2, VEC3, VEC4, MAT2, MAT3, MAT4",
                             ""};
        }
    }
    // byteLength ≥ 1 (glTF 2.0 §5.10): tinygltf 2.7 indexes byte 0 of an empty
    // .glb buffer and fails with "vector::_M_range_check".
    if (auto it = root.find("buffers"); it != root.end()) {
        for (size_t i = 0; i < it->size(); ++i) {
            Status status = requireInteger((*it)[i], indexed("buffers", i), "byteLength", 1);
            if (!status) return status;
        }
    }
    if (auto it = root.find("bufferViews"); it != root.end()) {
        for (size_t i = 0; i < it->size(); ++i) {
            for (auto [key, minimum] : {std::pair{"buffer", 0LL}, std::pair{"byteLength", 1LL}}) {
                Status status = requireInteger((*it)[i], indexed("bufferViews", i), key, minimum);
                if (!status) return status;
            }
        }
    }

    // A required extension changes what the data means (compressed geometry,
    // quantised positions, ...). Drawing the file without it would be wrong.
    if (auto it = root.find("extensionsRequired"); it != root.end()) {
        // Every missing one named at once, so one re-export can drop them all.
        std::string missing;
        size_t first = 0;
        for (size_t i = 0; i < it->size(); ++i) {
            const json& name = (*it)[i];
            if (!name.is_string())
                return Error{path + ": " + indexed("extensionsRequired", i), "must be a string", ""};
            if (kSupportedRequiredExtensions.count(name.get<std::string>())) continue;
            if (missing.empty()) first = i;
            missing += (missing.empty() ? "" : ", ") + name.get<std::string>();
        }
        if (!missing.empty())
            return Error{path + ": " + indexed("extensionsRequired", first),
                         "not drawn: the file requires " + missing +
                             ", which pipelens does not implement (a required extension changes what the data means)",
                         "re-export the model without " + missing + "; only KHR_lights_punctual is supported"};
    }

    for (const char* collection : {"buffers", "images"}) {
        auto it = root.find(collection);
        if (it == root.end()) continue;
        for (size_t i = 0; i < it->size(); ++i) {
            auto uri = (*it)[i].find("uri");
            if (uri == (*it)[i].end()) continue;
            std::string field = indexed(collection, i) + ".uri";
            if (!uri->is_string()) return Error{path + ": " + field, "must be a string", ""};
            std::string reason = uriRefusal(uri->get<std::string>());
            if (!reason.empty())
                return Error{path + ": " + field, "\"" + uri->get<std::string>() + "\" " + reason,
                             "keep buffers and images in the glTF file's folder or embed them"};
        }
    }
    return Status::success();
}

}  // namespace pl::gltf
