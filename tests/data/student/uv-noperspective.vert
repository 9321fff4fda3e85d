#version 330 core
// A right answer to lesson 14, task 1 (tests/data/student).
in vec3 inPosObject;
in vec2 inUv;

uniform mat4 worldFromObject;
uniform mat4 viewFromWorld;
uniform mat4 clipFromView;

noperspective
out vec2 uv;  // a learner's noperspective

void main() {
    uv = inUv;
    gl_Position = clipFromView * (viewFromWorld * (worldFromObject * vec4(inPosObject, 1.0)));
}
