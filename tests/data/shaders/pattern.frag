#version 450 core
// pattern.frag: a procedural pattern — octaves of a triangle wave summed in a
// loop (with break and continue), a function with two out parameters, a
// struct and an array. Everything is continuous in the inputs (the wave's
// slope sign only multiplies h·(1−h), which is 0 where the sign flips: at the
// halves and the whole numbers),
// so a last-bit difference between the engines moves a colour by far less
// than 1/255.
in vec2 patternUv;
noperspective in vec2 screenUv;
flat in int meshTag;
in vec3 patternNormal;

uniform vec3 Cd;
uniform vec3 Cs;

layout(location = 0) out vec4 outColor;

struct Octave {
    float amplitude;
    float frequency;
};

// The triangle wave of period 1: 1 at whole numbers, 0 at halves; `slope` is
// the sign of its derivative there.
void triangleWave(float x, out float height, out float slope) {
    float f = fract(x);
    height = 2.0 * abs(f - 0.5);
    slope = f < 0.5 ? -1.0 : 1.0;
}

float octaves(vec2 p, out int used) {
    Octave o = Octave(0.5, 1.0);
    float sum = 0.0;
    const float weights[5] = float[5](1.0, 0.8, 0.6, 0.4, 0.2);
    used = 0;
    for (int k = 0; k < 8; ++k) {
        if (k >= 5) break;
        used += 1;
        float hx, sx, hy, sy;
        triangleWave(p.x * o.frequency, hx, sx);
        triangleWave(p.y * o.frequency, hy, sy);
        o.frequency *= 2.0;
        if (k == 3) {           // the fourth octave skipped: continue with the next
            o.amplitude *= 0.5;
            continue;
        }
        sum += weights[k] * o.amplitude * (hx * hy + 0.25 * (sx * hx * (1.0 - hx)) * (sy * hy * (1.0 - hy)));
        o.amplitude *= 0.5;
    }
    return sum;
}

void main() {
    int used;
    float v = clamp(octaves(patternUv * 3.0 + screenUv * 0.5, used), 0.0, 1.0);
    float facing = 0.6 + 0.4 * abs(normalize(patternNormal).y);
    vec3 base = meshTag == 0 ? Cd : mix(Cd, Cs, 0.25);
    vec3 rgb = mix(base, vec3(1.0) - base, v) * facing * (float(used) / 5.0);
    outColor = vec4(rgb, 1.0);
}
