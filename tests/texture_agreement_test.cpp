// Textures, model against llvmpipe: the textured-plane scene (a mipmapped
// procedural texture on a floor out to the horizon, built-in) under every
// minification filter and wrap mode, magnified up close, with non-square and
// odd texture sizes; and the sampler's λ against llvmpipe's own, measured.
// Bounds (issue 12): coverage identical; colour |Δ| ≤ 1/255 on ≥ 99.9% of the
// pixels both cover, ≤ 2/255 on all.
#include <gtest/gtest.h>

#include "compare/frame_compare.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "scene/procedural.h"
#include "shared_gl_engine.h"
#include "texture/mipmap.h"

#include <cmath>

using namespace pl;
using testing_support::sharedGl;

namespace {

struct Case {
    std::string name;
    TextureFilter minFilter = TextureFilter::LinearMipmapLinear;
    TextureFilter magFilter = TextureFilter::Linear;
    TextureWrap wrap = TextureWrap::Repeat;
    bool closeUp = false;   // the eye a few centimetres above the floor: magnified
    int textureSide = 0;    // 0: the scene's 256×256; else a side×(side/2+1) texture (NPOT, non-square)
    int width = 640, height = 480;
    // Each level one solid colour, alternately dark and light: the colour is
    // then λ itself (the blend of two levels), so a λ off by 0.01 shows as ~2/255.
    bool levelColours = false;
    // A 60 × 60 floor out to the horizon that passes under the eye (clipped at
    // the near plane), instead of the scene's runway.
    bool floorToHorizon = false;
};

std::vector<Case> cases() {
    std::vector<Case> out;
    const std::pair<const char*, TextureFilter> filters[] = {
        {"nearest", TextureFilter::Nearest},
        {"linear", TextureFilter::Linear},
        {"nearest_mipmap_nearest", TextureFilter::NearestMipmapNearest},
        {"linear_mipmap_nearest", TextureFilter::LinearMipmapNearest},
        {"nearest_mipmap_linear", TextureFilter::NearestMipmapLinear},
        {"linear_mipmap_linear", TextureFilter::LinearMipmapLinear},
    };
    for (auto [name, filter] : filters) {
        Case c;
        c.name = name;
        c.minFilter = filter;
        out.push_back(c);
        c.name = std::string(name) + "_mag_nearest";
        c.magFilter = TextureFilter::Nearest;
        out.push_back(c);
    }
    for (auto [name, wrap] : {std::pair{"clamp", TextureWrap::ClampToEdge}, {"mirrored", TextureWrap::MirroredRepeat}}) {
        Case c;
        c.name = std::string("trilinear_") + name;
        c.wrap = wrap;
        out.push_back(c);
        c.name = std::string("nearest_") + name;
        c.minFilter = c.magFilter = TextureFilter::Nearest;
        out.push_back(c);
    }
    Case close;
    close.name = "close_up_linear";
    close.closeUp = true;
    out.push_back(close);
    close.name = "close_up_nearest";
    close.magFilter = TextureFilter::Nearest;
    out.push_back(close);
    for (int side : {100, 37}) {
        Case c;
        c.name = "npot_" + std::to_string(side);
        c.textureSide = side;
        out.push_back(c);
        c.name = "npot_" + std::to_string(side) + "_mirrored_nearest_mipmap_nearest";
        c.wrap = TextureWrap::MirroredRepeat;
        c.minFilter = TextureFilter::NearestMipmapNearest;
        out.push_back(c);
    }
    for (auto [name, filter] : {std::pair{"lambda_linear_mipmap_linear", TextureFilter::LinearMipmapLinear},
                                {"lambda_nearest_mipmap_nearest", TextureFilter::NearestMipmapNearest}}) {
        Case c;
        c.name = name;
        c.minFilter = filter;
        c.levelColours = true;
        out.push_back(c);
    }
    for (auto [name, filter] : {std::pair{"floor_linear_mipmap_linear", TextureFilter::LinearMipmapLinear},
                                {"floor_nearest_mipmap_nearest", TextureFilter::NearestMipmapNearest},
                                {"floor_nearest", TextureFilter::Nearest}}) {
        Case c;
        c.name = name;
        c.minFilter = filter;
        c.floorToHorizon = true;
        out.push_back(c);
    }
    Case odd;
    odd.name = "frame_333x217";
    odd.width = 333;
    odd.height = 217;
    out.push_back(odd);
    return out;
}

// The scene's texture with the case's sampler (and image, for the NPOT cases).
Scene sceneFor(const Case& c) {
    Scene scene = *makeBuiltinScene("textured-plane");
    auto texture = std::make_shared<Texture>(*scene.textures[0]);
    texture->sampler.minFilter = c.minFilter;
    texture->sampler.magFilter = c.magFilter;
    texture->sampler.wrapS = texture->sampler.wrapT = c.wrap;
    if (c.textureSide > 0) {
        // Rows of a side × (side/2 + 1) image cut from level 0 (not a power of two either way).
        TextureImage image;
        image.width = c.textureSide;
        image.height = c.textureSide / 2 + 1;
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const uint8_t* t = texture->levels[0].texel(x * 2, y * 3);
                image.rgba8.insert(image.rgba8.end(), t, t + 4);
            }
        texture->levels = buildMipChain(std::move(image), true);
    }
    if (c.levelColours)
        for (size_t l = 0; l < texture->levels.size(); ++l)
            for (size_t i = 0; i < texture->levels[l].rgba8.size(); i += 4) {
                const uint8_t code = l % 2 ? 250 : 20;
                texture->levels[l].rgba8[i] = code;
                texture->levels[l].rgba8[i + 1] = uint8_t(40 + 20 * l);
                texture->levels[l].rgba8[i + 2] = uint8_t(255 - code);
            }
    scene.textures[0] = texture;
    if (c.floorToHorizon) {
        Mesh floor = makePlane(60.0f, 16, 12.0f);
        floor.material = scene.meshes[0].material;
        scene.meshes[0] = floor;
        scene.camera.eyeWorld = {0.0f, 0.6f, 12.0f};
        scene.camera.targetWorld = {0.3f, 0.0f, -8.0f};
        scene.camera.fovYRadians = 0.8726646f;  // 50°
        scene.camera.zNear = 0.1f;
    }
    if (c.closeUp) {
        scene.camera.eyeWorld = {0.1f, 0.05f, 0.3f};
        scene.camera.targetWorld = {0.3f, 0.0f, -0.2f};
        scene.camera.zNear = 0.01f;
    }
    return scene;
}

bool picksNearestTexels(const Case& c) {
    return c.magFilter == TextureFilter::Nearest || c.minFilter == TextureFilter::Nearest ||
           c.minFilter == TextureFilter::NearestMipmapNearest || c.minFilter == TextureFilter::NearestMipmapLinear;
}

// Where a nearest choice flips on a difference of 1e-6: uv within 2e-3 texels
// of a texel edge on some level, or ρ² within 0.1% of a switch of the level
// choice (2^(2k+1) for *_MIPMAP_NEAREST, round(log2 ρ)) or of min/mag (ρ² = 1).
bool isTie(const Texture& texture, const TextureRecord& t) {
    auto near = [](double x) { return std::abs(x - std::round(x)) < 2e-3; };
    for (const TextureImage& level : texture.levels)
        if (near(double(t.uv.x) * level.width) || near(double(t.uv.y) * level.height)) return true;
    const double log2Rho2 = std::log2(double(t.rhoSquared));
    for (int k = -1; k < 32; ++k)
        if (std::abs(log2Rho2 - k) < 1.5e-3) return true;  // 2^k · (1 ± 0.1%)
    return false;
}

class TextureAgreement : public ::testing::TestWithParam<Case> {};

TEST_P(TextureAgreement, ModelMatchesLlvmpipe) {
    const Case& c = GetParam();
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    const Scene scene = sceneFor(c);
    RenderSettings settings;
    settings.width = c.width;
    settings.height = c.height;
    auto model = renderModel(scene, settings, TraceRequest::off());
    ASSERT_TRUE(model.ok()) << model.error().message();
    auto glr = gl->render(scene, settings, TraceRequest::off());
    ASSERT_TRUE(glr.ok()) << glr.error().message();
    const FrameComparison cmp = compareFrames(model->frame, glr->frame, nullptr);
    std::printf("%s: %llu px, max |delta| %d/255, within 1/255 on %.4f%%\n", c.name.c_str(),
                (unsigned long long)cmp.coveredBoth, cmp.maxDelta,
                100.0 * double(cmp.within(1)) / double(std::max<uint64_t>(cmp.coveredBoth, 1)));
    EXPECT_GT(cmp.coveredBoth, uint64_t(c.width) * c.height / 10);
    EXPECT_EQ(cmp.coveredOnlyA, 0u);
    EXPECT_EQ(cmp.coveredOnlyB, 0u);
    EXPECT_GE(double(cmp.within(1)), 0.999 * double(cmp.coveredBoth));
    if (!picksNearestTexels(c)) {
        EXPECT_LE(cmp.maxDelta, 2) << describeComparison(cmp, "model", "gl");
        return;
    }
    // A nearest choice (texel, or level) turns a uv difference of 1e-6 into a
    // whole step where uv lies on a texel edge or ρ on a level switch: the
    // model's uv is eq. 14.9 in double, llvmpipe's its own float plane
    // evaluation, not bit-identical (docs/textures.md). Every pixel beyond 2/255
    // must be such a tie, and few.
    const Frame &m = model->frame, &g = glr->frame;
    const Texture& texture = *scene.textures[0];
    uint64_t ties = 0;
    for (int y = 0; y < m.height; ++y)
        for (int x = 0; x < m.width; ++x) {
            const size_t p = (size_t(y) * size_t(m.width) + size_t(x)) * 4;
            int delta = 0;
            for (int k = 0; k < 3; ++k) delta = std::max(delta, std::abs(int(m.rgba8[p + k]) - int(g.rgba8[p + k])));
            if (delta <= 2) continue;
            auto pixel = renderModelPixel(scene, settings, x, y);
            ASSERT_TRUE(pixel.ok() && !pixel->trace.fragments.empty());
            const FragmentRecord& f = pixel->trace.fragments.back();
            ASSERT_TRUE(f.texture.sampled);
            EXPECT_TRUE(isTie(texture, f.texture))
                << "pixel (" << x << ", " << y << ") differs by " << delta << "/255 at uv (" << f.texture.uv.x
                << ", " << f.texture.uv.y << "), rho² " << f.texture.rhoSquared << ": no tie";
            ++ties;
        }
    std::printf("  %llu pixels at ties differ by more than 2/255\n", (unsigned long long)ties);
    EXPECT_LE(double(ties), 1e-4 * double(cmp.coveredBoth));
}

INSTANTIATE_TEST_SUITE_P(TexturedPlane, TextureAgreement, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

// The texture is really sampled: a frame with it differs from one without it
// (a test that could not tell a texture from a flat colour would pass both).
TEST(TextureAgreement, TheTextureShowsInBothEngines) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    Scene textured = *makeBuiltinScene("textured-plane");
    Scene flat = textured;
    flat.meshes[0].material.baseColorTexture = -1;
    RenderSettings settings;
    for (bool useGl : {false, true}) {
        auto a = useGl ? gl->render(textured, settings, TraceRequest::off()) : renderModel(textured, settings, {});
        auto b = useGl ? gl->render(flat, settings, TraceRequest::off()) : renderModel(flat, settings, {});
        ASSERT_TRUE(a.ok() && b.ok());
        const FrameComparison cmp = compareFrames(a->frame, b->frame, nullptr);
        EXPECT_GT(cmp.maxDelta, 50) << (useGl ? "gl" : "model");
        EXPECT_LT(double(cmp.within(1)), 0.5 * double(cmp.coveredBoth)) << (useGl ? "gl" : "model");
    }
}

}  // namespace

namespace {

// The probed fragment's albedo (C_d · texture rgb, shading.albedo) in GL is
// llvmpipe's texture() value itself: the model's must match it, pixel by pixel,
// near and far along the runway and under a nearest filter, within 3e-4 (0.08 of
// a 1/255 step): the engines' uv differ by float rounding, so their quad
// derivatives differ by ~1e-4 relative, and so λ's blend of two levels (measured
// worst: 1.1e-4).
TEST(TextureAgreement, ProbedTextureValuesMatchLlvmpipes) {
    GlEngine* gl = sharedGl();
    if (!gl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";
    for (TextureFilter minFilter : {TextureFilter::LinearMipmapLinear, TextureFilter::NearestMipmapNearest}) {
        Case c;
        c.minFilter = minFilter;
        const Scene scene = sceneFor(c);
        RenderSettings settings;
        settings.width = 320;
        settings.height = 240;
        int compared = 0;
        for (int y = 70; y < 170; y += 11)
            for (int x = 100; x < 220; x += 19) {
                auto model = renderModel(scene, settings, TraceRequest::pixel(x, y));
                auto glr = gl->render(scene, settings, TraceRequest::pixel(x, y));
                ASSERT_TRUE(model.ok() && glr.ok());
                if (model->trace.fragments.empty() || glr->trace.fragments.empty()) continue;
                const glm::vec3 m = model->trace.fragments.back().shading.albedo;
                const glm::vec3 g = glr->trace.fragments.back().shading.albedo;
                EXPECT_NEAR(m.r, g.r, 3e-4) << x << "," << y;
                EXPECT_NEAR(m.g, g.g, 3e-4) << x << "," << y;
                EXPECT_NEAR(m.b, g.b, 3e-4) << x << "," << y;
                ++compared;
            }
        EXPECT_GT(compared, 30);
    }
}

}  // namespace
