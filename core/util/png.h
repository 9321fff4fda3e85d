// Writing frames as PNG files (rows flipped: files start at the top, GL at the bottom).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "util/error.h"

namespace pl {
// rgba8 holds `size` bytes, width · height · 4 of them (else an error).
Status writePngBottomUp(const std::string& path, int width, int height, const uint8_t* rgba8, size_t size);
// Any vector of bytes: std::vector or a Frame's PixelBuffer (trace.h).
template <class Allocator>
Status writePngBottomUp(const std::string& path, int width, int height, const std::vector<uint8_t, Allocator>& rgba8) {
    return writePngBottomUp(path, width, height, rgba8.data(), rgba8.size());
}
}  // namespace pl
