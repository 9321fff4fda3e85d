#version 330 core
// reference.frag: Lambert plus Blinn-Phong's highlight,
//   L_o = A + Σ β (l·n) (C_d ρ/π + C_s (n·h)^(4α)),  h = normalize(l + v),
// both terms cut to zero where l·n ≤ 0.
in vec3 posWorld;
in vec3 normalWorld;

uniform vec3 ambient;
uniform vec3 eyeWorld;
uniform int lightCount;
uniform vec3 lightPositionWorld[8];
uniform vec3 lightPhi[8];
uniform vec3 Cd;
uniform vec3 Cs;
uniform float rho;
uniform float alpha;

out vec4 fragColor;

const float PI = 3.14159265358979;

void main() {
    vec3 n = normalize(normalWorld);
    vec3 v = normalize(eyeWorld - posWorld);
    vec3 radiance = ambient;
    for (int i = 0; i < lightCount; ++i) {
        vec3 toLight = lightPositionWorld[i] - posWorld;
        float distance2 = dot(toLight, toLight);
        vec3 l = toLight / sqrt(distance2);
        vec3 beta = lightPhi[i] / (4.0 * PI * distance2);
        float nDotL = dot(n, l);
        if (nDotL > 0.0) {
            vec3 h = normalize(l + v);
            float highlight = pow(max(dot(n, h), 0.0), 4.0 * alpha);
            radiance += beta * nDotL * (Cd * rho / PI + Cs * highlight);
        }
    }
    fragColor = vec4(radiance, 1.0);
}
