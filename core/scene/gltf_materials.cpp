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
    Expected<glm::vec3> emissive = mapEmissive(*source, materialIndex);
    if (!emissive) return emissive.error();
    material.emissive = *emissive;
    return material;
}

// glTF 2.0 §3.9.2 and KHR_materials_emissive_strength: the emission added to L_o
// is emissiveFactor (each in [0, 1]) · emissiveStrength (≥ 0, default 1). An
// emissiveTexture is not drawn (only baseColorTexture is sampled); the factor
// alone would light the whole surface where the texture lights a part (a lamp's
// bulb), so such a material emits nothing, and a note says so.
Expected<glm::vec3> SceneBuilder::mapEmissive(const tinygltf::Material& source, int materialIndex) {
    const std::string field =
        materialIndex >= 0 ? indexed("materials", size_t(materialIndex)) : std::string("default material");
    glm::vec3 factor(0.0f);
    if (source.emissiveFactor.size() >= 3) {
        for (size_t c = 0; c < 3; ++c) {
            const float x = toStoredFloat(source.emissiveFactor[c]);
            if (!std::isfinite(x))
                return errorAt(field + "." + indexed("emissiveFactor", c),
                               "is " + number(source.emissiveFactor[c]) + ", not a finite 32-bit float",
                               "factors are numbers from 0 to 1");
            if (x < 0.0f || x > 1.0f)
                noteOnce(field + "." + indexed("emissiveFactor", c) + ": " + number(source.emissiveFactor[c]) +
                         " clamped to [0, 1]");
            factor[int(c)] = std::clamp(x, 0.0f, 1.0f);
        }
    }
    float strength = 1.0f;
    auto ext = source.extensions.find("KHR_materials_emissive_strength");
    if (ext != source.extensions.end() && ext->second.IsObject() && ext->second.Has("emissiveStrength")) {
        const tinygltf::Value& v = ext->second.Get("emissiveStrength");
        const std::string strengthField = field + ".extensions.KHR_materials_emissive_strength.emissiveStrength";
        if (!v.IsNumber())
            return errorAt(strengthField, "is not a number", "a number ≥ 0 (1 if absent)");
        strength = toStoredFloat(v.GetNumberAsDouble());
        if (!(std::isfinite(strength) && strength >= 0.0f) || !std::isfinite(strength * factor.r) ||
            !std::isfinite(strength * factor.g) || !std::isfinite(strength * factor.b))
            return errorAt(strengthField, "is " + number(v.GetNumberAsDouble()) + ", not a finite float ≥ 0",
                           "a number ≥ 0 (1 if absent)");
    }
    if (factor == glm::vec3(0.0f)) return factor;
    if (source.emissiveTexture.index >= 0) {
        noteOnce("materials: emissiveTexture is not drawn, so a material with one emits nothing "
                 "(emissiveFactor alone would light the whole surface)");
        return glm::vec3(0.0f);
    }
    noteOnce("materials: emission = emissiveFactor · KHR_materials_emissive_strength, added to L_o");
    return factor * strength;
}

int SceneBuilder::baseColorTexCoord(int materialIndex) const {
    if (materialIndex < 0 || size_t(materialIndex) >= model_.materials.size()) return 0;
    const tinygltf::TextureInfo& info = model_.materials[size_t(materialIndex)].pbrMetallicRoughness.baseColorTexture;
    return info.index >= 0 ? info.texCoord : 0;
}

}  // namespace pl::gltf
