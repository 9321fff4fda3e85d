// Per-draw values out of the per-batch loop (compact.cpp hoistInvariant), and
// the fused head of an if (fuseIfHeads) at the end. Hoisting: what
// depends on uniforms and constants only runs once when a uniform is set, into
// fresh registers. Lane l has a = l; every expected value is worked by hand
// from the GLSL, for two settings of the uniforms (set between two draws).
#include "shader_test_util.h"

#include "shader/program.h"

using namespace shadertest;

namespace {
// A uniform-only value in a loop body (its temporaries reused by the next
// statements), a uniform condition in the loop, uniform-only sides of a
// divergent ?: and a product of two uniforms in the output.
const char* kShader = R"(#version 130
uniform float k;
uniform int mode;
in float a;
out vec4 c;
void main() {
    float sum = 0.0;
    for (int i = 0; i < 3; ++i) {
        float w = k * 2.0 + 1.0;
        if (mode == 1) sum += w * a;
        else sum -= w;
    }
    c = vec4(sum, k * k, a > 3.0 ? k + 1.0 : k - 1.0, float(mode == 1) + a);
}
)";

Fragments laneNumbers(GlslInterpreter& s) {
    Fragments f(s.varyingLayout().floatCount);
    for (int l = 0; l < kLanes; ++l) f.slots[0][l] = float(l);
    return f;
}

void setUniforms(GlslInterpreter& s, float k, int mode) {
    ASSERT_TRUE(s.setUniform("k", &k, 1));
    ASSERT_TRUE(s.setUniform("mode", &mode, 1));
}
}  // namespace

TEST(ShaderHoist, UniformOnlyValuesFollowTheUniformsBetweenDraws) {
    auto s = build(kShader);
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    setUniforms(*s, 0.5f, 1);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        const float a = float(l);
        // w = 0.5·2 + 1 = 2; mode 1: sum = 2a + 2a + 2a (three adds, exact for small a).
        EXPECT_EQ(f.color(0, l), 6.0f * a) << l;
        EXPECT_EQ(f.color(1, l), 0.25f) << l;
        EXPECT_EQ(f.color(2, l), l > 3 ? 1.5f : -0.5f) << l;
        EXPECT_EQ(f.color(3, l), 1.0f + a) << l;
    }
    setUniforms(*s, 2.0f, 0);  // the next draw
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        const float a = float(l);
        // w = 5; mode 0: sum = −5 − 5 − 5.
        EXPECT_EQ(f.color(0, l), -15.0f) << l;
        EXPECT_EQ(f.color(1, l), 4.0f) << l;
        EXPECT_EQ(f.color(2, l), l > 3 ? 3.0f : 1.0f) << l;
        EXPECT_EQ(f.color(3, l), a) << l;
    }
}

// The hoisting did happen: no instruction of the unrecorded fragment program
// reads k itself any more (k·2, k·k, k ± 1 all moved to the prologue).
TEST(ShaderHoist, NoInstructionReadsTheUniformPerBatch) {
    auto s = build(kShader);
    ASSERT_TRUE(s);
    int kRegister = -1;
    for (const auto& u : s->uniforms())
        if (u.name == "k") kRegister = u.firstRegister;
    ASSERT_GE(kRegister, 0);
    for (const pl::shader::Instr& in : s->fragmentProgram().code) {
        EXPECT_NE(in.a, kRegister) << "opcode " << in.op;
        EXPECT_NE(in.b, kRegister) << "opcode " << in.op;
    }
}

// The recorded program is not hoisted and keeps its own register file: a
// recorded run between two unrecorded ones changes neither's values.
TEST(ShaderHoist, RecordedRunBetweenUnrecordedRuns) {
    auto s = build(kShader);
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    setUniforms(*s, 0.5f, 1);
    f.run(*s);
    pl::shader::ShaderRecord record;
    s->runFragmentsRecorded(f.in, f.out, 5, record);
    EXPECT_EQ(f.color(0, 5), 30.0f);
    EXPECT_EQ(f.color(2, 5), 1.5f);
    bool sawW = false;
    for (const auto& v : record.values)
        if (v.name == "w") {
            sawW = true;
            EXPECT_EQ(v.values.at(0), 2.0);
        }
    EXPECT_TRUE(sawW);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        EXPECT_EQ(f.color(0, l), 6.0f * float(l)) << l;
        EXPECT_EQ(f.color(2, l), l > 3 ? 1.5f : -0.5f) << l;
    }
}

// An if's head fused into one IfBegin (compact.h fuseIfHeads): a divergent if
// with an else, one nested in it, and one no lane takes (its side skipped).
TEST(ShaderFusedIf, DivergentNestedAndSkippedIfs) {
    auto s = build(R"(#version 130
in float a;
out vec4 c;
void main() {
    float x = 0.0, y = 0.0;
    if (a < 5.0) {
        x = a + 1.0;
        if (a > 1.0) y = 2.0 * a;
    } else {
        x = -a;
    }
    if (a > 100.0) y = 1000.0;
    c = vec4(x, y, 0.0, 0.0);
}
)");
    ASSERT_TRUE(s);
    int heads = 0;
    for (const pl::shader::Instr& in : s->fragmentProgram().code)
        heads += in.op == pl::shader::opcode(pl::shader::Base::IfBegin, pl::shader::BasicType::Bool);
    EXPECT_GE(heads, 2);  // at least the divergent ones take the fused head
    Fragments f = laneNumbers(*s);
    f.run(*s);
    for (int l = 0; l < kLanes; ++l) {
        const float a = float(l);
        // a < 5: x = a + 1, y = 2a if a > 1 else 0; a ≥ 5: x = −a, y = 0; no lane has a > 100.
        EXPECT_EQ(f.color(0, l), l < 5 ? a + 1.0f : -a) << l;
        EXPECT_EQ(f.color(1, l), l < 5 && l > 1 ? 2.0f * a : 0.0f) << l;
    }
}
