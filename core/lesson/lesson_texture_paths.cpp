// texture.* parameter paths: the sampler state of the scene's textures, by GL's
// names. A Texture is shared and immutable once made (Scene::textures), so a
// change makes a new one: the GL engine's texture cache, keyed by the Texture,
// then uploads it with the new state, and the frame before keeps its own.
#include "lesson/lesson_texture_paths.h"

#include <algorithm>
#include <memory>

#include "texture/mipmap.h"

namespace pl {

namespace {

const TextureFilter kMinFilters[] = {TextureFilter::Nearest,
                                     TextureFilter::Linear,
                                     TextureFilter::NearestMipmapNearest,
                                     TextureFilter::LinearMipmapNearest,
                                     TextureFilter::NearestMipmapLinear,
                                     TextureFilter::LinearMipmapLinear};
const TextureFilter kMagFilters[] = {TextureFilter::Nearest, TextureFilter::Linear};
const TextureWrap kWraps[] = {TextureWrap::Repeat, TextureWrap::ClampToEdge, TextureWrap::MirroredRepeat};

template <class Enum, size_t N, class NameOf>
std::vector<std::string> namesOf(const Enum (&values)[N], NameOf nameOf) {
    std::vector<std::string> out;
    for (Enum v : values) out.push_back(nameOf(v));
    return out;
}

template <class Enum, size_t N, class NameOf>
Enum valueNamed(const Enum (&values)[N], NameOf nameOf, const std::string& name) {
    for (Enum v : values)
        if (name == nameOf(v)) return v;
    return values[0];  // not reached: the choice was checked against namesOf
}

// The chain has every level down to 1×1 (buildMipChain), or level 0 alone.
bool hasMipmaps(const Texture& t) {
    if (t.levels.empty()) return false;
    return t.levels.size() > 1 || (t.levels[0].width == 1 && t.levels[0].height == 1);
}

}  // namespace

const std::vector<std::string>* textureFieldChoices(const std::string& field) {
    static const std::vector<std::string> minFilters = namesOf(kMinFilters, textureFilterName);
    static const std::vector<std::string> magFilters = namesOf(kMagFilters, textureFilterName);
    static const std::vector<std::string> wraps = namesOf(kWraps, textureWrapName);
    static const std::vector<std::string> onOff = {"on", "off"};
    if (field == "minFilter") return &minFilters;
    if (field == "magFilter") return &magFilters;
    if (field == "wrapS" || field == "wrapT") return &wraps;
    if (field == "mipmaps") return &onOff;
    return nullptr;
}

Status setTextureField(Scene& scene, const std::string& field, const std::string& choice, const std::string& path,
                       bool apply) {
    if (scene.textures.empty() || !scene.textures[0])
        return Error{path, "the scene has no texture",
                     "texture.* paths need a textured scene: textured-plane, a glTF file with a base colour "
                     "texture, or a procedural scene with \"texture\": \"checker\""};
    if (!apply) return {};
    for (std::shared_ptr<const Texture>& shared : scene.textures) {
        if (!shared) continue;
        auto t = std::make_shared<Texture>(*shared);
        if (field == "minFilter") t->sampler.minFilter = valueNamed(kMinFilters, textureFilterName, choice);
        else if (field == "magFilter") t->sampler.magFilter = valueNamed(kMagFilters, textureFilterName, choice);
        else if (field == "wrapS") t->sampler.wrapS = valueNamed(kWraps, textureWrapName, choice);
        else if (field == "wrapT") t->sampler.wrapT = valueNamed(kWraps, textureWrapName, choice);
        else if (choice == "off") t->levels.resize(std::min<size_t>(t->levels.size(), 1));
        else if (!hasMipmaps(*t) && !t->levels.empty())
            t->levels = buildMipChain(t->levels[0], t->srgb);  // the same chain the loader built
        shared = std::move(t);
    }
    return {};
}

nlohmann::json textureFieldValue(const Scene& scene, const std::string& field) {
    if (scene.textures.empty() || !scene.textures[0]) return nullptr;
    const Texture& t = *scene.textures[0];
    if (field == "minFilter") return textureFilterName(t.sampler.minFilter);
    if (field == "magFilter") return textureFilterName(t.sampler.magFilter);
    if (field == "wrapS") return textureWrapName(t.sampler.wrapS);
    if (field == "wrapT") return textureWrapName(t.sampler.wrapT);
    return hasMipmaps(t) ? "on" : "off";
}

}  // namespace pl
