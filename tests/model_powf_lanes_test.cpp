// powfLanesFast (core/model/powf_lanes.h) against the C library's powf, lane by
// lane, bit for bit: the frame's specular lobe takes it instead of std::pow, so
// any difference would change a pixel. The reference is the library itself;
// exact powers (halves, squares) are checked against their values by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "model/powf_lanes.h"
#include "model/shading.h"

using namespace pl;

namespace {

uint32_t bits(float x) { return powf_detail::bitsAs<uint32_t>(x); }
float fromBits(uint32_t b) { return powf_detail::bitsAs<float>(b); }

// Every `stride`th float from the smallest normal to 1.125 (cosines, and a
// little past 1 where a dot of unit vectors rounds up), eight per call.
void expectLibraryBits(float y, uint32_t stride) {
    int compared = 0, mismatched = 0;
    for (uint32_t b = 0x00800000u; b < 0x3f900000u; b += 8 * stride) {
        FloatLanes x;
        for (int i = 0; i < kLanes; ++i) x[i] = fromBits(b + uint32_t(i) * stride);
        IntLanes slow;
        const FloatLanes fast = powfLanesFast(x, y, slow);
        for (int i = 0; i < kLanes; ++i) {
            if (slow[i]) {  // left to std::pow only where x^y overflows
                EXPECT_TRUE(std::isinf(std::pow(x[i], y))) << "x " << x[i] << " y " << y;
                continue;
            }
            ++compared;
            if (bits(fast[i]) != bits(std::pow(x[i], y)) && ++mismatched <= 3)
                ADD_FAILURE() << std::hexfloat << "x " << x[i] << " y " << y << ": lanes " << fast[i] << ", powf "
                              << std::pow(x[i], y);
        }
    }
    EXPECT_EQ(mismatched, 0) << "of " << compared;
}

}  // namespace

TEST(PowfLanes, ExactPowersByHand) {
    const FloatLanes x{0.5f, 0.25f, 1.0f, 0.75f, 0.5f, 0.125f, 2.0f, 0.0625f};
    IntLanes slow;
    const FloatLanes squared = powfLanesFast(x, 2.0f, slow);
    const float expected[] = {0.25f, 0.0625f, 1.0f, 0.5625f, 0.25f, 0.015625f, 4.0f, 0.00390625f};
    for (int i = 0; i < kLanes; ++i) {
        EXPECT_EQ(slow[i], 0);
        EXPECT_EQ(squared[i], expected[i]) << i;
    }
    const FloatLanes root = powfLanesFast(x, 0.5f, slow);
    EXPECT_EQ(root[1], 0.5f);    // √¼
    EXPECT_EQ(root[7], 0.25f);   // √(1/16)
    EXPECT_EQ(root[2], 1.0f);
    // 0.5^64 = 2^−64, 0.5^140 = 2^−140 (a subnormal float), 0.5^160 underflows to +0.
    EXPECT_EQ(powfLanesFast(splat<FloatLanes>(0.5f), 64.0f, slow)[0], std::ldexp(1.0f, -64));
    EXPECT_EQ(powfLanesFast(splat<FloatLanes>(0.5f), 140.0f, slow)[0], std::ldexp(1.0f, -140));
    const FloatLanes under = powfLanesFast(splat<FloatLanes>(0.5f), 160.0f, slow);
    EXPECT_EQ(bits(under[3]), 0u);
    EXPECT_EQ(slow[3], 0);
}

// The exponents of the scenes' lobes (α, 4α for α = 16, 32, 0.25·…) and others
// in between, over half a million cosines each.
TEST(PowfLanes, MatchesTheLibraryBitForBit) {
    for (float y : {64.0f, 16.0f, 128.0f, 4.0f, 1.0f, 0.5f, 2.3f, 37.7f, 1000.0f}) expectLibraryBits(y, 1999);
}

// What the fast path leaves to std::pow: x not a positive normal float (0, a
// subnormal, a negative number, infinity, NaN) and a result that overflows.
TEST(PowfLanes, MarksTheLanesItDoesNotCover) {
    const FloatLanes x{0.0f, fromBits(0x00000123u), -0.5f, INFINITY, NAN, 0.5f, 1.5f, 1.0e10f};
    IntLanes slow;
    powfLanesFast(x, 3.0f, slow);
    const int expected[] = {-1, -1, -1, -1, -1, 0, 0, 0};
    for (int i = 0; i < kLanes; ++i) EXPECT_EQ(slow[i], expected[i]) << i;
    powfLanesFast(x, 1000.0f, slow);  // 1.5^1000 and (10^10)^1000 overflow
    EXPECT_EQ(slow[5], 0);
    EXPECT_EQ(slow[6], -1);
    EXPECT_EQ(slow[7], -1);
}

// The shader's specularPower on lanes gives what it gives one fragment at a time
// (std::pow where cos > 0, else 0), slow lanes included.
TEST(PowfLanes, SpecularPowerLanesMatchOneAtATime) {
    const FloatLanes c{0.9f, 0.0f, -0.3f, fromBits(0x00000200u), 0.31f, 1.0f, NAN, 0.999f};
    for (float k : {64.0f, 4.0f, 1000.0f, 0.0f}) {
        const FloatLanes lanes = shading::specularPower(c, k);
        for (int i = 0; i < kLanes; ++i) EXPECT_EQ(bits(lanes[i]), bits(shading::specularPower(c[i], k))) << i << " k " << k;
    }
    EXPECT_TRUE(powfLanesMatchLibrary());
}
