// Stores without the execution mask (core/shader/lowering_scope.cpp) and the
// moves folded into their producers (compact.cpp): the cases where writing all
// eight lanes would be wrong, each with divergent lanes. Lane l has a = l;
// every expected value is worked by hand from the GLSL semantics.
#include "shader_test_util.h"

using namespace shadertest;

namespace {
Fragments laneNumbers(GlslInterpreter& s) {
    Fragments f(s.varyingLayout().floatCount);
    for (int l = 0; l < kLanes; ++l) f.slots[0][l] = float(l);
    return f;
}
}  // namespace

// x is declared before the loop (no initializer) and used only in its body:
// its block of uses is the body, but its first use there is an `if`, so the body's
// `x = 2.0` must keep lanes that continued (x keeps their value of last
// iteration, read in the next one).
TEST(ShaderUnmasked, VariableCarriedAcrossIterationsKeepsContinuedLanes) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    float x;
    float sum = 0.0;
    for (int i = 0; i < 3; ++i) {
        if (i == 0) x = 1.0;
        sum += x;
        if (i == 1 && a >= 4.0) continue;
        x = 2.0 + float(i);
    }
    c = vec4(sum, x, 0.0, 0.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        // i=0: x=1, sum=1, x=2.  i=1: sum=3; lanes a≥4 continue (x stays 2), others x=3.
        // i=2: sum += x (2 or 3); x = 4.
        const float sum = l >= 4 ? 5.0f : 6.0f;
        EXPECT_EQ(f.color(0, l), sum) << l;
        EXPECT_EQ(f.color(1, l), 4.0f) << l;
    }
}

// A variable declared inside a divergent `if`: the lanes outside it keep the
// value they never see (their c is from the other side).
TEST(ShaderUnmasked, LocalOfOneSideOfADivergentIf) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    c = vec4(-1.0);
    if (a < 3.0) {
        vec2 t = vec2(a, a * 2.0);
        t = t + 1.0;
        c = vec4(t, 0.0, 0.0);
    } else {
        vec2 t = vec2(10.0);
        c = vec4(t, a, 0.0);
    }
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        const float a = float(l);
        EXPECT_EQ(f.color(0, l), l < 3 ? a + 1.0f : 10.0f) << l;
        EXPECT_EQ(f.color(1, l), l < 3 ? a * 2.0f + 1.0f : 10.0f) << l;
        EXPECT_EQ(f.color(2, l), l < 3 ? 0.0f : a) << l;
    }
}

// An early return in some lanes: the function's result and the store after
// the return must leave those lanes' result alone; the only-return rule does
// not apply (two returns).
TEST(ShaderUnmasked, EarlyReturnInSomeLanes) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
float f(float x) {
    float y = x * 3.0;
    if (x > 4.0) return -y;
    y = y + 1.0;
    return y;
}
float g(float x) {
    float z = x + 0.5;
    return z * 2.0;
}
void main() {
    float r = f(a);
    float q = g(a);
    c = vec4(r, q, 0.0, 0.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        const float a = float(l);
        EXPECT_EQ(f.color(0, l), l > 4 ? -(a * 3.0f) : a * 3.0f + 1.0f) << l;
        EXPECT_EQ(f.color(1, l), (a + 0.5f) * 2.0f) << l;
    }
}

// A switch body adds lanes back at each case label (fall-through): a variable
// of the switch body's own statements must stay masked.
TEST(ShaderUnmasked, SwitchFallThrough) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    int k = int(a);
    float v = 0.0;
    switch (k & 3) {
        case 0:
            v = 10.0;
        case 1:
            v = v + 1.0;
            break;
        default:
            v = 5.0;
    }
    c = vec4(v, 0.0, 0.0, 0.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        const int k = l & 3;
        const float v = k == 0 ? 11.0f : (k == 1 ? 1.0f : 5.0f);
        EXPECT_EQ(f.color(0, l), v) << l;
    }
}

// Chained assignment `a = b = e`: the temporary of e is read twice, so the
// first store may not take it over; and a swizzled self-copy whose
// components overlap.
TEST(ShaderUnmasked, ChainedAssignmentAndOverlappingSwizzle) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    float p;
    float q;
    p = q = a * 2.0 + 1.0;
    vec3 w = vec3(a, a + 1.0, a + 2.0);
    w.yz = w.xy * 10.0;
    c = vec4(p, q, w.y, w.z);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        const float a = float(l);
        EXPECT_EQ(f.color(0, l), a * 2.0f + 1.0f) << l;
        EXPECT_EQ(f.color(1, l), a * 2.0f + 1.0f) << l;
        EXPECT_EQ(f.color(2, l), a * 10.0f) << l;          // old w.x
        EXPECT_EQ(f.color(3, l), (a + 1.0f) * 10.0f) << l; // old w.y
    }
}

// The float built-ins run inline (lowering_inline.cpp): a few values by hand.
TEST(ShaderUnmasked, InlineBuiltins) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    vec3 v = vec3(3.0, 4.0, 0.0) * a;
    vec3 r = reflect(vec3(1.0, -1.0, 0.0), vec3(0.0, 1.0, 0.0));
    c = vec4(length(v), dot(v, vec3(1.0)), clamp(a - 2.0, 0.0, 3.0) + fract(a * 0.25), r.y + max(a, 5.0));
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        const float a = float(l);
        EXPECT_EQ(f.color(0, l), 5.0f * a) << l;  // |(3a, 4a, 0)|, exact for these a
        EXPECT_EQ(f.color(1, l), 7.0f * a) << l;
        const float clamped = std::min(std::max(a - 2.0f, 0.0f), 3.0f);
        EXPECT_EQ(f.color(2, l), clamped + float(l % 4) * 0.25f) << l;
        EXPECT_EQ(f.color(3, l), 1.0f + std::max(a, 5.0f)) << l;  // reflect: y flips to +1
    }
}
