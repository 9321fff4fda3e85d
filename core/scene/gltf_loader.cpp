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
// Textures, skins and animations are not drawn; a note says so.
#include "scene/gltf_loader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

namespace pl {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// Limits that keep a hostile or absurd file from exhausting memory. A stepped CPU
// pipeline has no use for more; a file beyond them is refused with a hint.
constexpr size_t kMaxFileBytes = size_t(512) << 20;      // 512 MiB
constexpr size_t kMaxAccessorElements = size_t(1) << 22;  // 4 M vertices or indices
constexpr size_t kMaxTotalVertices = size_t(1) << 23;     // over all mesh instances
constexpr size_t kMaxLights = 8;  // MAX_LIGHTS in shaders/shading.glsl
constexpr float kPi = 3.14159265358979f;

// The extensions whose absence from this loader would make the file render wrong
// if ignored. Only KHR_lights_punctual is implemented (point lights).
const std::set<std::string> kSupportedRequiredExtensions = {"KHR_lights_punctual"};

std::string indexed(const std::string& name, size_t index) {
    return name + "[" + std::to_string(index) + "]";
}

// A number for a message: 0.01, 100, 1.33 — not std::to_string's 0.010000.
std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", x);
    return text;
}

// ---------------------------------------------------------------------------
// Pass 1: the file and its JSON.

Expected<std::vector<unsigned char>> readWholeFile(const std::string& path) {
    std::error_code ec;
    if (!fs::exists(path, ec))
        return Error{path, "file not found", "check the path; it is relative to the working directory"};
    if (!fs::is_regular_file(path, ec)) return Error{path, "not a regular file", ""};
    auto size = fs::file_size(path, ec);
    if (ec) return Error{path, "cannot read the file size: " + ec.message(), ""};
    if (size > kMaxFileBytes) return Error{path, "file is larger than 512 MiB", "use a smaller model"};
    std::ifstream in(path, std::ios::binary);
    if (!in) return Error{path, "cannot open the file", "check its permissions"};
    std::vector<unsigned char> bytes(static_cast<size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size)))
        return Error{path, "cannot read the file", ""};
    return bytes;
}

uint32_t readU32le(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

// The JSON chunk of a .glb (glTF 2.0 §4.4): a 12-byte header "glTF", version 2,
// total length; then chunk 0, which must be JSON: its length and type, then text.
Expected<std::string> glbJsonChunk(const std::string& path, const std::vector<unsigned char>& bytes) {
    const uint32_t kMagic = 0x46546C67;      // "glTF"
    const uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
    if (bytes.size() < 20 || readU32le(bytes.data()) != kMagic)
        return Error{path, "not a binary glTF (.glb) file: the header is not \"glTF\"",
                     "a text glTF file must end in .gltf"};
    if (readU32le(bytes.data() + 4) != 2)
        return Error{path + ": header.version", "is " + std::to_string(readU32le(bytes.data() + 4)) +
                                                    "; only glTF 2 is supported", ""};
    uint32_t chunkLength = readU32le(bytes.data() + 12);
    if (readU32le(bytes.data() + 16) != kJsonChunk)
        return Error{path + ": chunk 0", "the first chunk is not JSON", ""};
    if (chunkLength > bytes.size() - 20)
        return Error{path + ": chunk 0", "the JSON chunk claims " + std::to_string(chunkLength) +
                                             " bytes but the file holds only " +
                                             std::to_string(bytes.size() - 20) + " after the header",
                     "the file is truncated"};
    return std::string(reinterpret_cast<const char*>(bytes.data()) + 20, chunkLength);
}

// 1-based line of a byte offset, for "file.gltf:12".
size_t lineOfOffset(const std::string& text, size_t offset) {
    offset = std::min(offset, text.size());
    return 1 + size_t(std::count(text.begin(), text.begin() + std::ptrdiff_t(offset), '\n'));
}

std::string percentDecode(const std::string& uri) {
    std::string out;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
            out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
            i += 2;
        } else {
            out += uri[i];
        }
    }
    return out;
}

// Why a URI may not be read, or "" if it may. Data URIs are embedded. Anything
// else must be a relative path that stays inside the glTF file's folder: read
// lexically, after percent-decoding (tinygltf decodes before it opens), a ".."
// may not climb above the folder, and absolute paths and URLs are refused.
std::string uriRefusal(const std::string& uri) {
    if (uri.rfind("data:", 0) == 0) return "";
    std::string path = percentDecode(uri);
    if (path.empty()) return "is empty";
    if (path.find("://") != std::string::npos || path.rfind("file:", 0) == 0)
        return "is a URL; only files beside the glTF file are read";
    if (path[0] == '/' || path[0] == '\\' || (path.size() > 1 && path[1] == ':'))
        return "is an absolute path; only files beside the glTF file are read";
    if (path.find('\0') != std::string::npos) return "contains a NUL character";
    int depth = 0;
    std::string segment;
    for (size_t i = 0; i <= path.size(); ++i) {
        if (i == path.size() || path[i] == '/' || path[i] == '\\') {
            if (segment == "..") {
                if (--depth < 0) return "leaves the glTF file's folder";
            } else if (!segment.empty() && segment != ".") {
                ++depth;
            }
            segment.clear();
        } else {
            segment += path[i];
        }
    }
    return "";
}

// The checks tinygltf does not make on the JSON's shape.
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
        for (size_t i = 0; i < it->size(); ++i) {
            const json& name = (*it)[i];
            if (!name.is_string())
                return Error{path + ": " + indexed("extensionsRequired", i), "must be a string", ""};
            if (!kSupportedRequiredExtensions.count(name.get<std::string>()))
                return Error{path + ": " + indexed("extensionsRequired", i),
                             "the file requires the extension " + name.get<std::string>() +
                                 ", which pipelens does not implement",
                             "re-export the model without " + name.get<std::string>() +
                                 "; only KHR_lights_punctual is supported"};
        }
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

// ---------------------------------------------------------------------------
// Pass 2: tinygltf, fenced in to the file's folder.

struct FolderFence {
    fs::path folder;  // canonical
    std::vector<std::string> refused;

    bool contains(const std::string& candidate) const {
        std::error_code ec;
        fs::path resolved = fs::weakly_canonical(fs::absolute(candidate, ec), ec);
        if (ec) return false;
        // Inside means: the folder's components are a prefix of the candidate's.
        auto [folderEnd, candidateIt] =
            std::mismatch(folder.begin(), folder.end(), resolved.begin(), resolved.end());
        return folderEnd == folder.end() && candidateIt != resolved.end();
    }
};

bool fenceFileExists(const std::string& path, void* user) {
    auto* fence = static_cast<FolderFence*>(user);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return false;
    if (fence->contains(path)) return true;
    // There, but outside the folder (through a symbolic link, or tinygltf's second
    // search path, the working directory): refused, and remembered for the message.
    fence->refused.push_back(path);
    return false;
}

// No "~" or "$VAR" expansion: a file's URI means a path relative to its folder.
std::string fenceExpandFilePath(const std::string& path, void*) { return path; }

bool fenceReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                        void* user) {
    auto* fence = static_cast<FolderFence*>(user);
    if (!fence->contains(path)) {
        fence->refused.push_back(path);
        if (err) *err += "refused to read " + path + ": outside the glTF file's folder";
        return false;
    }
    Expected<std::vector<unsigned char>> bytes = readWholeFile(path);
    if (!bytes) {
        if (err) *err += bytes.error().message();
        return false;
    }
    *out = std::move(*bytes);
    return true;
}

bool fenceWriteWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "the loader writes no files";
    return false;
}

// Images are not drawn (no lesson uses textures yet); skipping their decoding
// keeps a missing or odd image from failing a load that does not need it.
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int,
               void*) {
    return true;
}

// tinygltf's messages end in newlines and may hold several lines; make one line.
std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    std::replace(text.begin(), text.end(), '\n', ';');
    return text;
}

// ---------------------------------------------------------------------------
// Pass 3: the scene, every index checked before use.

int componentCount(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return 1;
        case TINYGLTF_TYPE_VEC2: return 2;
        case TINYGLTF_TYPE_VEC3: return 3;
        case TINYGLTF_TYPE_VEC4: return 4;
        case TINYGLTF_TYPE_MAT2: return 4;
        case TINYGLTF_TYPE_MAT3: return 9;
        case TINYGLTF_TYPE_MAT4: return 16;
        default: return 0;
    }
}

const char* typeName(int type) {
    switch (type) {
        case TINYGLTF_TYPE_SCALAR: return "SCALAR";
        case TINYGLTF_TYPE_VEC2: return "VEC2";
        case TINYGLTF_TYPE_VEC3: return "VEC3";
        case TINYGLTF_TYPE_VEC4: return "VEC4";
        case TINYGLTF_TYPE_MAT2: return "MAT2";
        case TINYGLTF_TYPE_MAT3: return "MAT3";
        case TINYGLTF_TYPE_MAT4: return "MAT4";
        default: return "unknown";
    }
}

size_t componentBytes(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
        case TINYGLTF_COMPONENT_TYPE_SHORT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
        case TINYGLTF_COMPONENT_TYPE_INT:
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: return 8;
        default: return 0;
    }
}

const char* componentTypeName(int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE (5120)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE (5121)";
        case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT (5122)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT (5123)";
        case TINYGLTF_COMPONENT_TYPE_INT: return "INT (5124)";
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT (5125)";
        case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT (5126)";
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "DOUBLE (5130)";
        default: return "unknown";
    }
}

// One component as stored, unconverted (memcpy: buffer bytes need not be aligned).
double rawComponent(const unsigned char* p, int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: { int8_t v; std::memcpy(&v, p, 1); return v; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return p[0];
        case TINYGLTF_COMPONENT_TYPE_SHORT: { int16_t v; std::memcpy(&v, p, 2); return v; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { uint16_t v; std::memcpy(&v, p, 2); return v; }
        case TINYGLTF_COMPONENT_TYPE_INT: { int32_t v; std::memcpy(&v, p, 4); return v; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { uint32_t v; std::memcpy(&v, p, 4); return v; }
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { float v; std::memcpy(&v, p, 4); return v; }
        case TINYGLTF_COMPONENT_TYPE_DOUBLE: { double v; std::memcpy(&v, p, 8); return v; }
        default: return 0.0;
    }
}

// Normalised integers to [0,1] or [−1,1] (glTF 2.0 §3.11, "Animations", and
// §3.6.2.1: c/255, c/65535; max(c/127, −1), max(c/32767, −1)).
float normalizedComponent(double raw, int componentType) {
    switch (componentType) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: return std::max(float(raw) / 127.0f, -1.0f);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return float(raw) / 255.0f;
        case TINYGLTF_COMPONENT_TYPE_SHORT: return std::max(float(raw) / 32767.0f, -1.0f);
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return float(raw) / 65535.0f;
        default: return float(raw);
    }
}

// What a use of an accessor accepts.
struct AccessorRule {
    std::vector<int> types;           // TINYGLTF_TYPE_*
    std::vector<int> componentTypes;  // TINYGLTF_COMPONENT_TYPE_*
};

const AccessorRule kFloatVec3{{TINYGLTF_TYPE_VEC3}, {TINYGLTF_COMPONENT_TYPE_FLOAT}};
// COLOR_0 and TEXCOORD_0 may be float or normalised unsigned byte/short (§3.7.2.1).
const AccessorRule kColor{{TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4},
                          {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                           TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}};
const AccessorRule kTexcoord{{TINYGLTF_TYPE_VEC2},
                             {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                              TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT}};
const AccessorRule kIndices{{TINYGLTF_TYPE_SCALAR},
                            {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                             TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT}};

// An accessor's data after checks: count elements of `components` values each,
// unconverted (integers as integers), sparse substitution applied.
struct AccessorData {
    size_t count = 0;
    int components = 0;
    int componentType = 0;
    bool normalized = false;
    std::vector<double> raw;  // count · components

    // Element i, component c, as a float: normalised integers mapped to [0,1].
    float value(size_t i, int c) const {
        double r = raw[i * size_t(components) + size_t(c)];
        return componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ? float(r) : normalizedComponent(r, componentType);
    }
};

class GltfSceneBuilder {
public:
    GltfSceneBuilder(const std::string& path, const tinygltf::Model& model, Scene& scene)
        : path_(path), model_(model), scene_(scene) {}

    Status build();

private:
    Error errorAt(const std::string& field, std::string what, std::string hint = "") const {
        return Error{path_ + ": " + field, std::move(what), std::move(hint)};
    }
    void noteOnce(const std::string& note) {
        if (std::find(scene_.notes.begin(), scene_.notes.end(), note) == scene_.notes.end())
            scene_.notes.push_back(note);
    }

    // The bytes [offset, offset + length) of a bufferView, checked against its buffer.
    Expected<const unsigned char*> bufferViewBytes(int viewIndex, const std::string& referrer,
                                                   size_t* viewLength) const;
    Expected<AccessorData> readAccessor(int index, const std::string& usedAs, const AccessorRule& rule) const;
    Status applySparse(size_t index, const tinygltf::Accessor& accessor, AccessorData& data) const;

    Status visitNodes(const std::vector<int>& roots, const std::string& rootsField);
    Status addPrimitive(size_t meshIndex, size_t primitiveIndex, size_t nodeIndex, const glm::mat4& worldFromObject);
    Expected<Material> mapMaterial(int materialIndex, const std::string& referrer);
    void addLight(size_t nodeIndex, const glm::mat4& worldFromNode);
    Status takeCamera(size_t nodeIndex, const glm::mat4& worldFromNode);
    void finishCamera();

    const std::string& path_;
    const tinygltf::Model& model_;
    Scene& scene_;
    size_t totalVertices_ = 0;
    bool haveCamera_ = false;
    double cameraZFar_ = 0.0;  // 0: infinite in the file
};

Expected<const unsigned char*> GltfSceneBuilder::bufferViewBytes(int viewIndex, const std::string& referrer,
                                                                 size_t* viewLength) const {
    if (viewIndex < 0 || size_t(viewIndex) >= model_.bufferViews.size())
        return errorAt(referrer, "bufferView " + std::to_string(viewIndex) + " does not exist (the file has " +
                                     std::to_string(model_.bufferViews.size()) + " bufferViews)");
    const tinygltf::BufferView& view = model_.bufferViews[size_t(viewIndex)];
    std::string field = indexed("bufferViews", size_t(viewIndex));
    if (view.buffer < 0 || size_t(view.buffer) >= model_.buffers.size())
        return errorAt(field + ".buffer", "buffer " + std::to_string(view.buffer) + " does not exist (the file has " +
                                              std::to_string(model_.buffers.size()) + " buffers)");
    const tinygltf::Buffer& buffer = model_.buffers[size_t(view.buffer)];
    // offset + length ≤ size, written so that it cannot overflow.
    if (view.byteOffset > buffer.data.size() || view.byteLength > buffer.data.size() - view.byteOffset)
        return errorAt(field + ".byteLength",
                       "bytes " + std::to_string(view.byteOffset) + " + " + std::to_string(view.byteLength) +
                           " run past the end of buffer " + std::to_string(view.buffer) + " (" +
                           std::to_string(buffer.data.size()) + " bytes)");
    *viewLength = view.byteLength;
    return buffer.data.data() + view.byteOffset;
}

Expected<AccessorData> GltfSceneBuilder::readAccessor(int index, const std::string& usedAs,
                                                      const AccessorRule& rule) const {
    if (index < 0 || size_t(index) >= model_.accessors.size())
        return errorAt(usedAs, "accessor " + std::to_string(index) + " does not exist (the file has " +
                                   std::to_string(model_.accessors.size()) + " accessors)");
    const tinygltf::Accessor& accessor = model_.accessors[size_t(index)];
    const std::string field = indexed("accessors", size_t(index));

    // Type and component type, as this use requires.
    if (std::find(rule.types.begin(), rule.types.end(), accessor.type) == rule.types.end()) {
        std::string allowed;
        for (int t : rule.types) allowed += (allowed.empty() ? "" : " or ") + std::string(typeName(t));
        return errorAt(field + ".type", std::string("is ") + typeName(accessor.type) + ", but " + usedAs +
                                            " must be " + allowed);
    }
    if (std::find(rule.componentTypes.begin(), rule.componentTypes.end(), accessor.componentType) ==
        rule.componentTypes.end()) {
        std::string allowed;
        for (int t : rule.componentTypes)
            allowed += (allowed.empty() ? "" : " or ") + std::string(componentTypeName(t));
        return errorAt(field + ".componentType", std::string("is ") + componentTypeName(accessor.componentType) +
                                                     ", but " + usedAs + " must be " + allowed);
    }
    if (accessor.count == 0) return errorAt(field + ".count", "is 0; glTF requires at least 1");
    if (accessor.count > kMaxAccessorElements)
        return errorAt(field + ".count", "is " + std::to_string(accessor.count) + ", above pipelens' limit of " +
                                             std::to_string(kMaxAccessorElements),
                       "use a smaller model");

    AccessorData data;
    data.count = accessor.count;
    data.components = componentCount(accessor.type);
    data.componentType = accessor.componentType;
    data.normalized = accessor.normalized;
    const size_t componentSize = componentBytes(accessor.componentType);
    const size_t elementSize = componentSize * size_t(data.components);
    // Without a bufferView the data starts as zeros (§3.6.2.3, for sparse accessors).
    data.raw.assign(data.count * size_t(data.components), 0.0);

    if (accessor.bufferView >= 0) {
        size_t viewLength = 0;
        Expected<const unsigned char*> bytes = bufferViewBytes(accessor.bufferView, field + ".bufferView", &viewLength);
        if (!bytes) return bytes.error();
        const tinygltf::BufferView& view = model_.bufferViews[size_t(accessor.bufferView)];
        std::string viewField = indexed("bufferViews", size_t(accessor.bufferView));

        // byteStride 0 means tightly packed. Otherwise §3.6.2.4: 4..252, and each
        // element must fit in its stride and be aligned to its component size.
        size_t stride = view.byteStride == 0 ? elementSize : view.byteStride;
        if (view.byteStride != 0 && (view.byteStride > 252 || view.byteStride < elementSize ||
                                     view.byteStride % componentSize != 0))
            return errorAt(viewField + ".byteStride",
                           "is " + std::to_string(view.byteStride) + ", which does not fit " + field + " (" +
                               std::to_string(elementSize) + "-byte elements; glTF allows 4..252)");

        // The last element must end inside the view: offset + (count−1)·stride + size ≤ length.
        // count ≤ 2²² and stride ≤ 252, so the product cannot overflow.
        size_t needed = (data.count - 1) * stride + elementSize;
        if (accessor.byteOffset > viewLength || needed > viewLength - accessor.byteOffset)
            return errorAt(field + ".count",
                           "count " + std::to_string(data.count) + " at byteOffset " +
                               std::to_string(accessor.byteOffset) + " with stride " + std::to_string(stride) +
                               " needs " + std::to_string(accessor.byteOffset + needed) + " bytes, but " +
                               viewField + " has only " + std::to_string(viewLength),
                           "the accessor runs past the end of its data");

        const unsigned char* first = *bytes + accessor.byteOffset;
        for (size_t i = 0; i < data.count; ++i)
            for (int c = 0; c < data.components; ++c)
                data.raw[i * size_t(data.components) + size_t(c)] =
                    rawComponent(first + i * stride + size_t(c) * componentSize, accessor.componentType);
    } else if (!accessor.sparse.isSparse) {
        return errorAt(field + ".bufferView", "is missing, and the accessor is not sparse: it has no data");
    }

    if (accessor.sparse.isSparse) {
        Status sparse = applySparse(size_t(index), accessor, data);
        if (!sparse) return *sparse.error;
    }
    return data;
}

// Sparse accessors (§3.6.2.3): `count` indices into the accessor, each with a
// replacement value, tightly packed. tinygltf 2.7 parses but does not apply them.
Status GltfSceneBuilder::applySparse(size_t index, const tinygltf::Accessor& accessor, AccessorData& data) const {
    const std::string field = indexed("accessors", index) + ".sparse";
    const auto& sparse = accessor.sparse;
    if (sparse.count < 1 || size_t(sparse.count) > data.count)
        return errorAt(field + ".count", "is " + std::to_string(sparse.count) + "; it must be 1.." +
                                             std::to_string(data.count) + " (the accessor's count)");
    const size_t n = size_t(sparse.count);

    const int indexType = sparse.indices.componentType;
    if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        return errorAt(field + ".indices.componentType",
                       std::string("is ") + componentTypeName(indexType) + "; it must be an unsigned integer type");
    size_t indexLength = 0;
    Expected<const unsigned char*> indexBytes =
        bufferViewBytes(sparse.indices.bufferView, field + ".indices.bufferView", &indexLength);
    if (!indexBytes) return indexBytes.error();
    const size_t indexSize = componentBytes(indexType);
    if (sparse.indices.byteOffset < 0 || size_t(sparse.indices.byteOffset) > indexLength ||
        n * indexSize > indexLength - size_t(sparse.indices.byteOffset))
        return errorAt(field + ".indices.byteOffset",
                       std::to_string(n) + " indices at byteOffset " + std::to_string(sparse.indices.byteOffset) +
                           " do not fit in their bufferView (" + std::to_string(indexLength) + " bytes)");

    size_t valueLength = 0;
    Expected<const unsigned char*> valueBytes =
        bufferViewBytes(sparse.values.bufferView, field + ".values.bufferView", &valueLength);
    if (!valueBytes) return valueBytes.error();
    const size_t componentSize = componentBytes(data.componentType);
    const size_t elementSize = componentSize * size_t(data.components);
    if (sparse.values.byteOffset < 0 || size_t(sparse.values.byteOffset) > valueLength ||
        n * elementSize > valueLength - size_t(sparse.values.byteOffset))
        return errorAt(field + ".values.byteOffset",
                       std::to_string(n) + " values at byteOffset " + std::to_string(sparse.values.byteOffset) +
                           " do not fit in their bufferView (" + std::to_string(valueLength) + " bytes)");

    const unsigned char* indices = *indexBytes + sparse.indices.byteOffset;
    const unsigned char* values = *valueBytes + sparse.values.byteOffset;
    for (size_t k = 0; k < n; ++k) {
        double target = rawComponent(indices + k * indexSize, indexType);
        if (target >= double(data.count))
            return errorAt(field + ".indices", "index " + std::to_string(size_t(target)) + " (entry " +
                                                   std::to_string(k) + ") is not below the accessor's count " +
                                                   std::to_string(data.count));
        for (int c = 0; c < data.components; ++c)
            data.raw[size_t(target) * size_t(data.components) + size_t(c)] =
                rawComponent(values + k * elementSize + size_t(c) * componentSize, data.componentType);
    }
    return Status::success();
}

// A node's local transform (§3.5.3): its matrix, or T · R · S.
Expected<glm::mat4> localTransform(const tinygltf::Node& node, const std::string& path, const std::string& field) {
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16)
            return Error{path + ": " + field + ".matrix", "has " + std::to_string(node.matrix.size()) +
                                                              " numbers; it must have 16", ""};
        // glTF stores matrices column-major, as GLM does.
        glm::dmat4 m = glm::make_mat4(node.matrix.data());
        return glm::mat4(m);
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (!node.translation.empty()) {
        if (node.translation.size() != 3)
            return Error{path + ": " + field + ".translation", "must have 3 numbers", ""};
        t = glm::translate(glm::mat4(1.0f), glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4)
            return Error{path + ": " + field + ".rotation", "must have 4 numbers (x, y, z, w)", ""};
        // glTF writes (x, y, z, w); glm::quat's constructor takes (w, x, y, z).
        glm::quat q(float(node.rotation[3]), float(node.rotation[0]), float(node.rotation[1]), float(node.rotation[2]));
        // Normalise: exporters round (0.707 for √½), and a non-unit quaternion scales.
        float length = glm::length(q);
        if (!(length > 0.0f) || !std::isfinite(length))
            return Error{path + ": " + field + ".rotation", "is not a rotation (zero or non-finite)", ""};
        r = glm::mat4_cast(q / length);
    }
    if (!node.scale.empty()) {
        if (node.scale.size() != 3) return Error{path + ": " + field + ".scale", "must have 3 numbers", ""};
        s = glm::scale(glm::mat4(1.0f), glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return t * r * s;
}

// The scene's node trees, depth first from each root, parent before children, so
// that "the first camera" means the first one met in that order. A glTF hierarchy
// must be a set of disjoint trees (§3.5.2); a node met twice would mean a cycle or
// two parents, and is refused rather than followed forever.
Status GltfSceneBuilder::visitNodes(const std::vector<int>& roots, const std::string& rootsField) {
    struct Pending {
        int node;
        glm::mat4 worldFromParent;
        std::string referrer;  // the field that named this node, for messages
    };
    std::vector<bool> visited(model_.nodes.size(), false);
    std::vector<Pending> stack;
    for (size_t i = roots.size(); i-- > 0;)
        stack.push_back({roots[i], glm::mat4(1.0f), indexed(rootsField, i)});

    while (!stack.empty()) {
        Pending item = std::move(stack.back());
        stack.pop_back();
        if (item.node < 0 || size_t(item.node) >= model_.nodes.size())
            return errorAt(item.referrer, "node " + std::to_string(item.node) + " does not exist (the file has " +
                                              std::to_string(model_.nodes.size()) + " nodes)");
        const size_t nodeIndex = size_t(item.node);
        const std::string field = indexed("nodes", nodeIndex);
        if (visited[nodeIndex])
            return errorAt(item.referrer, "node " + std::to_string(nodeIndex) +
                                              " is reached a second time; glTF node hierarchies must be trees",
                           "a node may have one parent and may not be its own ancestor");
        visited[nodeIndex] = true;
        const tinygltf::Node& node = model_.nodes[nodeIndex];

        Expected<glm::mat4> local = localTransform(node, path_, field);
        if (!local) return local.error();
        // world = parent's world · local: the child's coordinates are in its parent's frame.
        const glm::mat4 worldFromNode = item.worldFromParent * *local;

        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model_.meshes.size())
                return errorAt(field + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist (the file has " +
                                                    std::to_string(model_.meshes.size()) + " meshes)");
            if (node.skin >= 0) noteOnce("skins: ignored; skinned meshes are drawn in their bind pose");
            for (size_t p = 0; p < model_.meshes[size_t(node.mesh)].primitives.size(); ++p) {
                Status added = addPrimitive(size_t(node.mesh), p, nodeIndex, worldFromNode);
                if (!added) return added;
            }
        } else if (node.mesh < -1) {
            return errorAt(field + ".mesh", "is negative");
        }
        if (node.camera >= 0) {
            Status camera = takeCamera(nodeIndex, worldFromNode);
            if (!camera) return camera;
        }
        addLight(nodeIndex, worldFromNode);

        for (size_t c = node.children.size(); c-- > 0;)
            stack.push_back({node.children[c], worldFromNode, field + "." + indexed("children", c)});
    }
    return Status::success();
}

// pbrMetallicRoughness onto the notes' material (DESIGN.md):
//   C_d = baseColorFactor.rgb — the diffuse colour. A metal's diffuse is really
//         ~0, but with point lights only and no environment, a black metal reads
//         as a bug to a learner, so metallic does not darken C_d.
//   C_s = F0 · (1 − roughness), F0 = mix(0.04, base, metallic) — the reflectance
//         at normal incidence (0.04 for dielectrics); a fully rough surface gets
//         no highlight, since the notes' unnormalised lobe that wide would only
//         brighten the whole surface.
//   α   = (2/r⁴ − 2)/4, r = roughness clamped to ≥ 0.05 — the usual match of a
//         Blinn-Phong exponent n = 2/r⁴ − 2 to a GGX roughness r, divided by 4
//         because our Blinn-Phong raises to 4α; clamped to 1..128.
//   ρ   = 1.
Expected<Material> GltfSceneBuilder::mapMaterial(int materialIndex, const std::string& referrer) {
    // No material: the spec's default, base colour 1, metallic 1, roughness 1.
    tinygltf::Material fallback;
    const tinygltf::Material* source = &fallback;
    if (materialIndex >= 0) {
        if (size_t(materialIndex) >= model_.materials.size())
            return errorAt(referrer, "material " + std::to_string(materialIndex) + " does not exist (the file has " +
                                         std::to_string(model_.materials.size()) + " materials)");
        source = &model_.materials[size_t(materialIndex)];
    }
    const tinygltf::PbrMetallicRoughness& pbr = source->pbrMetallicRoughness;
    glm::vec3 base(1.0f);
    if (pbr.baseColorFactor.size() >= 3)
        base = glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]);
    float metallic = std::clamp(float(pbr.metallicFactor), 0.0f, 1.0f);
    float roughness = std::clamp(float(pbr.roughnessFactor), 0.0f, 1.0f);

    Material material;
    material.Cd = base;
    glm::vec3 f0 = glm::mix(glm::vec3(0.04f), base, metallic);
    material.Cs = f0 * (1.0f - roughness);
    float r = std::max(roughness, 0.05f);
    material.alpha = std::clamp((2.0f / (r * r * r * r) - 2.0f) / 4.0f, 1.0f, 128.0f);
    material.rho = 1.0f;

    noteOnce("materials: C_d = baseColorFactor, C_s = mix(0.04, base, metallic)·(1 − roughness), "
             "α from roughness (n = 2/r⁴ − 2 = 4α)");
    if (pbr.baseColorTexture.index >= 0 || source->normalTexture.index >= 0)
        noteOnce("materials: textures ignored (factors only)");
    return material;
}

Status GltfSceneBuilder::addPrimitive(size_t meshIndex, size_t primitiveIndex, size_t nodeIndex,
                                      const glm::mat4& worldFromObject) {
    const tinygltf::Mesh& gltfMesh = model_.meshes[meshIndex];
    const tinygltf::Primitive& primitive = gltfMesh.primitives[primitiveIndex];
    const std::string field = indexed("meshes", meshIndex) + "." + indexed("primitives", primitiveIndex);

    // Points and lines draw nothing in a triangle pipeline.
    int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        scene_.notes.push_back(field + ": mode " + std::to_string(mode) +
                               " (points or lines) skipped; only triangles are drawn");
        return Status::success();
    }

    auto attribute = [&](const char* name) {
        auto it = primitive.attributes.find(name);
        return it == primitive.attributes.end() ? -2 : it->second;  // −2: absent
    };
    const std::string attributes = field + ".attributes.";

    // POSITION is required (§3.7.2.1) and sets the vertex count.
    int positionIndex = attribute("POSITION");
    if (positionIndex == -2) return errorAt(attributes + "POSITION", "is missing; a primitive needs positions");
    Expected<AccessorData> positions = readAccessor(positionIndex, attributes + "POSITION", kFloatVec3);
    if (!positions) return positions.error();
    const size_t vertexCount = positions->count;
    if (totalVertices_ + vertexCount > kMaxTotalVertices)
        return errorAt(field, "the scene has more than " + std::to_string(kMaxTotalVertices) +
                                  " vertices over all mesh instances", "use a smaller model");
    totalVertices_ += vertexCount;

    // Every other attribute must have one value per vertex.
    auto readPerVertex = [&](const char* name, const AccessorRule& rule) -> Expected<AccessorData> {
        Expected<AccessorData> data = readAccessor(attribute(name), attributes + name, rule);
        if (data && data->count != vertexCount)
            return errorAt(indexed("accessors", size_t(attribute(name))) + ".count",
                           "is " + std::to_string(data->count) + ", but " + attributes + name +
                               " must match POSITION's count " + std::to_string(vertexCount));
        return data;
    };

    Mesh mesh;
    mesh.name = (gltfMesh.name.empty() ? indexed("meshes", meshIndex) : gltfMesh.name) + " #" +
                std::to_string(primitiveIndex) + " @ " +
                (model_.nodes[nodeIndex].name.empty() ? indexed("nodes", nodeIndex) : model_.nodes[nodeIndex].name);
    mesh.worldFromObject = worldFromObject;
    mesh.posObject.resize(vertexCount);
    for (size_t i = 0; i < vertexCount; ++i)
        mesh.posObject[i] = {positions->value(i, 0), positions->value(i, 1), positions->value(i, 2)};

    bool hasNormals = attribute("NORMAL") != -2;
    if (hasNormals) {
        Expected<AccessorData> normals = readPerVertex("NORMAL", kFloatVec3);
        if (!normals) return normals.error();
        mesh.normalObject.resize(vertexCount);
        for (size_t i = 0; i < vertexCount; ++i)
            mesh.normalObject[i] = {normals->value(i, 0), normals->value(i, 1), normals->value(i, 2)};
    }

    // Morph targets (§3.7.2.2): p = p₀ + Σ wᵢ · Δpᵢ at the node's weights, or the
    // mesh's default weights. (Normals likewise, then renormalised below.)
    const std::vector<double>& weights =
        !model_.nodes[nodeIndex].weights.empty() ? model_.nodes[nodeIndex].weights : gltfMesh.weights;
    if (!primitive.targets.empty()) {
        for (size_t t = 0; t < primitive.targets.size() && t < weights.size(); ++t) {
            float w = float(weights[t]);
            if (w == 0.0f) continue;
            for (const char* name : {"POSITION", "NORMAL"}) {
                auto it = primitive.targets[t].find(name);
                if (it == primitive.targets[t].end()) continue;
                if (std::string(name) == "NORMAL" && !hasNormals) continue;
                std::string targetField = field + "." + indexed("targets", t) + "." + name;
                Expected<AccessorData> delta = readAccessor(it->second, targetField, kFloatVec3);
                if (!delta) return delta.error();
                if (delta->count != vertexCount)
                    return errorAt(targetField, "has " + std::to_string(delta->count) +
                                                    " values, but POSITION has " + std::to_string(vertexCount));
                auto& out = std::string(name) == "POSITION" ? mesh.posObject : mesh.normalObject;
                for (size_t i = 0; i < vertexCount; ++i)
                    out[i] += w * glm::vec3(delta->value(i, 0), delta->value(i, 1), delta->value(i, 2));
            }
        }
        noteOnce(field + ": morph targets applied at their default weights (no animation)");
    }

    mesh.color.assign(vertexCount, glm::vec4(1.0f));
    if (attribute("COLOR_0") != -2) {
        Expected<AccessorData> colors = readPerVertex("COLOR_0", kColor);
        if (!colors) return colors.error();
        for (size_t i = 0; i < vertexCount; ++i)
            mesh.color[i] = {colors->value(i, 0), colors->value(i, 1), colors->value(i, 2),
                             colors->components == 4 ? colors->value(i, 3) : 1.0f};
        if (colors->componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !colors->normalized)
            noteOnce(attributes + "COLOR_0: integer colours without normalized: true, read as normalised");
    }
    mesh.uv.assign(vertexCount, glm::vec2(0.0f));
    if (attribute("TEXCOORD_0") != -2) {
        Expected<AccessorData> uvs = readPerVertex("TEXCOORD_0", kTexcoord);
        if (!uvs) return uvs.error();
        for (size_t i = 0; i < vertexCount; ++i) mesh.uv[i] = {uvs->value(i, 0), uvs->value(i, 1)};
    }

    // Vertex order: the index accessor, or 0, 1, …, n−1 when there is none.
    std::vector<uint32_t> order;
    if (primitive.indices >= 0) {
        Expected<AccessorData> indices = readAccessor(primitive.indices, field + ".indices", kIndices);
        if (!indices) return indices.error();
        order.resize(indices->count);
        for (size_t k = 0; k < indices->count; ++k) {
            double index = indices->raw[k];
            if (index >= double(vertexCount))
                return errorAt(field + ".indices",
                               "index " + std::to_string(uint64_t(index)) + " (entry " + std::to_string(k) + " of " +
                                   indexed("accessors", size_t(primitive.indices)) +
                                   ") is not below the vertex count " + std::to_string(vertexCount));
            order[k] = uint32_t(index);
        }
    } else {
        order.resize(vertexCount);
        for (size_t k = 0; k < vertexCount; ++k) order[k] = uint32_t(k);
    }

    // To a triangle list (§3.7.2.1, "Mode"): strips p_i = (v_i, v_{i+1+i%2},
    // v_{i+2−i%2}), which keeps every triangle's winding; fans p_i = (v_{i+1}, v_{i+2}, v_0).
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (order.size() % 3 != 0)
            return errorAt(primitive.indices >= 0 ? field + ".indices" : attributes + "POSITION",
                           "has " + std::to_string(order.size()) + " vertices, not a multiple of 3 for TRIANGLES");
        mesh.indices = std::move(order);
    } else {
        if (order.size() < 3)
            return errorAt(field, "a triangle strip or fan needs at least 3 vertices, not " +
                                      std::to_string(order.size()));
        for (size_t i = 0; i + 2 < order.size(); ++i) {
            if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
                mesh.indices.insert(mesh.indices.end(),
                                    {order[i], order[i + 1 + i % 2], order[i + 2 - i % 2]});
            else
                mesh.indices.insert(mesh.indices.end(), {order[i + 1], order[i + 2], order[0]});
        }
        scene_.notes.push_back(field + ": triangle " + (mode == TINYGLTF_MODE_TRIANGLE_STRIP ? "strip" : "fan") +
                               " converted to a triangle list");
    }

    // Missing normals: area-weighted smooth normals. The face normal
    // (b − a) × (c − a) has length 2·area, so summing it unnormalised weights each
    // face by its area; a vertex on no face of positive area faces +z.
    if (!hasNormals) {
        mesh.normalObject.assign(vertexCount, glm::vec3(0.0f));
        for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
            uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
            glm::vec3 faceNormal = glm::cross(mesh.posObject[b] - mesh.posObject[a], mesh.posObject[c] - mesh.posObject[a]);
            mesh.normalObject[a] += faceNormal;
            mesh.normalObject[b] += faceNormal;
            mesh.normalObject[c] += faceNormal;
        }
        scene_.notes.push_back(field + ": no NORMAL; area-weighted smooth normals computed");
    }
    if (!hasNormals || !primitive.targets.empty()) {
        for (glm::vec3& n : mesh.normalObject) {
            float length = glm::length(n);
            n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
        }
    }

    Expected<Material> material = mapMaterial(primitive.material, field + ".material");
    if (!material) return material.error();
    mesh.material = *material;
    scene_.meshes.push_back(std::move(mesh));
    return Status::success();
}

// KHR_lights_punctual: nodes[i].extensions.KHR_lights_punctual.light names a light
// of the file's light list. Its intensity is in candela (lm/sr). An isotropic point
// source of intensity I emits the power φ = 4π·I (the solid angle of the sphere),
// and then our β = φ/(4π d²) = I/d², exactly the irradiance the glTF light gives
// at distance d. Spot lights are drawn as point lights (no cone); directional
// lights, having no position, are skipped.
void GltfSceneBuilder::addLight(size_t nodeIndex, const glm::mat4& worldFromNode) {
    const tinygltf::Node& node = model_.nodes[nodeIndex];
    auto ext = node.extensions.find("KHR_lights_punctual");
    if (ext == node.extensions.end()) return;
    const std::string field = indexed("nodes", nodeIndex) + ".extensions.KHR_lights_punctual.light";
    if (!ext->second.IsObject() || !ext->second.Has("light") || !ext->second.Get("light").IsNumber()) {
        scene_.notes.push_back(field + ": missing or not a number; light skipped");
        return;
    }
    int lightIndex = ext->second.Get("light").GetNumberAsInt();
    if (lightIndex < 0 || size_t(lightIndex) >= model_.lights.size()) {
        scene_.notes.push_back(field + ": light " + std::to_string(lightIndex) + " does not exist; skipped");
        return;
    }
    const tinygltf::Light& source = model_.lights[size_t(lightIndex)];
    if (source.type == "directional") {
        scene_.notes.push_back(field + ": directional light skipped (only point lights are modelled)");
        return;
    }
    if (source.type == "spot") noteOnce("lights: spot lights drawn as point lights (cone ignored)");
    if (scene_.lights.size() >= kMaxLights) {
        scene_.notes.push_back(field + ": more than " + std::to_string(kMaxLights) + " lights; skipped");
        return;
    }
    PointLight light;
    light.name = source.name.empty() ? "lights[" + std::to_string(lightIndex) + "]" : source.name;
    light.positionWorld = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    if (source.color.size() >= 3) light.color = glm::vec3(source.color[0], source.color[1], source.color[2]);
    light.intensity = 4.0f * kPi * float(source.intensity);
    scene_.lights.push_back(light);
    noteOnce("lights: KHR_lights_punctual intensity I (candela) taken as power φ = 4π·I, so β = I/d²");
}

// A glTF camera looks down its node's −z with +y up (§3.10). We keep the first
// perspective one; its target is put at the depth of the scene's centre (after
// the meshes are known, in finishCamera) so an orbit turns about the object.
Status GltfSceneBuilder::takeCamera(size_t nodeIndex, const glm::mat4& worldFromNode) {
    const tinygltf::Node& node = model_.nodes[nodeIndex];
    const std::string nodeField = indexed("nodes", nodeIndex) + ".camera";
    if (size_t(node.camera) >= model_.cameras.size())
        return errorAt(nodeField, "camera " + std::to_string(node.camera) + " does not exist (the file has " +
                                      std::to_string(model_.cameras.size()) + " cameras)");
    if (haveCamera_) return Status::success();
    const tinygltf::Camera& source = model_.cameras[size_t(node.camera)];
    const std::string field = indexed("cameras", size_t(node.camera));
    if (source.type != "perspective") {
        noteOnce(field + ": " + source.type + " camera ignored; pipelens draws perspective views only");
        return Status::success();
    }
    const tinygltf::PerspectiveCamera& p = source.perspective;
    if (!(p.yfov > 0.0 && p.yfov < double(kPi)))
        return errorAt(field + ".perspective.yfov", "is " + number(p.yfov) + "; it must be in (0, π)");
    if (!(p.znear > 0.0)) return errorAt(field + ".perspective.znear", "must be greater than 0");
    if (p.zfar != 0.0 && !(p.zfar > p.znear))
        return errorAt(field + ".perspective.zfar", "must be greater than znear (or absent, for infinite)");

    Camera& camera = scene_.camera;
    camera.eyeWorld = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    glm::vec3 forward = glm::vec3(worldFromNode * glm::vec4(0.0f, 0.0f, -1.0f, 0.0f));
    glm::vec3 up = glm::vec3(worldFromNode * glm::vec4(0.0f, 1.0f, 0.0f, 0.0f));
    if (!(glm::length(forward) > 0.0f) || !(glm::length(up) > 0.0f))
        return errorAt(indexed("nodes", nodeIndex), "the camera node's transform is singular");
    forward = glm::normalize(forward);
    camera.upWorld = glm::normalize(up);
    camera.targetWorld = camera.eyeWorld + forward;  // refined in finishCamera
    camera.fovYRadians = float(p.yfov);
    camera.zNear = float(p.znear);
    camera.zFar = float(p.zfar);
    cameraZFar_ = p.zfar;
    haveCamera_ = true;
    scene_.notes.push_back("camera: " + field + " on " + indexed("nodes", nodeIndex));
    if (p.aspectRatio > 0.0)
        noteOnce("camera: the file's aspectRatio " + number(p.aspectRatio) +
                 " is not used; the viewport's aspect is");
    return Status::success();
}

void GltfSceneBuilder::finishCamera() {
    Bounds bounds = worldBounds(scene_);
    Camera& camera = scene_.camera;
    glm::vec3 forward = glm::normalize(camera.targetWorld - camera.eyeWorld);
    glm::vec3 centre = 0.5f * (bounds.min + bounds.max);
    float radius = 0.5f * glm::length(bounds.max - bounds.min);
    // Target: the point straight ahead at the depth of the scene's centre.
    float depth = glm::dot(centre - camera.eyeWorld, forward);
    if (!bounds.empty && depth > 0.0f) camera.targetWorld = camera.eyeWorld + depth * forward;

    // An infinite far plane (zfar absent) has no finite matrix in our Camera:
    // put it beyond the whole scene, at twice the farthest distance (and at least
    // 10 zNear, for a scene squeezed against the near plane), and say so. Nearer
    // than that would clip; much farther would only waste depth precision.
    if (cameraZFar_ == 0.0) {
        float farthest = glm::length(centre - camera.eyeWorld) + radius;
        camera.zFar = std::max(2.0f * farthest, 10.0f * camera.zNear);
        scene_.notes.push_back("camera: the file's far plane is infinite; zFar set to " +
                               number(camera.zFar) + ", beyond the whole scene");
    }
}

Status GltfSceneBuilder::build() {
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

    Status visited = visitNodes(roots, rootsField);
    if (!visited) return visited;
    if (scene_.meshes.empty() || scene_.triangleCount() == 0)
        return Error{path_, "nothing to draw: the scene has no triangle primitives",
                     "pipelens draws triangle meshes; check the file's default scene"};

    if (!model_.animations.empty()) noteOnce("animations: ignored; the static pose is drawn");
    if (haveCamera_) {
        finishCamera();
    } else {
        scene_.notes.push_back("camera: the scene has no perspective camera; framed on its bounds");
        frameCameraOnBounds(scene_);
    }
    if (scene_.lights.empty()) {
        scene_.notes.push_back("lights: the file has no KHR_lights_punctual point lights");
        addDefaultLightRig(scene_);
    }
    return Status::success();
}

Expected<Scene> loadGltfChecked(const std::string& path) {
    // Which parser: by extension, as the user named the file.
    std::string extension = fs::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    const bool binary = extension == ".glb";
    if (!binary && extension != ".gltf")
        return Error{path, "not a glTF file name", "the file must end in .gltf or .glb"};

    // Pass 1.
    Expected<std::vector<unsigned char>> bytes = readWholeFile(path);
    if (!bytes) return bytes.error();
    std::string jsonText;
    if (binary) {
        Expected<std::string> chunk = glbJsonChunk(path, *bytes);
        if (!chunk) return chunk.error();
        jsonText = std::move(*chunk);
    } else {
        jsonText.assign(bytes->begin(), bytes->end());
    }
    json root;
    try {
        root = json::parse(jsonText);
    } catch (const json::parse_error& e) {
        // e.what() is "[json.exception.parse_error.101] parse error at line …": keep
        // the part after the bracket.
        std::string what = e.what();
        if (size_t bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
        return Error{path + ":" + std::to_string(lineOfOffset(jsonText, e.byte == 0 ? 0 : e.byte - 1)),
                     "bad JSON: " + what, "fix the JSON syntax; python3 -m json.tool FILE shows where"};
    }
    Status shape = precheckJson(path, root);
    if (!shape) return *shape.error;

    // Pass 2.
    std::error_code ec;
    fs::path folder = fs::path(path).parent_path();
    if (folder.empty()) folder = ".";
    FolderFence fence;
    fence.folder = fs::weakly_canonical(fs::absolute(folder, ec), ec);
    if (ec) return Error{path, "cannot resolve the file's folder: " + ec.message(), ""};

    tinygltf::TinyGLTF parser;
    parser.SetFsCallbacks({&fenceFileExists, &fenceExpandFilePath, &fenceReadWholeFile, &fenceWriteWholeFile, &fence});
    parser.SetImageLoader(&skipImage, nullptr);
    tinygltf::Model model;
    std::string err, warn;
    bool loaded = binary ? parser.LoadBinaryFromMemory(&model, &err, &warn, bytes->data(),
                                                       static_cast<unsigned int>(bytes->size()), folder.string())
                         : parser.LoadASCIIFromString(&model, &err, &warn, jsonText.data(),
                                                      static_cast<unsigned int>(jsonText.size()), folder.string());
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

    // Pass 3.
    Scene scene;
    scene.id = path;
    scene.source = path;
    if (!warn.empty()) scene.notes.push_back("tinygltf: " + oneLine(warn));
    if (!model.images.empty()) scene.notes.push_back("images: not loaded (no lesson uses textures)");
    GltfSceneBuilder builder(path, model, scene);
    Status built = builder.build();
    if (!built) return *built.error;
    return scene;
}

}  // namespace

Expected<Scene> loadGltf(const std::string& path) {
    // tinygltf and nlohmann may throw on inputs we did not foresee (and
    // allocation may fail); nothing may cross the module boundary.
    try {
        return loadGltfChecked(path);
    } catch (const std::exception& e) {
        return Error{path, std::string("could not load the file: ") + e.what(), ""};
    } catch (...) {
        return Error{path, "could not load the file (unknown exception)", ""};
    }
}

}  // namespace pl
