// Stage 7: 24-bit depth and unorm8 colour, with llvmpipe's rounding (REFERENCE.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "model/stage7_output.h"

using namespace pl;

TEST(OutputStage, Depth24) {
    EXPECT_EQ(depth24FromWindowZ(0.0f), 0u);
    EXPECT_EQ(depth24FromWindowZ(1.0f), 16777215u);
    // 0.5 · 16777215 = 8388607.5 exactly (float has the bits): half to even → 8388608.
    EXPECT_EQ(depth24FromWindowZ(0.5f), 8388608u);
    // Out of range is clamped (z is clamped to [0,1] before the conversion).
    EXPECT_EQ(depth24FromWindowZ(1.5f), 16777215u);
    EXPECT_EQ(depth24FromWindowZ(-0.25f), 0u);
}

TEST(OutputStage, DepthTestLess) {
    EXPECT_TRUE(depthTestLess(10, 11));
    EXPECT_FALSE(depthTestLess(11, 11));  // GL_LESS: equal fails
}

TEST(OutputStage, Unorm8) {
    EXPECT_EQ(unorm8FromFloat(0.0f), 0);
    EXPECT_EQ(unorm8FromFloat(1.0f), 255);
    // 0.5·255 = 127.5: half to even → 128.
    EXPECT_EQ(unorm8FromFloat(0.5f), 128);
    // 0.25·255 = 63.75 → 64; 0.75·255 = 191.25 → 191 (products exact in float).
    EXPECT_EQ(unorm8FromFloat(0.25f), 64);
    EXPECT_EQ(unorm8FromFloat(0.75f), 191);
    EXPECT_EQ(unorm8FromFloat(1.0000001f), 255);
    EXPECT_EQ(unorm8FromFloat(2.0f), 255);
    EXPECT_EQ(unorm8FromFloat(INFINITY), 255);
    EXPECT_EQ(unorm8FromFloat(-0.1f), 0);
    EXPECT_EQ(unorm8FromFloat(-0.0f), 0);
    EXPECT_EQ(unorm8FromFloat(NAN), 0);
    EXPECT_EQ(unorm8FromFloat(-INFINITY), 0);
}

// srgb8Lanes against srgb8FromLinear (the scalar form, which matches llvmpipe:
// tests/materials_test.cpp) on every float in [0, 1] — all 1,065,353,217 bit
// patterns from +0 to 1.0, eight at a time — and on the inputs clamping decides:
// negatives, −0, above 1, ±inf, NaNs with several payloads and the float
// neighbours of the linear segment's end. Any lane differing fails.
TEST(OutputStage, SrgbLanesEqualScalarOnEveryFloatInUnitInterval) {
    const uint32_t oneBits = 0x3F800000u;
    uint64_t mismatches = 0;
    uint32_t firstBad = 0;
    for (uint64_t base = 0; base <= oneBits; base += kLanes) {
        FloatLanes c;
        for (int i = 0; i < kLanes; ++i) {
            const uint32_t bits = uint32_t(std::min<uint64_t>(base + uint64_t(i), oneBits));
            std::memcpy(&c[i], &bits, 4);
        }
        const IntLanes lanes = srgb8Lanes(c);
        for (int i = 0; i < kLanes; ++i)
            if (lanes[i] != int32_t(srgb8FromLinear(c[i])) && mismatches++ == 0) std::memcpy(&firstBad, &c[i], 4);
    }
    EXPECT_EQ(mismatches, 0u) << "first at bits 0x" << std::hex << firstBad;

    const float specials[] = {-0.0f, -1e-30f, -0.5f, -1.0f, -INFINITY, 1.0000001f, 2.0f, 255.0f, 1e30f, INFINITY,
                              NAN, -NAN, std::nextafter(0.0031308f, 0.0f), 0.0031308f, std::nextafter(0.0031308f, 1.0f),
                              std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min()};
    for (float s : specials) {
        const IntLanes lanes = srgb8Lanes(splat<FloatLanes>(s));
        EXPECT_EQ(lanes[0], int32_t(srgb8FromLinear(s))) << s;
    }
    for (uint32_t payload : {0x7FC00000u, 0x7F800001u, 0x7FFFFFFFu, 0xFFC00000u, 0xFF800001u}) {
        float nan;
        std::memcpy(&nan, &payload, 4);
        EXPECT_EQ(srgb8Lanes(splat<FloatLanes>(nan))[3], 0) << std::hex << payload;
        EXPECT_EQ(srgb8FromLinear(nan), 0) << std::hex << payload;
    }
    // Values worked out from eq. 17.1 (the exact curve, rounded): the fit is
    // within one code of it; the ends are exact.
    EXPECT_EQ(srgb8Lanes(splat<FloatLanes>(1.0f))[0], 255);
    EXPECT_EQ(srgb8Lanes(splat<FloatLanes>(0.0f))[0], 0);
    EXPECT_NEAR(srgb8Lanes(splat<FloatLanes>(0.5f))[0], 188, 1);  // 255·(1.055·0.5^(1/2.4) − 0.055) = 187.5
}
