#version 330 core
// starter.frag: Lambert, not finished. Each light's β is here, and the BRDF
// C_d ρ/π; what is missing is Lambert's cosine l·n and the cut where the light
// is behind the surface. Write them (lesson.md), then: pipelens check 12-write-lambert
//   --vertex lit-world.vert --fragment YOUR.frag
in vec3 posWorld;
in vec3 normalWorld;

uniform vec3 ambient;
uniform int lightCount;
uniform vec3 lightPositionWorld[8];
uniform vec3 lightPhi[8];
uniform vec3 Cd;
uniform float rho;

out vec4 fragColor;

const float PI = 3.14159265358979;

void main() {
    vec3 n = normalize(normalWorld);
    vec3 radiance = ambient;
    for (int i = 0; i < lightCount; ++i) {
        vec3 toLight = lightPositionWorld[i] - posWorld;
        float distance2 = dot(toLight, toLight);
        vec3 l = toLight / sqrt(distance2);
        vec3 beta = lightPhi[i] / (4.0 * PI * distance2);
        vec3 brdf = Cd * rho / PI;
        // TODO: Lambert's cosine, cut to zero where the light is behind the surface.
        radiance += beta * brdf;
    }
    fragColor = vec4(radiance, 1.0);
}
