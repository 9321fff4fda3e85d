#version 330 core
// loop_nan.vert: the position given straight in clip space (the scene's
// matrices unused), so that a test knows every fragment's window position.
in vec3 inPosObject;

void main() {
    vec4 posClip = vec4(inPosObject.xy, 0.5, 1.0);
    gl_Position = posClip;
}
