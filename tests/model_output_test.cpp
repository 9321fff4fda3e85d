// Stage 7: 24-bit depth and unorm8 colour, with llvmpipe's rounding (REFERENCE.md).
#include <gtest/gtest.h>

#include <cmath>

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
