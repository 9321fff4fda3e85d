#version 330 core
// toon.frag: cel shading in BANDS flat bands of the brightest light's cosine.
// Each band edge is a narrow smoothstep (EDGE wide), not a step, so a cosine
// that differs in its last bit between two engines cannot jump a whole band.
in vec3 toonNormalWorld;
in vec3 toonPosWorld;

uniform vec3 Cd;
uniform vec3 ambient;
uniform int lightCount;
uniform vec3 lightPositionWorld[8];

out vec4 fragColor;

const float BANDS = 4.0;
const float EDGE = 0.08;

void main() {
    vec3 n = normalize(toonNormalWorld);
    float cosine = 0.0;
    for (int i = 0; i < lightCount; ++i) {
        vec3 l = normalize(lightPositionWorld[i] - toonPosWorld);
        cosine = max(cosine, dot(n, l));
    }
    float scaled = cosine * BANDS;
    float band = (floor(scaled) + smoothstep(0.5 - EDGE, 0.5 + EDGE, fract(scaled))) / BANDS;
    vec3 rgb = Cd * (0.15 + 0.85 * band) + ambient;
    fragColor = vec4(min(rgb, vec3(1.0)), 1.0);
}
