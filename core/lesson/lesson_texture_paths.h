// The lesson parameter paths of the texture's sampler (lessons/README.md):
//   texture.minFilter   NEAREST | LINEAR | NEAREST_MIPMAP_NEAREST | LINEAR_MIPMAP_NEAREST |
//                       NEAREST_MIPMAP_LINEAR | LINEAR_MIPMAP_LINEAR   (GL 4.6 §8.14.2, Table 8.21)
//   texture.magFilter   NEAREST | LINEAR                               (§8.14.4)
//   texture.wrapS|wrapT REPEAT | CLAMP_TO_EDGE | MIRRORED_REPEAT       (§8.14.2, Table 8.20)
//   texture.mipmaps     on | off: the whole chain, or level 0 alone (GL_TEXTURE_MAX_LEVEL 0:
//                       a mipmapped filter then reads level 0 at every λ, §8.14.3)
// Each sets every texture of the scene (a lesson has one). The names are GL's
// enums, as the trace and the inspector print them. Internal to core/lesson.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/scene.h"
#include "util/error.h"

namespace pl {

// The choices of texture.<field>, or nullptr when the field is not a sampler path.
const std::vector<std::string>* textureFieldChoices(const std::string& field);

// Check (apply = false) or set (apply = true) texture.<field> = choice on every
// texture of the scene; an Error naming `path` when the scene has none.
Status setTextureField(Scene& scene, const std::string& field, const std::string& choice, const std::string& path,
                       bool apply);

// texture.<field> of the scene's first texture; null when it has none.
nlohmann::json textureFieldValue(const Scene& scene, const std::string& field);

}  // namespace pl
