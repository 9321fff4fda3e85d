// glTF files made by the tests themselves, so a test states its input in a few
// lines: positions and indices go into buffer 0 (a base64 data URI in a .gltf,
// or the BIN chunk of a .glb), accessors and bufferViews are added to match.
#pragma once
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace pl::testing {

class GltfWriter {
public:
    GltfWriter() {
        root["asset"] = {{"version", "2.0"}};
        root["scenes"] = nlohmann::json::array({{{"nodes", nlohmann::json::array()}}});
        root["scene"] = 0;
        for (const char* name : {"nodes", "meshes", "accessors", "bufferViews"}) root[name] = nlohmann::json::array();
    }

    // A FLOAT VEC3 accessor over new bytes in buffer 0.
    int addPositions(const std::vector<glm::vec3>& positions) {
        int view = addView(positions.data(), positions.size() * sizeof(glm::vec3));
        root["accessors"].push_back({{"bufferView", view}, {"componentType", 5126},
                                     {"count", positions.size()}, {"type", "VEC3"}});
        return int(root["accessors"].size()) - 1;
    }
    // A FLOAT VEC2 accessor (texture coordinates) over new bytes in buffer 0.
    int addVec2(const std::vector<glm::vec2>& values) {
        int view = addView(values.data(), values.size() * sizeof(glm::vec2));
        root["accessors"].push_back({{"bufferView", view}, {"componentType", 5126},
                                     {"count", values.size()}, {"type", "VEC2"}});
        return int(root["accessors"].size()) - 1;
    }
    // Bytes (an image file) as a bufferView of buffer 0.
    int addBytes(const std::string& bytes) { return addView(bytes.data(), bytes.size()); }
    // An UNSIGNED_INT SCALAR accessor over new bytes in buffer 0.
    int addIndices(const std::vector<uint32_t>& indices) {
        int view = addView(indices.data(), indices.size() * sizeof(uint32_t));
        return addIndexAccessor(view, indices.size());
    }
    // Another accessor over an existing index bufferView (instancing of data).
    int addIndexAccessor(int view, size_t count) {
        root["accessors"].push_back({{"bufferView", view}, {"componentType", 5125}, {"count", count},
                                     {"type", "SCALAR"}});
        return int(root["accessors"].size()) - 1;
    }
    int viewOf(int accessor) const { return root["accessors"][size_t(accessor)]["bufferView"].get<int>(); }

    // A mesh of triangle primitives, each (POSITION accessor, indices accessor or −1).
    int addMesh(const std::vector<std::pair<int, int>>& primitives, const std::string& name = "") {
        nlohmann::json mesh = {{"primitives", nlohmann::json::array()}};
        for (auto [position, indices] : primitives) {
            nlohmann::json p = {{"attributes", {{"POSITION", position}}}};
            if (indices >= 0) p["indices"] = indices;
            mesh["primitives"].push_back(p);
        }
        if (!name.empty()) mesh["name"] = name;
        root["meshes"].push_back(mesh);
        return int(root["meshes"].size()) - 1;
    }
    // A node (its JSON as given); a root of scene 0 unless `root` is false.
    int addNode(const nlohmann::json& node, bool isRoot = true) {
        root["nodes"].push_back(node);
        int index = int(root["nodes"].size()) - 1;
        if (isRoot) root["scenes"][0]["nodes"].push_back(index);
        return index;
    }

    // The file as .gltf text, buffer 0 embedded as base64.
    std::string gltfText() const {
        nlohmann::json out = root;
        out["buffers"] = nlohmann::json::array(
            {{{"byteLength", bin.size()}, {"uri", "data:application/octet-stream;base64," + base64(bin)}}});
        return out.dump();
    }
    // The file as .glb: header, JSON chunk, BIN chunk (glTF 2.0 §4.4).
    std::string glb() const {
        nlohmann::json out = root;
        out["buffers"] = nlohmann::json::array({{{"byteLength", bin.size()}}});
        std::string json = out.dump();
        while (json.size() % 4) json += ' ';
        std::string data = bin;
        while (data.size() % 4) data += '\0';
        std::string file;
        auto u32 = [&](uint32_t v) { file.append(reinterpret_cast<const char*>(&v), 4); };
        file += "glTF";
        u32(2);
        u32(uint32_t(12 + 8 + json.size() + 8 + data.size()));
        u32(uint32_t(json.size()));
        u32(0x4E4F534A);
        file += json;
        u32(uint32_t(data.size()));
        u32(0x004E4942);
        file += data;
        return file;
    }
    static void write(const std::string& path, const std::string& bytes) {
        std::ofstream(path, std::ios::binary) << bytes;
    }

    nlohmann::json root;
    std::string bin;

    static std::string base64(const std::string& in);

private:
    int addView(const void* data, size_t bytes) {
        while (bin.size() % 4) bin += '\0';
        size_t offset = bin.size();
        bin.append(static_cast<const char*>(data), bytes);
        root["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
        return int(root["bufferViews"].size()) - 1;
    }
};

inline std::string GltfWriter::base64(const std::string& in) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16 | uint32_t(uint8_t(in[i + 1])) << 8 | uint8_t(in[i + 2]);
        for (int s = 18; s >= 0; s -= 6) out += table[(v >> s) & 63];
    }
    if (i < in.size()) {
        uint32_t v = uint32_t(uint8_t(in[i])) << 16 | (i + 1 < in.size() ? uint32_t(uint8_t(in[i + 1])) << 8 : 0);
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += i + 1 < in.size() ? table[(v >> 6) & 63] : '=';
        out += '=';
    }
    return out;
}

// A 4 × 4 grid of quads facing +z (25 vertices, 32 triangles) with three bad
// vertices at grid corners: (0,0) NaN, (4,0) +Inf, (4,4) 3e38. Each corner is in
// one quad; a quad's diagonal runs from its (x, y) corner to (x+1, y+1), so both
// of its triangles use (0,0) and (4,4), and one uses (4,0): 2 + 1 + 2 = 5.
inline GltfWriter gridWithBadCorners() {
    GltfWriter gltf;
    std::vector<glm::vec3> positions;
    for (int y = 0; y <= 4; ++y)
        for (int x = 0; x <= 4; ++x) positions.push_back({float(x), float(y), 0.0f});
    positions[0].x = std::numeric_limits<float>::quiet_NaN();
    positions[4].y = std::numeric_limits<float>::infinity();
    positions[24].z = 3e38f;
    std::vector<uint32_t> indices;
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 4; ++x) {
            uint32_t a = y * 5 + x, b = a + 1, c = a + 6, d = a + 5;
            indices.insert(indices.end(), {a, b, c, a, c, d});
        }
    int position = gltf.addPositions(positions);
    int index = gltf.addIndices(indices);
    gltf.addNode({{"mesh", gltf.addMesh({{position, index}})}});
    return gltf;
}

}  // namespace pl::testing
