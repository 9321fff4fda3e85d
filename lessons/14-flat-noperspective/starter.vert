#version 330 core
// starter.vert: uv declared without a qualifier, so smooth (perspective-correct). The tasks ask you to declare it noperspective, then flat, in both files (lesson.md).
in vec3 inPosObject;
in vec2 inUv;

uniform mat4 worldFromObject;
uniform mat4 viewFromWorld;
uniform mat4 clipFromView;

out vec2 uv;

void main() {
    uv = inUv;
    gl_Position = clipFromView * (viewFromWorld * (worldFromObject * vec4(inPosObject, 1.0)));
}
