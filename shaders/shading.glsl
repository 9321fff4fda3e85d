// shading.glsl — the shading equation of the course notes, shared by lit.vert
// (per-vertex, Gouraud) and lit.frag (per-fragment). core/model/shading.cpp has
// the same functions under the same names; keep the two line for line alike.
//
//   L_o(X, v) = A + Σ_{Y ∈ lights} β(Y, X) · (l·n) · f(v, l)
//   β(Y, X)   = φ / (4π |Y − X|²) · spot · window,  φ = lightColor · lightIntensity
//               (KHR_lights_punctual: spot = the cone's smooth falloff, window =
//               the range's; both 1 for a point light without range), or
//             = E, the irradiance of a directional light (no falloff)
//   f         = C_d ρ/π + C_s · cos^k     (the specular lobe by BRDF)
// Both terms are 0 where l·n ≤ 0 or v·n ≤ 0 (light or eye behind the surface).

const float PI = 3.14159265358979;
// |Y − X|² is clamped so a light on the surface gives a large, finite β
// instead of Inf (REFERENCE.md: known failure modes).
const float MIN_DISTANCE2 = 1.0e-8;

const int BRDF_LAMBERT = 0;
const int BRDF_PHONG = 1;
const int BRDF_BLINN_PHONG = 2;        // (n·h)^(4α), the usual form
const int BRDF_BLINN_PHONG_NOTES = 3;  // (h·v)^(4α), as the course notes write it

const int MAX_LIGHTS = 8;
uniform int lightCount;
uniform vec3 lightPositionWorld[MAX_LIGHTS];
uniform vec3 lightPhi[MAX_LIGHTS];  // φ; E for a directional light
// KHR_lights_punctual (core/uniforms.h): LIGHT_* below; the spot's axis or the
// directional light's direction of travel; range (0 = none); the cone's falloff
// as the spec's scale and offset.
const int LIGHT_POINT = 0;
const int LIGHT_SPOT = 1;
const int LIGHT_DIRECTIONAL = 2;
uniform int lightType[MAX_LIGHTS];
uniform vec3 lightDirectionWorld[MAX_LIGHTS];
uniform float lightRange[MAX_LIGHTS];
uniform float lightSpotScale[MAX_LIGHTS];
uniform float lightSpotOffset[MAX_LIGHTS];
uniform vec3 ambient;  // A
uniform vec3 eyeWorld;
uniform int brdf;
uniform vec3 Cd;
uniform vec3 Cs;
uniform float rho;
uniform float alpha;
uniform float checkerCount;
uniform vec3 checkerCd2;

// β(Y, X) = φ / (4π |Y − X|²)
vec3 beta(vec3 phi, float distance2) {
    return phi / (4.0 * PI * max(distance2, MIN_DISTANCE2));
}

// KHR_lights_punctual's recommended range window, clamp(1 − (d/range)⁴, 0, 1):
// β falls smoothly to 0 at d = range. No range (0): 1.
float rangeWindow(float dist, float range) {
    if (range <= 0.0) return 1.0;
    float q = dist / range;
    q = q * q;
    return clamp(1.0 - q * q, 0.0, 1.0);
}

// KHR_lights_punctual's smooth angular falloff: t = clamp(cos θ · scale + offset,
// 0, 1) with cos θ = axis · (−l), squared; 1 inside the inner cone, 0 outside the outer.
float spotFactor(vec3 l, vec3 axis, float scale, float offset) {
    float cd = dot(axis, -l);
    float t = clamp(cd * scale + offset, 0.0, 1.0);
    return t * t;
}

// Lambert: f = ρ/π
float lambertBrdf(float rho_) {
    return rho_ / PI;
}

// The cosine the specular lobe raises to a power: r·v (Phong), n·h or h·v
// (Blinn-Phong), clamped at 0.
float specularCosine(int brdf_, vec3 n, vec3 l, vec3 v, vec3 h, vec3 r) {
    if (brdf_ == BRDF_PHONG) return max(dot(r, v), 0.0);
    if (brdf_ == BRDF_BLINN_PHONG) return max(dot(n, h), 0.0);
    if (brdf_ == BRDF_BLINN_PHONG_NOTES) return max(dot(h, v), 0.0);
    return 0.0;
}

// Phong raises to α, Blinn-Phong to 4α (so the two highlights are about the same size).
float specularExponent(int brdf_, float alpha_) {
    return brdf_ == BRDF_PHONG ? alpha_ : 4.0 * alpha_;
}

// cos^k with 0^0 = 1 and 0^k = 0 spelled out: GLSL leaves pow(0, y) undefined.
float specularPower(float cosine, float k) {
    if (k == 0.0) return 1.0;
    return cosine > 0.0 ? pow(cosine, k) : 0.0;
}

// A checkerboard of C_d and checkerCd2, checkerCount squares per uv unit.
// A triangle wave in u (and one in v) is +1 at the centre of a C_d square, −1 at
// the centre of the next and 0 on the edge between; its sign, softened over the
// outer 8% of each square, picks the colour. The soft edge is what lets two
// engines whose uv differ by 1e-6 agree to far less than 1/255.
float checkerSign(float s) {
    float wave = 1.0 - 4.0 * abs(fract(s * checkerCount * 0.5 + 0.25) - 0.5);
    return clamp(wave * 12.5, -1.0, 1.0);
}

vec3 albedoAt(vec2 uv, vec3 vertexColor) {
    vec3 albedo = Cd * vertexColor;
    if (checkerCount > 0.0) {
        float t = 0.5 + 0.5 * checkerSign(uv.x) * checkerSign(uv.y);
        albedo = mix(checkerCd2 * vertexColor, albedo, t);
    }
    return albedo;
}

// A zero-length normal (interpolated between opposite normals) has no direction;
// it is taken to face the viewer rather than turned into NaN.
vec3 safeNormalize(vec3 x, vec3 fallback) {
    float len2 = dot(x, x);
    return len2 > 0.0 ? x * inversesqrt(len2) : fallback;
}

#ifndef PROBE_LIGHT
#define PROBE_LIGHT(i, Y, phi, l, dist, b, nDotL, h, r, cosine, diffuse, specular, spot, window)
#endif

// L_o(X, v) for a point X with unit normal n, unit view vector v and albedo C_d.
vec3 shadePoint(vec3 X, vec3 n, vec3 v, vec3 albedo) {
    vec3 radiance = ambient;
    for (int i = 0; i < lightCount; ++i) {
        vec3 toLight = lightPositionWorld[i] - X;
        float distance2 = dot(toLight, toLight);
        float dist = sqrt(distance2);
        // A directional light comes from infinitely far: l against its direction
        // of travel, β = E. A spot's cone and a range window scale β; for a point
        // light without range both are exactly 1. (Each value assigned once.)
        bool directional = lightType[i] == LIGHT_DIRECTIONAL;
        vec3 l = directional ? -lightDirectionWorld[i] : safeNormalize(toLight, n);
        float window = directional ? 1.0 : rangeWindow(dist, lightRange[i]);
        float spot = lightType[i] == LIGHT_SPOT
                         ? spotFactor(l, lightDirectionWorld[i], lightSpotScale[i], lightSpotOffset[i])
                         : 1.0;
        vec3 b = directional ? lightPhi[i] : beta(lightPhi[i], distance2) * (spot * window);
        float nDotL = dot(n, l);
        float nDotV = dot(n, v);
        // h is undefined where l = −v; n stands in for it there.
        vec3 h = safeNormalize(l + v, n);
        vec3 r = reflect(-l, n);
        float cosine = specularCosine(brdf, n, l, v, h, r);
        vec3 diffuse = vec3(0.0);
        vec3 specular = vec3(0.0);
        if (nDotL > 0.0 && nDotV > 0.0) {
            diffuse = b * albedo * lambertBrdf(rho) * nDotL;
            if (brdf != BRDF_LAMBERT)
                specular = b * Cs * specularPower(cosine, specularExponent(brdf, alpha)) * nDotL;
        }
        PROBE_LIGHT(i, lightPositionWorld[i], lightPhi[i], l, dist, b, nDotL, h, r, cosine, diffuse, specular, spot,
                    window);
        radiance += diffuse + specular;
    }
    return radiance;
}
