// The sampler on eight lanes (sampler.h's RgbaLanes sampleTexture) against the
// one-lookup sampler, bit for bit, as tests/model_lanes_test.cpp holds the
// frame's other lane code: random textures (power-of-two and not, sRGB and
// linear, one level or a chain), every filter and wrap mode, and uv and quads
// from tiny to huge with zeros, NaN, ∞ and denormal derivatives, each lane its
// own quad (so lanes differ in λ, level and filter) or all lanes one quad's
// derivatives (the shared-level path). And the lane decode of sRGB against
// llvmpipe's polynomial written out here, on all 256 codes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "texture/mipmap.h"
#include "texture/sampler.h"

using namespace pl;

namespace {

uint32_t bitsOf(float x) {
    uint32_t b;
    std::memcpy(&b, &x, 4);
    return b;
}
// Bit for bit, any NaN matching any NaN (GL gives NaN payloads no meaning).
bool sameFloat(float a, float b) { return bitsOf(a) == bitsOf(b) || (a != a && b != b); }

constexpr TextureFilter kMinFilters[] = {TextureFilter::Nearest,
                                         TextureFilter::Linear,
                                         TextureFilter::NearestMipmapNearest,
                                         TextureFilter::LinearMipmapNearest,
                                         TextureFilter::NearestMipmapLinear,
                                         TextureFilter::LinearMipmapLinear};
constexpr TextureWrap kWraps[] = {TextureWrap::Repeat, TextureWrap::ClampToEdge, TextureWrap::MirroredRepeat};

}  // namespace

TEST(TextureLanes, EachLaneIsTheOneLookupBitForBit) {
    std::mt19937 rng(20261220);
    auto uniform = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
    auto pick = [&](int n) { return int(rng() % uint32_t(n)); };
    const int sizes[] = {1, 2, 3, 4, 5, 16, 37, 64, 100, 128};
    int lookups = 0, mismatches = 0, magnified = 0, twoLevels = 0;
    for (int t = 0; t < 600; ++t) {
        Texture texture;
        texture.srgb = pick(2) == 1;
        TextureImage image;
        image.width = sizes[pick(10)];
        image.height = sizes[pick(10)];
        image.rgba8.resize(size_t(image.width) * size_t(image.height) * 4);
        for (uint8_t& b : image.rgba8) b = uint8_t(rng());
        texture.levels = pick(4) ? buildMipChain(image, texture.srgb) : std::vector<TextureImage>{image};
        texture.sampler.minFilter = kMinFilters[pick(6)];
        texture.sampler.magFilter = pick(2) ? TextureFilter::Linear : TextureFilter::Nearest;
        texture.sampler.wrapS = kWraps[pick(3)];
        texture.sampler.wrapT = kWraps[pick(3)];
        const std::shared_ptr<const DecodedTexels> decoded = decodedTexelsOf(texture);
        ASSERT_TRUE(decoded);
        for (int group = 0; group < 25; ++group) {
            const bool oneQuadScale = pick(2) == 1;  // all lanes one quad's derivatives: one level
            glm::vec2 sharedDx{0.0f}, sharedDy{0.0f};
            UvLanes uv;
            QuadUvLanes quad;
            std::array<glm::vec2, kLanes> uvs;
            std::array<QuadUv, kLanes> quads;
            for (int l = 0; l < kLanes; ++l) {
                const float range = std::pow(10.0f, uniform(-1.0f, 7.0f));
                glm::vec2 p(uniform(-range, range), uniform(-range, range));
                if (pick(3)) p *= 0.001f;
                switch (pick(40)) {
                case 0: p.x = NAN; break;
                case 1: p.y = INFINITY; break;
                case 2: p.x = -INFINITY; break;
                case 3: p.x = 3e9f; break;  // past the 2^20 bound
                default: break;
                }
                const float scale = std::pow(10.0f, uniform(-9.0f, 4.0f));
                glm::vec2 dx(uniform(-1, 1) * scale, uniform(-1, 1) * scale);
                glm::vec2 dy(uniform(-1, 1) * scale, uniform(-1, 1) * scale);
                if (pick(10) == 0) dx = dy = glm::vec2(0.0f);
                if (pick(30) == 0) dx.x = NAN;
                if (pick(30) == 0) dy.y = INFINITY;
                if (pick(30) == 0) dx.x = 1e-42f;  // ρ² a denormal (or zero)
                if (pick(30) == 0) dx.x = 3e19f;   // ρ² = ∞
                if (oneQuadScale) {
                    if (l == 0) sharedDx = dx, sharedDy = dy;
                    dx = sharedDx, dy = sharedDy;
                }
                quads[size_t(l)] = QuadUv{p, p + dx, p + dy};
                uvs[size_t(l)] = pick(2) ? p : p + dx;
                uv.u[l] = uvs[size_t(l)].x, uv.v[l] = uvs[size_t(l)].y;
                quad.atOrigin.u[l] = p.x, quad.atOrigin.v[l] = p.y;
                quad.atRight.u[l] = p.x + dx.x, quad.atRight.v[l] = p.y + dx.y;
                quad.atAbove.u[l] = p.x + dy.x, quad.atAbove.v[l] = p.y + dy.y;
            }
            const RgbaLanes lanes = sampleTexture(texture, uv, quad);
            // The same lookups from the decoded copy of the levels (the frame's path).
            const RgbaLanes fromDecoded = sampleTexture(texture, uv, quad, decoded.get());
            for (int l = 0; l < kLanes; ++l) {
                const float viaDecoded[4] = {fromDecoded.r[l], fromDecoded.g[l], fromDecoded.b[l], fromDecoded.a[l]};
                const glm::vec4 one = sampleTexture(texture, uvs[size_t(l)], quads[size_t(l)]);
                for (int k = 0; k < 4; ++k)
                    if (!sameFloat(viaDecoded[k], one[k]) && ++mismatches <= 5)
                        ADD_FAILURE() << "texture " << t << " group " << group << " lane " << l << " channel " << k
                                      << ": from the decoded levels " << viaDecoded[k] << ", one lookup " << one[k];
                const TextureLod lod = textureLod(texture, quads[size_t(l)]);
                magnified += lod.magnified;
                twoLevels += lod.levelWeight != 0.0f;
                ++lookups;
                const float lane[4] = {lanes.r[l], lanes.g[l], lanes.b[l], lanes.a[l]};
                bool same = true;
                for (int k = 0; k < 4; ++k) same = same && sameFloat(lane[k], one[k]);
                if (!same && ++mismatches <= 5)
                    ADD_FAILURE() << "texture " << t << " group " << group << " lane " << l << ": lanes (" << lane[0]
                                  << ", " << lane[1] << ", " << lane[2] << ", " << lane[3] << ") one lookup ("
                                  << one.r << ", " << one.g << ", " << one.b << ", " << one.a << ")";
            }
        }
    }
    EXPECT_EQ(mismatches, 0) << "of " << lookups;
    // The cases are all there: magnified and minified, between two levels.
    EXPECT_GT(magnified, lookups / 10);
    EXPECT_GT(lookups - magnified, lookups / 10);
    EXPECT_GT(twoLevels, lookups / 100);
}

TEST(TextureLanes, SrgbDecodeIsLlvmpipesPolynomialOnAll256Codes) {
    // A 256×1 sRGB texture whose texel c holds code c in r, g, b and 255 − c in
    // alpha, read NEAREST at texel centres eight at a time.
    Texture texture;
    texture.srgb = true;
    texture.sampler.magFilter = texture.sampler.minFilter = TextureFilter::Nearest;
    TextureImage image;
    image.width = 256;
    image.height = 1;
    for (int c = 0; c < 256; ++c) image.rgba8.insert(image.rgba8.end(), {uint8_t(c), uint8_t(c), uint8_t(c), uint8_t(255 - c)});
    texture.levels.push_back(image);
    for (int first = 0; first < 256; first += kLanes) {
        UvLanes uv;
        for (int l = 0; l < kLanes; ++l) uv.u[l] = (float(first + l) + 0.5f) / 256.0f, uv.v[l] = 0.5f;
        const QuadUvLanes quad{uv, uv, uv};  // no derivatives: magnified, level 0
        const RgbaLanes lanes = sampleTexture(texture, uv, quad);
        for (int l = 0; l < kLanes; ++l) {
            const int c = first + l;
            // lp_build_srgb_to_linear (docs/textures.md): c/(12.6·255) up to 15, else
            // 0.3012x³ + 0.6935x² + 0.0030x + 0.0023 in x = c/255, Horner, in float.
            const float x = float(c) * (1.0f / 255.0f);
            const float expected = c <= 15 ? float(c) * (1.0f / (12.6f * 255.0f))
                                           : ((0.3012f * x + 0.6935f) * x + 0.0030f) * x + 0.0023f;
            EXPECT_TRUE(sameFloat(lanes.r[l], expected)) << "code " << c << ": " << lanes.r[l] << " vs " << expected;
            EXPECT_TRUE(sameFloat(lanes.b[l], expected)) << "code " << c;
            EXPECT_TRUE(sameFloat(lanes.r[l], linearFromSrgbLlvmpipe(uint8_t(c)))) << "code " << c;
            // The one-lookup sampler decodes by table: the same numbers.
            const glm::vec4 one = sampleTexture(texture, {uv.u[l], uv.v[l]}, QuadUv{{uv.u[l], 0.5f}, {uv.u[l], 0.5f}, {uv.u[l], 0.5f}});
            EXPECT_TRUE(sameFloat(one.g, expected)) << "code " << c;
            // Alpha is linear: (255 − c)/255.
            EXPECT_TRUE(sameFloat(lanes.a[l], float(255 - c) * (1.0f / 255.0f))) << "code " << c;
        }
    }
}

// The decoded copy the frame samples from (decodedTexelsOf): made once and
// reused while the texture is unchanged, made again when its levels or sRGB
// flag change in place, not carried by a copy, and not made past the size limit.
TEST(TextureLanes, DecodedCopyFollowsTheTexture) {
    Texture texture;
    TextureImage image;
    image.width = 2;
    image.height = 1;
    image.rgba8 = {0, 15, 16, 255, 128, 200, 255, 0};
    texture.levels = {image};
    texture.srgb = true;
    const std::shared_ptr<const DecodedTexels> first = decodedTexelsOf(texture);
    ASSERT_TRUE(first);
    EXPECT_EQ(decodedTexelsOf(texture), first);  // reused
    ASSERT_EQ(first->levels.size(), 1u);
    ASSERT_EQ(first->levels[0].size(), 8u);
    for (size_t k = 0; k < 8; ++k) {
        const bool alpha = k % 4 == 3;
        const float expected = alpha ? float(image.rgba8[k]) / 255.0f : linearFromSrgbLlvmpipe(image.rgba8[k]);
        EXPECT_EQ(bitsOf(first->levels[0][k]), bitsOf(expected)) << "channel " << k;
    }
    EXPECT_EQ(first->levels[0][0], 0.0f);
    EXPECT_EQ(first->levels[0][3], 1.0f);  // alpha 255

    texture.srgb = false;  // changed in place: made again, c/255
    const std::shared_ptr<const DecodedTexels> linear = decodedTexelsOf(texture);
    ASSERT_TRUE(linear);
    EXPECT_NE(linear, first);
    EXPECT_EQ(bitsOf(linear->levels[0][4]), bitsOf(128.0f / 255.0f));

    texture.levels.push_back(TextureImage{1, 1, {1, 2, 3, 4}});  // another level: made again
    const std::shared_ptr<const DecodedTexels> twoLevels = decodedTexelsOf(texture);
    ASSERT_TRUE(twoLevels);
    EXPECT_EQ(twoLevels->levels.size(), 2u);

    const Texture copy = texture;
    EXPECT_FALSE(copy.decodedSlot.decoded);

    // A level past 512² texels is left out of the copy (an empty level), and a
    // texture with no level small enough gets none.
    Texture large;
    large.levels = {TextureImage{513, 512, std::vector<uint8_t>(size_t(513) * 512 * 4)}};
    EXPECT_FALSE(decodedTexelsOf(large));  // 262,656 texels > 512²
    large.levels.push_back(TextureImage{256, 256, std::vector<uint8_t>(size_t(256) * 256 * 4, 255)});
    const std::shared_ptr<const DecodedTexels> partly = decodedTexelsOf(large);
    ASSERT_TRUE(partly);
    ASSERT_EQ(partly->levels.size(), 2u);
    EXPECT_TRUE(partly->levels[0].empty());
    ASSERT_EQ(partly->levels[1].size(), size_t(256) * 256 * 4);
    EXPECT_EQ(partly->levels[1][0], 1.0f);  // code 255, sRGB: the polynomial's 1
}

// Groups as the frame makes them: eight neighbouring pixels of one row, every
// lane one quad's derivatives (one level), uv in and around [0, 1] so that most
// groups read both texels of each bilinear row side by side in the decoded copy
// (the sampler's paired load) and some wrap between them at an edge (the texel by
// texel path): every filter, wrap mode and size, power of two and not, from the
// decoded copy against the one-lookup sampler, bit for bit.
// `sizes`: the sides textures are made with; `textures` of them.
static void expectRowGroupsMatchOneLookup(const std::vector<int>& sizes, int textures, uint32_t seed) {
    std::mt19937 rng(seed);
    auto uniform = [&](float lo, float hi) { return std::uniform_real_distribution<float>(lo, hi)(rng); };
    auto pick = [&](int n) { return int(rng() % uint32_t(n)); };
    const int sizeCount = int(sizes.size());
    int lookups = 0, mismatches = 0;
    for (int t = 0; t < textures; ++t) {
        Texture texture;
        texture.srgb = pick(2) == 1;
        TextureImage image;
        image.width = sizes[size_t(pick(sizeCount))];
        image.height = sizes[size_t(pick(sizeCount))];
        image.rgba8.resize(size_t(image.width) * size_t(image.height) * 4);
        for (uint8_t& b : image.rgba8) b = uint8_t(rng());
        texture.levels = buildMipChain(image, texture.srgb);
        texture.sampler.minFilter = kMinFilters[pick(6)];
        texture.sampler.magFilter = pick(2) ? TextureFilter::Linear : TextureFilter::Nearest;
        texture.sampler.wrapS = kWraps[pick(3)];
        texture.sampler.wrapT = kWraps[pick(3)];
        const std::shared_ptr<const DecodedTexels> decoded = decodedTexelsOf(texture);
        ASSERT_TRUE(decoded);
        for (int group = 0; group < 40; ++group) {
            // A pixel's step in uv: magnified up to minified by 64 texels a pixel.
            const float step = std::pow(2.0f, uniform(-8.0f, 6.0f)) / float(image.width);
            const glm::vec2 dx(step, uniform(-0.2f, 0.2f) * step), dy(uniform(-0.2f, 0.2f) * step, step);
            const glm::vec2 start(uniform(-1.5f, 2.5f), uniform(-1.5f, 2.5f));
            UvLanes uv;
            QuadUvLanes quad;
            for (int l = 0; l < kLanes; ++l) {
                const glm::vec2 p = start + float(l) * dx;
                uv.u[l] = p.x, uv.v[l] = p.y;
                quad.atOrigin.u[l] = p.x, quad.atOrigin.v[l] = p.y;
                quad.atRight.u[l] = p.x + dx.x, quad.atRight.v[l] = p.y + dx.y;
                quad.atAbove.u[l] = p.x + dy.x, quad.atAbove.v[l] = p.y + dy.y;
            }
            const RgbaLanes lanes = sampleTexture(texture, uv, quad, decoded.get());
            for (int l = 0; l < kLanes; ++l) {
                const QuadUv q{{quad.atOrigin.u[l], quad.atOrigin.v[l]},
                               {quad.atRight.u[l], quad.atRight.v[l]},
                               {quad.atAbove.u[l], quad.atAbove.v[l]}};
                const glm::vec4 one = sampleTexture(texture, {uv.u[l], uv.v[l]}, q);
                const float lane[4] = {lanes.r[l], lanes.g[l], lanes.b[l], lanes.a[l]};
                ++lookups;
                for (int k = 0; k < 4; ++k)
                    if (!sameFloat(lane[k], one[k]) && ++mismatches <= 5)
                        ADD_FAILURE() << "texture " << t << " group " << group << " lane " << l << " channel " << k
                                      << ": lanes " << lane[k] << ", one lookup " << one[k];
            }
        }
    }
    EXPECT_EQ(mismatches, 0) << "of " << lookups;
}

TEST(TextureLanes, RowGroupsFromTheDecodedCopyAreTheOneLookupBitForBit) {
    expectRowGroupsMatchOneLookup({2, 16, 37, 64, 256}, 300, 20261221);
}

// The same where level 0 is past kMaxDecodedLevelTexels: its rows are read from
// the bytes two texels a load (fetchBytePair), the smaller levels from the copy.
TEST(TextureLanes, RowGroupsFromALevelsBytesAreTheOneLookupBitForBit) {
    expectRowGroupsMatchOneLookup({520, 1024}, 8, 20261222);
}

// The paired load against bilinear filtering worked out by hand: a 4×2 linear
// texture whose red channel is 10·x + 100·y (codes), LINEAR, no mip chain, REPEAT;
// eight lanes at u' = 1.25 … 2.125 texels on row v' = 0.75 (no lane wraps). With
// a = u' − ½ − ⌊u' − ½⌋ and b = 0.25, red = (10·(i0 + a) + 100·b)/255 by eq. 8.11
// to within rounding, and bit for bit the three float lerps (s first, then t)
// that llvmpipe does (docs/textures.md).
TEST(TextureLanes, PairedBilinearRowMatchesEquation8_11) {
    Texture texture;
    texture.srgb = false;
    texture.sampler.magFilter = texture.sampler.minFilter = TextureFilter::Linear;
    TextureImage image;
    image.width = 4;
    image.height = 2;
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) image.rgba8.insert(image.rgba8.end(), {uint8_t(10 * x + 100 * y), 0, 0, 255});
    texture.levels = {image};
    const std::shared_ptr<const DecodedTexels> decoded = decodedTexelsOf(texture);
    UvLanes uv;
    for (int l = 0; l < kLanes; ++l) uv.u[l] = (1.25f + 0.125f * float(l)) / 4.0f, uv.v[l] = 0.75f / 2.0f;
    const QuadUvLanes quad{uv, uv, uv};  // no derivatives: magnified, level 0
    const RgbaLanes lanes = sampleTexture(texture, uv, quad, decoded.get());
    for (int l = 0; l < kLanes; ++l) {
        const float us = 1.25f + 0.125f * float(l) - 0.5f;  // u' − ½ in [0.75, 1.625]
        const int i0 = int(std::floor(us));
        const float a = us - float(i0), b = 0.25f;
        auto red = [](int x, int y) { return float(10 * x + 100 * y) * (1.0f / 255.0f); };  // unorm8: c·(1/255)
        const float row0 = red(i0, 0) + a * (red(i0 + 1, 0) - red(i0, 0));
        const float row1 = red(i0, 1) + a * (red(i0 + 1, 1) - red(i0, 1));
        const float expected = row0 + b * (row1 - row0);
        EXPECT_TRUE(sameFloat(lanes.r[l], expected)) << "lane " << l << ": " << lanes.r[l] << " vs " << expected;
        EXPECT_NEAR(lanes.r[l], (10.0f * (float(i0) + a) + 100.0f * b) / 255.0f, 1e-6f) << "lane " << l;
        EXPECT_EQ(lanes.a[l], 1.0f);
    }
}
