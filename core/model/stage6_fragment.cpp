#include "model/stage6_fragment.h"

#include "model/shading.h"

namespace pl {

namespace {

// One varying's components, at offset kVaryingOffset[v].
template <class F>
Vec3<F> varying3(const std::array<F, kVaryingFloats>& in, Varying v) {
    const int k = kVaryingOffset[int(v)];
    return {in[k], in[k + 1], in[k + 2]};
}

// lit.frag's main() up to the emission, for one fragment (F = float) or eight (F = FloatLanes).
template <class F>
Vec3<F> fragmentRadiance(const std::array<F, kVaryingFloats>& in, const FrameUniforms& frame, const Material& material,
                     const RenderSettings& settings, ShadingRecord* record, LightTermRecord* lights,
                     MaskOf<F> wanted, const Vec3<F>* baseColorSample, bool frontFacing) {
    if (settings.shadingRate == ShadingRate::PerVertex) return varying3(in, Varying::ShadedColor);
    Vec3<F> posWorld = varying3(in, Varying::PosWorld);
    // vec3 normal = doubleSided && !gl_FrontFacing ? -normalWorld : normalWorld;
    Vec3<F> normalWorld = varying3(in, Varying::NormalWorld);
    if (material.doubleSided && !frontFacing) normalWorld = -normalWorld;
    Vec3<F> color = varying3(in, Varying::Color);  // .rgb
    const int uv = kVaryingOffset[int(Varying::Uv)];

    // n, v and C_d at X, as lit.frag computes them.
    Vec3<F> v0 = splat3<F>(frame.eyeWorld) - posWorld;
    Vec3<F> n = shading::safeNormalize(normalWorld, shading::safeNormalize(v0, splat3<F>(glm::vec3(0.0f, 0.0f, 1.0f))));
    Vec3<F> v = shading::safeNormalize(v0, n);
    Vec3<F> albedo = shading::albedoAt(material, in[uv], in[uv + 1], color);
    // if (hasBaseColorTexture) albedo *= texture(baseColorTexture, uv).rgb;
    if (baseColorSample) albedo = {albedo.x * baseColorSample->x, albedo.y * baseColorSample->y,
                                   albedo.z * baseColorSample->z};
    Vec3<F> radiance = shading::shadePoint(frame, material, posWorld, n, v, albedo, lights, wanted);
    if constexpr (!isLanes<F>) {
        if (record) {
            auto g = [](Vec3<float> a) { return glm::vec3(a.x, a.y, a.z); };
            record->positionWorld = g(posWorld);
            record->normal = g(n);
            record->view = g(v);
            record->albedo = g(albedo);
            record->ambient = frame.ambient;
            record->lightCount = uint32_t(frame.lightCount);
        }
    }
    return radiance;
}

// The end of lit.frag's main(): radiance += emissive; fragColor.rgb = radiance · exposure.
template <class F>
Vec3<F> fragmentMain(const std::array<F, kVaryingFloats>& in, const FrameUniforms& frame, const Material& material,
                     const RenderSettings& settings, ShadingRecord* record, LightTermRecord* lights,
                     MaskOf<F> wanted, const Vec3<F>* baseColorSample, bool frontFacing) {
    Vec3<F> radiance =
        fragmentRadiance(in, frame, material, settings, record, lights, wanted, baseColorSample, frontFacing);
    radiance = radiance + splat3<F>(material.emissive);
    if constexpr (!isLanes<F>) {
        if (record) {
            record->emissive = material.emissive;
            record->exposure = frame.exposure;
        }
    }
    return radiance * splat<F>(frame.exposure);
}

}  // namespace

template <class F>
F fragmentAlpha(const Material& material, F colorAlpha, const F* baseColorAlpha) {
    F a = material.baseAlpha * colorAlpha;
    if (baseColorAlpha) a = a * *baseColorAlpha;
    return a;
}
template float fragmentAlpha<float>(const Material&, float, const float*);
template FloatLanes fragmentAlpha<FloatLanes>(const Material&, FloatLanes, const FloatLanes*);

glm::vec4 runFragmentShader(const VaryingValues& in, const FrameUniforms& frame, const Material& material,
                            const RenderSettings& settings, ShadingRecord* record, LightTermRecord* lights,
                            const glm::vec3* baseColorSample, bool frontFacing, float baseColorAlpha) {
    Vec3<float> sample{};
    if (baseColorSample) sample = {baseColorSample->x, baseColorSample->y, baseColorSample->z};
    Vec3<float> radiance = fragmentMain<float>(in, frame, material, settings, record, record ? lights : nullptr, true,
                                               baseColorSample ? &sample : nullptr, frontFacing);
    const float alpha = fragmentAlpha(material, in[kVaryingOffset[int(Varying::Color)] + 3],
                                      baseColorSample ? &baseColorAlpha : nullptr);
    glm::vec4 fragColor(radiance.x, radiance.y, radiance.z,
                        material.alphaMode == Material::AlphaMode::Blend ? alpha : 1.0f);
    if (record) record->color = fragColor;
    return fragColor;
}

void runFragmentShaderLanes(const VaryingLanes& in, const FrameUniforms& frame, const Material& material,
                            const RenderSettings& settings, Vec3<FloatLanes>& radiance, FloatMask wanted,
                            const Vec3<FloatLanes>* baseColorSample, bool frontFacing) {
    radiance = fragmentMain<FloatLanes>(in, frame, material, settings, nullptr, nullptr, wanted, baseColorSample,
                                        frontFacing);
}

}  // namespace pl
