#include "texture/image_decode.h"

#include <climits>
#include <cstring>

#include <stb_image.h>

namespace pl {

Expected<TextureImage> decodeImage(const uint8_t* bytes, size_t size, const std::string& name) {
    if (size == 0) return Error{name, "is empty", "give a PNG or JPEG image"};
    if (size > size_t(INT_MAX)) return Error{name, "is larger than 2 GiB", "use a smaller image"};
    int width = 0, height = 0, channels = 0;
    // The header alone: the limits are checked before a texel is decoded.
    if (!stbi_info_from_memory(bytes, int(size), &width, &height, &channels))
        return Error{name, std::string("is not an image stb_image can read (") + stbi_failure_reason() + ")",
                     "give a PNG or JPEG image"};
    if (width <= 0 || height <= 0) return Error{name, "has no texels", "give a PNG or JPEG image"};
    if (width > kMaxTextureSide || height > kMaxTextureSide ||
        size_t(width) * size_t(height) > kMaxTextureTexels)
        return Error{name,
                     "is " + std::to_string(width) + "×" + std::to_string(height) + " texels, over the limit of " +
                         std::to_string(kMaxTextureSide) + " on a side and " + std::to_string(kMaxTextureTexels) +
                         " texels",
                     "scale the image down"};
    int w = 0, h = 0, n = 0;
    stbi_uc* texels = stbi_load_from_memory(bytes, int(size), &w, &h, &n, 4);
    if (!texels)
        return Error{name, std::string("could not be decoded (") + stbi_failure_reason() + ")",
                     "give a PNG or JPEG image"};
    TextureImage image;
    image.width = w;
    image.height = h;
    image.rgba8.assign(texels, texels + size_t(w) * size_t(h) * 4);
    stbi_image_free(texels);
    return image;
}

}  // namespace pl
