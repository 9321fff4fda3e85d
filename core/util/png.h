// Writing frames as PNG files (rows flipped: files start at the top, GL at the bottom).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "util/error.h"

namespace pl {
Status writePngBottomUp(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba8);
}  // namespace pl
