// The interpreter's operators (GLSL 4.50 §5) on values worked out by hand.
// Inputs come through varyings or uniforms so that glslang cannot fold them.
#include <cmath>

#include "shader_test_util.h"

using namespace shadertest;

TEST(ShaderOperators, FloatArithmeticIsRoundedPerOperation) {
    auto s = build(R"(#version 130
in float a; in float b;
out vec4 c;
void main() { c = vec4(a + b, a - b, a * b, a / b); }
)");
    ASSERT_TRUE(s);
    Fragments f(s->varyingLayout().floatCount);
    for (int l = 0; l < kLanes; ++l) {
        f.slots[0][l] = 1.0f + float(l);
        f.slots[1][l] = 3.0f;
    }
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        float a = 1.0f + float(l);
        EXPECT_EQ(f.color(0, l), a + 3.0f);
        EXPECT_EQ(f.color(1, l), a - 3.0f);
        EXPECT_EQ(f.color(2, l), a * 3.0f);
        EXPECT_EQ(f.color(3, l), a / 3.0f);  // 1/3 rounded once: not 1 * (1/3)
    }
    EXPECT_EQ(f.color(3, 0), 1.0f / 3.0f);
}

TEST(ShaderOperators, IntegerDivisionModuloShiftsAndBits) {
    auto s = build(R"(#version 130
uniform int a; uniform int b; uniform uint ua; uniform uint ub;
out vec4 c;
void main() {
    c = vec4(float(a / b), float(a % b), float((a << 3) | 1), float(a >> 1));
}
)");
    ASSERT_TRUE(s);
    int32_t a = -7, b = 2;
    ASSERT_TRUE(s->setUniform("a", &a, 1));
    ASSERT_TRUE(s->setUniform("b", &b, 1));
    Fragments f(0);
    f.run(*s);
    EXPECT_EQ(f.color(0, 0), -3.0f);   // §5.9: truncation toward zero
    // −7 % 2: llvmpipe takes Mesa's umod of the bits (measured: −7 % 3 = 0,
    // −6 % 3 = 1, −8 % 3 = 2, −7 % −3 = −7): 4294967289 % 2 = 1 (C would give −1).
    EXPECT_EQ(f.color(1, 0), 1.0f);
    EXPECT_EQ(f.color(2, 0), -55.0f);  // −56 | 1
    EXPECT_EQ(f.color(3, 0), -4.0f);   // arithmetic shift of a signed int
}

TEST(ShaderOperators, IntegerDivisionByZeroDoesNotTrap) {
    auto s = build(R"(#version 130
uniform int a; uniform int zero; uniform uint ua; uniform uint uzero;
out ivec4 c;  // an integer output: the colour slots hold its bits
void main() {
    c = ivec4(a / zero, int(ua / uzero), int(ua % uzero), (-2147483647 - 1) / (zero - 1));
}
)");
    ASSERT_TRUE(s);
    int32_t a = 7, zero = 0;
    uint32_t ua = 7, uzero = 0;
    s->setUniform("a", &a, 1);
    s->setUniform("zero", &zero, 1);
    s->setUniform("ua", &ua, 1);
    s->setUniform("uzero", &uzero, 1);
    Fragments f(0);
    f.run(*s);
    // llvmpipe (gallivm lp_bld_nir.c do_int_divide / do_int_mod; the same
    // values measured on Mesa 22.3 through transform feedback): a zero divisor
    // is made all ones; signed x/0 is then masked to 0, unsigned x/0 and x%0
    // are 0xffffffff; INT_MIN / −1 divides by 1.
    EXPECT_EQ(f.colorBits(0, 0), 0);
    EXPECT_EQ(uint32_t(f.colorBits(1, 0)), 0xffffffffu);
    EXPECT_EQ(uint32_t(f.colorBits(2, 0)), 0xffffffffu);
    EXPECT_EQ(f.colorBits(3, 0), INT32_MIN);
}

TEST(ShaderOperators, ComparisonsLogicAndTernaryPerLane) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    bool big = a > 3.5;
    bool mid = a >= 2.0 && a <= 5.0;
    c = vec4(big ? 1.0 : 0.0, mid ? 1.0 : 0.0, (big || a == 0.0) ? 2.0 : -2.0, float(!(a != 4.0)));
}
)");
    ASSERT_TRUE(s);
    Fragments f(s->varyingLayout().floatCount);
    for (int l = 0; l < kLanes; ++l) f.slots[0][l] = float(l);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), l > 3.5 ? 1.0f : 0.0f) << l;
        EXPECT_EQ(f.color(1, l), (l >= 2 && l <= 5) ? 1.0f : 0.0f) << l;
        EXPECT_EQ(f.color(2, l), (l > 3.5 || l == 0) ? 2.0f : -2.0f) << l;
        EXPECT_EQ(f.color(3, l), l == 4 ? 1.0f : 0.0f) << l;
    }
}

TEST(ShaderOperators, ShortCircuitSkipsTheRightSidePerLane) {
    // §5.9: the right operand of && is evaluated only where the left one is true.
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    int count = 0;
    bool r = a > 2.0 && (++count > 0);
    bool q = a > 5.0 || (++count > 5);
    c = vec4(float(count), float(r), float(q), 0.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f(s->varyingLayout().floatCount);
    for (int l = 0; l < kLanes; ++l) f.slots[0][l] = float(l);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        int count = (l > 2 ? 1 : 0) + (l > 5 ? 0 : 1);
        EXPECT_EQ(f.color(0, l), float(count)) << l;
        EXPECT_EQ(f.color(1, l), l > 2 ? 1.0f : 0.0f) << l;
        EXPECT_EQ(f.color(2, l), l > 5 ? 1.0f : 0.0f) << l;
    }
}

TEST(ShaderOperators, MatrixTimesVectorAndMatrix) {
    auto s = build(R"(#version 130
uniform mat2 m; uniform vec2 v;
out vec4 c;
void main() {
    vec2 mv = m * v;          // columns scaled by v's components: (1·5 + 3·6, 2·5 + 4·6)
    vec2 vm = v * m;          // dot(v, column): (5·1 + 6·2, 5·3 + 6·4)
    mat2 mm = m * m;          // [[1,2],[3,4]]² column-major: col0 = (7, 10), col1 = (15, 22)
    c = vec4(mv.x + 100.0 * vm.x, mv.y + 100.0 * vm.y, mm[0][1], mm[1][0]);
}
)");
    ASSERT_TRUE(s);
    float m[4] = {1, 2, 3, 4}, v[2] = {5, 6};
    ASSERT_TRUE(s->setUniform("m", m, 4));
    ASSERT_TRUE(s->setUniform("v", v, 2));
    Fragments f(0);
    f.run(*s);
    EXPECT_EQ(f.color(0, 0), 23.0f + 100.0f * 17.0f);
    EXPECT_EQ(f.color(1, 0), 34.0f + 100.0f * 39.0f);
    EXPECT_EQ(f.color(2, 0), 10.0f);
    EXPECT_EQ(f.color(3, 0), 15.0f);
}

TEST(ShaderOperators, ConstructorsAndConversions) {
    auto s = build(R"(#version 130
uniform float x; uniform int i;
out vec4 c;
void main() {
    mat3 d = mat3(x);                  // x on the diagonal
    mat2 t = mat2(mat3(1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0) * x);  // upper-left 2×2
    ivec2 iv = ivec2(vec2(x, -x));     // truncation toward zero
    bvec2 bv = bvec2(i, 0);
    c = vec4(d[1][1] + d[0][1], t[1][0], float(iv.x * 10 + iv.y), float(bv.x) + float(bv.y) * 2.0);
}
)");
    ASSERT_TRUE(s);
    float x = 2.75f;
    int32_t i = 5;
    s->setUniform("x", &x, 1);
    s->setUniform("i", &i, 1);
    Fragments f(0);
    f.run(*s);
    EXPECT_EQ(f.color(0, 0), 2.75f);
    EXPECT_EQ(f.color(1, 0), 4.0f * 2.75f);
    EXPECT_EQ(f.color(2, 0), 2.0f * 10.0f - 2.0f);
    EXPECT_EQ(f.color(3, 0), 1.0f);
}

// The right side is read whole before the left is written (GLSL 4.50 §5.8):
// `v = v.wzyx` reverses v, and `v.xy = v.yx` swaps (piglit's glsl-fs-swizzle-1
// once read the v.y it had just written).
TEST(ShaderOperators, SelfSwizzleAssignmentReadsBeforeItWrites) {
    auto s = build(R"(#version 130
uniform vec4 u;
out vec4 c;
void main() {
    vec4 v = u;
    v = v.wzyx;     // (4, 3, 2, 1)
    v.xy = v.yx;    // (3, 4, 2, 1)
    c = v;
}
)");
    ASSERT_TRUE(s);
    float u[4] = {1, 2, 3, 4};
    s->setUniform("u", u, 4);
    Fragments f(0);
    f.run(*s);
    EXPECT_EQ(f.color(0, 0), 3.0f);
    EXPECT_EQ(f.color(1, 0), 4.0f);
    EXPECT_EQ(f.color(2, 0), 2.0f);
    EXPECT_EQ(f.color(3, 0), 1.0f);
}

// An assignment's value is its left side after the store (§5.8): in
// `a = (v = v.wzyx)` a gets the reversed v, not the registers the store wrote over;
// the same through a dynamic index, where the store may write any element.
TEST(ShaderOperators, ChainedSelfSwizzleAssignmentYieldsTheStoredValue) {
    auto s = build(R"(#version 130
uniform vec4 u;
uniform int k;
out vec4 c;
void main() {
    vec4 v = u;
    vec4 a = (v = v.wzyx);          // (4, 3, 2, 1)
    vec4 arr[2];
    arr[0] = u; arr[1] = u;
    vec4 b = (arr[k] = arr[k].yxwz); // (2, 1, 4, 3)
    c = a * 10.0 + b;               // (42, 31, 24, 13)
}
)");
    ASSERT_TRUE(s);
    float u[4] = {1, 2, 3, 4};
    s->setUniform("u", u, 4);
    int k = 1;
    s->setUniform("k", &k, 1);
    Fragments f(0);
    f.run(*s);
    EXPECT_EQ(f.color(0, 0), 42.0f);
    EXPECT_EQ(f.color(1, 0), 31.0f);
    EXPECT_EQ(f.color(2, 0), 24.0f);
    EXPECT_EQ(f.color(3, 0), 13.0f);
}

TEST(ShaderOperators, SwizzleWritesAndCompoundAssignment) {
    auto s = build(R"(#version 130
uniform vec4 u;
out vec4 c;
void main() {
    vec4 v = u;
    v.zx = vec2(10.0, 20.0);   // v = (20, u.y, 10, u.w)
    v.yw *= 2.0;
    v.x -= 1.0;
    v++;
    c = v;
}
)");
    ASSERT_TRUE(s);
    float u[4] = {1, 2, 3, 4};
    s->setUniform("u", u, 4);
    Fragments f(0);
    f.run(*s);
    EXPECT_EQ(f.color(0, 0), 20.0f);
    EXPECT_EQ(f.color(1, 0), 5.0f);
    EXPECT_EQ(f.color(2, 0), 11.0f);
    EXPECT_EQ(f.color(3, 0), 9.0f);
}

TEST(ShaderOperators, DoublesAndUintsKeepTheirOwnArithmetic) {
    auto s = build(R"(#version 400
uniform double x; uniform uint u;
out vec4 c;
void main() {
    double tiny = (x + 1.0e-10LF) - x;      // survives in double, 0 in float
    dvec2 v = dvec2(x) * 3.0LF;
    uint wrapped = u + 4294967295u;          // u − 1 modulo 2^32
    c = vec4(float(tiny), float(v.y), float(wrapped), float(u >> 1u));
}
)");
    ASSERT_TRUE(s);
    double x = 1.0 / 3.0;
    uint32_t u = 5;
    ASSERT_TRUE(s->setUniform("x", &x, 1));
    ASSERT_TRUE(s->setUniform("u", &u, 1));
    Fragments f(0);
    f.run(*s);
    EXPECT_EQ(f.color(0, 0), float((x + 1.0e-10) - x));
    EXPECT_NE(f.color(0, 0), 0.0f);
    EXPECT_EQ(f.color(1, 0), float(x * 3.0));
    EXPECT_EQ(f.color(2, 0), 4.0f);
    EXPECT_EQ(f.color(3, 0), 2.0f);
}
