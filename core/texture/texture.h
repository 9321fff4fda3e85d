// A texture as both engines use it: a mip chain of RGBA8 images built once by
// the program (mipmap.h), the sampler state of glTF 2.0 §5.26 (wrap modes and
// filters, as GL's enums), and whether the texels are sRGB-encoded (glTF base
// colour textures are: §3.9.2). The GL engine uploads every level as it is
// (glTexImage2D per level, no glGenerateMipmap), the model samples the same
// bytes (sampler.h), so the two read the same texels.
#pragma once
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace pl {

// One image: width·height texels of 4 bytes (r, g, b, a); row 0 is t = 0 (for a
// glTF image, the file's top row: image_decode.h).
struct TextureImage {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> rgba8;

    const uint8_t* texel(int x, int y) const { return &rgba8[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

// GL's values (glTF uses the same numbers).
enum class TextureWrap : int {
    Repeat = 0x2901,          // GL_REPEAT (glTF's default)
    ClampToEdge = 0x812F,     // GL_CLAMP_TO_EDGE
    MirroredRepeat = 0x8370,  // GL_MIRRORED_REPEAT
};
enum class TextureFilter : int {
    Nearest = 0x2600,
    Linear = 0x2601,
    NearestMipmapNearest = 0x2700,
    LinearMipmapNearest = 0x2701,
    NearestMipmapLinear = 0x2702,
    LinearMipmapLinear = 0x2703,
};
// Header-only, so the trace's JSON (pipelens_base) can name them without linking this library.
inline const char* textureWrapName(TextureWrap wrap) {
    switch (wrap) {
    case TextureWrap::Repeat: return "REPEAT";
    case TextureWrap::ClampToEdge: return "CLAMP_TO_EDGE";
    case TextureWrap::MirroredRepeat: return "MIRRORED_REPEAT";
    }
    return "?";
}
inline const char* textureFilterName(TextureFilter filter) {
    switch (filter) {
    case TextureFilter::Nearest: return "NEAREST";
    case TextureFilter::Linear: return "LINEAR";
    case TextureFilter::NearestMipmapNearest: return "NEAREST_MIPMAP_NEAREST";
    case TextureFilter::LinearMipmapNearest: return "LINEAR_MIPMAP_NEAREST";
    case TextureFilter::NearestMipmapLinear: return "NEAREST_MIPMAP_LINEAR";
    case TextureFilter::LinearMipmapLinear: return "LINEAR_MIPMAP_LINEAR";
    }
    return "?";
}
inline bool isMipmapped(TextureFilter minFilter) {
    return minFilter != TextureFilter::Nearest && minFilter != TextureFilter::Linear;
}

struct SamplerState {
    TextureWrap wrapS = TextureWrap::Repeat;
    TextureWrap wrapT = TextureWrap::Repeat;
    // glTF leaves the filters to the viewer when undefined; ours are trilinear.
    TextureFilter magFilter = TextureFilter::Linear;
    TextureFilter minFilter = TextureFilter::LinearMipmapLinear;
};

// A slot for the sampler's decoded copy of a texture's levels (sampler.h's
// DecodedTexels, made on a frame's first use): a copy of the Texture starts
// with the slot empty, since the copy is usually made to change it.
struct DecodedTexels;
class DecodedTexelsSlot {
public:
    DecodedTexelsSlot() = default;
    DecodedTexelsSlot(const DecodedTexelsSlot&) {}
    DecodedTexelsSlot& operator=(const DecodedTexelsSlot&) {
        const std::lock_guard<std::mutex> lock(mutex);
        decoded.reset();
        return *this;
    }
    std::mutex mutex;
    std::shared_ptr<const DecodedTexels> decoded;
};

struct Texture {
    std::string name;                 // for messages and the trace: "images[2] (brick.png)"
    std::vector<TextureImage> levels;  // level 0 first, down to 1×1 (buildMipChain)
    SamplerState sampler;
    bool srgb = true;  // texels are sRGB-encoded: decoded to linear before filtering (GL_SRGB8_ALPHA8)
    mutable DecodedTexelsSlot decodedSlot;  // decodedTexelsOf's cache (sampler.h)
};

}  // namespace pl
