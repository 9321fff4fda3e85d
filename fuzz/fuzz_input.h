// Shared by the fuzz targets: the loaders read files by path, so each input is
// written to a scratch folder first (one per process, made once, removed at exit).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace pl::fuzz {

// A fresh folder under $TMPDIR (or /tmp), e.g. /tmp/pipelens-fuzz-gltf-XXXXXX.
const std::string& scratchDir(const char* target);

// Writes exactly `size` bytes to `path` (replacing it). Aborts if that fails:
// a fuzzer that cannot write its input would test nothing.
void writeInput(const std::string& path, const uint8_t* data, size_t size);

}  // namespace pl::fuzz

// libFuzzer's entry point, defined once per target; the replay program calls it
// the same way libFuzzer does.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);
