// The picked fragment's texture story (trace.h TextureRecord, and the JSON's
// "texture", "lod", "mip_levels", "texels") follows from the texel data: every
// number is recomputed here from the texture's bytes and GL 4.6 §8.14, not
// read back from the sampler.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "model/model_engine.h"
#include "model/stage1_vertex.h"
#include "model/stage4_raster.h"
#include "model/stage6_texture.h"
#include "texture/mipmap.h"
#include "scene/builtin_scenes.h"
#include "trace/trace_json.h"

using namespace pl;

namespace {

double exactLinearFromSrgb(uint8_t code) {
    const double c = code / 255.0;
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

uint32_t bitsOf(float x) {
    uint32_t b;
    std::memcpy(&b, &x, 4);
    return b;
}

}  // namespace

TEST(TextureTrace, PickedFragmentsStoryFollowsFromTheTexels) {
    const Scene scene = *makeBuiltinScene("textured-plane");
    const Texture& texture = *scene.textures[0];
    RenderSettings settings;
    // Pixels near the runway's near end (low levels), the middle and the far end (high levels).
    for (auto [x, y] : {std::pair{320, 150}, {300, 250}, {330, 330}}) {
        auto result = renderModel(scene, settings, TraceRequest::pixel(x, y));
        ASSERT_TRUE(result.ok()) << result.error().message();
        ASSERT_FALSE(result->trace.fragments.empty()) << x << "," << y;
        const FragmentRecord& f = result->trace.fragments.back();
        const TextureRecord& t = f.texture;
        ASSERT_TRUE(t.sampled);
        // The quad: even origin holding the pixel; the fragment's own pixel is no helper.
        EXPECT_EQ(t.quadOrigin.x % 2, 0);
        EXPECT_EQ(t.quadOrigin.y % 2, 0);
        const int own = (x - t.quadOrigin.x) + 2 * (y - t.quadOrigin.y);
        ASSERT_TRUE(own >= 0 && own < 4);
        EXPECT_FALSE(t.helper[size_t(own)]);
        EXPECT_EQ(t.quadUv[size_t(own)], t.uv);
        // ddx, ddy are differences from the quad's origin; ρ² from them and the size (eq. 8.7–8.9).
        EXPECT_EQ(t.dUvDx, t.quadUv[1] - t.quadUv[0]);
        EXPECT_EQ(t.dUvDy, t.quadUv[2] - t.quadUv[0]);
        const double w = texture.levels[0].width, h = texture.levels[0].height;
        const double lx = std::hypot(t.dUvDx.x * w, t.dUvDx.y * h), ly = std::hypot(t.dUvDy.x * w, t.dUvDy.y * h);
        const double rho = std::max(lx, ly);
        EXPECT_NEAR(t.rhoSquared, rho * rho, 1e-4 * rho * rho);
        // λ: log2 ρ within the piecewise-linear log2's error (at most 0.086 in log2 ρ², 0.043 in λ).
        EXPECT_NEAR(t.lambda, std::log2(rho), 0.044);
        EXPECT_EQ(t.magnified, rho <= 1.0);
        // Trilinear: levels ⌊λ⌋ and ⌊λ⌋ + 1, weighted by its fraction.
        if (!t.magnified) {
            EXPECT_EQ(int(t.level0), int(std::floor(t.lambda)));
            EXPECT_EQ(t.level1, t.level0 + 1);
            EXPECT_NEAR(t.levelWeight, t.lambda - std::floor(t.lambda), 1e-6);
        }
        // The texels: 8 (two bilinear levels) or 4, weights summing to 1, each
        // value the texel's bytes decoded (sRGB within llvmpipe's 1.2e-3), the
        // result their weighted sum.
        ASSERT_EQ(t.texels.size(), t.magnified || t.levelWeight == 0.0f ? 4u : 8u);
        double weights = 0.0;
        glm::dvec4 sum(0.0);
        for (const TexelRecord& r : t.texels) {
            const TextureImage& level = texture.levels.at(r.level);
            ASSERT_TRUE(r.x >= 0 && r.x < level.width && r.y >= 0 && r.y < level.height);
            const uint8_t* bytes = level.texel(r.x, r.y);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(r.value[c], exactLinearFromSrgb(bytes[c]), 1.2e-3);
            EXPECT_NEAR(r.value[3], bytes[3] / 255.0, 1e-6);
            EXPECT_GE(r.weight, 0.0f);
            weights += r.weight;
            sum += double(r.weight) * glm::dvec4(r.value);
        }
        EXPECT_NEAR(weights, 1.0, 1e-5);
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(t.result[c], sum[c], 1e-5);
        // The texture multiplies C_d (1 here) times the vertex colour (white): albedo = result.rgb.
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(f.shading.albedo[c], t.result[c], 1e-6);

        // The JSON carries the same story under the fragment.
        const auto j = pixelHistoryJson(scene, *result, x, y);
        const auto& jf = j["fragments"].back();
        ASSERT_TRUE(jf.contains("lod") && jf.contains("mip_levels") && jf.contains("texels") && jf.contains("texture"));
        EXPECT_FLOAT_EQ(jf["lod"]["lambda"].get<float>(), t.lambda);
        EXPECT_EQ(jf["texels"].size(), t.texels.size());
        EXPECT_EQ(jf["mip_levels"][0]["level"].get<uint32_t>(), t.level0);
        EXPECT_EQ(jf["texture"]["quad"].size(), 4u);
    }
}

TEST(TextureTrace, AQuadAtATriangleEdgeHasHelpers) {
    // Find a fragment on the floor's edge whose quad reaches outside the triangle.
    const Scene scene = *makeBuiltinScene("textured-plane");
    RenderSettings settings;
    settings.width = 64;
    settings.height = 48;
    int helpers = 0;
    for (int y = 0; y < settings.height && helpers == 0; ++y) {
        auto result = renderModel(scene, settings, TraceRequest::pixel(31, y));
        ASSERT_TRUE(result.ok());
        for (const FragmentRecord& f : result->trace.fragments)
            for (bool h : f.texture.helper) helpers += h;
    }
    // A column crosses the plane's diagonal triangle edges: some quad there has a helper.
    EXPECT_GT(helpers, 0);
}

// The frame samples eight fragments at once (stage6_texture's sampleTextureLanes,
// each lane's quad uv interpolated by the lane code); the picked fragment's
// record is made one lookup at a time (traceTextureLookup). The two agree bit
// for bit on random triangles, qualifiers and precisions, with the lanes
// holding runs of a row (as the tile loop gathers them), a partly filled
// group, or pixels scattered over the triangle.
TEST(TextureTrace, FrameLanesSampleWhatThePickedRecordSays) {
    std::mt19937 rng(16);
    std::uniform_real_distribution<float> coord(-8.0f, 56.0f), w(0.2f, 5.0f), uv(-3.0f, 3.0f);
    Texture texture;
    TextureImage image;
    image.width = 64;
    image.height = 32;
    for (int i = 0; i < 64 * 32 * 4; ++i) image.rgba8.push_back(uint8_t(rng()));
    texture.levels = buildMipChain(image, true);
    const Qualifier qualifiers[] = {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat};
    const TextureFilter filters[] = {TextureFilter::LinearMipmapLinear, TextureFilter::NearestMipmapNearest,
                                     TextureFilter::Linear};
    int compared = 0;
    for (int t = 0; t < 120; ++t) {
        RenderSettings settings;
        settings.width = settings.height = 48;
        settings.precision = t % 4 == 0 ? Precision::Float : Precision::Double;
        settings.qualifiers[int(Varying::Uv)] = qualifiers[t % 3];
        texture.sampler.minFilter = filters[(t / 3) % 3];
        texture.sampler.wrapS = t % 2 ? TextureWrap::Repeat : TextureWrap::MirroredRepeat;
        std::array<ClippedVertex, 3> v;
        std::array<glm::vec3, 3> win;
        for (int i = 0; i < 3; ++i) {
            win[i] = {coord(rng), coord(rng), 0.5f};
            v[i].posWindow = win[i];
            v[i].invW = 1.0f / w(rng);
            setVarying<2>(v[i].varyings, Varying::Uv, glm::vec2(uv(rng), uv(rng)));
        }
        const TriangleSetup setup = setupTriangle(win, settings);
        if (setup.fate != PrimitiveFate::Rasterized) continue;
        std::vector<std::pair<int, int>> pixels;
        rasterizeTriangle(setup, [&](int x, int y) { pixels.push_back({x, y}); });
        if (t % 2) std::shuffle(pixels.begin(), pixels.end(), rng);  // lanes from anywhere in the triangle
        const TriangleVertices compact = interpolationVertices(v);
        for (size_t first = 0; first < pixels.size(); first += kLanes) {
            FragmentLanes f;
            f.count = int(std::min<size_t>(kLanes, pixels.size() - first));
            for (int i = 0; i < f.count; ++i) f.x[i] = pixels[first + i].first, f.y[i] = pixels[first + i].second;
            interpolateDepthLanes(setup, f);
            interpolateVaryingsLanes(compact, setup, settings, kAllVaryings, f);
            Vec3<FloatLanes> rgb;
            FloatLanes alpha;
            sampleTextureLanes(texture, compact, setup, settings, f, rgb, &alpha);
            for (int i = 0; i < f.count; ++i) {
                const int x = f.x[i], y = f.y[i];
                const InterpolatedFragment one = interpolateFragment(compact, setup, x, y, settings, kAllVaryings);
                const TextureRecord r =
                    traceTextureLookup(texture, compact, setup, x, y, getVarying<2>(one.varyings, Varying::Uv), settings);
                const float lane[4] = {rgb.x[i], rgb.y[i], rgb.z[i], alpha[i]};
                for (int c = 0; c < 4; ++c)
                    ASSERT_EQ(bitsOf(lane[c]), bitsOf(r.result[c]))
                        << "triangle " << t << " pixel " << x << "," << y << " channel " << c;
                ++compared;
            }
        }
    }
    EXPECT_GT(compared, 10000);
}
