#include "model/shading.h"

#include <cmath>

namespace pl::shading {

glm::vec3 beta(glm::vec3 phi, float distance2) {
    return phi / (4.0f * PI * std::max(distance2, MIN_DISTANCE2));
}

float lambertBrdf(float rho) { return rho / PI; }

float specularCosine(Brdf brdf, glm::vec3 n, glm::vec3 l, glm::vec3 v, glm::vec3 h, glm::vec3 r) {
    switch (brdf) {
        case Brdf::Phong: return std::max(glm::dot(r, v), 0.0f);
        case Brdf::BlinnPhong: return std::max(glm::dot(n, h), 0.0f);
        case Brdf::BlinnPhongNotes: return std::max(glm::dot(h, v), 0.0f);
        case Brdf::Lambert: break;
    }
    (void)l;
    return 0.0f;
}

float specularExponent(Brdf brdf, float alpha) { return brdf == Brdf::Phong ? alpha : 4.0f * alpha; }

float specularPower(float cosine, float k) {
    if (k == 0.0f) return 1.0f;
    return cosine > 0.0f ? std::pow(cosine, k) : 0.0f;
}

float fract(float x) { return x - std::floor(x); }

// GLSL 4.50 §8.5: I − 2·dot(N, I)·N.
glm::vec3 reflect(glm::vec3 i, glm::vec3 n) { return i - 2.0f * glm::dot(n, i) * n; }

float checkerSign(const Material& material, float s) {
    float wave = 1.0f - 4.0f * std::abs(fract(s * material.checkerCount * 0.5f + 0.25f) - 0.5f);
    return std::min(std::max(wave * 12.5f, -1.0f), 1.0f);
}

glm::vec3 albedoAt(const Material& material, glm::vec2 uv, glm::vec3 vertexColor) {
    glm::vec3 albedo = material.Cd * vertexColor;
    if (material.checkerCount > 0.0f) {
        // The sign of a triangle wave in u times one in v picks the square's colour;
        // softened at the edges (see shading.glsl for why).
        float t = 0.5f + 0.5f * checkerSign(material, uv.x) * checkerSign(material, uv.y);
        albedo = glm::mix(material.checkerCd2 * vertexColor, albedo, t);
    }
    return albedo;
}

glm::vec3 safeNormalize(glm::vec3 x, glm::vec3 fallback) {
    float len2 = glm::dot(x, x);
    return len2 > 0.0f ? x * (1.0f / std::sqrt(len2)) : fallback;
}

glm::vec3 shadePoint(const FrameUniforms& frame, const Material& material, glm::vec3 X, glm::vec3 n,
                     glm::vec3 v, glm::vec3 albedo, LightTermRecord* lights) {
    glm::vec3 radiance = frame.ambient;
    for (int i = 0; i < frame.lightCount; ++i) {
        // Y − X, and |Y − X|² for the inverse-square law.
        glm::vec3 toLight = frame.lightPositionWorld[i] - X;
        float distance2 = glm::dot(toLight, toLight);
        float dist = std::sqrt(distance2);
        glm::vec3 l = safeNormalize(toLight, n);
        glm::vec3 b = beta(frame.lightPhi[i], distance2);
        float nDotL = glm::dot(n, l);
        float nDotV = glm::dot(n, v);
        // h is undefined where l = −v; n stands in for it there. h and r are only
        // worked out where the BRDF (or the trace) uses them.
        const bool wantH = lights || frame.brdf == Brdf::BlinnPhong || frame.brdf == Brdf::BlinnPhongNotes;
        const bool wantR = lights || frame.brdf == Brdf::Phong;
        glm::vec3 h = wantH ? safeNormalize(l + v, n) : glm::vec3(0.0f);
        glm::vec3 r = wantR ? reflect(-l, n) : glm::vec3(0.0f);
        float cosine = specularCosine(frame.brdf, n, l, v, h, r);
        glm::vec3 diffuse{0.0f};
        glm::vec3 specular{0.0f};
        // Light or eye behind the surface: the BRDF is zero (DESIGN.md, Lambert).
        if (nDotL > 0.0f && nDotV > 0.0f) {
            diffuse = b * albedo * lambertBrdf(material.rho) * nDotL;
            if (frame.brdf != Brdf::Lambert)
                specular = b * material.Cs * specularPower(cosine, specularExponent(frame.brdf, material.alpha)) * nDotL;
        }
        if (lights) {
            lights[i] = LightTermRecord{frame.lightPositionWorld[i], frame.lightPhi[i], l, dist, b, nDotL,
                                        h, r, cosine, diffuse, specular};
        }
        radiance += diffuse + specular;
    }
    return radiance;
}

}  // namespace pl::shading
