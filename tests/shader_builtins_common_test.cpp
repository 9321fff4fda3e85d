// §8.3 common functions on eight lanes: values from the spec's definitions,
// worked out by hand; each lane has its own input, and lanes left as NaN
// garbage (all bits set) do not disturb the others.
#include "shader_builtins_values.h"

namespace pl::shader {
namespace {
using namespace testing_support;
using glslang::TOperator;

const ValueShape kFloat = shapeOf(BasicType::Float);
const ValueShape kBool = shapeOf(BasicType::Bool);

TEST(ShaderBuiltinsCommon, RoundingFamily) {
    Value x = floats({-1.5f, 2.5f, 3.5f, -0.5f, 0.25f, -2.75f});  // lanes 6, 7: NaN garbage
    Value fl = call(glslang::EOpFloor, {&x}), ce = call(glslang::EOpCeil, {&x}), tr = call(glslang::EOpTrunc, {&x});
    Value re = call(glslang::EOpRoundEven, {&x}), ro = call(glslang::EOpRound, {&x});
    const float floor_[] = {-2, 2, 3, -1, 0, -3}, ceil_[] = {-1, 3, 4, -0.0f, 1, -2};
    const float trunc_[] = {-1, 2, 3, -0.0f, 0, -2}, even[] = {-2, 2, 4, -0.0f, 0, -3};
    for (int lane = 0; lane < 6; ++lane) {
        EXPECT_SAME_FLOAT(floor_[lane], fl.f(0, lane));
        EXPECT_SAME_FLOAT(ceil_[lane], ce.f(0, lane));
        EXPECT_SAME_FLOAT(trunc_[lane], tr.f(0, lane));
        EXPECT_SAME_FLOAT(even[lane], re.f(0, lane));
        EXPECT_SAME_FLOAT(even[lane], ro.f(0, lane));  // round's ties go to even, as Mesa's round_even
    }
}

TEST(ShaderBuiltinsCommon, FractModModf) {
    Value x = floats({-1.25f, 5.75f, -7.0f, 7.0f, 1e-9f, 3.0f});
    Value y = floats({1.0f, 2.0f, 3.0f, -3.0f, 1.0f, 0.5f});
    Value fr = call(glslang::EOpFract, {&x});
    const float fract_[] = {0.75f, 0.75f, 0.0f, 0.0f, 1e-9f, 0.0f};
    for (int lane = 0; lane < 6; ++lane) EXPECT_SAME_FLOAT(fract_[lane], fr.f(0, lane));
    // mod(x, y) = x − y·floor(x/y): the sign of y.
    Value m = call(glslang::EOpMod, {&x, &y});
    const float mod_[] = {0.75f, 1.75f, 2.0f, -2.0f, 1e-9f, 0.0f};
    for (int lane = 0; lane < 6; ++lane) EXPECT_SAME_FLOAT(mod_[lane], m.f(0, lane));
    // mod(vec2, float): the scalar is broadcast.
    Value v = floatVec(2, {{5.5f, -0.5f}, {9.0f, 10.0f}});
    Value two = floats({2.0f, 4.0f});
    Value mv = call(glslang::EOpMod, {&v, &two});
    EXPECT_SAME_FLOAT(1.5f, mv.f(0, 0));
    EXPECT_SAME_FLOAT(1.5f, mv.f(1, 0));
    EXPECT_SAME_FLOAT(1.0f, mv.f(0, 1));
    EXPECT_SAME_FLOAT(2.0f, mv.f(1, 1));
    // modf: the whole part out, the fraction returned, both with x's sign.
    Value whole(kFloat);
    Value f = call(glslang::EOpModf, {&x, &whole}, kFloat);
    // x − trunc(x) of a whole x is +0 (IEEE: x − x), whatever the sign the spec asks for.
    const float wholes[] = {-1.0f, 5.0f, -7.0f, 7.0f, 0.0f, 3.0f}, parts[] = {-0.25f, 0.75f, 0.0f, 0.0f, 1e-9f, 0.0f};
    for (int lane = 0; lane < 6; ++lane) {
        EXPECT_SAME_FLOAT(wholes[lane], whole.f(0, lane));
        EXPECT_SAME_FLOAT(parts[lane], f.f(0, lane));
    }
}

TEST(ShaderBuiltinsCommon, SignAbs) {
    Value x = floats({-3.0f, 0.5f, 0.0f, -0.0f, -kInf});
    Value s = call(glslang::EOpSign, {&x}), a = call(glslang::EOpAbs, {&x});
    const float sign_[] = {-1, 1, 0, 0, -1}, abs_[] = {3, 0.5f, 0, 0, kInf};
    for (int lane = 0; lane < 5; ++lane) {
        EXPECT_SAME_FLOAT(sign_[lane], s.f(0, lane));
        EXPECT_SAME_FLOAT(abs_[lane], a.f(0, lane));
    }
    Value i = ints({-7, 7, 0, std::numeric_limits<int32_t>::min()});
    Value ai = call(glslang::EOpAbs, {&i}), si = call(glslang::EOpSign, {&i});
    EXPECT_EQ(7, ai.i(0, 0));
    EXPECT_EQ(7, ai.i(0, 1));
    EXPECT_EQ(0, ai.i(0, 2));
    EXPECT_EQ(std::numeric_limits<int32_t>::min(), ai.i(0, 3));  // two's complement wraps
    EXPECT_EQ(-1, si.i(0, 0));
    EXPECT_EQ(1, si.i(0, 1));
    EXPECT_EQ(0, si.i(0, 2));
    EXPECT_EQ(-1, si.i(0, 3));
}

TEST(ShaderBuiltinsCommon, MinMaxClamp) {
    Value a = floats({1.0f, -2.0f, kNan, 4.0f, 0.3f});
    Value b = floats({2.0f, -3.0f, 5.0f, kNan, 0.7f});
    Value mn = call(glslang::EOpMin, {&a, &b}), mx = call(glslang::EOpMax, {&a, &b});
    const float min_[] = {1, -3, 5, 4, 0.3f}, max_[] = {2, -2, 5, 4, 0.7f};  // a NaN gives the other
    for (int lane = 0; lane < 5; ++lane) {
        EXPECT_SAME_FLOAT(min_[lane], mn.f(0, lane));
        EXPECT_SAME_FLOAT(max_[lane], mx.f(0, lane));
    }
    // clamp(x, lo, hi) = min(max(x, lo), hi): with lo > hi (undefined) it gives hi.
    Value x = floats({5.0f, -5.0f, 0.5f, 0.5f});
    Value lo = floats({0.0f, 0.0f, 0.0f, 1.0f});
    Value hi = floats({1.0f, 1.0f, 1.0f, 0.0f});
    Value c = call(glslang::EOpClamp, {&x, &lo, &hi});
    const float clamp_[] = {1, 0, 0.5f, 0};
    for (int lane = 0; lane < 4; ++lane) EXPECT_SAME_FLOAT(clamp_[lane], c.f(0, lane));
    // clamp(vec3, float, float) broadcasts the bounds.
    Value v = floatVec(3, {{-1.0f, 0.5f, 2.0f}});
    Value zero = floats({0.0f}), one = floats({1.0f});
    Value cv = call(glslang::EOpClamp, {&v, &zero, &one});
    EXPECT_SAME_FLOAT(0.0f, cv.f(0, 0));
    EXPECT_SAME_FLOAT(0.5f, cv.f(1, 0));
    EXPECT_SAME_FLOAT(1.0f, cv.f(2, 0));
    // Integers and unsigned integers.
    Value i = ints({-5, 3, 9}), ilo = ints({0, 0, 0}), ihi = ints({4, 4, 4});
    Value ci = call(glslang::EOpClamp, {&i, &ilo, &ihi});
    EXPECT_EQ(0, ci.i(0, 0));
    EXPECT_EQ(3, ci.i(0, 1));
    EXPECT_EQ(4, ci.i(0, 2));
    Value u = uints({0x80000000u, 1u}), w = uints({1u, 0x80000000u});
    Value mu = call(glslang::EOpMin, {&u, &w});
    EXPECT_EQ(1u, mu.u(0, 0));  // unsigned compare: 2^31 is large, not negative
    EXPECT_EQ(1u, mu.u(0, 1));
}

TEST(ShaderBuiltinsCommon, MixStepSmoothstep) {
    // mix(x, y, a) = x·(1 − a) + y·a.
    Value x = floats({1.0f, 10.0f, -4.0f}), y = floats({3.0f, 20.0f, 4.0f}), t = floats({0.25f, 1.0f, 0.5f});
    Value m = call(glslang::EOpMix, {&x, &y, &t});
    EXPECT_SAME_FLOAT(1.5f, m.f(0, 0));
    EXPECT_SAME_FLOAT(20.0f, m.f(0, 1));
    EXPECT_SAME_FLOAT(0.0f, m.f(0, 2));
    // With a bool selector: a ? y : x, per lane.
    Value sel = bools({true, false, true});
    Value mb = call(glslang::EOpMix, {&x, &y, &sel});
    EXPECT_SAME_FLOAT(3.0f, mb.f(0, 0));
    EXPECT_SAME_FLOAT(10.0f, mb.f(0, 1));
    EXPECT_SAME_FLOAT(4.0f, mb.f(0, 2));
    Value bx = bools({false, true}), by = bools({true, false}), bs = bools({true, true});
    Value mbb = call(glslang::EOpMix, {&bx, &by, &bs});
    EXPECT_EQ(1u, mbb.u(0, 0));
    EXPECT_EQ(0u, mbb.u(0, 1));
    // step(edge, x) = x < edge ? 0 : 1.
    Value edge = floats({0.5f, 0.5f, 0.5f, 0.5f}), xs = floats({0.4f, 0.5f, 0.6f, kNan});
    Value s = call(glslang::EOpStep, {&edge, &xs});
    const float step_[] = {0, 1, 1, 0};
    for (int lane = 0; lane < 4; ++lane) EXPECT_SAME_FLOAT(step_[lane], s.f(0, lane));
    // smoothstep(0, 2, x): t = x/2 clamped, t²(3 − 2t): x = 0.5 → 0.0625·2.5 = 0.15625.
    Value e0 = floats({0.0f, 0.0f, 0.0f, 0.0f}), e1 = floats({2.0f, 2.0f, 2.0f, 1.0f});
    Value xv = floats({0.5f, -1.0f, 3.0f, 0.5f});
    Value ss = call(glslang::EOpSmoothStep, {&e0, &e1, &xv});
    const float smooth[] = {0.15625f, 0.0f, 1.0f, 0.5f};
    for (int lane = 0; lane < 4; ++lane) EXPECT_SAME_FLOAT(smooth[lane], ss.f(0, lane));
}

TEST(ShaderBuiltinsCommon, IsNanIsInf) {
    Value x = floats({kNan, kInf, -kInf, 1.0f, 0.0f, std::numeric_limits<float>::max()});
    Value n = call(glslang::EOpIsNan, {&x}, kBool), i = call(glslang::EOpIsInf, {&x}, kBool);
    const uint32_t nan_[] = {1, 0, 0, 0, 0, 0}, inf_[] = {0, 1, 1, 0, 0, 0};
    for (int lane = 0; lane < 6; ++lane) {
        EXPECT_EQ(nan_[lane], n.u(0, lane)) << lane;
        EXPECT_EQ(inf_[lane], i.u(0, lane)) << lane;
    }
}

TEST(ShaderBuiltinsCommon, Doubles) {
    Value x = doubles({-1.25, 2.5, 1e300}), y = doubles({1.0, 2.0, 3.0});
    Value fr = call(glslang::EOpFract, {&x}), mx = call(glslang::EOpMax, {&x, &y}), re = call(glslang::EOpRoundEven, {&x});
    EXPECT_EQ(0.75, fr.d(0, 0));
    EXPECT_EQ(0.5, fr.d(0, 1));
    EXPECT_EQ(1.0, mx.d(0, 0));
    EXPECT_EQ(2.5, mx.d(0, 1));
    EXPECT_EQ(1e300, mx.d(0, 2));
    EXPECT_EQ(2.0, re.d(0, 1));
    Value small = doubles({-0.3, -0.0, 0.3});
    Value rs = call(glslang::EOpRoundEven, {&small});
    for (int lane = 0; lane < 3; ++lane) EXPECT_FALSE(std::signbit(rs.d(0, lane))) << lane;  // llvmpipe's +0
}

TEST(ShaderBuiltinsCommon, NotOursIsRefused) {
    Value x = floats({1.0f});
    Value r(kFloat);
    BuiltinArgument a = x.arg();
    EXPECT_FALSE(evaluateBuiltin(glslang::EOpDPdx, &a, 1, r.arg(), allActive()));
    EXPECT_FALSE(evaluateBuiltin(glslang::EOpTexture, &a, 1, r.arg(), allActive()));
}

}  // namespace
}  // namespace pl::shader
