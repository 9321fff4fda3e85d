// core/texture on its own: the decoder's limits and errors, the mip chain, and
// the sampler's rules (sampler.h) against values worked out by hand from
// GL 4.6 §8.14 and from the measured llvmpipe rules in docs/textures.md.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <stb_image_write.h>

#include "texture/image_decode.h"
#include "texture/mipmap.h"
#include "texture/sampler.h"

using namespace pl;

namespace {

// A linear (not sRGB) texture of one level whose red channel holds `codes`, row by row.
Texture linearTexture(int width, int height, const std::vector<uint8_t>& codes, SamplerState sampler = {}) {
    Texture t;
    t.srgb = false;
    t.sampler = sampler;
    TextureImage image;
    image.width = width;
    image.height = height;
    for (uint8_t c : codes) image.rgba8.insert(image.rgba8.end(), {c, 0, 0, 255});
    t.levels.push_back(image);
    return t;
}

// A quad whose uv changes by (dx, 0) to the right and (0, dy) upwards.
QuadUv quadWith(glm::vec2 uv, glm::vec2 ddx, glm::vec2 ddy) { return {uv, uv + ddx, uv + ddy}; }

std::string pngOf(int width, int height, const std::vector<uint8_t>& rgba) {
    std::string out;
    stbi_write_png_to_func([](void* ctx, void* data, int size) {
        static_cast<std::string*>(ctx)->append(static_cast<const char*>(data), size_t(size));
    }, &out, width, height, 4, rgba.data(), width * 4);
    return out;
}

}  // namespace

TEST(TextureSampler, FastLog2IsExactAtPowersOfTwoAndLinearBetween) {
    EXPECT_EQ(fastLog2(8.0f), 3.0f);
    EXPECT_EQ(fastLog2(0.25f), -2.0f);
    EXPECT_EQ(fastLog2(12.0f), 3.5f);   // 2^3 · 1.5: 3 − 1 + 1.5
    EXPECT_EQ(fastLog2(1.5f), 0.5f);    // exact log2 would be 0.585
}

TEST(TextureSampler, LambdaIsHalfFastLog2OfRhoSquaredPerQuad) {
    Texture t = linearTexture(64, 64, std::vector<uint8_t>(64 * 64, 0));
    t.levels = buildMipChain(t.levels[0], false);  // 7 levels: 64 … 1
    ASSERT_EQ(t.levels.size(), 7u);
    // 4 texels a pixel along x: ρ² = 16, λ = 2 exactly, level 2 alone.
    TextureLod lod = textureLod(t, quadWith({0.5f, 0.5f}, {4.0f / 64, 0}, {0, 1.0f / 64}));
    EXPECT_FLOAT_EQ(lod.rhoSquared, 16.0f);
    EXPECT_FLOAT_EQ(lod.lambda, 2.0f);
    EXPECT_FALSE(lod.magnified);
    EXPECT_EQ(lod.level0, 2);
    EXPECT_EQ(lod.levelWeight, 0.0f);
    // 6 texels a pixel: ρ² = 36 = 2^5 · 1.125, λ = ½(5 − 1 + 1.125) = 2.5625 (exact: 2.585).
    lod = textureLod(t, quadWith({0.5f, 0.5f}, {6.0f / 64, 0}, {0, 1.0f / 64}));
    EXPECT_FLOAT_EQ(lod.lambda, 2.5625f);
    EXPECT_EQ(lod.level0, 2);
    EXPECT_EQ(lod.level1, 3);
    EXPECT_FLOAT_EQ(lod.levelWeight, 0.5625f);
    // The longer of the two derivative vectors: (3, 4) texels along x is ρ = 5, ρ² = 25.
    lod = textureLod(t, quadWith({0.5f, 0.5f}, {3.0f / 64, 4.0f / 64}, {0, 2.0f / 64}));
    EXPECT_FLOAT_EQ(lod.rhoSquared, 25.0f);
    // NEAREST_MIPMAP_NEAREST: ρ² = 36 has exponent 5, level ⌊6/2⌋ = 3 (round(log2 6) = round(2.585)).
    t.sampler.minFilter = TextureFilter::NearestMipmapNearest;
    lod = textureLod(t, quadWith({0.5f, 0.5f}, {6.0f / 64, 0}, {0, 1.0f / 64}));
    EXPECT_EQ(lod.level0, 3);
    // ρ² = 2.9 (exponent 1): level 1; ρ² = 1.9 (exponent 0): level 0 — the switch is at ρ = √2.
    lod = textureLod(t, quadWith({0.5f, 0.5f}, {std::sqrt(2.9f) / 64, 0}, {0, 0}));
    EXPECT_EQ(lod.level0, 1);
    lod = textureLod(t, quadWith({0.5f, 0.5f}, {std::sqrt(1.9f) / 64, 0}, {0, 0}));
    EXPECT_EQ(lod.level0, 0);
    // Less than one texel a pixel: magnified. Beyond the chain: clamped to the last level.
    EXPECT_TRUE(textureLod(t, quadWith({0.5f, 0.5f}, {0.5f / 64, 0}, {0, 0.5f / 64})).magnified);
    t.sampler.minFilter = TextureFilter::LinearMipmapLinear;
    lod = textureLod(t, quadWith({0.5f, 0.5f}, {1000.0f / 64, 0}, {0, 0}));
    EXPECT_EQ(lod.level0, 6);
    EXPECT_EQ(lod.levelWeight, 0.0f);
}

TEST(TextureSampler, SrgbDecodeIsLlvmpipesPolynomialCloseToTheExactCurve) {
    EXPECT_EQ(linearFromSrgbLlvmpipe(0), 0.0f);
    EXPECT_FLOAT_EQ(linearFromSrgbLlvmpipe(255), 1.0f);  // 0.3012 + 0.6935 + 0.0030 + 0.0023
    EXPECT_FLOAT_EQ(linearFromSrgbLlvmpipe(15), 15.0f / (12.6f * 255.0f));
    for (int c = 0; c < 256; ++c) {
        double x = c / 255.0;
        double exact = x <= 0.04045 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4);
        EXPECT_NEAR(linearFromSrgbLlvmpipe(uint8_t(c)), exact, 1.2e-3) << "code " << c;
    }
}

TEST(TextureSampler, WrapModesPickTexelsAsTable820Says) {
    // Four texels 0, 80, 160, 240 in a row; NEAREST everywhere.
    SamplerState s;
    s.magFilter = TextureFilter::Nearest;
    s.minFilter = TextureFilter::Nearest;
    auto red = [&](TextureWrap wrap, float u) {
        s.wrapS = s.wrapT = wrap;
        Texture t = linearTexture(4, 1, {0, 80, 160, 240}, s);
        return std::lround(sampleTexture(t, {u, 0.5f}, quadWith({u, 0.5f}, {0, 0}, {0, 0})).r * 255.0f);
    };
    // u = −0.1: u' = −0.4, i = −1.
    EXPECT_EQ(red(TextureWrap::Repeat, -0.1f), 240);
    EXPECT_EQ(red(TextureWrap::ClampToEdge, -0.1f), 0);
    EXPECT_EQ(red(TextureWrap::MirroredRepeat, -0.1f), 0);
    // u = 1.3: u' = 5.2, i = 5: repeat 1; clamp 3; mirrored (4−1) − mirror(5 mod 8 − 4) = 2.
    EXPECT_EQ(red(TextureWrap::Repeat, 1.3f), 80);
    EXPECT_EQ(red(TextureWrap::ClampToEdge, 1.3f), 240);
    EXPECT_EQ(red(TextureWrap::MirroredRepeat, 1.3f), 160);
}

TEST(TextureSampler, BilinearWeightsFollowTheTexelCentres) {
    SamplerState s;
    s.wrapS = s.wrapT = TextureWrap::ClampToEdge;
    s.magFilter = TextureFilter::Linear;
    // 2×2: 0 100 / 200 40 (row 0 first). At the centre all four weigh ¼: 85.
    Texture t = linearTexture(2, 2, {0, 100, 200, 40}, s);
    TextureSample at = sampleTextureTraced(t, {0.5f, 0.5f}, quadWith({0.5f, 0.5f}, {0, 0}, {0, 0}));
    EXPECT_NEAR(at.color.r * 255.0f, 85.0f, 1e-4);
    ASSERT_EQ(at.texels.size(), 4u);
    for (const TexelRead& r : at.texels) EXPECT_FLOAT_EQ(r.weight, 0.25f);
    // u = 0.375 on row 0's centre (v = 0.25): u' − ½ = 0.25, so ¾·0 + ¼·100 = 25.
    at = sampleTextureTraced(t, {0.375f, 0.25f}, quadWith({0.375f, 0.25f}, {0, 0}, {0, 0}));
    EXPECT_NEAR(at.color.r * 255.0f, 25.0f, 1e-4);
}

TEST(TextureMipmap, LevelsHalveDownToOneAndAverageBoxes) {
    TextureImage image;
    image.width = 4;
    image.height = 2;
    for (uint8_t c : {0, 40, 100, 100, 80, 120, 200, 0}) image.rgba8.insert(image.rgba8.end(), {c, c, c, 255});
    std::vector<TextureImage> levels = buildMipChain(image, false);
    ASSERT_EQ(levels.size(), 3u);  // 4×2, 2×1, 1×1
    EXPECT_EQ(levels[1].width, 2);
    EXPECT_EQ(levels[1].height, 1);
    EXPECT_EQ(levels[1].texel(0, 0)[0], 60);   // (0 + 40 + 80 + 120)/4
    EXPECT_EQ(levels[1].texel(1, 0)[0], 100);  // (100 + 100 + 200 + 0)/4
    EXPECT_EQ(levels[2].texel(0, 0)[0], 80);
    // sRGB: averaged in linear light. Black and white average to linear 0.5,
    // which encodes to 0.7354 · 255 = 187.5 → 188, not 128.
    TextureImage bw;
    bw.width = 2;
    bw.height = 1;
    bw.rgba8 = {0, 0, 0, 255, 255, 255, 255, 255};
    EXPECT_EQ(buildMipChain(bw, true)[1].texel(0, 0)[0], 188);
}

TEST(TextureDecode, PngRoundTripsAndBadImagesAreNamed) {
    std::vector<uint8_t> rgba = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 255, 10, 20, 30, 40};
    std::string png = pngOf(2, 2, rgba);
    auto image = decodeImage(reinterpret_cast<const uint8_t*>(png.data()), png.size(), "images[0] (a.png)");
    ASSERT_TRUE(image.ok()) << image.error().message();
    EXPECT_EQ(image->width, 2);
    EXPECT_EQ(image->rgba8, rgba);  // first row of the file is row 0

    const std::string junk = "not an image at all";
    auto bad = decodeImage(reinterpret_cast<const uint8_t*>(junk.data()), junk.size(), "images[3] (junk.png)");
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error().message().find("images[3] (junk.png)"), std::string::npos);
}

TEST(TextureDecode, HugeImagesAreRefusedFromTheHeader) {
    // A PNG claiming 9000 × 9000 with no pixel data: refused on its header (no 324 MB decode). (stb_image itself refuses headers past 2^30 bytes, as "unknown image type".)
    std::string png = pngOf(1, 1, {0, 0, 0, 255});
    auto put32 = [&](size_t at, uint32_t v) {
        for (int i = 0; i < 4; ++i) png[at + size_t(i)] = char((v >> (24 - 8 * i)) & 0xFF);
    };
    put32(16, 9000);  // IHDR width
    put32(20, 9000);  // IHDR height
    auto image = decodeImage(reinterpret_cast<const uint8_t*>(png.data()), png.size(), "images[1]");
    ASSERT_FALSE(image.ok());
    EXPECT_NE(image.error().message().find("9000×9000"), std::string::npos) << image.error().message();
}
