// The glTF loader's parts, shared between its files (private to core/scene; only
// gltf_loader.h is public). In the order a file goes through them:
//   gltf_file.cpp          pass 1 and 2: the file, the .glb container, URIs and the
//                          folder fence tinygltf reads through
//   gltf_json_shape.cpp    pass 1: the JSON's shape, which tinygltf does not check
//   gltf_accessors.cpp     pass 3: accessors read with every byte range checked
//   gltf_nodes.cpp         pass 3: the node hierarchy and each primitive it draws
//   gltf_materials.cpp     pass 3: materials (and images, which are skipped)
//   gltf_lights_cameras.cpp pass 3: KHR_lights_punctual lights and the camera
//   gltf_unsupported.cpp   pass 3: what the file holds that is not drawn, one note a feature
//   gltf_loader.cpp        the passes in order, and the scene's finishing touches
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "scene/scene.h"
#include "texture/texture.h"
#include "util/error.h"

namespace pl::gltf {

using json = nlohmann::json;

// Limits that keep a hostile or absurd file from exhausting memory. A stepped CPU
// pipeline has no use for more; a file beyond them is refused with a hint.
constexpr size_t kMaxFileBytes = size_t(256) << 20;      // the .gltf or .glb: 256 MiB
constexpr size_t kMaxExternalBytes = size_t(512) << 20;  // its buffers and images together: 512 MiB
constexpr size_t kMaxAccessorElements = size_t(1) << 22;  // 4 M vertices or indices
// Over all mesh instances, checked before building (SceneBuilder::checkTotals).
// A Mesh vertex takes 48 bytes and an index 4, so the largest scene is about
// 4 M · 48 + 6 M · 4 ≈ 226 MB of mesh data; 2 M triangles is twice the largest
// benchmark scene (sphere-1m). 65,536 instances keeps per-Mesh overhead small.
constexpr size_t kMaxTotalVertices = size_t(1) << 22;     // 4,194,304
constexpr size_t kMaxTotalTriangles = size_t(1) << 21;    // 2,097,152
constexpr size_t kMaxTotalIndices = 3 * kMaxTotalTriangles;  // as read, before strips become lists
constexpr size_t kMaxMeshInstances = size_t(1) << 16;     // 65,536 Mesh objects
constexpr size_t kMaxMorphElements = size_t(1) << 24;     // 16,777,216 target values read
// Names from the file (meshes, nodes, lights) are kept to this many bytes: a
// mesh name is copied into every Mesh made from it.
constexpr size_t kMaxNameBytes = 128;
constexpr size_t kMaxLights = 8;  // MAX_LIGHTS in shaders/shading.glsl
constexpr float kPi = 3.14159265358979f;

// A number from the file as the float it is stored in. C++ leaves double → float
// undefined past float's range (clang's -fsanitize=float-cast-overflow reports
// it), so out-of-range values become ±Inf here, explicitly, and are refused by
// the finiteness checks that follow.
inline float toStoredFloat(double x) {
    constexpr double kFloatMax = double(std::numeric_limits<float>::max());
    if (std::isnan(x)) return std::numeric_limits<float>::quiet_NaN();
    if (x > kFloatMax) return std::numeric_limits<float>::infinity();
    if (x < -kFloatMax) return -std::numeric_limits<float>::infinity();
    return float(x);
}

inline std::string indexed(const std::string& name, size_t index) {
    return name + "[" + std::to_string(index) + "]";
}

// A number for a message: 0.01, 100, 1.33 — not std::to_string's 0.010000.
inline std::string number(double x) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", x);
    return text;
}

// ---- gltf_file.cpp ----------------------------------------------------------

// The glTF file itself, through the file fence (allowedFolder "" : anywhere).
Expected<std::string> readGltfFile(const std::string& path, const std::string& allowedFolder);
// A .glb's chunks, every length checked against the file (glTF 2.0 §4.4).
struct GlbChunks {
    std::string json;      // chunk 0
    size_t binLength = 0;  // chunk 1 (BIN), 0 if absent
};
Expected<GlbChunks> glbChunks(const std::string& path, const std::string& file);
// 1-based line of a byte offset, for "file.gltf:12".
size_t lineOfOffset(const std::string& text, size_t offset);
// Why a buffer or image URI may not be read, or "" if it may.
std::string uriRefusal(const std::string& uri);
// tinygltf's messages end in newlines and may hold several lines; make one line.
std::string oneLine(std::string text);

// Each external buffer is there, inside the folder, and as long as byteLength.
Status checkExternalBuffers(const std::string& path, const json& root, const std::string& folder);

// The folder tinygltf may read from, and the paths it was refused.
struct FolderFence {
    std::string folder;  // canonical
    std::vector<std::string> refused;
    size_t bytesRead = 0;  // buffers and images so far
    bool contains(const std::string& candidate) const;
};
// tinygltf's file-system callbacks, each given the FolderFence as user data.
tinygltf::FsCallbacks fenceCallbacks(FolderFence& fence);

// ---- gltf_json_shape.cpp ----------------------------------------------------

// The checks tinygltf does not make on the JSON's shape.
Status precheckJson(const std::string& path, const json& root);

// ---- gltf_accessors.cpp -----------------------------------------------------

const char* componentTypeName(int componentType);

// What a use of an accessor accepts.
struct AccessorRule {
    std::vector<int> types;           // TINYGLTF_TYPE_*
    std::vector<int> componentTypes;  // TINYGLTF_COMPONENT_TYPE_*
};
extern const AccessorRule kFloatVec3;
extern const AccessorRule kColor;
extern const AccessorRule kTexcoord;
extern const AccessorRule kIndices;

// An accessor's data after checks: count elements of `components` values each,
// unconverted (integers as integers), sparse substitution applied.
struct AccessorData {
    size_t count = 0;
    int components = 0;
    int componentType = 0;
    bool normalized = false;
    std::vector<double> raw;  // count · components

    // Element i, component c, as a float: normalised integers mapped to [0,1].
    float value(size_t i, int c) const;
};

// ---- gltf_materials.cpp -----------------------------------------------------

// ---- gltf_textures.cpp ------------------------------------------------------

// Over all images of a file: 64 M texels (256 MiB of level-0 RGBA8; the mip chains add a third).
constexpr size_t kMaxTotalTexels = size_t(1) << 26;

// The images tinygltf handed to decodeGltfImage (pass 2), by image index: the
// texels, or why there are none. tinygltf's own Image stays empty.
struct DecodedImages {
    struct Entry {
        bool decoded = false;
        TextureImage image;
        std::string failure;  // when not decoded: the message, naming the image
    };
    std::vector<Entry> images;
    size_t totalTexels = 0;
};
// tinygltf's image callback (user data: DecodedImages). It never fails the load:
// an image that cannot be decoded is noted where a material uses it.
bool decodeGltfImage(tinygltf::Image* image, const int imageIndex, std::string* err, std::string* warn, int, int,
                     const unsigned char* bytes, int size, void* user);

// ---- the builder: pass 3, one method group per file -------------------------

class SceneBuilder {
public:
    SceneBuilder(const std::string& path, const tinygltf::Model& model, Scene& scene, DecodedImages& images)
        : path_(path), model_(model), scene_(scene), images_(images) {}

    Status build();  // gltf_loader.cpp

private:
    Error errorAt(const std::string& field, std::string what, std::string hint = "") const {
        return Error{path_ + ": " + field, std::move(what), std::move(hint)};
    }
    void noteOnce(const std::string& note);
    // A name from the file, shortened to kMaxNameBytes (with a note) and escaped.
    std::string nameOf(const std::string& name, const std::string& field);
    // Triangles that use a vertex whose world position is not framable (scene.h)
    // are removed from mesh.indices, and counted.
    void dropUnframableTriangles(Mesh& mesh);

    // gltf_accessors.cpp. The bytes [offset, offset + length) of a bufferView,
    // checked against its buffer.
    Expected<const unsigned char*> bufferViewBytes(int viewIndex, const std::string& referrer,
                                                   size_t* viewLength) const;
    Expected<AccessorData> readAccessor(int index, const std::string& usedAs, const AccessorRule& rule) const;
    Status applySparse(size_t index, const tinygltf::Accessor& accessor, AccessorData& data) const;

    // gltf_nodes.cpp
    Status checkTotals(const std::vector<int>& roots) const;
    Status visitNodes(const std::vector<int>& roots, const std::string& rootsField);
    Status addPrimitive(size_t meshIndex, size_t primitiveIndex, size_t nodeIndex, const glm::mat4& worldFromObject);
    Status readAttributes(const tinygltf::Primitive& primitive, const std::string& field, Mesh& mesh,
                          bool& hasNormals);
    Status applyMorphTargets(const tinygltf::Primitive& primitive, const std::vector<double>& weights,
                             const std::string& weightsField, const std::string& field, bool hasNormals, Mesh& mesh);
    // EXT_mesh_gpu_instancing (gltf_nodes.cpp): how many times a node draws its
    // mesh, counted from the accessors (1 without the extension), and each
    // instance's transform T · R · S read from them, checked.
    uint64_t instanceCountOf(const tinygltf::Node& node) const;
    Expected<std::vector<glm::mat4>> instanceTransforms(size_t nodeIndex);
    Expected<std::vector<uint32_t>> vertexOrder(const tinygltf::Primitive& primitive, const std::string& field,
                                                size_t vertexCount) const;
    Status toTriangleList(int mode, std::vector<uint32_t> order, const tinygltf::Primitive& primitive,
                          const std::string& field, Mesh& mesh);

    // gltf_materials.cpp
    Expected<Material> mapMaterial(int materialIndex, const std::string& referrer);
    Expected<glm::vec3> mapEmissive(const tinygltf::Material& source, int materialIndex);
    // The TEXCOORD_n set a material's baseColorTexture reads (0 if none).
    int baseColorTexCoord(int materialIndex) const;

    // gltf_textures.cpp: scene texture index for a glTF texture, built on first
    // use (image decoded in pass 2, mip chain, sampler); −1, with a note, when
    // it cannot be drawn.
    Expected<int> sceneTexture(int textureIndex, const std::string& referrer);

    // gltf_lights_cameras.cpp
    void addLight(size_t nodeIndex, const glm::mat4& worldFromNode);
    Status takeCamera(size_t nodeIndex, const glm::mat4& worldFromNode);
    void finishCamera();
    void chooseExposure();

    // gltf_unsupported.cpp: one note per feature the file uses and pipelens does not draw.
    void noteUnsupported();

    const std::string& path_;
    const tinygltf::Model& model_;
    Scene& scene_;
    DecodedImages& images_;
    std::vector<int> sceneTextureOf_;  // by glTF texture index: −2 not yet built, −1 not drawable
    size_t totalVertices_ = 0;
    size_t droppedVertices_ = 0;   // not framable: non-finite or beyond ±kMaxFramedCoordinate
    size_t droppedTriangles_ = 0;  // that used one
    std::string firstDropped_;     // the first primitive with such a vertex, for the note
    std::set<std::string> noted_;  // noteOnce's notes, for a lookup that does not grow with the notes
    bool haveCamera_ = false;
    double cameraZFar_ = 0.0;  // 0: infinite in the file
};

}  // namespace pl::gltf
