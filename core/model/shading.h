// The shading equation on the CPU: the twin of shaders/shading.glsl, function
// for function and name for name, written with GLM so it reads like the GLSL.
//
//   L_o(X, v) = A + Σ_{Y ∈ lights} β(Y, X) · (l·n) · f(v, l)
//   β(Y, X)   = φ / (4π |Y − X|²),  φ = lightColor · lightIntensity
//   f         = C_d ρ/π + C_s · cos^k
//   Lambert:      cos^k = 0
//   Phong:        cos = r·v,  k = α,   r = reflect(−l, n)
//   Blinn-Phong:  cos = n·h,  k = 4α,  h = normalize(l + v)
//   notes' form:  cos = h·v,  k = 4α   (the course notes' literal formula)
// Both terms are 0 where l·n ≤ 0 or v·n ≤ 0.
#pragma once
#include <glm/glm.hpp>

#include "render_settings.h"
#include "trace/trace.h"
#include "uniforms.h"

namespace pl::shading {

constexpr float PI = 3.14159265358979f;
constexpr float MIN_DISTANCE2 = 1.0e-8f;  // as in shading.glsl: β stays finite at |Y−X| = 0

glm::vec3 beta(glm::vec3 phi, float distance2);
float lambertBrdf(float rho);
float specularCosine(Brdf brdf, glm::vec3 n, glm::vec3 l, glm::vec3 v, glm::vec3 h, glm::vec3 r);
float specularExponent(Brdf brdf, float alpha);
float specularPower(float cosine, float k);
float checkerSign(const Material& material, float s);
glm::vec3 albedoAt(const Material& material, glm::vec2 uv, glm::vec3 vertexColor);
glm::vec3 safeNormalize(glm::vec3 x, glm::vec3 fallback);

// GLSL built-ins whose exact definition matters for agreement with the GPU.
glm::vec3 reflect(glm::vec3 i, glm::vec3 n);
float fract(float x);

// L_o at X. When `lights` is non-null, each light's terms are written to
// lights[0 .. lightCount) (the trace); the result does not depend on it.
glm::vec3 shadePoint(const FrameUniforms& frame, const Material& material, glm::vec3 X, glm::vec3 n,
                     glm::vec3 v, glm::vec3 albedo, LightTermRecord* lights);

}  // namespace pl::shading
