// What the interpreter computes without lane masks since issue 11's speed work
// (docs/shader-interpreter.md, "Pure functions"): a pure function in a ?: side
// computed in every lane and selected; a pure function of leading
// `if (c) return e;` heads lowered to selects; && with an effect-free right
// side as a plain and; a loop without break/continue; a vec3 array indexed
// per lane (one Gather of three components that scales its index by 3); a
// discard in main only. Lane l has a = l; every expected value is worked by
// hand from the GLSL below, and the recording still holds only what each lane
// executed.
#include "shader_test_util.h"

#include "shader/program.h"

using namespace shadertest;

namespace {
const char* kShader = R"(#version 130
uniform vec3 table[3];
in float a;
out vec4 c;
float ramp(float x, float limit) {
    if (x <= 0.0) return -1.0;
    if (x > limit) return 2.0;
    float q = x / limit;
    return q * q;
}
void main() {
    float r = a > 5.0 ? 7.0 : ramp(a, 4.0);
    bool both = a > 1.0 && a < 6.0;
    float s = 0.0;
    for (int k = 0; k < 3; ++k) s += table[k].x;
    int i = clamp(int(a) - 2, 0, 2);
    vec3 t = table[i];
    if (a == 7.0) discard;
    c = vec4(r, both ? 1.0 : 0.0, t.y, t.z + s);
}
)";

std::unique_ptr<GlslInterpreter> shaderWithTable() {
    auto s = build(kShader);
    if (!s) return s;
    const float table[9] = {0, 1, 2, 10, 11, 12, 20, 21, 22};
    EXPECT_TRUE(s->setUniform("table", table, 9));
    return s;
}

Fragments laneNumbers(GlslInterpreter& s) {
    Fragments f(s.varyingLayout().floatCount);
    for (int l = 0; l < kLanes; ++l) f.slots[0][l] = float(l);
    return f;
}
}  // namespace

TEST(ShaderPureCalls, ValuesByHand) {
    auto s = shaderWithTable();
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    f.run(*s);
    // r: a > 5 → 7; else ramp(a, 4): a = 0 → −1; a = 5 > 4 → 2; else (a/4)².
    const float r[kLanes] = {-1.0f, 0.0625f, 0.25f, 0.5625f, 1.0f, 2.0f, 7.0f, 7.0f};
    // table[clamp(a − 2, 0, 2)]: lanes 0–2 → element 0, 3 → 1, 4–7 → 2.
    const float ty[kLanes] = {1, 1, 1, 11, 21, 21, 21, 21};
    for (int l = 0; l < 7; ++l) {
        EXPECT_EQ(f.color(0, l), r[l]) << l;
        EXPECT_EQ(f.color(1, l), l >= 2 && l <= 5 ? 1.0f : 0.0f) << l;
        EXPECT_EQ(f.color(2, l), ty[l]) << l;
        EXPECT_EQ(f.color(3, l), ty[l] + 1.0f + 30.0f) << l;  // t.z = t.y + 1; s = 0 + 10 + 20
        EXPECT_EQ(f.out.discarded[l], 0) << l;
    }
    EXPECT_NE(f.out.discarded[7], 0);
}

// The index clamp(a − 2, 0, 2) differs per lane; the same vec3 read with one index for all
// lanes (the loop's table[k].x) takes the one-register path of the Gather.
TEST(ShaderPureCalls, TheArrayReadIsOneScaledGather) {
    auto s = shaderWithTable();
    ASSERT_TRUE(s);
    int scaledVec3 = 0;
    for (const pl::shader::Instr& in : s->fragmentProgram().code)
        if (in.op / 5 == int(pl::shader::Base::Gather) && in.n == 3 && in.sa == 3) ++scaledVec3;
    EXPECT_EQ(scaledVec3, 1);
}

// ramp's q is recorded for the lanes that reached it: not lane 6 (took the
// other side of ?:), not lane 0 (returned at the first head), not lane 5
// (returned at the second); lane 3 has q = 3/4.
TEST(ShaderPureCalls, RecordsOnlyWhatTheLaneExecuted) {
    auto s = shaderWithTable();
    ASSERT_TRUE(s);
    Fragments f = laneNumbers(*s);
    auto qRecords = [&](int lane, std::vector<double>& values) {
        pl::shader::ShaderRecord record;
        s->runFragmentsRecorded(f.in, f.out, lane, record);
        values.clear();
        for (const auto& v : record.values)
            if (v.name == "q") values.push_back(v.values.at(0));
    };
    std::vector<double> q;
    qRecords(3, q);
    ASSERT_EQ(q.size(), 1u);
    EXPECT_EQ(q[0], 0.75);
    for (int lane : {0, 5, 6}) {
        qRecords(lane, q);
        EXPECT_TRUE(q.empty()) << lane;
    }
    EXPECT_EQ(f.color(0, 3), 0.5625f);  // the recorded run computes the same
}
