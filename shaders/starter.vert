#version 330 core
// starter.vert: where the Shader tab starts for the course's own scenes (issue 14).
// A standalone file — its own #version, no preamble — using only the names the
// program feeds every pair (docs/shader-uniforms.md). It is lit.vert without the
// course's qualifier and probe macros: edit it and both engines redraw.
in vec3 inPosObject;     // location 0
in vec3 inNormalObject;  // location 1
in vec4 inColor;         // location 2
in vec2 inUv;            // location 3

uniform mat4 worldFromObject;
uniform mat3 normalWorldFromObject;
uniform mat4 viewFromWorld;
uniform mat4 clipFromView;

out vec3 posWorld;
out vec3 normalWorld;
out vec4 color;
out vec2 uv;

void main() {
    vec4 posWorld4 = worldFromObject * vec4(inPosObject, 1.0);
    posWorld = posWorld4.xyz;
    normalWorld = normalWorldFromObject * inNormalObject;
    color = inColor;
    uv = inUv;
    gl_Position = clipFromView * (viewFromWorld * posWorld4);
}
