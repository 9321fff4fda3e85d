// Pass 3 of the glTF loader: the node hierarchy (glTF 2.0 §3.5), each node's
// transform, and each triangle primitive it draws (§3.7.2) turned into one Mesh
// with its world transform baked in.
#include <algorithm>
#include <cmath>
#include <array>
#include <cstdint>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scene/gltf_internal.h"

namespace pl::gltf {

namespace {

// Numbers of a node's transform, each checked as the float it is stored in: a
// JSON 1e39 is +Inf as a float.
Status finiteFloats(const std::vector<double>& values, const std::string& path, const std::string& field) {
    for (size_t k = 0; k < values.size(); ++k)
        if (!std::isfinite(toStoredFloat(values[k])))
            return Error{path + ": " + indexed(field, k), "is " + number(values[k]) + ", not a finite 32-bit float",
                         "pipelens stores transforms in float; use a smaller value"};
    return Status::success();
}

// A node's local transform (§3.5.3): its matrix, or T · R · S.
Expected<glm::mat4> localTransform(const tinygltf::Node& node, const std::string& path, const std::string& field) {
    if (!node.matrix.empty()) {
        if (node.matrix.size() != 16)
            return Error{path + ": " + field + ".matrix", "has " + std::to_string(node.matrix.size()) +
                                                              " numbers; it must have 16", ""};
        if (Status finite = finiteFloats(node.matrix, path, field + ".matrix"); !finite) return *finite.error;
        // glTF stores matrices column-major, as GLM does.
        glm::mat4 m = glm::mat4(glm::dmat4(glm::make_mat4(node.matrix.data())));
        // §3.5.3: a node's matrix is affine, its last row (0, 0, 0, 1) — elements
        // 3, 7, 11, 15 column-major. A projective row would make w ≠ 1 on every
        // vertex; the bounds and the lights assume w = 1.
        if (m[0][3] != 0.0f || m[1][3] != 0.0f || m[2][3] != 0.0f || m[3][3] != 1.0f)
            return Error{path + ": " + field + ".matrix",
                         "has the last row (" + number(m[0][3]) + ", " + number(m[1][3]) + ", " + number(m[2][3]) +
                             ", " + number(m[3][3]) + "); a node matrix must be affine, last row (0, 0, 0, 1)",
                         "elements 3, 7 and 11 must be 0 and element 15 must be 1 (column-major)"};
        return m;
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (!node.translation.empty()) {
        if (node.translation.size() != 3)
            return Error{path + ": " + field + ".translation", "must have 3 numbers", ""};
        if (Status finite = finiteFloats(node.translation, path, field + ".translation"); !finite) return *finite.error;
        t = glm::translate(glm::mat4(1.0f), glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (!node.rotation.empty()) {
        if (node.rotation.size() != 4)
            return Error{path + ": " + field + ".rotation", "must have 4 numbers (x, y, z, w)", ""};
        if (Status finite = finiteFloats(node.rotation, path, field + ".rotation"); !finite) return *finite.error;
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
        if (Status finite = finiteFloats(node.scale, path, field + ".scale"); !finite) return *finite.error;
        s = glm::scale(glm::mat4(1.0f), glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
    }
    return t * r * s;
}

bool allFinite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// a + b, saturating: counts from a file may be anything up to 2⁶⁴ − 1.
uint64_t addSaturating(uint64_t a, uint64_t b) { return a > UINT64_MAX - b ? UINT64_MAX : a + b; }
// a · b, saturating.
uint64_t times(uint64_t a, uint64_t b) { return b != 0 && a > UINT64_MAX / b ? UINT64_MAX : a * b; }

std::string withCommas(uint64_t n) {
    std::string digits = std::to_string(n), out;
    for (size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

}  // namespace


// What the scene will hold, counted from the accessors' counts before anything
// is read or built: mesh instances (one Mesh per primitive per node), vertices,
// indices and triangles over all of them. Node instancing multiplies: a mesh of
// 64 primitives on 1,000 nodes is 64,000 meshes. Each total is compared with its
// limit as it grows, so the walk stops at the primitive that passes it, and the
// message names that primitive. Structural errors (a missing accessor, a cycle)
// are left to the build, which reports them in context.
Status SceneBuilder::checkTotals(const std::vector<int>& roots) const {
    auto countOf = [&](int accessor) -> uint64_t {
        return accessor >= 0 && size_t(accessor) < model_.accessors.size() ? model_.accessors[size_t(accessor)].count : 0;
    };
    uint64_t instances = 0, vertices = 0, indices = 0, triangles = 0, morphElements = 0;
    std::vector<bool> visited(model_.nodes.size(), false);
    std::vector<int> stack(roots.rbegin(), roots.rend());
    while (!stack.empty()) {
        int nodeIndex = stack.back();
        stack.pop_back();
        if (nodeIndex < 0 || size_t(nodeIndex) >= model_.nodes.size() || visited[size_t(nodeIndex)]) continue;
        visited[size_t(nodeIndex)] = true;
        const tinygltf::Node& node = model_.nodes[size_t(nodeIndex)];
        for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.push_back(*c);
        if (node.mesh < 0 || size_t(node.mesh) >= model_.meshes.size()) continue;
        const tinygltf::Mesh& mesh = model_.meshes[size_t(node.mesh)];
        // EXT_mesh_gpu_instancing draws the mesh once per instance.
        const uint64_t copies = instanceCountOf(node);
        for (size_t p = 0; p < mesh.primitives.size(); ++p) {
            const tinygltf::Primitive& primitive = mesh.primitives[p];
            int mode = primitive.mode < 0 ? TINYGLTF_MODE_TRIANGLES : primitive.mode;
            if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
                mode != TINYGLTF_MODE_TRIANGLE_FAN)
                continue;
            auto position = primitive.attributes.find("POSITION");
            const uint64_t n = position == primitive.attributes.end() ? 0 : countOf(position->second);
            const uint64_t order = primitive.indices >= 0 ? countOf(primitive.indices) : n;
            const uint64_t made = mode == TINYGLTF_MODE_TRIANGLES ? order / 3 : (order >= 3 ? order - 2 : 0);
            // Morph targets are read per instance: each POSITION or NORMAL target
            // with a weight costs a full read of n elements.
            const std::vector<double>& weights = !node.weights.empty() ? node.weights : mesh.weights;
            const uint64_t targets = std::min(primitive.targets.size(), weights.size());
            morphElements = addSaturating(morphElements, times(copies, targets > 0 && n > UINT64_MAX / (2 * targets)
                                                                           ? UINT64_MAX : 2 * targets * n));
            instances = addSaturating(instances, copies);
            vertices = addSaturating(vertices, times(copies, n));
            indices = addSaturating(indices, times(copies, order));
            triangles = addSaturating(triangles, times(copies, made));
            const std::string field = indexed("meshes", size_t(node.mesh)) + "." + indexed("primitives", p);
            const std::string on = " (drawn by " + indexed("nodes", size_t(nodeIndex)) + ")";
            auto over = [&](const std::string& at, const char* what, uint64_t total, size_t limit) {
                return errorAt(at, "brings the scene to " + withCommas(total) + " " + what + " over all mesh instances" +
                                       on + ", more than pipelens' limit of " + withCommas(limit),
                               "use a smaller model, or fewer instances of its meshes");
            };
            if (instances > kMaxMeshInstances)
                return over(field, "primitive instances (meshes drawn by nodes)", instances, kMaxMeshInstances);
            if (vertices > kMaxTotalVertices)
                return over(field + ".attributes.POSITION", "vertices", vertices, kMaxTotalVertices);
            if (indices > kMaxTotalIndices)
                return over(primitive.indices >= 0 ? field + ".indices" : field + ".attributes.POSITION", "indices",
                            indices, kMaxTotalIndices);
            if (morphElements > kMaxMorphElements)
                return over(field + ".targets", "morph target values (targets with a weight × vertices)",
                            morphElements, kMaxMorphElements);
            if (triangles > kMaxTotalTriangles)
                return over(primitive.indices >= 0 ? field + ".indices" : field + ".attributes.POSITION", "triangles",
                            triangles, kMaxTotalTriangles);
        }
    }
    return Status::success();
}

// The scene's node trees, depth first from each root, parent before children, so
// that "the first camera" means the first one met in that order. A glTF hierarchy
// must be a set of disjoint trees (§3.5.2); a node met twice would mean a cycle or
// two parents, and is refused rather than followed forever.
Status SceneBuilder::visitNodes(const std::vector<int>& roots, const std::string& rootsField) {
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
        if (!allFinite(worldFromNode))
            return errorAt(field, "its world transform (its ancestors' transforms times its own) is not finite in float",
                           "the scales along this branch of the hierarchy multiply past 3.4e38");

        if (node.mesh >= 0) {
            if (size_t(node.mesh) >= model_.meshes.size())
                return errorAt(field + ".mesh", "mesh " + std::to_string(node.mesh) + " does not exist (the file has " +
                                                    std::to_string(model_.meshes.size()) + " meshes)");
            // EXT_mesh_gpu_instancing: the mesh once per instance transform, each
            // placed by worldFromNode · instance (the extension's T · R · S).
            Expected<std::vector<glm::mat4>> instances = instanceTransforms(nodeIndex);
            if (!instances) return instances.error();
            for (const glm::mat4& instance : *instances)
                for (size_t p = 0; p < model_.meshes[size_t(node.mesh)].primitives.size(); ++p) {
                    Status added = addPrimitive(size_t(node.mesh), p, nodeIndex, worldFromNode * instance);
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


namespace {
const char* const kInstanceAttributes[3] = {"TRANSLATION", "ROTATION", "SCALE"};
const AccessorRule kFloatVec4{{TINYGLTF_TYPE_VEC4}, {TINYGLTF_COMPONENT_TYPE_FLOAT}};

// The accessor index of nodes[i].extensions.EXT_mesh_gpu_instancing.attributes.NAME, or −1.
int instanceAccessor(const tinygltf::Value& extension, const char* name) {
    if (!extension.IsObject() || !extension.Has("attributes")) return -1;
    const tinygltf::Value& attributes = extension.Get("attributes");
    if (!attributes.IsObject() || !attributes.Has(name) || !attributes.Get(name).IsNumber()) return -1;
    return attributes.Get(name).GetNumberAsInt();
}
}  // namespace

uint64_t SceneBuilder::instanceCountOf(const tinygltf::Node& node) const {
    auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
    if (ext == node.extensions.end()) return 1;
    for (const char* name : kInstanceAttributes) {
        int accessor = instanceAccessor(ext->second, name);
        if (accessor >= 0 && size_t(accessor) < model_.accessors.size()) return model_.accessors[size_t(accessor)].count;
    }
    return 1;  // no usable attribute: instanceTransforms says why
}

// EXT_mesh_gpu_instancing: attributes TRANSLATION (vec3), ROTATION (unit
// quaternion x, y, z, w) and SCALE (vec3), all with one element per instance;
// an absent one is the identity. Each instance is T · R · S, applied before
// the node's own world transform.
Expected<std::vector<glm::mat4>> SceneBuilder::instanceTransforms(size_t nodeIndex) {
    const tinygltf::Node& node = model_.nodes[nodeIndex];
    auto ext = node.extensions.find("EXT_mesh_gpu_instancing");
    if (ext == node.extensions.end()) return std::vector<glm::mat4>{glm::mat4(1.0f)};
    const std::string field = indexed("nodes", nodeIndex) + ".extensions.EXT_mesh_gpu_instancing.attributes";
    std::array<AccessorData, 3> data;
    std::array<bool, 3> present{};
    size_t count = 0;
    bool first = true;
    for (int k = 0; k < 3; ++k) {
        const int accessor = instanceAccessor(ext->second, kInstanceAttributes[k]);
        if (accessor < 0) continue;
        Expected<AccessorData> read =
            readAccessor(accessor, field + "." + kInstanceAttributes[k], k == 1 ? kFloatVec4 : kFloatVec3);
        if (!read) return read.error();
        if (!first && read->count != count)
            return errorAt(field + "." + kInstanceAttributes[k],
                           "has " + std::to_string(read->count) + " elements, the other attributes " +
                               std::to_string(count),
                           "every instancing attribute has one element per instance");
        count = read->count;
        first = false;
        data[size_t(k)] = std::move(*read);
        present[size_t(k)] = true;
    }
    if (first)
        return errorAt(field, "names none of TRANSLATION, ROTATION, SCALE",
                       "give at least one accessor, one element per instance");
    std::vector<glm::mat4> instances;
    instances.reserve(count);
    for (size_t i = 0; i < count; ++i) {
        auto component = [&](int k, int c) { return data[size_t(k)].value(i, c); };
        glm::mat4 t(1.0f), r(1.0f), s(1.0f);
        if (present[0]) t = glm::translate(glm::mat4(1.0f), glm::vec3(component(0, 0), component(0, 1), component(0, 2)));
        if (present[1]) {
            glm::quat q(component(1, 3), component(1, 0), component(1, 1), component(1, 2));  // (w, x, y, z)
            float length = glm::length(q);
            if (!(length > 0.0f) || !std::isfinite(length))
                return errorAt(field + ".ROTATION", "element " + std::to_string(i) + " is not a rotation (zero or non-finite)");
            r = glm::mat4_cast(q / length);
        }
        if (present[2]) s = glm::scale(glm::mat4(1.0f), glm::vec3(component(2, 0), component(2, 1), component(2, 2)));
        const glm::mat4 instance = t * r * s;
        if (!allFinite(instance))
            return errorAt(field, "instance " + std::to_string(i) + " has a transform that is not finite in float");
        instances.push_back(instance);
    }
    scene_.notes.push_back(indexed("nodes", nodeIndex) + ": EXT_mesh_gpu_instancing: " + std::to_string(count) +
                           " instances, each drawn as a mesh of its own");
    return instances;
}

// One primitive of one node: a Mesh of its own (the world transform is per mesh).
Status SceneBuilder::addPrimitive(size_t meshIndex, size_t primitiveIndex, size_t nodeIndex,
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

    Mesh mesh;
    const tinygltf::Node& node = model_.nodes[nodeIndex];
    mesh.name = (gltfMesh.name.empty() ? indexed("meshes", meshIndex)
                                       : nameOf(gltfMesh.name, indexed("meshes", meshIndex) + ".name")) +
                " #" + std::to_string(primitiveIndex) + " @ " +
                (node.name.empty() ? indexed("nodes", nodeIndex) : nameOf(node.name, indexed("nodes", nodeIndex) + ".name"));
    mesh.worldFromObject = worldFromObject;

    bool hasNormals = false;
    if (Status read = readAttributes(primitive, field, mesh, hasNormals); !read) return read;
    if (!primitive.targets.empty()) {
        // The node's weights, or the mesh's default weights.
        const bool nodeWeights = !node.weights.empty();
        const std::vector<double>& weights = nodeWeights ? node.weights : gltfMesh.weights;
        const std::string weightsField = nodeWeights ? indexed("nodes", nodeIndex) + ".weights"
                                                     : indexed("meshes", meshIndex) + ".weights";
        if (Status morphed = applyMorphTargets(primitive, weights, weightsField, field, hasNormals, mesh); !morphed)
            return morphed;
    }

    Expected<std::vector<uint32_t>> order = vertexOrder(primitive, field, mesh.vertexCount());
    if (!order) return order.error();
    if (Status listed = toTriangleList(mode, std::move(*order), primitive, field, mesh); !listed) return listed;
    const size_t droppedBefore = droppedVertices_;
    dropUnframableTriangles(mesh);
    if (droppedVertices_ > droppedBefore && firstDropped_.empty()) firstDropped_ = field;

    // Missing normals: area-weighted smooth normals. The face normal
    // (b − a) × (c − a) has length 2·area, so summing it unnormalised weights each
    // face by its area; a vertex on no face of positive area faces +z.
    if (!hasNormals) {
        mesh.normalObject.assign(mesh.vertexCount(), glm::vec3(0.0f));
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
    // glTF 2.0 §3.9.5: a single-sided material's back faces are not drawn.
    mesh.cull = mesh.material.doubleSided ? CullMode::None : CullMode::Back;
    // §3.7.4: a transform with a negative determinant mirrors the mesh, which
    // turns its counter-clockwise triangles clockwise on screen; the winding
    // that faces out is then clockwise (glFrontFace(GL_CW) for this mesh).
    if (glm::determinant(glm::mat3(worldFromObject)) < 0.0f) {
        mesh.frontFaceClockwise = true;
        noteOnce("winding: a mesh under a mirroring node (negative determinant) is drawn with glFrontFace(GL_CW)");
    }
    scene_.meshes.push_back(std::move(mesh));
    return Status::success();
}

// Issue 10: a few NaN, Inf or 3e38 positions must not blank the frame. Such a
// vertex is kept (the vertex table shows it) but the triangles that use it are
// removed here, so that both engines draw the rest alike, and worldBounds leaves
// it out of the framing and the default lights by the same test (isFramable).
void SceneBuilder::dropUnframableTriangles(Mesh& mesh) {
    std::vector<bool> framable(mesh.vertexCount());
    size_t unframable = 0;
    for (size_t i = 0; i < mesh.vertexCount(); ++i) {
        framable[i] = isFramable(glm::vec3(mesh.worldFromObject * glm::vec4(mesh.posObject[i], 1.0f)));
        unframable += framable[i] ? 0 : 1;
    }
    if (unframable == 0) return;
    droppedVertices_ += unframable;
    size_t kept = 0;
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const uint32_t a = mesh.indices[t], b = mesh.indices[t + 1], c = mesh.indices[t + 2];
        if (!framable[a] || !framable[b] || !framable[c]) {
            ++droppedTriangles_;
            continue;
        }
        mesh.indices[kept++] = a;
        mesh.indices[kept++] = b;
        mesh.indices[kept++] = c;
    }
    mesh.indices.resize(kept);
}

// POSITION (required, §3.7.2.1: it sets the vertex count), NORMAL, COLOR_0 and
// TEXCOORD_0, each with one value per vertex; absent colours are white, absent
// texture coordinates 0.
Status SceneBuilder::readAttributes(const tinygltf::Primitive& primitive, const std::string& field, Mesh& mesh,
                                    bool& hasNormals) {
    auto attribute = [&](const char* name) {
        auto it = primitive.attributes.find(name);
        return it == primitive.attributes.end() ? -2 : it->second;  // −2: absent
    };
    const std::string attributes = field + ".attributes.";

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

    mesh.posObject.resize(vertexCount);
    for (size_t i = 0; i < vertexCount; ++i)
        mesh.posObject[i] = {positions->value(i, 0), positions->value(i, 1), positions->value(i, 2)};

    hasNormals = attribute("NORMAL") != -2;
    if (hasNormals) {
        Expected<AccessorData> normals = readPerVertex("NORMAL", kFloatVec3);
        if (!normals) return normals.error();
        mesh.normalObject.resize(vertexCount);
        for (size_t i = 0; i < vertexCount; ++i)
            mesh.normalObject[i] = {normals->value(i, 0), normals->value(i, 1), normals->value(i, 2)};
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
    // The uv set the base colour texture names (its texCoord, §5.20.2; 0 without one).
    const std::string texcoordName = "TEXCOORD_" + std::to_string(baseColorTexCoord(primitive.material));
    mesh.uv.assign(vertexCount, glm::vec2(0.0f));
    if (attribute(texcoordName.c_str()) != -2) {
        Expected<AccessorData> uvs = readPerVertex(texcoordName.c_str(), kTexcoord);
        if (!uvs) return uvs.error();
        for (size_t i = 0; i < vertexCount; ++i) mesh.uv[i] = {uvs->value(i, 0), uvs->value(i, 1)};
    } else if (texcoordName != "TEXCOORD_0") {
        noteOnce(attributes + texcoordName + ": absent, though the base colour texture uses it; uv 0");
    }

    // A NaN or Inf normal, colour or texture coordinate would shade its triangles
    // NaN (8/255 in the model, 0 in GL): each is replaced by the value used when
    // the attribute is absent (+z before smoothing, white, 0) and counted in a note.
    auto finite = [](auto v) {
        for (int k = 0; k < v.length(); ++k)
            if (!std::isfinite(v[k])) return false;
        return true;
    };
    auto replaceNonFinite = [&](auto& values, auto fallback, const char* name) {
        size_t replaced = 0;
        for (auto& v : values)
            if (!finite(v)) {
                v = fallback;
                ++replaced;
            }
        if (replaced > 0)
            scene_.notes.push_back(attributes + name + ": " + std::to_string(replaced) +
                                   " values not finite, replaced by the default");
    };
    if (hasNormals) replaceNonFinite(mesh.normalObject, glm::vec3(0.0f, 0.0f, 1.0f), "NORMAL");
    replaceNonFinite(mesh.color, glm::vec4(1.0f), "COLOR_0");
    replaceNonFinite(mesh.uv, glm::vec2(0.0f), texcoordName.c_str());
    return Status::success();
}

// Morph targets (§3.7.2.2): p = p₀ + Σ wᵢ · Δpᵢ at the given weights (normals
// likewise, renormalised by the caller).
Status SceneBuilder::applyMorphTargets(const tinygltf::Primitive& primitive, const std::vector<double>& weights,
                                       const std::string& weightsField, const std::string& field, bool hasNormals,
                                       Mesh& mesh) {
    const size_t vertexCount = mesh.vertexCount();
    for (size_t t = 0; t < primitive.targets.size() && t < weights.size(); ++t) {
        float w = toStoredFloat(weights[t]);
        if (!std::isfinite(w))
            return errorAt(indexed(weightsField, t), "is " + number(weights[t]) + ", not a finite 32-bit float");
        if (w == 0.0f) continue;
        for (const char* name : {"POSITION", "NORMAL"}) {
            auto it = primitive.targets[t].find(name);
            if (it == primitive.targets[t].end()) continue;
            if (std::string(name) == "NORMAL" && !hasNormals) continue;
            std::string targetField = field + "." + indexed("targets", t) + "." + name;
            Expected<AccessorData> delta = readAccessor(it->second, targetField, kFloatVec3);
            if (!delta) return delta.error();
            if (delta->count != vertexCount)
                return errorAt(targetField, "has " + std::to_string(delta->count) + " values, but POSITION has " +
                                                std::to_string(vertexCount));
            auto& out = std::string(name) == "POSITION" ? mesh.posObject : mesh.normalObject;
            for (size_t i = 0; i < vertexCount; ++i)
                out[i] += w * glm::vec3(delta->value(i, 0), delta->value(i, 1), delta->value(i, 2));
        }
    }
    return Status::success();
}

// Vertex order: the index accessor, every index below the vertex count, or
// 0, 1, …, n−1 when there is none.
Expected<std::vector<uint32_t>> SceneBuilder::vertexOrder(const tinygltf::Primitive& primitive,
                                                          const std::string& field, size_t vertexCount) const {
    std::vector<uint32_t> order;
    if (primitive.indices < 0) {
        order.resize(vertexCount);
        for (size_t k = 0; k < vertexCount; ++k) order[k] = uint32_t(k);
        return order;
    }
    Expected<AccessorData> indices = readAccessor(primitive.indices, field + ".indices", kIndices);
    if (!indices) return indices.error();
    order.resize(indices->count);
    for (size_t k = 0; k < indices->count; ++k) {
        double index = indices->raw[k];
        if (index >= double(vertexCount))
            return errorAt(field + ".indices", "index " + std::to_string(uint64_t(index)) + " (entry " +
                                                   std::to_string(k) + " of " +
                                                   indexed("accessors", size_t(primitive.indices)) +
                                                   ") is not below the vertex count " + std::to_string(vertexCount));
        order[k] = uint32_t(index);
    }
    return order;
}

// To a triangle list (§3.7.2.1, "Mode"): strips p_i = (v_i, v_{i+1+i%2},
// v_{i+2−i%2}), which keeps every triangle's winding; fans p_i = (v_{i+1}, v_{i+2}, v_0).
Status SceneBuilder::toTriangleList(int mode, std::vector<uint32_t> order, const tinygltf::Primitive& primitive,
                                    const std::string& field, Mesh& mesh) {
    if (mode == TINYGLTF_MODE_TRIANGLES) {
        if (order.size() % 3 != 0)
            return errorAt(primitive.indices >= 0 ? field + ".indices" : field + ".attributes.POSITION",
                           "has " + std::to_string(order.size()) + " vertices, not a multiple of 3 for TRIANGLES");
        mesh.indices = std::move(order);
        return Status::success();
    }
    if (order.size() < 3)
        return errorAt(field, "a triangle strip or fan needs at least 3 vertices, not " + std::to_string(order.size()));
    for (size_t i = 0; i + 2 < order.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
            mesh.indices.insert(mesh.indices.end(), {order[i], order[i + 1 + i % 2], order[i + 2 - i % 2]});
        else
            mesh.indices.insert(mesh.indices.end(), {order[i + 1], order[i + 2], order[0]});
    }
    scene_.notes.push_back(field + ": triangle " + (mode == TINYGLTF_MODE_TRIANGLE_STRIP ? "strip" : "fan") +
                           " converted to a triangle list");
    return Status::success();
}

}  // namespace pl::gltf
