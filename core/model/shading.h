// The shading equation on the CPU: the twin of shaders/shading.glsl, function
// for function and name for name.
//
//   L_o(X, v) = A + Σ_{Y ∈ lights} β(Y, X) · (l·n) · f(v, l)
//   β(Y, X)   = φ / (4π |Y − X|²) · spot · window,  φ = lightColor · lightIntensity
//               (KHR_lights_punctual's cone falloff and range window), or E for
//               a directional light
//   f         = C_d ρ/π + C_s · cos^k
//   Lambert:      cos^k = 0
//   Phong:        cos = r·v,  k = α,   r = reflect(−l, n)
//   Blinn-Phong:  cos = n·h,  k = 4α,  h = normalize(l + v)
//   notes' form:  cos = h·v,  k = 4α   (the course notes' literal formula)
// Both terms are 0 where l·n ≤ 0 or v·n ≤ 0.
//
// Each function is a template on its number type F (core/model/lanes.h): float
// shades one point, FloatLanes eight at once, with the same arithmetic in the
// same order. The GLSL's `if` on a per-fragment value is a select on a mask.
// The glm overloads at the end are the one-point form the tests and the
// Gouraud vertex stage call.
#pragma once
#include <glm/glm.hpp>

#include "model/lanes.h"
#include "model/powf_lanes.h"
#include "render_settings.h"
#include "trace/trace.h"
#include "uniforms.h"

namespace pl::shading {

constexpr float PI = 3.14159265358979f;
constexpr float MIN_DISTANCE2 = 1.0e-8f;  // as in shading.glsl: β stays finite at |Y−X| = 0

// β(Y, X) = φ / (4π |Y − X|²)
template <class F>
Vec3<F> beta(glm::vec3 phi, F distance2) {
    return splat3<F>(phi) / (4.0f * PI * maxOf(distance2, splat<F>(MIN_DISTANCE2)));
}

// KHR_lights_punctual's recommended range window, clamp(1 − (d/range)⁴, 0, 1);
// 1 without a range (range 0).
template <class F>
F rangeWindow(F dist, float range) {
    if (range <= 0.0f) return splat<F>(1.0f);
    F q = dist / range;
    q = q * q;
    return minOf(maxOf(1.0f - q * q, splat<F>(0.0f)), splat<F>(1.0f));
}

// KHR_lights_punctual's smooth angular falloff: t = clamp(cos θ · scale + offset,
// 0, 1), cos θ = axis · (−l), squared.
template <class F>
F spotFactor(Vec3<F> l, glm::vec3 axis, float scale, float offset) {
    F cd = dot(splat3<F>(axis), -l);
    F t = minOf(maxOf(cd * scale + offset, splat<F>(0.0f)), splat<F>(1.0f));
    return t * t;
}

// Lambert: f = ρ/π (ρ is a uniform).
inline float lambertBrdf(float rho) { return rho / PI; }

// The cosine the specular lobe raises to a power, clamped at 0.
template <class F>
F specularCosine(Brdf brdf, Vec3<F> n, Vec3<F> h, Vec3<F> v, Vec3<F> r) {
    switch (brdf) {
        case Brdf::Phong: return maxOf(dot(r, v), splat<F>(0.0f));
        case Brdf::BlinnPhong: return maxOf(dot(n, h), splat<F>(0.0f));
        case Brdf::BlinnPhongNotes: return maxOf(dot(h, v), splat<F>(0.0f));
        case Brdf::Lambert: break;
    }
    return splat<F>(0.0f);
}

// Phong raises to α, Blinn-Phong to 4α.
inline float specularExponent(Brdf brdf, float alpha) { return brdf == Brdf::Phong ? alpha : 4.0f * alpha; }

// cos^k with 0^0 = 1 and 0^k = 0 spelled out (GLSL leaves pow(0, y) undefined).
// Eight lanes take the C library's powf algorithm in vector form (powf_lanes.h:
// the same bits); a lane it does not cover, or a C library it does not match,
// calls std::pow, only where cos > 0.
template <class F>
F specularPower(F cosine, float k) {
    if (k == 0.0f) return splat<F>(1.0f);
    auto one = [k](float c) { return c > 0.0f ? std::pow(c, k) : 0.0f; };
    if constexpr (isLanes<F>) {
        if (std::isfinite(k) && powfLanesMatchLibrary()) {
            IntLanes slow;
            const F fast = powfLanesFast(cosine, k, slow);
            const auto positive = cosine > 0.0f;
            F power = select(positive, fast, splat<F>(0.0f));
            if (anyLane(slow & positive))
                for (int i = 0; i < kLanes; ++i)
                    if (slow[i] && positive[i]) power[i] = one(cosine[i]);
            return power;
        }
    }
    return eachLane(cosine, one);
}

template <class F>
F fract(F x) {
    return x - floorOf(x);
}

// GLSL 4.50 §8.5: I − 2·dot(N, I)·N.
template <class F>
Vec3<F> reflect(Vec3<F> i, Vec3<F> n) {
    return i - (2.0f * dot(n, i)) * n;
}

// A triangle wave in s, +1 at the centre of a C_d square, −1 at the next, softened
// at the edges (see shading.glsl for why).
template <class F>
F checkerSign(const Material& material, F s) {
    F wave = 1.0f - 4.0f * absOf(fract(s * material.checkerCount * 0.5f + 0.25f) - 0.5f);
    return minOf(maxOf(wave * 12.5f, splat<F>(-1.0f)), splat<F>(1.0f));
}

template <class F>
Vec3<F> albedoAt(const Material& material, F u, F v, Vec3<F> vertexColor) {
    Vec3<F> albedo = splat3<F>(material.Cd) * vertexColor;
    if (material.checkerCount > 0.0f) {
        // The sign of a triangle wave in u times one in v picks the square's colour.
        F t = 0.5f + 0.5f * checkerSign(material, u) * checkerSign(material, v);
        // glm::mix(x, y, t) = x·(1 − t) + y·t
        Vec3<F> other = splat3<F>(material.checkerCd2) * vertexColor;
        albedo = other * (1.0f - t) + albedo * t;
    }
    return albedo;
}

// A zero-length vector has no direction: `fallback` stands in for it.
template <class F>
Vec3<F> safeNormalize(Vec3<F> x, Vec3<F> fallback) {
    F len2 = dot(x, x);
    return select(len2 > 0.0f, x * (1.0f / sqrtOf(len2)), fallback);
}

// L_o at X, for unit normal n, unit view vector v and albedo C_d. When F is
// float and `lights` is non-null, each light's terms are written to
// lights[0 .. lightCount) (the trace); the result does not depend on it.
// `wanted`: the lanes whose result is used; the others get the ambient term
// alone, which spares them pow (a small triangle fills few of its lanes, and a
// fragment that failed the depth test is not written). The wanted lanes' values
// do not depend on it.
template <class F>
Vec3<F> shadePoint(const FrameUniforms& frame, const Material& material, Vec3<F> X, Vec3<F> n, Vec3<F> v,
                   Vec3<F> albedo, LightTermRecord* lights = nullptr, MaskOf<F> wanted = allLanes<F>()) {
    const Vec3<F> zero = splat3<F>(glm::vec3(0.0f));
    Vec3<F> radiance = splat3<F>(frame.ambient);
    for (int i = 0; i < frame.lightCount; ++i) {
        // Y − X, and |Y − X|² for the inverse-square law.
        Vec3<F> toLight = splat3<F>(frame.lightPositionWorld[i]) - X;
        F distance2 = dot(toLight, toLight);
        // KHR_lights_punctual: a directional light comes from infinitely far (l
        // against its travel, β = E); a spot's cone and a range window scale β
        // (both exactly 1 for a point light without range, so β is unchanged).
        // The type is a uniform: the GLSL's ?: is a branch here.
        const bool directional = frame.lightType[i] == int(Light::Type::Directional);
        Vec3<F> l = directional ? splat3<F>(-frame.lightDirectionWorld[i]) : safeNormalize(toLight, n);
        F window = directional ? splat<F>(1.0f) : rangeWindow(sqrtOf(distance2), frame.lightRange[i]);
        F spot = frame.lightType[i] == int(Light::Type::Spot)
                     ? spotFactor(l, frame.lightDirectionWorld[i], frame.lightSpotScale[i], frame.lightSpotOffset[i])
                     : splat<F>(1.0f);
        Vec3<F> b = directional ? splat3<F>(frame.lightPhi[i]) : beta(frame.lightPhi[i], distance2) * (spot * window);
        F nDotL = dot(n, l);
        F nDotV = dot(n, v);
        // h is undefined where l = −v; n stands in for it there. h and r are only
        // worked out where the BRDF (or the trace) uses them.
        const bool wantH = lights || frame.brdf == Brdf::BlinnPhong || frame.brdf == Brdf::BlinnPhongNotes;
        const bool wantR = lights || frame.brdf == Brdf::Phong;
        Vec3<F> h = wantH ? safeNormalize(l + v, n) : zero;
        Vec3<F> r = wantR ? reflect(-l, n) : zero;
        F cosine = specularCosine(frame.brdf, n, h, v, r);
        // Light or eye behind the surface: the BRDF is zero (DESIGN.md, Lambert).
        auto lit = (nDotL > 0.0f) & (nDotV > 0.0f) & wanted;
        Vec3<F> diffuse = zero, specular = zero;
        if (anyLane(lit)) {
            diffuse = select(lit, b * albedo * lambertBrdf(material.rho) * nDotL, zero);
            if (frame.brdf != Brdf::Lambert) {
                // Dark lanes ask pow for nothing.
                F power = specularPower(select(lit, cosine, splat<F>(0.0f)), specularExponent(frame.brdf, material.alpha));
                specular = select(lit, b * splat3<F>(material.Cs) * power * nDotL, zero);
            }
        }
        if constexpr (!isLanes<F>) {
            if (lights) {
                auto g = [](Vec3<float> a) { return glm::vec3(a.x, a.y, a.z); };
                lights[i] = LightTermRecord{frame.lightPositionWorld[i], frame.lightPhi[i], g(l), std::sqrt(distance2),
                                            g(b), nDotL, g(h), g(r), cosine, g(diffuse), g(specular),
                                            frame.lightType[i], spot, window};
            }
        }
        radiance = radiance + (diffuse + specular);
    }
    return radiance;
}

// One point, in glm types.
glm::vec3 beta(glm::vec3 phi, float distance2);
float specularCosine(Brdf brdf, glm::vec3 n, glm::vec3 l, glm::vec3 v, glm::vec3 h, glm::vec3 r);
float specularPower(float cosine, float k);
float checkerSign(const Material& material, float s);
glm::vec3 albedoAt(const Material& material, glm::vec2 uv, glm::vec3 vertexColor);
glm::vec3 safeNormalize(glm::vec3 x, glm::vec3 fallback);
glm::vec3 reflect(glm::vec3 i, glm::vec3 n);
float fract(float x);
float rangeWindow(float dist, float range);
float spotFactor(glm::vec3 l, glm::vec3 axis, float scale, float offset);
glm::vec3 shadePoint(const FrameUniforms& frame, const Material& material, glm::vec3 X, glm::vec3 n,
                     glm::vec3 v, glm::vec3 albedo, LightTermRecord* lights);

}  // namespace pl::shading
