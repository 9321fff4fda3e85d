#version 330 core
// A wrong answer to lesson 14, task 1: flat where noperspective is asked.
in vec3 inPosObject;
in vec2 inUv;

uniform mat4 worldFromObject;
uniform mat4 viewFromWorld;
uniform mat4 clipFromView;

flat out vec2 uv;

void main() {
    uv = inUv;
    gl_Position = clipFromView * (viewFromWorld * (worldFromObject * vec4(inPosObject, 1.0)));
}
