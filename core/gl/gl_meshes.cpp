#include "gl/gl_meshes.h"

#include <algorithm>
#include <cstring>

namespace pl::gl {

namespace {

template <class T>
void uploadAttribute(GLuint location, const Buffer& buffer, const std::vector<T>& values, int components) {
    if (values.empty()) {
        // A mesh without this attribute: the array stays disabled and the
        // shader reads GL's current generic value, (0, 0, 0, 1) (§10.2).
        glDisableVertexAttribArray(location);
        return;
    }
    glBindBuffer(GL_ARRAY_BUFFER, buffer.id);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(values.size() * sizeof(T)), values.data(), GL_STATIC_DRAW);
    glVertexAttribPointer(location, components, GL_FLOAT, GL_FALSE, sizeof(T), nullptr);
    glEnableVertexAttribArray(location);
}

// `order` empty: the mesh's own vertices plus its index buffer. Otherwise the
// vertices listed in `order`, one after the other (de-indexed triangles).
template <class T>
std::vector<T> gather(const std::vector<T>& values, const std::vector<uint32_t>* order) {
    if (!order || values.empty()) return values;
    std::vector<T> out;
    out.reserve(order->size());
    for (uint32_t i : *order) out.push_back(values[i]);
    return out;
}

// Byte for byte: −0 and +0 differ, and a NaN equals itself (float == would
// take the first for a match and never match the second).
template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

void uploadMesh(MeshArrays& arrays, const Mesh& mesh, bool deIndex) {
    glBindVertexArray(arrays.vao.id);
    const std::vector<uint32_t>* order = deIndex ? &mesh.indices : nullptr;
    uploadAttribute(0, arrays.position, gather(mesh.posObject, order), 3);
    uploadAttribute(1, arrays.normal, gather(mesh.normalObject, order), 3);
    uploadAttribute(2, arrays.color, gather(mesh.color, order), 4);
    uploadAttribute(3, arrays.uv, gather(mesh.uv, order), 2);
    if (deIndex) {
        arrays.count = GLsizei(mesh.indices.size());
        arrays.indexed = false;
    } else {
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, arrays.elements.id);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * 4), mesh.indices.data(),
                     GL_STATIC_DRAW);
        arrays.count = GLsizei(mesh.indices.size());
        arrays.indexed = true;
    }
    glBindVertexArray(0);
}

void MeshCache::useScene(const Scene& scene) {
    entries_.resize(std::min(entries_.size(), scene.meshes.size()));
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        if (m < entries_.size()) {
            const Entry& e = *entries_[m];
            if (sameBytes(e.posObject, mesh.posObject) && sameBytes(e.normalObject, mesh.normalObject) &&
                sameBytes(e.color, mesh.color) && sameBytes(e.uv, mesh.uv) && sameBytes(e.indices, mesh.indices))
                continue;
        } else {
            entries_.push_back(nullptr);
        }
        // New buffer names as well: nothing of the old mesh's arrays is reused.
        auto e = std::make_unique<Entry>();
        e->posObject = mesh.posObject;
        e->normalObject = mesh.normalObject;
        e->color = mesh.color;
        e->uv = mesh.uv;
        e->indices = mesh.indices;
        uploadMesh(e->indexed, mesh, false);
        entries_[m] = std::move(e);
        ++uploads_;
    }
}

const MeshArrays& MeshCache::deIndexed(size_t m, const Mesh& mesh) {
    Entry& e = *entries_[m];
    if (!e.deIndexed) {
        e.deIndexed = std::make_unique<MeshArrays>();
        uploadMesh(*e.deIndexed, mesh, true);
    }
    return *e.deIndexed;
}

}  // namespace pl::gl
