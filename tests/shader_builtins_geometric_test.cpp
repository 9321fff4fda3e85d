// §8.5 geometric, §8.7 vector relational, §8.1 and §8.2 functions on eight
// lanes: hand-computed values, and the geometric functions lit.frag calls held
// bit for bit to the model's C++ twin (core/model/shading.h, lanes.h), which the
// interpreter running lit.frag must reproduce.
#include <random>

#include "model/shading.h"
#include "shader_builtins_values.h"

namespace pl::shader {
namespace {
using namespace testing_support;

const ValueShape kFloat = shapeOf(BasicType::Float);
const ValueShape kVec3 = shapeOf(BasicType::Float, 3);
const ValueShape kBool = shapeOf(BasicType::Bool);

TEST(ShaderBuiltinsGeometric, HandValues) {
    Value a = floatVec(3, {{1, 2, 3}, {3, 4, 0}, {1, 0, 0}});
    Value b = floatVec(3, {{4, 5, 6}, {0, 0, 1}, {0, 1, 0}});
    Value d = call(glslang::EOpDot, {&a, &b}, kFloat);
    EXPECT_SAME_FLOAT(32.0f, d.f(0, 0));  // 4 + 10 + 18
    EXPECT_SAME_FLOAT(0.0f, d.f(0, 1));
    Value len = call(glslang::EOpLength, {&a}, kFloat);
    EXPECT_SAME_FLOAT(5.0f, len.f(0, 1));
    EXPECT_SAME_FLOAT(1.0f, len.f(0, 2));
    Value dist = call(glslang::EOpDistance, {&a, &b}, kFloat);
    EXPECT_SAME_FLOAT(std::sqrt(27.0f), dist.f(0, 0));  // (−3)² · 3
    EXPECT_SAME_FLOAT(std::sqrt(26.0f), dist.f(0, 1));  // 9 + 16 + 1
    Value c = call(glslang::EOpCross, {&a, &b});
    const float cross0[] = {-3, 6, -3}, cross1[] = {4, -3, 0}, cross2[] = {0, 0, 1};
    for (int k = 0; k < 3; ++k) {
        EXPECT_SAME_FLOAT(cross0[k], c.f(k, 0));
        EXPECT_SAME_FLOAT(cross1[k], c.f(k, 1));
        EXPECT_SAME_FLOAT(cross2[k], c.f(k, 2));
    }
    // normalize((3, 4, 0)) = (3, 4, 0)·(1/5), each product rounded once.
    Value n = call(glslang::EOpNormalize, {&a});
    EXPECT_SAME_FLOAT(3.0f * 0.2f, n.f(0, 1));
    EXPECT_SAME_FLOAT(4.0f * 0.2f, n.f(1, 1));
    EXPECT_SAME_FLOAT(0.0f, n.f(2, 1));
    // A scalar normalizes to its sign (Mesa's _normalize).
    Value s = floats({-2.5f, 0.0f, 7.0f});
    Value ns = call(glslang::EOpNormalize, {&s});
    EXPECT_SAME_FLOAT(-1.0f, ns.f(0, 0));
    EXPECT_SAME_FLOAT(0.0f, ns.f(0, 1));
    EXPECT_SAME_FLOAT(1.0f, ns.f(0, 2));
}

TEST(ShaderBuiltinsGeometric, ReflectRefractFaceforward) {
    Value i = floatVec(3, {{1, -1, 0}, {0.6f, -0.8f, 0}, {0.6f, -0.8f, 0}});
    Value n = floatVec(3, {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}});
    Value r = call(glslang::EOpReflect, {&i, &n});
    EXPECT_SAME_FLOAT(1.0f, r.f(0, 0));
    EXPECT_SAME_FLOAT(1.0f, r.f(1, 0));
    EXPECT_SAME_FLOAT(0.0f, r.f(2, 0));
    // η = 1 passes straight through; η = 2 at 53° from the normal: sin = 1.2 > 1,
    // total internal reflection gives 0; η = 0.5: k = 1 − 0.25·(1 − 0.64) = 0.91.
    Value eta = floats({1.0f, 2.0f, 0.5f});
    Value t = call(glslang::EOpRefract, {&i, &n, &eta});
    EXPECT_SAME_FLOAT(1.0f, t.f(0, 0));
    EXPECT_SAME_FLOAT(-1.0f, t.f(1, 0));
    for (int k = 0; k < 3; ++k) EXPECT_SAME_FLOAT(0.0f, t.f(k, 1));
    EXPECT_FLOAT_EQ(0.3f, t.f(0, 2));                         // η·I.x
    EXPECT_FLOAT_EQ(0.5f * -0.8f + (0.4f - std::sqrt(0.91f)), t.f(1, 2));  // η·I.y − (η·(−0.8) + √k)
    // faceforward(N, I, Nref) = dot(Nref, I) < 0 ? N : −N.
    Value nref = floatVec(3, {{0, 1, 0}, {0, -1, 0}, {1, 0, 0}});
    Value f = call(glslang::EOpFaceForward, {&n, &i, &nref});
    EXPECT_SAME_FLOAT(1.0f, f.f(1, 0));
    EXPECT_SAME_FLOAT(-1.0f, f.f(1, 1));
    EXPECT_SAME_FLOAT(-1.0f, f.f(1, 2));  // dot = 0.6 ≥ 0
}

// The functions lit.frag calls, against the twin's own arithmetic on random
// vectors: dot, reflect and normalize (safeNormalize's x·(1/sqrt(x·x))) bit for bit.
TEST(ShaderBuiltinsGeometric, SameBitsAsTheTwin) {
    std::mt19937 random(11);
    std::uniform_real_distribution<float> uniform(-100.0f, 100.0f);
    for (int round = 0; round < 200; ++round) {
        Value x(kVec3), y(kVec3);
        Vec3<FloatLanes> tx, ty;
        for (int lane = 0; lane < kLanes; ++lane)
            for (int k = 0; k < 3; ++k) {
                x.f(k, lane) = uniform(random) * (round % 7 == 0 ? 1e-20f : 1.0f);
                y.f(k, lane) = uniform(random);
            }
        tx = {x.components[0].f, x.components[1].f, x.components[2].f};
        ty = {y.components[0].f, y.components[1].f, y.components[2].f};
        Value d = call(glslang::EOpDot, {&x, &y}, kFloat);
        Value r = call(glslang::EOpReflect, {&x, &y});
        Value n = call(glslang::EOpNormalize, {&x});
        Value len = call(glslang::EOpLength, {&x}, kFloat);
        FloatLanes twinDot = dot(tx, ty);
        Vec3<FloatLanes> twinReflect = shading::reflect(tx, ty);
        Vec3<FloatLanes> twinNormal = shading::safeNormalize(tx, ty);
        FloatLanes twinLength = sqrtOf(dot(tx, tx));
        for (int lane = 0; lane < kLanes; ++lane) {
            EXPECT_SAME_FLOAT(twinDot[lane], d.f(0, lane));
            EXPECT_SAME_FLOAT(twinLength[lane], len.f(0, lane));
            EXPECT_SAME_FLOAT(twinReflect.x[lane], r.f(0, lane));
            EXPECT_SAME_FLOAT(twinReflect.y[lane], r.f(1, lane));
            EXPECT_SAME_FLOAT(twinReflect.z[lane], r.f(2, lane));
            EXPECT_SAME_FLOAT(twinNormal.x[lane], n.f(0, lane));
            EXPECT_SAME_FLOAT(twinNormal.z[lane], n.f(2, lane));
        }
        // max and clamp as shading.h's maxOf / minOf(maxOf(…)).
        Value lo = uniformFloat(-1.0f), hi = uniformFloat(1.0f);
        Value scaled(kFloat);
        for (int lane = 0; lane < kLanes; ++lane) scaled.f(0, lane) = x.f(0, lane) / 50.0f;
        Value cl = call(glslang::EOpClamp, {&scaled, &lo, &hi});
        Value mx = call(glslang::EOpMax, {&d, &hi});
        FloatLanes twinClamp = minOf(maxOf(scaled.components[0].f, splat<FloatLanes>(-1.0f)), splat<FloatLanes>(1.0f));
        FloatLanes twinMax = maxOf(twinDot, splat<FloatLanes>(1.0f));
        for (int lane = 0; lane < kLanes; ++lane) {
            EXPECT_SAME_FLOAT(twinClamp[lane], cl.f(0, lane));
            EXPECT_SAME_FLOAT(twinMax[lane], mx.f(0, lane));
        }
    }
}

TEST(ShaderBuiltinsRelational, ComparesPerComponent) {
    Value a = floats({1.0f, 2.0f, kNan, -0.0f}), b = floats({2.0f, 2.0f, 1.0f, 0.0f});
    const uint32_t lt[] = {1, 0, 0, 0}, le[] = {1, 1, 0, 1}, gt[] = {0, 0, 0, 0}, ge[] = {0, 1, 0, 1};
    const uint32_t eq[] = {0, 1, 0, 1}, ne[] = {1, 0, 1, 0};  // −0 = +0; NaN ≠ anything
    Value rlt = call(glslang::EOpLessThan, {&a, &b}, kBool), rle = call(glslang::EOpLessThanEqual, {&a, &b}, kBool);
    Value rgt = call(glslang::EOpGreaterThan, {&a, &b}, kBool), rge = call(glslang::EOpGreaterThanEqual, {&a, &b}, kBool);
    Value req = call(glslang::EOpVectorEqual, {&a, &b}, kBool), rne = call(glslang::EOpVectorNotEqual, {&a, &b}, kBool);
    for (int lane = 0; lane < 4; ++lane) {
        EXPECT_EQ(lt[lane], rlt.u(0, lane)) << lane;
        EXPECT_EQ(le[lane], rle.u(0, lane)) << lane;
        EXPECT_EQ(gt[lane], rgt.u(0, lane)) << lane;
        EXPECT_EQ(ge[lane], rge.u(0, lane)) << lane;
        EXPECT_EQ(eq[lane], req.u(0, lane)) << lane;
        EXPECT_EQ(ne[lane], rne.u(0, lane)) << lane;
    }
    Value i = ints({-1, 5}), j = ints({1, 5});
    EXPECT_EQ(1u, call(glslang::EOpLessThan, {&i, &j}, kBool).u(0, 0));
    Value u = uints({0xffffffffu, 3u}), w = uints({1u, 3u});
    Value ul = call(glslang::EOpLessThan, {&u, &w}, kBool);
    EXPECT_EQ(0u, ul.u(0, 0));  // unsigned: 2^32 − 1 is the largest
    Value dd = doubles({0.1, 0.2}), de = doubles({0.1, 0.1});
    Value deq = call(glslang::EOpVectorEqual, {&dd, &de}, kBool);
    EXPECT_EQ(1u, deq.u(0, 0));
    EXPECT_EQ(0u, deq.u(0, 1));
}

TEST(ShaderBuiltinsRelational, AnyAllNot) {
    Value v(shapeOf(BasicType::Bool, 3));
    const bool lanes[4][3] = {{false, false, false}, {true, false, false}, {true, true, true}, {false, true, true}};
    for (int lane = 0; lane < 4; ++lane)
        for (int k = 0; k < 3; ++k) v.u(k, lane) = lanes[lane][k];
    Value any = call(glslang::EOpAny, {&v}, kBool), all = call(glslang::EOpAll, {&v}, kBool);
    Value no = call(glslang::EOpVectorLogicalNot, {&v});
    const uint32_t any_[] = {0, 1, 1, 1}, all_[] = {0, 0, 1, 0};
    for (int lane = 0; lane < 4; ++lane) {
        EXPECT_EQ(any_[lane], any.u(0, lane));
        EXPECT_EQ(all_[lane], all.u(0, lane));
        for (int k = 0; k < 3; ++k) EXPECT_EQ(uint32_t(!lanes[lane][k]), no.u(k, lane));
    }
    Value eq = call(glslang::EOpVectorEqual, {&v, &no}, shapeOf(BasicType::Bool, 3));
    EXPECT_EQ(0u, eq.u(0, 0));
}

TEST(ShaderBuiltinsTrigExp, HandValues) {
    const float pi = 3.14159265358979f;
    Value deg = floats({180.0f, 90.0f, -45.0f});
    Value rad = call(glslang::EOpRadians, {&deg});
    EXPECT_FLOAT_EQ(pi, rad.f(0, 0));
    EXPECT_FLOAT_EQ(pi / 2, rad.f(0, 1));
    Value back = call(glslang::EOpDegrees, {&rad});
    EXPECT_FLOAT_EQ(180.0f, back.f(0, 0));
    EXPECT_FLOAT_EQ(-45.0f, back.f(0, 2));
    Value x = floats({0.0f, pi / 2, pi, pi / 4});
    Value s = call(glslang::EOpSin, {&x}), c = call(glslang::EOpCos, {&x}), t = call(glslang::EOpTan, {&x});
    EXPECT_SAME_FLOAT(0.0f, s.f(0, 0));
    EXPECT_FLOAT_EQ(1.0f, s.f(0, 1));
    EXPECT_FLOAT_EQ(-1.0f, c.f(0, 2));
    EXPECT_FLOAT_EQ(1.0f, t.f(0, 3));
    Value yy = floats({1.0f, 0.0f, -1.0f, 0.0f}), xx = floats({1.0f, -1.0f, 0.0f, 0.0f});
    Value a2 = call(glslang::EOpAtan, {&yy, &xx});
    EXPECT_FLOAT_EQ(pi / 4, a2.f(0, 0));
    EXPECT_FLOAT_EQ(pi, a2.f(0, 1));
    EXPECT_FLOAT_EQ(-pi / 2, a2.f(0, 2));
    EXPECT_SAME_FLOAT(0.0f, a2.f(0, 3));
    Value one = floats({0.5f, 1.0f, 2.0f});
    EXPECT_FLOAT_EQ(pi / 6, call(glslang::EOpAsin, {&one}).f(0, 0));
    EXPECT_SAME_FLOAT(0.0f, call(glslang::EOpAcos, {&one}).f(0, 1));
    EXPECT_TRUE(std::isnan(call(glslang::EOpAcos, {&one}).f(0, 2)));
    EXPECT_FLOAT_EQ((std::exp(1.0f) - std::exp(-1.0f)) / 2, call(glslang::EOpSinh, {&one}).f(0, 1));
    EXPECT_FLOAT_EQ((std::exp(2.0f) + std::exp(-2.0f)) / 2, call(glslang::EOpCosh, {&one}).f(0, 2));
    EXPECT_FLOAT_EQ(0.5493061443f, call(glslang::EOpAtanh, {&one}).f(0, 0));  // ½·ln 3
    EXPECT_FLOAT_EQ(1.3169578969f, call(glslang::EOpAcosh, {&one}).f(0, 2));  // ln(2 + √3)
    EXPECT_FLOAT_EQ(0.8813735870f, call(glslang::EOpAsinh, {&one}).f(0, 1));  // ln(1 + √2)
    // §8.2: exact cases.
    Value b = floats({2.0f, 9.0f, 0.25f, 16.0f, 0.0f, -1.0f, kNan, -8.0f}), e = floats({10.0f, 0.5f, -1.0f, 0.25f, 0.0f, -1.0f, 1.0f, 3.0f});
    Value p = call(glslang::EOpPow, {&b, &e});
    // Undefined by the spec, llvmpipe's values: pow(0, 0) = 0, pow(x < 0, y) = NaN, pow(NaN, 1) = 0.
    EXPECT_SAME_FLOAT(0.0f, p.f(0, 4));
    EXPECT_TRUE(std::isnan(p.f(0, 5)));
    EXPECT_SAME_FLOAT(0.0f, p.f(0, 6));
    EXPECT_TRUE(std::isnan(p.f(0, 7)));
    EXPECT_SAME_FLOAT(1024.0f, p.f(0, 0));
    EXPECT_SAME_FLOAT(3.0f, p.f(0, 1));
    EXPECT_SAME_FLOAT(4.0f, p.f(0, 2));
    EXPECT_SAME_FLOAT(2.0f, p.f(0, 3));
    Value v = floats({3.0f, 8.0f, 0.25f, 16.0f});
    EXPECT_SAME_FLOAT(8.0f, call(glslang::EOpExp2, {&v}).f(0, 0));
    EXPECT_SAME_FLOAT(3.0f, call(glslang::EOpLog2, {&v}).f(0, 1));
    EXPECT_SAME_FLOAT(0.5f, call(glslang::EOpSqrt, {&v}).f(0, 2));
    EXPECT_SAME_FLOAT(0.25f, call(glslang::EOpInverseSqrt, {&v}).f(0, 3));
    EXPECT_FLOAT_EQ(20.085536923f, call(glslang::EOpExp, {&v}).f(0, 0));
    EXPECT_FLOAT_EQ(2.0794415417f, call(glslang::EOpLog, {&v}).f(0, 1));
    Value z = floats({0.0f, -1.0f});
    EXPECT_SAME_FLOAT(-kInf, call(glslang::EOpLog, {&z}).f(0, 0));
    EXPECT_TRUE(std::isnan(call(glslang::EOpSqrt, {&z}).f(0, 1)));
    EXPECT_SAME_FLOAT(kInf, call(glslang::EOpInverseSqrt, {&z}).f(0, 0));
    Value dv = doubles({2.0, 0.25});
    EXPECT_EQ(std::sqrt(2.0), call(glslang::EOpSqrt, {&dv}).d(0, 0));
    EXPECT_EQ(2.0, call(glslang::EOpInverseSqrt, {&dv}).d(0, 1));
}

}  // namespace
}  // namespace pl::shader
