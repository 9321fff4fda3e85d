// Pass 3 of the glTF loader, its lowest layer: accessors (glTF 2.0 §3.6), read
// only after every byte range they name is checked to lie inside its bufferView
// and buffer, with sparse substitution (§3.6.2.3) applied, which tinygltf 2.7
// parses but does not apply.
#include <algorithm>
#include <cstring>

#include "scene/gltf_internal.h"

namespace pl::gltf {

namespace {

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

}  // namespace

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
float AccessorData::value(size_t i, int c) const {
    double r = raw[i * size_t(components) + size_t(c)];
    return componentType == TINYGLTF_COMPONENT_TYPE_FLOAT ? float(r) : normalizedComponent(r, componentType);
}

Expected<const unsigned char*> SceneBuilder::bufferViewBytes(int viewIndex, const std::string& referrer,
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

Expected<AccessorData> SceneBuilder::readAccessor(int index, const std::string& usedAs,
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
Status SceneBuilder::applySparse(size_t index, const tinygltf::Accessor& accessor, AccessorData& data) const {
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

}  // namespace pl::gltf
