#version 330 core
// starter.frag: Lambert (lesson 12's answer): no highlight yet. Add Blinn-Phong's
// specular lobe C_s (n·h)^(4α), h = normalize(l + v), lit only where l·n > 0
// (lesson.md). Then: pipelens check 13-blinn-phong-highlight --vertex lit-world.vert --fragment YOUR.frag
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
        float nDotL = max(dot(n, l), 0.0);
        radiance += beta * nDotL * brdf;
    }
    fragColor = vec4(radiance, 1.0);
}
