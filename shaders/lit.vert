// lit.vert — the vertex shader (core/model/stage1_vertex.cpp is its CPU twin).
// object → world → view → clip; normals by the inverse-transpose.
// Prepended by the program builder: #version 450 core, the qualifier macros
// QUALIFIER_<varying> (smooth | noperspective | flat), GOURAUD when shading
// per vertex, then probe.glsl and shading.glsl.

layout(location = 0) in vec3 inPosObject;
layout(location = 1) in vec3 inNormalObject;
layout(location = 2) in vec4 inColor;
layout(location = 3) in vec2 inUv;

uniform mat4 worldFromObject;
uniform mat3 normalWorldFromObject;
uniform mat4 viewFromWorld;
uniform mat4 clipFromView;

QUALIFIER_posWorld out vec3 posWorld;
QUALIFIER_normalWorld out vec3 normalWorld;
QUALIFIER_color out vec4 color;
QUALIFIER_uv out vec2 uv;
QUALIFIER_shadedColor out vec3 shadedColor;

void main() {
    vec4 posWorld4 = worldFromObject * vec4(inPosObject, 1.0);
    posWorld = posWorld4.xyz;
    normalWorld = normalWorldFromObject * inNormalObject;
    color = inColor;
    uv = inUv;
#ifdef GOURAUD
    vec3 n = safeNormalize(normalWorld, vec3(0.0, 0.0, 1.0));
    vec3 v = safeNormalize(eyeWorld - posWorld, n);
    shadedColor = shadePoint(posWorld, n, v, albedoAt(uv, color.rgb));
#else
    shadedColor = vec3(0.0);
#endif
    gl_Position = clipFromView * (viewFromWorld * posWorld4);
    PROBE_VERTEX();
}
