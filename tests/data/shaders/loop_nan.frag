#version 330 core
// loop_nan.frag: a loop, two nested loops, a NaN and a discard, every value
// driven by gl_FragCoord alone, so that a test can work them out by hand at a
// pixel (tests/gui_line_view_test.cpp) and check the line-by-line view.
out vec4 fragColor;

void main() {
    float x = gl_FragCoord.x;
    float sum = 0.0;
    for (int i = 0; i < 3; ++i) {
        float term = x * float(i + 1);
        sum += term;
    }
    float grid = 0.0;
    for (int a = 0; a < 2; ++a) {
        for (int b = 0; b < 2; ++b) {
            grid += float(a * 2 + b) * gl_FragCoord.y;
        }
    }
    // sqrt of a negative number is NaN (GLSL 4.50 §8.2: undefined; IEEE and
    // both engines give NaN) wherever sum < 1000, i.e. for x < 1000 / 6.
    float root = sqrt(sum - 1000.0);
    float shade = isnan(root) ? 0.25 : 0.75;
    if (gl_FragCoord.x < 8.0) discard;
    fragColor = vec4(fract(sum / 64.0), shade, fract(grid / 256.0), 1.0);
}
