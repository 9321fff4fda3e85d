#version 330 core
// reference.frag: Lambert, L_o = A + Σ β (l·n) C_d ρ/π with the cut at l·n ≤ 0.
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
