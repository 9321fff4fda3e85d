// Pass 2 and 3 of the glTF loader for textures (glTF 2.0 §5.26–5.29): images
// decoded as tinygltf reads them (through the folder fence, like buffers), and
// each texture the materials use built once: its image's mip chain and its
// sampler. An image that cannot be drawn is not an error: the material is drawn
// without it, with a note naming the image and why.
#include "scene/gltf_internal.h"
#include "texture/image_decode.h"
#include "texture/mipmap.h"
#include "util/safe_text.h"

namespace pl::gltf {

namespace {

std::string imageName(const tinygltf::Image& image, int index) {
    std::string name = indexed("images", size_t(index));
    if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0) name += " (" + image.uri.substr(0, 128) + ")";
    else if (!image.name.empty()) name += " (" + image.name.substr(0, 128) + ")";
    return name;
}

}  // namespace

bool decodeGltfImage(tinygltf::Image* image, const int imageIndex, std::string*, std::string*, int, int,
                     const unsigned char* bytes, int size, void* user) {
    DecodedImages& store = *static_cast<DecodedImages*>(user);
    if (imageIndex < 0) return true;
    if (size_t(imageIndex) >= store.images.size()) store.images.resize(size_t(imageIndex) + 1);
    DecodedImages::Entry& entry = store.images[size_t(imageIndex)];
    const std::string name = imageName(*image, imageIndex);
    if (store.totalTexels >= kMaxTotalTexels) {
        entry.failure = name + ": not decoded, the file's images already hold " + std::to_string(kMaxTotalTexels) +
                        " texels (the limit)";
        return true;
    }
    Expected<TextureImage> decoded = decodeImage(bytes, size < 0 ? 0 : size_t(size), name);
    if (!decoded) {
        entry.failure = decoded.error().where + " " + decoded.error().what;
        return true;
    }
    const size_t texels = size_t(decoded->width) * size_t(decoded->height);
    if (store.totalTexels + texels > kMaxTotalTexels) {
        entry.failure = name + ": not decoded, with it the file's images would hold more than " +
                        std::to_string(kMaxTotalTexels) + " texels (the limit)";
        return true;
    }
    store.totalTexels += texels;
    entry.decoded = true;
    entry.image = std::move(*decoded);
    return true;
}

namespace {

// glTF's sampler values are GL's enums (§5.26); anything else is refused.
bool wrapFrom(int value, TextureWrap& wrap) {
    switch (value) {
    case 10497: wrap = TextureWrap::Repeat; return true;
    case 33071: wrap = TextureWrap::ClampToEdge; return true;
    case 33648: wrap = TextureWrap::MirroredRepeat; return true;
    }
    return false;
}
bool filterFrom(int value, TextureFilter& filter, bool magnification) {
    switch (value) {
    case 9728: filter = TextureFilter::Nearest; return true;
    case 9729: filter = TextureFilter::Linear; return true;
    }
    if (magnification) return false;
    switch (value) {
    case 9984: filter = TextureFilter::NearestMipmapNearest; return true;
    case 9985: filter = TextureFilter::LinearMipmapNearest; return true;
    case 9986: filter = TextureFilter::NearestMipmapLinear; return true;
    case 9987: filter = TextureFilter::LinearMipmapLinear; return true;
    }
    return false;
}

}  // namespace

Expected<int> SceneBuilder::sceneTexture(int textureIndex, const std::string& referrer) {
    if (textureIndex < 0 || size_t(textureIndex) >= model_.textures.size())
        return errorAt(referrer + ".index",
                       "texture " + std::to_string(textureIndex) + " does not exist (the file has " +
                           std::to_string(model_.textures.size()) + " textures)");
    if (sceneTextureOf_.empty()) sceneTextureOf_.assign(model_.textures.size(), -2);
    int& built = sceneTextureOf_[size_t(textureIndex)];
    if (built != -2) return built;
    built = -1;
    const std::string field = indexed("textures", size_t(textureIndex));
    const tinygltf::Texture& source = model_.textures[size_t(textureIndex)];
    if (source.source < 0) {
        noteOnce(field + ": no source image (an extension's image format?); drawn without it");
        return built;
    }
    if (size_t(source.source) >= model_.images.size())
        return errorAt(field + ".source", "image " + std::to_string(source.source) + " does not exist (the file has " +
                                              std::to_string(model_.images.size()) + " images)");
    const size_t imageIndex = size_t(source.source);
    const std::string name = imageName(model_.images[imageIndex], int(imageIndex));
    if (imageIndex >= images_.images.size() || !images_.images[imageIndex].decoded) {
        std::string why = imageIndex < images_.images.size() && !images_.images[imageIndex].failure.empty()
                              ? images_.images[imageIndex].failure
                              : name + ": not read (a missing file, or a URI outside the glTF file's folder)";
        noteOnce(field + ": " + why + "; drawn without the texture");
        return built;
    }

    auto texture = std::make_shared<Texture>();
    texture->name = name;
    texture->srgb = true;  // base colour textures are sRGB-encoded (glTF §3.9.2)
    if (source.sampler >= 0) {
        if (size_t(source.sampler) >= model_.samplers.size())
            return errorAt(field + ".sampler", "sampler " + std::to_string(source.sampler) +
                                                   " does not exist (the file has " +
                                                   std::to_string(model_.samplers.size()) + " samplers)");
        const tinygltf::Sampler& sampler = model_.samplers[size_t(source.sampler)];
        const std::string samplerField = indexed("samplers", size_t(source.sampler));
        SamplerState& state = texture->sampler;
        if (!wrapFrom(sampler.wrapS, state.wrapS))
            return errorAt(samplerField + ".wrapS", "is " + std::to_string(sampler.wrapS),
                           "use 10497 (REPEAT), 33071 (CLAMP_TO_EDGE) or 33648 (MIRRORED_REPEAT)");
        if (!wrapFrom(sampler.wrapT, state.wrapT))
            return errorAt(samplerField + ".wrapT", "is " + std::to_string(sampler.wrapT),
                           "use 10497 (REPEAT), 33071 (CLAMP_TO_EDGE) or 33648 (MIRRORED_REPEAT)");
        // −1: undefined, the viewer's choice (ours: LINEAR, LINEAR_MIPMAP_LINEAR).
        if (sampler.magFilter != -1 && !filterFrom(sampler.magFilter, state.magFilter, true))
            return errorAt(samplerField + ".magFilter", "is " + std::to_string(sampler.magFilter),
                           "use 9728 (NEAREST) or 9729 (LINEAR)");
        if (sampler.minFilter != -1 && !filterFrom(sampler.minFilter, state.minFilter, false))
            return errorAt(samplerField + ".minFilter", "is " + std::to_string(sampler.minFilter),
                           "use 9728, 9729 or 9984–9987 (the mipmapped filters)");
    }
    texture->levels = buildMipChain(images_.images[imageIndex].image, texture->srgb);
    built = int(scene_.textures.size());
    scene_.textures.push_back(std::move(texture));
    return built;
}

}  // namespace pl::gltf
