#include "util/png.h"

#include <cstring>
#include <string>

#include <stb_image_write.h>

#include "util/write_file.h"

namespace pl {

Status writePngBottomUp(const std::string& path, int width, int height, const uint8_t* rgba8, size_t size) {
    if (size != size_t(width) * height * 4) return Error{path, "image data has the wrong size", ""};
    const size_t stride = size_t(width) * 4;
    std::vector<uint8_t> topDown(size);
    for (int y = 0; y < height; ++y)
        std::memcpy(&topDown[size_t(height - 1 - y) * stride], &rgba8[size_t(y) * stride], stride);
    // Encoded in memory, then written through the checked writer: stbi_write_png
    // itself ignores fwrite's and fclose's results (a full disk "succeeds").
    std::string png;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), size_t(size));
    };
    if (!stbi_write_png_to_func(append, &png, width, height, 4, topDown.data(), int(stride)))
        return Error{path, "could not encode the PNG image", ""};
    return writeWholeFile(path, png);
}

}  // namespace pl
