#version 330 core
// A right answer to lesson 12, written as a learner might: the cut as an if,
// the terms in another order (float rounding may differ by a step: tolerance 1).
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
        if (cosine > 0.0)
            sum += Cd * (rho / 3.14159265) * cosine * lightPhi[i] / (4.0 * 3.14159265 * dot(d, d));
    }
    fragColor = vec4(sum, 1.0);
}
