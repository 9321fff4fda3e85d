// A helper for scene_gltf_limits_test: loads one glTF file in a fresh process and
// prints what it cost, so the test can hold peak memory to a bound.
//   gltf_load_rss FILE  →  "ok|error baseline_kib peak_kib scene_bytes"
// baseline: VmRSS before the load; peak: VmHWM after it (the process's high-water
// mark, reset first through /proc/self/clear_refs where the kernel allows);
// scene_bytes: what the loaded scene needs (its Mesh records, names, vertex
// attributes at 48 bytes a vertex, and 4 bytes an index).
#include <cstdio>
#include <fstream>
#include <string>

#include "scene/gltf_loader.h"

namespace {

long statusKib(const char* key) {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind(key, 0) == 0) return std::stol(line.substr(std::string(key).size()));
    return -1;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: gltf_load_rss FILE\n");
        return 2;
    }
    std::ofstream("/proc/self/clear_refs") << "5";  // reset VmHWM to VmRSS (Linux ≥ 4.0)
    long baseline = statusKib("VmRSS:");
    pl::Expected<pl::Scene> scene = pl::loadGltf(argv[1]);
    long peak = statusKib("VmHWM:");
    size_t sceneBytes = 0;
    if (scene) {
        for (const pl::Mesh& mesh : scene->meshes)
            sceneBytes += sizeof(pl::Mesh) + mesh.name.size() + mesh.vertexCount() * 48 + mesh.indices.size() * 4;
        for (const std::string& note : scene->notes) sceneBytes += note.size();
    }
    std::printf("%s %ld %ld %zu\n", scene ? "ok" : "error", baseline, peak, sceneBytes);
    if (!scene) std::printf("%s\n", scene.error().message().c_str());
    return 0;
}
