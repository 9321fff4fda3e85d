#include "util/png.h"

#include <cerrno>
#include <cstring>

#include <stb_image_write.h>

namespace pl {

Status writePngBottomUp(const std::string& path, int width, int height, const std::vector<uint8_t>& rgba8) {
    if (rgba8.size() != size_t(width) * height * 4) return Error{path, "image data has the wrong size", ""};
    const size_t stride = size_t(width) * 4;
    std::vector<uint8_t> topDown(rgba8.size());
    for (int y = 0; y < height; ++y)
        std::memcpy(&topDown[size_t(height - 1 - y) * stride], &rgba8[size_t(y) * stride], stride);
    if (!stbi_write_png(path.c_str(), width, height, 4, topDown.data(), int(stride)))
        return Error{path, std::string("could not write the PNG file: ") + std::strerror(errno),
                     "check that the folder exists and is writable"};
    return Status::success();
}

}  // namespace pl
