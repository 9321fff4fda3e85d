#version 450 core
// pattern.vert: explicit locations (as lit.vert), uv passed on noperspective.
layout(location = 0) in vec3 inPosObject;
layout(location = 1) in vec3 inNormalObject;
layout(location = 3) in vec2 inUv;

uniform mat4 worldFromObject;
uniform mat3 normalWorldFromObject;
uniform mat4 viewFromWorld;
uniform mat4 clipFromView;

out vec2 patternUv;
noperspective out vec2 screenUv;
flat out int meshTag;
out vec3 patternNormal;

void main() {
    vec4 posWorld = worldFromObject * vec4(inPosObject, 1.0);
    patternUv = inUv;
    patternNormal = normalWorldFromObject * inNormalObject;
    gl_Position = clipFromView * (viewFromWorld * posWorld);
    screenUv = gl_Position.xy / gl_Position.w;
    meshTag = gl_VertexID % 2;
}
