// The fragment program specialized for a draw's uniforms (specialize.cpp):
// a loop with a uniform trip count unrolled, gathers by its counter resolved,
// uniform selects decided, per-lane branches kept with the values both paths
// need; a loop whose trip count is per lane makes it give up. Lane l has
// a = l; every expected value is worked by hand from the GLSL, for two
// settings of the uniforms (set between two draws).
#include "shader_test_util.h"

#include "shader/program.h"

using namespace shadertest;
using pl::shader::Base;
using pl::shader::BasicType;
using pl::shader::Program;
using pl::shader::opcode;

namespace {

Fragments laneNumbers(GlslInterpreter& s) {
    Fragments f(s.varyingLayout().floatCount);
    for (int l = 0; l < kLanes; ++l) f.slots[0][l] = float(l);
    return f;
}

bool hasBackwardJump(const Program& p) {
    for (size_t i = 0; i < p.code.size(); ++i)
        if (p.code[i].op == opcode(Base::Jump, BasicType::Bool) && size_t(p.code[i].c) <= i) return true;
    return false;
}

// A light loop in miniature: a uniform count, arrays read by the counter, a
// select on a uniform array element, and a per-lane branch inside.
const char* kLoop = R"(#version 130
uniform int count;
uniform float w[4];
uniform int kind[4];
in float a;
out vec4 c;
void main() {
    float sum = 0.0;
    float big = 0.0;
    for (int i = 0; i < count; ++i) {
        float v = kind[i] == 1 ? w[i] * 2.0 : w[i];
        if (a > 3.0) big += v;
        sum += v;
    }
    c = vec4(sum, big, a, 1.0);
}
)";

}  // namespace

TEST(ShaderSpecialize, UniformLoopUnrolledAcrossTwoDraws) {
    auto s = build(kLoop);
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    const float w[4] = {1.0f, 2.0f, 4.0f, 8.0f};
    const int kind[4] = {0, 1, 0, 1};
    ASSERT_TRUE(s->setUniform("w", w, 4));
    ASSERT_TRUE(s->setUniform("kind", kind, 4));
    const int three = 3;
    ASSERT_TRUE(s->setUniform("count", &three, 1));
    f.run(*s);
    const Program* special = s->specializedFragmentProgram();
    ASSERT_NE(special, nullptr);
    EXPECT_FALSE(hasBackwardJump(*special));  // the loop is unrolled
    EXPECT_TRUE(hasBackwardJump(s->fragmentProgram()));
    for (int l = 0; l < kLanes; ++l) {
        // v = 1, 2·2 = 4, 4: sum 9; big only where a > 3.
        EXPECT_EQ(f.color(0, l), 9.0f) << l;
        EXPECT_EQ(f.color(1, l), l > 3 ? 9.0f : 0.0f) << l;
        EXPECT_EQ(f.color(2, l), float(l)) << l;
    }
    const int four = 4;  // the next draw: one more light, of kind 1
    ASSERT_TRUE(s->setUniform("count", &four, 1));
    f.run(*s);
    ASSERT_NE(s->specializedFragmentProgram(), nullptr);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), 25.0f) << l;  // 9 + 8·2
        EXPECT_EQ(f.color(1, l), l > 3 ? 25.0f : 0.0f) << l;
    }
    const int none = 0;
    ASSERT_TRUE(s->setUniform("count", &none, 1));
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) EXPECT_EQ(f.color(0, l), 0.0f) << l;
}

// A value known before a per-lane branch that one side overwrites: the lanes
// that skip the side read it from its register, which must hold it. A value
// a call inside the side needs in its register (a built-in's argument) is not
// in it for the lanes that skipped: after the branch it is written again.
TEST(ShaderSpecialize, KnownValuesReachBothSidesOfAPerLaneBranch) {
    auto s = build(R"(#version 130
uniform float k;
in float a;
out vec4 c;
void main() {
    float t = k * 2.0;
    float u = k + 1.0;
    float side = 0.0;
    if (a > 3.0) {
        t = a;
        side = sin(u);
    }
    c = vec4(t, side, sin(u), 1.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    const float k = 0.25f;
    ASSERT_TRUE(s->setUniform("k", &k, 1));
    f.run(*s);
    ASSERT_NE(s->specializedFragmentProgram(), nullptr);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), l > 3 ? float(l) : 0.5f) << l;  // k·2 where the side is skipped
        // sin(1.25) is the same computation in every lane and on both sides.
        EXPECT_EQ(f.colorBits(2, l), f.colorBits(2, 0)) << l;
        if (l > 3) EXPECT_EQ(f.colorBits(1, l), f.colorBits(2, 0)) << l;
        else EXPECT_EQ(f.color(1, l), 0.0f) << l;
    }
    EXPECT_NEAR(f.color(2, 0), 0.9489846f, 1e-5f);  // sin(1.25)
}

// A trip count that differs between lanes: the loop cannot be unrolled, the
// program runs as it is.
TEST(ShaderSpecialize, PerLaneLoopRunsUnspecialized) {
    auto s = build(R"(#version 130
uniform float step_;
in float a;
out vec4 c;
void main() {
    float x = 0.0;
    int n = 0;
    while (x < a) {
        x += step_;
        ++n;
    }
    c = vec4(x, float(n), 0.0, 1.0);
}
)");
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    const float step = 2.0f;
    ASSERT_TRUE(s->setUniform("step_", &step, 1));
    f.run(*s);
    EXPECT_EQ(s->specializedFragmentProgram(), nullptr);
    for (int l = 0; l < kLanes; ++l) {
        const int n = (l + 1) / 2;  // steps of 2 until x ≥ l
        EXPECT_EQ(f.color(0, l), 2.0f * float(n)) << l;
        EXPECT_EQ(f.color(1, l), float(n)) << l;
    }
}
