#version 330 core
// A wrong answer to lesson 12: the cosine without the cut, so light from
// behind the surface takes light away (darker than the ambient term).
in vec3 posWorld;
in vec3 normalWorld;
uniform vec3 ambient;
uniform int lightCount;
uniform vec3 lightPositionWorld[8];
uniform vec3 lightPhi[8];
uniform vec3 Cd;
uniform float rho;
out vec4 fragColor;

void main() {
    vec3 n = normalize(normalWorld);
    vec3 sum = ambient;
    for (int i = 0; i < lightCount; ++i) {
        vec3 d = lightPositionWorld[i] - posWorld;
        float cosine = dot(n, normalize(d));
        sum += Cd * (rho / 3.14159265) * cosine * lightPhi[i] / (4.0 * 3.14159265 * dot(d, d));
    }
    fragColor = vec4(sum, 1.0);
}
