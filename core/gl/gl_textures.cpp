#include "gl/gl_textures.h"

#include <algorithm>

namespace pl::gl {

namespace {

GLuint upload(const Texture& texture) {
    GLuint id = 0;
    glGenTextures(1, &id);
    glBindTexture(GL_TEXTURE_2D, id);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    // GL_SRGB8_ALPHA8: rgb decoded to linear before filtering (GL 4.6 §8.24).
    const GLint format = texture.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8;
    for (size_t level = 0; level < texture.levels.size(); ++level) {
        const TextureImage& image = texture.levels[level];
        glTexImage2D(GL_TEXTURE_2D, GLint(level), format, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     image.rgba8.data());
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(texture.levels.size()) - 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(texture.sampler.wrapS));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(texture.sampler.wrapT));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GLint(texture.sampler.magFilter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLint(texture.sampler.minFilter));
    glBindTexture(GL_TEXTURE_2D, 0);
    return id;
}

}  // namespace

TextureCache::~TextureCache() {
    for (Entry& e : entries_) glDeleteTextures(1, &e.id);
}

void TextureCache::useScene(const Scene& scene) {
    std::vector<Entry> kept;
    for (const std::shared_ptr<const Texture>& texture : scene.textures) {
        if (!texture || texture->levels.empty()) continue;
        auto it = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.texture == texture; });
        if (it != entries_.end()) {
            kept.push_back(std::move(*it));
            entries_.erase(it);
        } else {
            kept.push_back({texture, upload(*texture)});
        }
    }
    for (Entry& e : entries_) glDeleteTextures(1, &e.id);
    entries_ = std::move(kept);
}

GLuint TextureCache::find(const Texture* texture) const {
    for (const Entry& e : entries_)
        if (e.texture.get() == texture) return e.id;
    return 0;
}

void TextureCache::bindForMesh(const Scene& scene, const Mesh& mesh, GLint hasTextureLocation) const {
    const int index = mesh.material.baseColorTexture;
    GLuint id = 0;
    if (index >= 0 && size_t(index) < scene.textures.size()) id = find(scene.textures[size_t(index)].get());
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, id);
    glUniform1i(hasTextureLocation, id != 0 ? 1 : 0);
}

}  // namespace pl::gl
