// Images from glTF files decoded with stb_image (PNG and JPEG), with limits
// checked on the header alone (stbi_info) before any texel is decoded.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "texture/texture.h"
#include "util/error.h"

namespace pl {

// 8192 on a side (GL_MAX_TEXTURE_SIZE of llvmpipe is 16384), 16 M texels (64 MiB
// of RGBA8) for one image.
constexpr int kMaxTextureSide = 8192;
constexpr size_t kMaxTextureTexels = size_t(1) << 24;

// Decodes `bytes` (a PNG or JPEG file's contents) to RGBA8 in the file's row
// order, not flipped: glTF's uv (0, 0) is the image's top-left corner (§3.7.2.1)
// and GL's t = 0 is the first row given to glTexImage2D, so the file's first
// row is row 0 of both. `name` names the image in errors.
Expected<TextureImage> decodeImage(const uint8_t* bytes, size_t size, const std::string& name);

}  // namespace pl
