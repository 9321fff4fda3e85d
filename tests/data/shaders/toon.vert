#version 330 core
// toon.vert: written for pipelens' scenes by the documented names only
// (docs/shader-uniforms.md). No layout(location): the engines bind inPosObject
// and inNormalObject to locations 0 and 1 (declared here in the other order, so
// that a linker's own assignment would put them the wrong way round).
in vec3 inNormalObject;
in vec3 inPosObject;

uniform mat4 worldFromObject;
uniform mat3 normalWorldFromObject;
uniform mat4 viewFromWorld;
uniform mat4 clipFromView;

out vec3 toonNormalWorld;
out vec3 toonPosWorld;

void main() {
    vec4 posWorld = worldFromObject * vec4(inPosObject, 1.0);
    toonPosWorld = posWorld.xyz;
    toonNormalWorld = normalWorldFromObject * inNormalObject;
    gl_Position = clipFromView * (viewFromWorld * posWorld);
}
