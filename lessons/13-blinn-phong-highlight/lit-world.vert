#version 330 core
// lit-world.vert: the position and normal in world space, for a fragment
// shader that lights per fragment. Names from docs/shader-uniforms.md.
in vec3 inPosObject;
in vec3 inNormalObject;

uniform mat4 worldFromObject;
uniform mat3 normalWorldFromObject;
uniform mat4 viewFromWorld;
uniform mat4 clipFromView;

out vec3 posWorld;
out vec3 normalWorld;

void main() {
    vec4 p = worldFromObject * vec4(inPosObject, 1.0);
    posWorld = p.xyz;
    normalWorld = normalWorldFromObject * inNormalObject;
    gl_Position = clipFromView * (viewFromWorld * p);
}
