// The one-point forms of shading.h in glm types: each calls the template with F = float.
#include "model/shading.h"

#include <cmath>

namespace pl::shading {

namespace {
Vec3<float> in(glm::vec3 a) { return {a.x, a.y, a.z}; }
glm::vec3 out(Vec3<float> a) { return {a.x, a.y, a.z}; }
}  // namespace

glm::vec3 beta(glm::vec3 phi, float distance2) { return out(beta<float>(phi, distance2)); }

float specularCosine(Brdf brdf, glm::vec3 n, glm::vec3 l, glm::vec3 v, glm::vec3 h, glm::vec3 r) {
    (void)l;  // no lobe here uses l directly (it is in h and r)
    return specularCosine<float>(brdf, in(n), in(h), in(v), in(r));
}

float specularPower(float cosine, float k) { return specularPower<float>(cosine, k); }

float fract(float x) { return fract<float>(x); }

float rangeWindow(float dist, float range) { return rangeWindow<float>(dist, range); }

float spotFactor(glm::vec3 l, glm::vec3 axis, float scale, float offset) {
    return spotFactor<float>(in(l), axis, scale, offset);
}

glm::vec3 reflect(glm::vec3 i, glm::vec3 n) { return out(reflect(in(i), in(n))); }

float checkerSign(const Material& material, float s) { return checkerSign<float>(material, s); }

glm::vec3 albedoAt(const Material& material, glm::vec2 uv, glm::vec3 vertexColor) {
    return out(albedoAt<float>(material, uv.x, uv.y, in(vertexColor)));
}

glm::vec3 safeNormalize(glm::vec3 x, glm::vec3 fallback) { return out(safeNormalize(in(x), in(fallback))); }

glm::vec3 shadePoint(const FrameUniforms& frame, const Material& material, glm::vec3 X, glm::vec3 n,
                     glm::vec3 v, glm::vec3 albedo, LightTermRecord* lights) {
    return out(shadePoint<float>(frame, material, in(X), in(n), in(v), in(albedo), lights));
}

}  // namespace pl::shading
