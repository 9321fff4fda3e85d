#version 330 core
// reference-noperspective.frag: uv declared noperspective: interpolated linearly in screen space (eq. 14.10).
// A checkerboard of 8 × 8 squares over uv, each edge softened over 8% of a
// square (as shading.glsl's checkerSign) so that two engines whose uv differ
// in the last bits agree to well under 1/255.
noperspective in vec2 uv;

uniform vec3 Cd;
uniform vec3 checkerCd2;

out vec4 fragColor;

float checkerSign(float s) {
    float wave = 1.0 - 4.0 * abs(fract(s * 8.0 * 0.5 + 0.25) - 0.5);
    return clamp(wave * 12.5, -1.0, 1.0);
}

void main() {
    float t = 0.5 + 0.5 * checkerSign(uv.x) * checkerSign(uv.y);
    fragColor = vec4(mix(checkerCd2, Cd, t), 1.0);
}
