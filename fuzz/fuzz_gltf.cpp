// Fuzz target: the glTF loader (core/scene/gltf_loader) on one file. Built twice,
// with PIPELENS_FUZZ_TARGET "gltf" (JSON text) and "glb" (the binary container),
// the input's file extension, because the loader picks the parser by it.
// Any input must give a Scene or an Error — never a crash, a hang or a
// sanitizer report.
#include <string>

#include "fuzz_input.h"
#include "scene/gltf_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string path = pl::fuzz::scratchDir(PIPELENS_FUZZ_TARGET) + "/input." PIPELENS_FUZZ_TARGET;
    pl::fuzz::writeInput(path, data, size);
    auto scene = pl::loadGltf(path);
    // The message is what a user would see: build it, as the CLI does.
    if (!scene) (void)scene.error().message().size();
    return 0;
}
