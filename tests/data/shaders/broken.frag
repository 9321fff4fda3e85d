#version 330 core
// broken.frag: an error on line 9 (an undeclared name), for the tests.
uniform vec3 Cd;
out vec4 fragColor;

void main() {
    vec3 rgb = Cd;
    rgb *= 0.5;
    fragColor = vec4(rgb * brightness, 1.0);
}
