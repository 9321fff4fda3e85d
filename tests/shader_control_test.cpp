// Control flow with divergent lanes (each lane a different path, as on a
// SIMD GPU), functions with in/out/inout (§6.1.1), structs, arrays and
// dynamic indexing (§5.7), switch. Expected values are worked by hand.
#include "shader_test_util.h"

using namespace shadertest;

namespace {
// Slot 0 of every test: lane l gets the value l.
Fragments laneNumbers(GlslInterpreter& s) {
    Fragments f(s.varyingLayout().floatCount);
    for (int l = 0; l < kLanes; ++l) f.slots[0][l] = float(l);
    return f;
}
}  // namespace

TEST(ShaderControl, LoopTripCountDiffersPerLane) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    int n = int(a);
    float sum = 0.0;
    int trips = 0;
    for (int i = 0; i < n; ++i) { sum += float(i); trips++; }
    c = vec4(sum, float(trips), 0.0, 0.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), float(l * (l - 1) / 2)) << l;  // 0 + 1 + … + (l − 1)
        EXPECT_EQ(f.color(1, l), float(l)) << l;
    }
}

TEST(ShaderControl, BreakAndContinueInSomeLanes) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    int k = int(a);
    int sum = 0;
    int i = 0;
    while (true) {
        i++;
        if (i == 3) continue;    // every lane skips 3
        if (i > k) break;        // lane l leaves after i = l + 1
        sum += i;
    }
    int d = 0;
    do { d += 2; } while (d < k);
    c = vec4(float(sum), float(i), float(d), 0.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        int sum = 0;
        for (int i = 1; i <= l; ++i)
            if (i != 3) sum += i;
        int breakAt = l + 1 == 3 ? 4 : l + 1;  // i = 3 continues before the break test
        int d = 0;
        do d += 2; while (d < l);
        EXPECT_EQ(f.color(0, l), float(sum)) << l;
        EXPECT_EQ(f.color(1, l), float(breakAt)) << l;
        EXPECT_EQ(f.color(2, l), float(d)) << l;
    }
}

TEST(ShaderControl, DiscardInSomeLanes) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    c = vec4(1.0);
    int n = int(a);
    if ((n & 1) == 1) discard;
    c = vec4(a);
}
)");
    ASSERT_TRUE(s);
    EXPECT_TRUE(s->usesDiscard());
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.out.discarded[l], (l & 1) ? -1 : 0) << l;
        if (!(l & 1)) EXPECT_EQ(f.color(0, l), float(l));
    }
}

TEST(ShaderControl, DiscardInsideALoopStopsThatLaneOnly) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    float x = 0.0;
    for (int i = 0; i < 6; ++i) {
        if (i == int(a)) discard;
        x += 1.0;
    }
    c = vec4(x);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.out.discarded[l], l < 6 ? -1 : 0) << l;
        if (l >= 6) EXPECT_EQ(f.color(0, l), 6.0f) << l;
    }
}

TEST(ShaderControl, FunctionsWithOutInoutAndEarlyReturn) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void split(in float x, out float whole, inout float acc) {
    whole = float(int(x) / 2);
    acc += x;
    x = 100.0;                    // a copy: the caller's value is untouched
}
float clampedTwice(float x) {
    if (x > 4.0) return 4.0;      // some lanes return early
    return x * 2.0;
}
void main() {
    float w = -1.0, acc = 10.0, keep = a;
    split(keep, w, acc);
    c = vec4(w, acc, keep, clampedTwice(a));
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), float(l / 2)) << l;
        EXPECT_EQ(f.color(1, l), 10.0f + float(l)) << l;
        EXPECT_EQ(f.color(2, l), float(l)) << l;
        EXPECT_EQ(f.color(3, l), l > 4 ? 4.0f : 2.0f * float(l)) << l;
    }
}

// An out argument's place is fixed before the call (§6.1.1): f(i, v[i]) copies
// back into v[old i] although the body sets i to 0; an out int passed a float is
// converted on the way back, and the call keeps its return value (glslang writes
// such a call as a comma list: piglit's out-parameter-indexing and
// qualifiers/vs-out-conversion-* once failed on the model).
TEST(ShaderControl, OutArgumentsKeepTheirPlaceAndConvertOnTheWayBack) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void zeroAndSet(inout int i, inout float x) { i = 0; x = 1.0; }
float fourAndHalf(out int x) { x = 4; return 0.5; }
void sevenAndZero(inout int i, out int x) { x = 7; i = 0; }
void main() {
    int i = int(a) % 4;
    vec4 v = vec4(0.0);
    zeroAndSet(i, v[i]);
    float asFloat;
    float returned = fourAndHalf(asFloat);
    int j = int(a) % 4;
    vec4 w = vec4(0.0);
    sevenAndZero(j, w[j]);
    c = vec4(v[int(a) % 4] + float(i) * 100.0, returned, asFloat, w[int(a) % 4] + dot(w, vec4(1.0)));
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), 1.0f) << l;  // v[l % 4] = 1, and i is 0 after the call
        EXPECT_EQ(f.color(1, l), 0.5f) << l;
        EXPECT_EQ(f.color(2, l), 4.0f) << l;
        EXPECT_EQ(f.color(3, l), 14.0f) << l;  // w[l % 4] = 7 and no other element written
    }
}

TEST(ShaderControl, StructsArraysAndDynamicIndexing) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
struct Light { vec3 position; float power; };
uniform Light lights[3];
void main() {
    int i = int(a) % 3;             // lane l reads light l mod 3
    float table[4];
    for (int k = 0; k < 4; ++k) table[k] = float(k * k);
    table[int(a) % 4] = -1.0;       // a per-lane write
    Light l = lights[i];
    mat2 m = mat2(1.0, 2.0, 3.0, 4.0);
    c = vec4(l.position.y + l.power, table[(int(a) + 1) % 4], table[int(a) % 4], m[i % 2][1]);
}
)");
    ASSERT_TRUE(s);
    for (int k = 0; k < 3; ++k) {
        float p[3] = {0.0f, float(10 * k), 0.0f}, power = float(k) + 0.5f;
        ASSERT_TRUE(s->setUniform("lights[" + std::to_string(k) + "].position", p, 3));
        ASSERT_TRUE(s->setUniform("lights[" + std::to_string(k) + "].power", &power, 1));
    }
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        int i = l % 3;
        int next = (l + 1) % 4;
        EXPECT_EQ(f.color(0, l), float(10 * i) + float(i) + 0.5f) << l;
        EXPECT_EQ(f.color(1, l), float(next * next)) << l;
        EXPECT_EQ(f.color(2, l), -1.0f) << l;
        EXPECT_EQ(f.color(3, l), i % 2 ? 4.0f : 2.0f) << l;
    }
}

TEST(ShaderControl, ArraysOfArraysAndArrayOfStructWrites) {
    auto s = build(R"(#version 430
in float a;
out vec4 c;
struct S { int n; vec2 v[2]; };
void main() {
    float grid[2][3];
    for (int r = 0; r < 2; ++r)
        for (int k = 0; k < 3; ++k) grid[r][k] = float(r * 10 + k);
    int r = int(a) % 2, k = int(a) % 3;
    S s[2];
    s[r].v[1] = vec2(a, -a);
    s[1 - r].v[1] = vec2(7.0);
    c = vec4(grid[r][k], s[0].v[1].x, s[1].v[1].y, float(grid.length() * 10 + grid[0].length()));
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        int r = l % 2, k = l % 3;
        EXPECT_EQ(f.color(0, l), float(r * 10 + k)) << l;
        EXPECT_EQ(f.color(1, l), r == 0 ? float(l) : 7.0f) << l;
        EXPECT_EQ(f.color(2, l), r == 1 ? -float(l) : 7.0f) << l;
        EXPECT_EQ(f.color(3, l), 23.0f) << l;
    }
}

// Three per-lane indices in one write (piglit's variable-indexing/*-index-col-row-wr):
// m[i][c][r] = v lands in element i, column c, row r of that lane and nowhere else.
TEST(ShaderControl, ThreeDynamicIndicesWriteInPlace) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    mat2 m[3];
    for (int k = 0; k < 3; ++k) m[k] = mat2(0.0);
    int i = int(a) % 3, col = int(a) % 2, row = (int(a) / 2) % 2;
    m[i][col][row] = a + 1.0;
    float sum = 0.0;
    for (int k = 0; k < 3; ++k) sum += m[k][0][0] + m[k][0][1] + m[k][1][0] + m[k][1][1];
    c = vec4(m[i][col][row], sum, m[(i + 1) % 3][col][row], 0.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), float(l) + 1.0f) << l;  // written where it was aimed
        EXPECT_EQ(f.color(1, l), float(l) + 1.0f) << l;  // and only there
        EXPECT_EQ(f.color(2, l), 0.0f) << l;
    }
}

TEST(ShaderControl, SwitchWithFallThroughAndDefault) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    int x = 0;
    switch (int(a)) {
        case 1: x += 1;             // falls through to 2
        case 2: x += 10; break;
        case 5: x = 50; break;
        default: x = -1;
    }
    c = vec4(float(x));
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    int expected[8] = {-1, 11, 10, -1, -1, 50, -1, -1};
    for (int l = 0; l < kLanes; ++l) EXPECT_EQ(f.color(0, l), float(expected[l])) << l;
}

TEST(ShaderControl, DerivativesAreDifferencesInsideEachQuad) {
    auto s = build(R"(#version 130
out vec4 c;
void main() {
    float v = gl_FragCoord.x * gl_FragCoord.x + 3.0 * gl_FragCoord.y;
    c = vec4(dFdx(v), dFdy(v), fwidth(v), 0.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f(0);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        // Quads at x = 0,1 (lanes 0–3) and x = 2,3 (lanes 4–7); centres at +0.5.
        float x0 = float((l / 4) * 2) + 0.5f, x1 = x0 + 1.0f;
        EXPECT_EQ(f.color(0, l), x1 * x1 - x0 * x0) << l;
        EXPECT_EQ(f.color(1, l), 3.0f) << l;
        EXPECT_EQ(f.color(2, l), x1 * x1 - x0 * x0 + 3.0f) << l;
    }
}

TEST(ShaderControl, ALoopThatNeverEndsStopsInBoundedTime) {
    // Lanes 0–3 leave at once; lanes 4–7 loop for ever (a GPU would hang). The
    // run stops after kMaxLoopIterations (its outputs are then whatever they
    // were: undefined, as the GL's would be) and says so.
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    float x = 0.0;
    while (a > 3.5) { x += 1.0; }
    c = vec4(7.0, x, 0.0, 0.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    EXPECT_EQ(s->stoppedRuns(), 1u);
    for (int l = 0; l < kLanes; ++l) f.slots[0][l] = 0.0f;  // now every lane leaves: a normal run
    f.run(*s);
    EXPECT_EQ(s->stoppedRuns(), 1u);
    EXPECT_EQ(f.color(0, 5), 7.0f);
}

TEST(ShaderControl, ProceduralPatternWithBuiltinsLoopsAndFunctions) {
    // A shader written elsewhere in style: a checkerboard from floor/mod, a
    // toon quantisation in a helper, and a loop of step() sums. Lane l sits
    // at x = l + 0.25, so every value is worked by hand below.
    auto s = build(R"(#version 330
in float a;
out vec4 c;
float toon(float v, int levels) { return floor(v * float(levels)) / float(levels); }
void main() {
    float x = a + 0.25;
    float checker = mod(floor(x) + floor(x * 0.5), 2.0);
    float stairs = 0.0;
    for (int k = 1; k <= 4; ++k) stairs += step(float(k), x);
    if (checker > 0.5 && x > 6.0) discard;
    c = vec4(checker, toon(x / 8.0, 4), stairs, clamp(x, 1.0, 3.0));
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        float x = float(l) + 0.25f;
        float checker = float((l + l / 2) % 2);
        bool discarded = checker > 0.5f && x > 6.0f;
        EXPECT_EQ(f.out.discarded[l], discarded ? -1 : 0) << l;
        if (discarded) continue;
        EXPECT_EQ(f.color(0, l), checker) << l;
        EXPECT_EQ(f.color(1, l), float(int(x / 2.0f)) / 4.0f) << l;  // floor(4·x/8)/4
        EXPECT_EQ(f.color(2, l), float(std::min(l, 4))) << l;        // k ≤ x for k = 1…min(l, 4)
        EXPECT_EQ(f.color(3, l), std::min(std::max(x, 1.0f), 3.0f)) << l;
    }
}
