// §8.6 matrix, §8.3 bit-level, §8.8 integer, §8.4 packing and §8.13 noise on
// eight lanes: values worked out by hand from the spec's definitions.
#include <cmath>

#include "shader_builtins_values.h"

namespace pl::shader {
namespace {
using namespace testing_support;

// A float matrix with `rows` rows from row-major rows (as written on paper),
// the same in lanes 0 … lanes−1; lanes beyond stay NaN garbage.
Value matrixFromRows(int rows, int columns, std::vector<float> rowMajor, int lanes = 3) {
    Value m(shapeOf(BasicType::Float, rows, columns));
    for (int lane = 0; lane < lanes; ++lane)
        for (int r = 0; r < rows; ++r)
            for (int c = 0; c < columns; ++c) m.f(c * rows + r, lane) = rowMajor[r * columns + c] * float(lane + 1);
    return m;
}
const ValueShape kFloat = shapeOf(BasicType::Float);

TEST(ShaderBuiltinsMatrix, TransposeOuterCompMult) {
    Value m = matrixFromRows(3, 2, {1, 2, 3, 4, 5, 6});  // mat2x3: 2 columns, 3 rows
    Value t = call(glslang::EOpTranspose, {&m}, shapeOf(BasicType::Float, 2, 3));
    // Transposed: rows (1 3 5), (2 4 6); column-major (1, 2), (3, 4), (5, 6) times the lane's scale.
    for (int lane = 0; lane < 3; ++lane)
        for (int k = 0; k < 6; ++k) EXPECT_SAME_FLOAT(float(k + 1) * float(lane + 1), t.f(k, lane));
    Value c = floatVec(2, {{1, 2}, {-1, 0.5f}}), r = floatVec(3, {{3, 4, 5}, {2, 2, 2}});
    Value o = call(glslang::EOpOuterProduct, {&c, &r}, shapeOf(BasicType::Float, 2, 3));
    const float lane0[] = {3, 6, 4, 8, 5, 10}, lane1[] = {-2, 1, -2, 1, -2, 1};  // column j = c·r[j]
    for (int k = 0; k < 6; ++k) {
        EXPECT_SAME_FLOAT(lane0[k], o.f(k, 0));
        EXPECT_SAME_FLOAT(lane1[k], o.f(k, 1));
    }
    Value a = matrixFromRows(2, 2, {1, 2, 3, 4}), b = matrixFromRows(2, 2, {5, 6, 7, 8});
    Value p = call(glslang::EOpMul, {&a, &b});
    const float products[] = {5, 21, 12, 32};  // column-major: (1·5, 3·7), (2·6, 4·8)
    for (int k = 0; k < 4; ++k) EXPECT_SAME_FLOAT(products[k], p.f(k, 0));
}

TEST(ShaderBuiltinsMatrix, Determinant) {
    Value m2 = matrixFromRows(2, 2, {1, 3, 2, 4});
    Value m3 = matrixFromRows(3, 3, {6, 1, 1, 4, -2, 5, 2, 8, 7});
    Value m4 = matrixFromRows(4, 4, {1, 0, 2, -1, 3, 0, 0, 5, 2, 1, 4, -3, 1, 0, 5, 0});
    Value d2 = call(glslang::EOpDeterminant, {&m2}, kFloat), d3 = call(glslang::EOpDeterminant, {&m3}, kFloat);
    Value d4 = call(glslang::EOpDeterminant, {&m4}, kFloat);
    for (int lane = 0; lane < 3; ++lane) {
        const float s = float(lane + 1);  // the matrix times s: det times s^n
        EXPECT_SAME_FLOAT(-2.0f * s * s, d2.f(0, lane));
        EXPECT_SAME_FLOAT(-306.0f * s * s * s, d3.f(0, lane));  // 6(−14 − 40) − 1(28 − 10) + 1(32 + 4)
        EXPECT_SAME_FLOAT(30.0f * s * s * s * s, d4.f(0, lane));
    }
}

TEST(ShaderBuiltinsMatrix, Inverse) {
    // [[4, 7], [2, 6]]⁻¹ = [[0.6, −0.7], [−0.2, 0.4]].
    Value m2 = matrixFromRows(2, 2, {4, 7, 2, 6}, 1);
    Value i2 = call(glslang::EOpMatrixInverse, {&m2});
    const float inv2[] = {0.6f, -0.2f, -0.7f, 0.4f};  // column-major
    for (int k = 0; k < 4; ++k) EXPECT_FLOAT_EQ(inv2[k], i2.f(k, 0));
    // Powers of two on the diagonal invert exactly; a general matrix gives M·M⁻¹ ≈ I.
    Value d4 = matrixFromRows(4, 4, {2, 0, 0, 0, 0, 4, 0, 0, 0, 0, 0.5f, 0, 0, 0, 0, -8}, 1);
    Value i4 = call(glslang::EOpMatrixInverse, {&d4});
    const float diag[] = {0.5f, 0.25f, 2.0f, -0.125f};
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            if (c == r) EXPECT_SAME_FLOAT(diag[c], i4.f(c * 4 + r, 0));
            else EXPECT_EQ(0.0f, i4.f(c * 4 + r, 0));  // +0 or −0
        }
    for (int n : {3, 4}) {
        std::vector<float> rows = n == 3 ? std::vector<float>{6, 1, 1, 4, -2, 5, 2, 8, 7}
                                         : std::vector<float>{1, 0, 2, -1, 3, 0, 0, 5, 2, 1, 4, -3, 1, 0, 5, 0};
        Value m = matrixFromRows(n, n, rows, 1);
        Value inv = call(glslang::EOpMatrixInverse, {&m});
        for (int r = 0; r < n; ++r)
            for (int c = 0; c < n; ++c) {
                double sum = 0;  // (M·M⁻¹)(r, c)
                for (int k = 0; k < n; ++k) sum += double(m.f(k * n + r, 0)) * double(inv.f(c * n + k, 0));
                EXPECT_NEAR(r == c ? 1.0 : 0.0, sum, 1e-5) << n << "x" << n << " at " << r << "," << c;
            }
    }
}

TEST(ShaderBuiltinsBits, BitCopiesFmaFrexpLdexp) {
    Value x = floats({1.0f, -2.0f, kNan});
    Value asUint = call(glslang::EOpFloatBitsToUint, {&x}, shapeOf(BasicType::Uint));
    EXPECT_EQ(0x3f800000u, asUint.u(0, 0));
    EXPECT_EQ(0xc0000000u, asUint.u(0, 1));
    Value u = uints({0xbf800000u, 0x7fc00001u});
    Value back = call(glslang::EOpUintBitsToFloat, {&u}, kFloat);
    EXPECT_SAME_FLOAT(-1.0f, back.f(0, 0));
    EXPECT_EQ(0x7fc00001u, bitsOf(back.f(0, 1)));  // a NaN's payload is kept
    Value i = ints({0x40400000});
    EXPECT_SAME_FLOAT(3.0f, call(glslang::EOpIntBitsToFloat, {&i}, kFloat).f(0, 0));
    // fma as llvmpipe computes it, the product rounded before the sum:
    // (1 + 2^−23)(1 − 2^−23) = 1 − 2^−46 rounds to 1, and 1 − 1 = 0 (one
    // rounding would give −2^−46).
    const float e = std::ldexp(1.0f, -23);
    Value a = floats({1 + e, 2}), b = floats({1 - e, 3}), c = floats({-1, 1});
    Value f = call(glslang::EOpFma, {&a, &b, &c});
    EXPECT_SAME_FLOAT(0.0f, f.f(0, 0));
    EXPECT_SAME_FLOAT(7.0f, f.f(0, 1));
    Value v = floats({8.0f, -0.75f, 0.0f, 1e-40f, kInf, -kInf});
    Value exponent(shapeOf(BasicType::Int));
    Value m = call(glslang::EOpFrexp, {&v, &exponent}, kFloat);
    EXPECT_SAME_FLOAT(0.5f, m.f(0, 0));
    EXPECT_EQ(4, exponent.i(0, 0));
    EXPECT_SAME_FLOAT(-0.75f, m.f(0, 1));
    EXPECT_EQ(0, exponent.i(0, 1));
    EXPECT_SAME_FLOAT(0.0f, m.f(0, 2));
    EXPECT_EQ(0, exponent.i(0, 2));
    // 1e−40 is subnormal: 1e−40 = m·2^e with m in [0.5, 1): e = −132.
    EXPECT_EQ(-132, exponent.i(0, 3));
    EXPECT_SAME_FLOAT(std::ldexp(m.f(0, 3), -132), 1e-40f);
    // ±inf, undefined: llvmpipe's reading of the bits, ±0.5 and exponent 255 − 126.
    EXPECT_SAME_FLOAT(0.5f, m.f(0, 4));
    EXPECT_EQ(129, exponent.i(0, 4));
    EXPECT_SAME_FLOAT(-0.5f, m.f(0, 5));
    Value mant = floats({0.75f, 1.0f, 1.0f}), ex = ints({3, 128, -149});
    Value l = call(glslang::EOpLdexp, {&mant, &ex}, kFloat);
    EXPECT_SAME_FLOAT(6.0f, l.f(0, 0));
    EXPECT_SAME_FLOAT(kInf, l.f(0, 1));
    EXPECT_EQ(1u, bitsOf(l.f(0, 2)));  // the smallest subnormal
}

TEST(ShaderBuiltinsInteger, CarryBorrowExtended) {
    const ValueShape kUint = shapeOf(BasicType::Uint), kInt = shapeOf(BasicType::Int);
    Value x = uints({0xffffffffu, 1u, 5u}), y = uints({2u, 2u, 3u});
    Value carry(kUint), borrow(kUint);
    Value sum = call(glslang::EOpAddCarry, {&x, &y, &carry}), diff = call(glslang::EOpSubBorrow, {&x, &y, &borrow});
    const uint32_t sums[] = {1, 3, 8}, carries[] = {1, 0, 0}, diffs[] = {0xfffffffdu, 0xffffffffu, 2}, borrows[] = {0, 1, 0};
    for (int lane = 0; lane < 3; ++lane) {
        EXPECT_EQ(sums[lane], sum.u(0, lane));
        EXPECT_EQ(carries[lane], carry.u(0, lane));
        EXPECT_EQ(diffs[lane], diff.u(0, lane));
        EXPECT_EQ(borrows[lane], borrow.u(0, lane));
    }
    Value big = uints({0xffffffffu, 0x10000u}), msb(kUint), lsb(kUint);
    Value unused(kUint);
    std::vector<BuiltinArgument> args = {big.arg(), big.arg(), msb.arg(), lsb.arg()};
    ASSERT_TRUE(evaluateBuiltin(glslang::EOpUMulExtended, args.data(), 4, unused.arg(), allActive()));
    EXPECT_EQ(0xfffffffeu, msb.u(0, 0));  // (2^32 − 1)² = 2^64 − 2^33 + 1
    EXPECT_EQ(1u, lsb.u(0, 0));
    EXPECT_EQ(1u, msb.u(0, 1));  // 2^32
    EXPECT_EQ(0u, lsb.u(0, 1));
    Value s = ints({-2, 0x40000000}), t = ints({3, 4}), smsb(kInt), slsb(kInt);
    std::vector<BuiltinArgument> sargs = {s.arg(), t.arg(), smsb.arg(), slsb.arg()};
    ASSERT_TRUE(evaluateBuiltin(glslang::EOpIMulExtended, sargs.data(), 4, unused.arg(), allActive()));
    EXPECT_EQ(-1, smsb.i(0, 0));
    EXPECT_EQ(-6, slsb.i(0, 0));
    EXPECT_EQ(1, smsb.i(0, 1));  // 2^32
    EXPECT_EQ(0, slsb.i(0, 1));
}

TEST(ShaderBuiltinsInteger, Bitfields) {
    const ValueShape kInt = shapeOf(BasicType::Int), kUint = shapeOf(BasicType::Uint);
    Value v = uints({0xf0u, 0xf0u, 0xdeadbeefu, 0x12345678u}), off = ints({4, 0, 0, 28}), bits = ints({4, 0, 32, 8});
    Value ex = call(glslang::EOpBitfieldExtract, {&v, &off, &bits});
    EXPECT_EQ(0xfu, ex.u(0, 0));
    EXPECT_EQ(0u, ex.u(0, 1));           // bits = 0 gives 0
    EXPECT_EQ(0xdeadbeefu, ex.u(0, 2));  // the whole word
    EXPECT_EQ(1u, ex.u(0, 3));           // offset + bits > 32, undefined: llvmpipe's (v >> 28) & 0xff
    Value sv = ints({0xf0, 0x70, -1}), soff = ints({4, 4, 31}), sbits = ints({4, 4, 1});
    Value sex = call(glslang::EOpBitfieldExtract, {&sv, &soff, &sbits});
    EXPECT_EQ(-1, sex.i(0, 0));  // 1111 sign-extends
    EXPECT_EQ(7, sex.i(0, 1));
    EXPECT_EQ(-1, sex.i(0, 2));
    Value base = uints({0xffffffffu, 0x0u, 0xabcdu}), ins = uints({0u, 0xffffffffu, 0x1u});
    Value ioff = ints({8, 28, 0}), ibits = ints({8, 4, 0});
    Value in4 = call(glslang::EOpBitfieldInsert, {&base, &ins, &ioff, &ibits});
    EXPECT_EQ(0xffff00ffu, in4.u(0, 0));
    EXPECT_EQ(0xf0000000u, in4.u(0, 1));
    EXPECT_EQ(0xabcdu, in4.u(0, 2));  // bits = 0 keeps base
    Value r = uints({1u, 0xf0000000u});
    Value rev = call(glslang::EOpBitFieldReverse, {&r});
    EXPECT_EQ(0x80000000u, rev.u(0, 0));
    EXPECT_EQ(0xfu, rev.u(0, 1));
    Value n = ints({0xff, -1, 0, 8, 0x100, -2});
    Value count = call(glslang::EOpBitCount, {&n}, kInt), low = call(glslang::EOpFindLSB, {&n}, kInt);
    Value high = call(glslang::EOpFindMSB, {&n}, kInt);
    const int32_t counts[] = {8, 32, 0, 1, 1, 31}, lows[] = {0, 0, -1, 3, 8, 1}, highs[] = {7, -1, -1, 3, 8, 0};
    for (int lane = 0; lane < 6; ++lane) {
        EXPECT_EQ(counts[lane], count.i(0, lane)) << lane;
        EXPECT_EQ(lows[lane], low.i(0, lane)) << lane;
        EXPECT_EQ(highs[lane], high.i(0, lane)) << lane;  // int: the highest bit unlike the sign bit
    }
    Value un = uints({0x80000000u, 0u});
    Value uhigh = call(glslang::EOpFindMSB, {&un}, kInt);
    EXPECT_EQ(31, uhigh.i(0, 0));
    EXPECT_EQ(-1, uhigh.i(0, 1));
    (void)kUint;
}

TEST(ShaderBuiltinsPacking, PackUnpack) {
    const ValueShape kUint = shapeOf(BasicType::Uint);
    Value v2 = floatVec(2, {{0.0f, 1.0f}, {0.5f, 2.0f}, {-1.0f, 0.5f}, {kNan, -3.0f}});
    Value unorm = call(glslang::EOpPackUnorm2x16, {&v2}, kUint), snorm = call(glslang::EOpPackSnorm2x16, {&v2}, kUint);
    EXPECT_EQ(0xffff0000u, unorm.u(0, 0));
    EXPECT_EQ(0xffff8000u, unorm.u(0, 1));  // 0.5·65535 = 32767.5 → even 32768
    EXPECT_EQ(0x40008001u, snorm.u(0, 2));  // −1 → −32767 = 0x8001; 16383.5 → 16384
    EXPECT_EQ(0x80018001u, snorm.u(0, 3));  // NaN clamps to the lower bound −1, −3 to −1: 0x8001 each
    Value v4 = floatVec(4, {{1.0f, 0.0f, 0.5f, 2.0f}, {-1.0f, 1.0f, 0.0f, -0.5f}});
    Value u8 = call(glslang::EOpPackUnorm4x8, {&v4}, kUint), s8 = call(glslang::EOpPackSnorm4x8, {&v4}, kUint);
    EXPECT_EQ(0xff8000ffu, u8.u(0, 0));  // 127.5 → 128
    EXPECT_EQ(0xc0007f81u, s8.u(0, 1));  // −63.5 → even −64 = 0xc0
    Value h = floatVec(2, {{1.0f, -2.0f}, {65504.0f, 65520.0f}, {1e-7f, 1.0f + std::ldexp(1.0f, -11)},
                           {1.0f + 3 * std::ldexp(1.0f, -11), 0.0f}});
    Value half = call(glslang::EOpPackHalf2x16, {&h}, kUint);
    EXPECT_EQ(0xc0003c00u, half.u(0, 0));
    EXPECT_EQ(0x7c007bffu, half.u(0, 1));  // 65504 the largest half; 65520 rounds to inf
    EXPECT_EQ(0x3c000002u, half.u(0, 2));  // 1e−7 = 1.68·2^−24 → 2; 1 + 2^−11 ties to even 1.0
    EXPECT_EQ(0x00003c02u, half.u(0, 3));  // 1 + 3·2^−11 ties up to odd → even 0x3c02
    Value packed = uints({0x7c003c00u, 0x00018000u, 0xffff0000u, 0x80008001u});
    Value uh = call(glslang::EOpUnpackHalf2x16, {&packed}, shapeOf(BasicType::Float, 2));
    EXPECT_SAME_FLOAT(1.0f, uh.f(0, 0));
    EXPECT_SAME_FLOAT(kInf, uh.f(1, 0));
    EXPECT_SAME_FLOAT(-0.0f, uh.f(0, 1));
    EXPECT_SAME_FLOAT(std::ldexp(1.0f, -24), uh.f(1, 1));
    Value uu = call(glslang::EOpUnpackUnorm2x16, {&packed}, shapeOf(BasicType::Float, 2));
    EXPECT_SAME_FLOAT(0.0f, uu.f(0, 2));
    EXPECT_SAME_FLOAT(1.0f, uu.f(1, 2));
    EXPECT_SAME_FLOAT(15360.0f / 65535.0f, uu.f(0, 0));  // a true division
    Value us = call(glslang::EOpUnpackSnorm2x16, {&packed}, shapeOf(BasicType::Float, 2));
    EXPECT_SAME_FLOAT(-1.0f, us.f(0, 3));  // −32767/32767
    EXPECT_SAME_FLOAT(-1.0f, us.f(1, 3));  // −32768/32767 clamps to −1
    Value four = uints({0x0000ff80u});
    Value u4 = call(glslang::EOpUnpackUnorm4x8, {&four}, shapeOf(BasicType::Float, 4));
    EXPECT_SAME_FLOAT(128.0f / 255.0f, u4.f(0, 0));
    EXPECT_SAME_FLOAT(1.0f, u4.f(1, 0));
    Value s4 = call(glslang::EOpUnpackSnorm4x8, {&four}, shapeOf(BasicType::Float, 4));
    EXPECT_SAME_FLOAT(-1.0f, s4.f(0, 0));  // −128/127 clamps
    EXPECT_SAME_FLOAT(-1.0f / 127.0f, s4.f(1, 0));
    Value words(shapeOf(BasicType::Uint, 2));
    words.u(0, 0) = 0;
    words.u(1, 0) = 0x3ff00000u;
    Value d = call(glslang::EOpPackDouble2x32, {&words}, shapeOf(BasicType::Double));
    EXPECT_EQ(1.0, d.d(0, 0));
    Value split = call(glslang::EOpUnpackDouble2x32, {&d}, shapeOf(BasicType::Uint, 2));
    EXPECT_EQ(0u, split.u(0, 0));
    EXPECT_EQ(0x3ff00000u, split.u(1, 0));
    Value p = floatVec(3, {{1.0f, 2.0f, 3.0f}});
    Value noise = call(glslang::EOpNoise, {&p}, shapeOf(BasicType::Float, 2));
    for (int lane = 0; lane < kLanes; ++lane) {
        EXPECT_SAME_FLOAT(0.0f, noise.f(0, lane));
        EXPECT_SAME_FLOAT(0.0f, noise.f(1, lane));
    }
}

}  // namespace
}  // namespace pl::shader
