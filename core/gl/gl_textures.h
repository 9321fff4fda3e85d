// Internal to core/gl: the scene's textures as GL textures, uploaded once and
// kept while scenes use them. Every level of the program's mip chain is given
// with its own glTexImage2D (no glGenerateMipmap), so GL samples exactly the
// texels the model samples (core/texture).
#pragma once
#include <memory>
#include <vector>

#include <glad/gl.h>

#include "scene/scene.h"

namespace pl::gl {

class TextureCache {
public:
    TextureCache() = default;
    ~TextureCache();
    TextureCache(const TextureCache&) = delete;
    TextureCache& operator=(const TextureCache&) = delete;

    // The scene's textures uploaded (those already uploaded are reused); the
    // ones no longer in the scene are deleted.
    void useScene(const Scene& scene);
    // Binds the mesh's base colour texture to unit 0 and sets the uniform that
    // says whether there is one.
    void bindForMesh(const Scene& scene, const Mesh& mesh, GLint hasTextureLocation) const;

private:
    GLuint find(const Texture* texture) const;
    struct Entry {
        std::shared_ptr<const Texture> texture;  // kept alive while uploaded: its address is the key
        GLuint id = 0;
    };
    std::vector<Entry> entries_;
};

}  // namespace pl::gl
