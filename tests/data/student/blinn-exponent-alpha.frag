#version 330 core
// A wrong answer to lesson 13: the exponent α where Blinn-Phong takes 4α,
// so the highlight comes out four times too wide.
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

void main() {
    const float pi = 3.14159265;
    vec3 n = normalize(normalWorld);
    vec3 toEye = normalize(eyeWorld - posWorld);
    vec3 diffuse = vec3(0.0), specular = vec3(0.0);
    for (int i = 0; i < lightCount; ++i) {
        vec3 d = lightPositionWorld[i] - posWorld;
        vec3 l = normalize(d);
        vec3 incoming = lightPhi[i] / (4.0 * pi * dot(d, d));
        float c = dot(n, l);
        if (c <= 0.0) continue;
        vec3 halfway = normalize(l + toEye);
        diffuse += incoming * c * Cd * rho / pi;
        specular += incoming * c * Cs * pow(max(dot(n, halfway), 0.0), alpha);
    }
    fragColor = vec4(ambient + diffuse + specular, 1.0);
}
