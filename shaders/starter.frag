#version 330 core
// starter.frag: the course's shading equation written out in one place
//   L_o = A + sum over lights of  beta_i * (C_d * rho/pi + C_s * (n.h)^(4 alpha)) * (n.l)
//   beta_i = phi_i / (4 pi |Y_i - X|^2)
// (Blinn-Phong in its usual form; lit.frag also has Lambert, Phong and the
// notes' form, chosen by `brdf`), and one knob of its own to show reflection:
// a rim light, off while rimStrength is 0 (an unset uniform is 0 on both engines).
in vec3 posWorld;
in vec3 normalWorld;
in vec4 color;
in vec2 uv;

uniform vec3 eyeWorld;
uniform vec3 ambient;
uniform int lightCount;
uniform vec3 lightPositionWorld[8];
uniform vec3 lightPhi[8];
uniform vec3 Cd;
uniform vec3 Cs;
uniform float rho;
uniform float alpha;

uniform float rimStrength;  // yours: a slider in the Parameters tab
uniform vec3 rimColor;      // a colour picker (the name says colour)

out vec4 fragColor;

const float PI = 3.14159265358979;

void main() {
    vec3 n = normalize(normalWorld);
    vec3 v = normalize(eyeWorld - posWorld);
    vec3 albedo = Cd * color.rgb;
    vec3 radiance = ambient;
    for (int i = 0; i < lightCount; ++i) {
        vec3 toLight = lightPositionWorld[i] - posWorld;
        float distance2 = dot(toLight, toLight);
        vec3 l = toLight / sqrt(distance2);
        vec3 beta = lightPhi[i] / (4.0 * PI * distance2);
        float nDotL = dot(n, l);
        if (nDotL > 0.0 && dot(n, v) > 0.0) {
            vec3 h = normalize(l + v);
            float specular = pow(max(dot(n, h), 0.0), 4.0 * alpha);
            radiance += beta * (albedo * rho / PI + Cs * specular) * nDotL;
        }
    }
    float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0);
    radiance += rimStrength * rim * rimColor;
    fragColor = vec4(radiance, 1.0);
}
