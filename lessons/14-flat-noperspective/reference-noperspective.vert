#version 330 core
// reference-noperspective.vert: uv declared noperspective: interpolated linearly in screen space (eq. 14.10).
in vec3 inPosObject;
in vec2 inUv;

uniform mat4 worldFromObject;
uniform mat4 viewFromWorld;
uniform mat4 clipFromView;

noperspective out vec2 uv;

void main() {
    uv = inUv;
    gl_Position = clipFromView * (viewFromWorld * (worldFromObject * vec4(inPosObject, 1.0)));
}
