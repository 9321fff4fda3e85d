// Pass 3 of the glTF loader: materials (pbrMetallicRoughness factors onto the
// notes' Blinn-Phong material, and the base colour texture: gltf_textures.cpp).
#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "scene/gltf_internal.h"

namespace pl::gltf {

// pbrMetallicRoughness onto the notes' material (DESIGN.md):
//   C_d = baseColorFactor.rgb — the diffuse colour. A metal's diffuse is really
//         ~0, but with point lights only and no environment, a black metal reads
//         as a bug to a learner, so metallic does not darken C_d.
//   C_s = F0 · (1 − roughness), F0 = mix(0.04, base, metallic) — the reflectance
//         at normal incidence (0.04 for dielectrics); a fully rough surface gets
//         no highlight, since the notes' unnormalised lobe that wide would only
//         brighten the whole surface.
//   α   = (2/r⁴ − 2)/4, r = roughness clamped to ≥ 0.05 — the usual match of a
//         Blinn-Phong exponent n = 2/r⁴ − 2 to a GGX roughness r, divided by 4
//         because our Blinn-Phong raises to 4α; clamped to 1..128.
//   ρ   = 1.
Expected<Material> SceneBuilder::mapMaterial(int materialIndex, const std::string& referrer) {
    // No material: the spec's default, base colour 1, metallic 1, roughness 1.
    tinygltf::Material fallback;
    const tinygltf::Material* source = &fallback;
    if (materialIndex >= 0) {
        if (size_t(materialIndex) >= model_.materials.size())
            return errorAt(referrer, "material " + std::to_string(materialIndex) + " does not exist (the file has " +
                                         std::to_string(model_.materials.size()) + " materials)");
        source = &model_.materials[size_t(materialIndex)];
    }
    const tinygltf::PbrMetallicRoughness& pbr = source->pbrMetallicRoughness;
    // Each factor checked as the float it becomes (glTF 2.0 §5.22: all in [0, 1]);
    // std::clamp would pass a NaN through, and 1e39 is Inf as a float.
    const std::string field = materialIndex >= 0 ? indexed("materials", size_t(materialIndex)) + ".pbrMetallicRoughness"
                                                 : std::string("default material");
    auto unitFloat = [&](double value, const std::string& name) -> Status {
        float x = toStoredFloat(value);
        if (!std::isfinite(x))
            return errorAt(field + "." + name, "is " + number(value) + ", not a finite 32-bit float",
                           "factors are numbers from 0 to 1");
        if (x < 0.0f || x > 1.0f) noteOnce(field + "." + name + ": " + number(value) + " clamped to [0, 1]");
        return Status::success();
    };
    glm::vec3 base(1.0f);
    if (pbr.baseColorFactor.size() >= 3) {
        for (size_t c = 0; c < 3; ++c)
            if (Status s = unitFloat(pbr.baseColorFactor[c], indexed("baseColorFactor", c)); !s) return *s.error;
        base = glm::clamp(glm::vec3(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2]), 0.0f, 1.0f);
    }
    if (Status s = unitFloat(pbr.metallicFactor, "metallicFactor"); !s) return *s.error;
    if (Status s = unitFloat(pbr.roughnessFactor, "roughnessFactor"); !s) return *s.error;
    float metallic = std::clamp(float(pbr.metallicFactor), 0.0f, 1.0f);
    float roughness = std::clamp(float(pbr.roughnessFactor), 0.0f, 1.0f);

    Material material;
    material.Cd = base;
    glm::vec3 f0 = glm::mix(glm::vec3(0.04f), base, metallic);
    material.Cs = f0 * (1.0f - roughness);
    float r = std::max(roughness, 0.05f);
    material.alpha = std::clamp((2.0f / (r * r * r * r) - 2.0f) / 4.0f, 1.0f, 128.0f);
    material.rho = 1.0f;

    // glTF 2.0 §3.9.4 (alpha coverage) and §3.9.5 (double sided).
    if (pbr.baseColorFactor.size() >= 4) {
        if (Status s = unitFloat(pbr.baseColorFactor[3], indexed("baseColorFactor", 3)); !s) return *s.error;
        material.baseAlpha = std::clamp(float(pbr.baseColorFactor[3]), 0.0f, 1.0f);
    }
    const std::string materialField = materialIndex >= 0 ? indexed("materials", size_t(materialIndex)) : field;
    if (source->alphaMode == "MASK") {
        material.alphaMode = Material::AlphaMode::Mask;
        const float cutoff = toStoredFloat(source->alphaCutoff);
        if (!std::isfinite(cutoff) || cutoff < 0.0f)
            return errorAt(materialField + ".alphaCutoff", "is " + number(source->alphaCutoff) + ", not a finite number ≥ 0",
                           "alphaCutoff is an alpha value, 0.5 by default");
        material.alphaCutoff = cutoff;
        noteOnce("materials: alphaMode MASK: a fragment whose alpha < alphaCutoff is discarded before the depth test");
    } else if (source->alphaMode == "BLEND") {
        material.alphaMode = Material::AlphaMode::Blend;
        noteOnce("materials: alphaMode BLEND: blended (src alpha, 1 − src alpha) in the output stage, drawn after "
                 "the opaque meshes in file order; not sorted by depth");
    } else if (source->alphaMode != "OPAQUE" && !source->alphaMode.empty()) {
        return errorAt(materialField + ".alphaMode", "is \"" + source->alphaMode + "\"",
                       "alphaMode is OPAQUE, MASK or BLEND");
    }
    material.doubleSided = source->doubleSided;

    noteOnce("materials: C_d = baseColorFactor, C_s = mix(0.04, base, metallic)·(1 − roughness), "
             "α from roughness (n = 2/r⁴ − 2 = 4α)");
    if (pbr.baseColorTexture.index >= 0) {
        Expected<int> texture = sceneTexture(pbr.baseColorTexture.index, field + ".baseColorTexture");
        if (!texture) return texture.error();
        material.baseColorTexture = *texture;
        if (*texture >= 0) noteOnce("materials: C_d = baseColorFactor · baseColorTexture (sRGB) · COLOR_0");
    }
    if (source->normalTexture.index >= 0 || source->emissiveTexture.index >= 0 ||
        source->occlusionTexture.index >= 0 || pbr.metallicRoughnessTexture.index >= 0)
        noteOnce("materials: only baseColorTexture is drawn (normal, emissive, occlusion and "
                 "metallic-roughness textures are ignored)");
    return material;
}

int SceneBuilder::baseColorTexCoord(int materialIndex) const {
    if (materialIndex < 0 || size_t(materialIndex) >= model_.materials.size()) return 0;
    const tinygltf::TextureInfo& info = model_.materials[size_t(materialIndex)].pbrMetallicRoughness.baseColorTexture;
    return info.index >= 0 ? info.texCoord : 0;
}

}  // namespace pl::gltf
