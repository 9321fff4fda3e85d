// The texture lesson's vocabulary (issue 12, item 5): the sampler's parameter
// paths, the fragment.texture.* quantities and the texture equations, each
// against values worked out here from the spec's rules (GL 4.6 §8.14) and the
// texture's own size — not from the sampler's code.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "data_paths.h"
#include "lesson/lesson.h"
#include "lesson/lesson_check.h"
#include "model/model_engine.h"

using namespace pl;

namespace {

const char* kLesson = "11-texture-mapping";

// gallivm's lp_build_fast_log2 as docs/textures.md states it:
// ⌊log2 x⌋ − 1 + x/2^⌊log2 x⌋, written here from that statement.
double fastLog2ByHand(double x) {
    const double e = std::floor(std::log2(x));
    return e - 1.0 + x / std::exp2(e);
}

const TextureRecord* pickedTexture(const Scene& scene, const RenderSettings& settings, std::pair<int, int> pick,
                                   RenderResult& keep) {
    const int x = pick.first, y = settings.height - 1 - pick.second;
    auto r = renderModel(scene, settings, TraceRequest::pixel(x, y));
    if (!r) return nullptr;
    keep = std::move(*r);
    auto frags = keep.trace.fragmentsAt(x, y);
    if (frags.empty()) return nullptr;
    return &frags.back()->texture;
}

TEST(LessonTexturePaths, SetTheSamplerOfEveryTextureAndKeepTheOldOne) {
    auto lesson = loadLesson(kLesson, lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    ASSERT_EQ(lesson->scene.textures.size(), 1u);
    Scene s = lesson->scene;
    RenderSettings r = lesson->settings;
    EXPECT_EQ(parameterValue(s, r, "texture.minFilter"), "LINEAR_MIPMAP_LINEAR");
    EXPECT_EQ(parameterValue(s, r, "texture.mipmaps"), "on");
    ASSERT_TRUE(applyParameter(s, r, "texture.minFilter", "NEAREST").ok());
    ASSERT_TRUE(applyParameter(s, r, "texture.magFilter", "NEAREST").ok());
    ASSERT_TRUE(applyParameter(s, r, "texture.wrapS", "CLAMP_TO_EDGE").ok());
    ASSERT_TRUE(applyParameter(s, r, "texture.wrapT", "MIRRORED_REPEAT").ok());
    // GL's enum values (glcorearb.h: NEAREST 0x2600, CLAMP_TO_EDGE 0x812F, MIRRORED_REPEAT 0x8370).
    EXPECT_EQ(int(s.textures[0]->sampler.minFilter), 0x2600);
    EXPECT_EQ(int(s.textures[0]->sampler.magFilter), 0x2600);
    EXPECT_EQ(int(s.textures[0]->sampler.wrapS), 0x812F);
    EXPECT_EQ(int(s.textures[0]->sampler.wrapT), 0x8370);
    EXPECT_EQ(parameterValue(s, r, "texture.wrapT"), "MIRRORED_REPEAT");
    // The lesson's own texture is shared and unchanged.
    EXPECT_EQ(int(lesson->scene.textures[0]->sampler.minFilter), 0x2703);
    EXPECT_EQ(int(lesson->scene.textures[0]->sampler.wrapS), 0x2901);
}

TEST(LessonTexturePaths, BadValuesAndUntexturedScenesChangeNothing) {
    auto lesson = loadLesson(kLesson, lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    Scene s = lesson->scene;
    RenderSettings r = lesson->settings;
    struct Bad { const char* path; nlohmann::json value; const char* says; };
    const Bad bad[] = {
        {"texture.minFilter", "BILINEAR", "not one of"},
        // A magnified texel has no smaller level to go to (§8.14.4): no mipmapped magnification.
        {"texture.magFilter", "LINEAR_MIPMAP_LINEAR", "not one of"},
        {"texture.wrapS", "CLAMP_TO_BORDER", "not one of"},
        {"texture.mipmaps", true, "must be a string"},
        {"texture.lodBias", "1", "unknown parameter path"},
    };
    for (const Bad& b : bad) {
        Status st = applyParameter(s, r, b.path, b.value);
        ASSERT_FALSE(st.ok()) << b.path << " = " << b.value.dump();
        EXPECT_NE(st.error->message().find(b.says), std::string::npos) << st.error->message();
    }
    EXPECT_EQ(s.textures[0], lesson->scene.textures[0]) << "nothing changed";
    auto untextured = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(untextured.ok());
    Status none = applyParameter(untextured->scene, untextured->settings, "texture.minFilter", "NEAREST");
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.error->message().find("no texture"), std::string::npos) << none.error->message();
    EXPECT_TRUE(parameterValue(untextured->scene, untextured->settings, "texture.minFilter").is_null());
}

TEST(LessonTexturePaths, MipmapsOffKeepsLevelZeroAndOnRebuildsTheSameChain) {
    auto lesson = loadLesson(kLesson, lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    const Texture& original = *lesson->scene.textures[0];
    // A 256×256 chain down to 1×1 (§8.14.3): log2 256 + 1 = 9 levels.
    ASSERT_EQ(original.levels.size(), 9u);
    Scene s = lesson->scene;
    RenderSettings r = lesson->settings;
    ASSERT_TRUE(applyParameter(s, r, "texture.mipmaps", "off").ok());
    ASSERT_EQ(s.textures[0]->levels.size(), 1u);
    EXPECT_EQ(s.textures[0]->levels[0].rgba8, original.levels[0].rgba8);
    EXPECT_EQ(parameterValue(s, r, "texture.mipmaps"), "off");
    ASSERT_TRUE(applyParameter(s, r, "texture.mipmaps", "on").ok());
    ASSERT_EQ(s.textures[0]->levels.size(), 9u);
    for (size_t l = 0; l < 9; ++l) {
        EXPECT_EQ(s.textures[0]->levels[l].width, 256 >> l);
        EXPECT_EQ(s.textures[0]->levels[l].rgba8, original.levels[l].rgba8) << "level " << l;
    }
}

TEST(LessonTextureQuantities, Grammar) {
    EXPECT_TRUE(parseQuantity("fragment.texture.lambda").ok());
    EXPECT_TRUE(parseQuantity("fragment.texture.dUvDx.y").ok());
    EXPECT_TRUE(parseQuantity("fragment.texture.result.a").ok());
    EXPECT_FALSE(parseQuantity("fragment.texture.lambda.x").ok()) << "a scalar has no components";
    EXPECT_FALSE(parseQuantity("fragment.texture.uv.z").ok()) << "uv has two";
    EXPECT_FALSE(parseQuantity("fragment.texture.lod").ok()) << "λ is called lambda";
}

TEST(LessonTextureQuantities, AFragmentWithoutATextureSaysSo) {
    auto lesson = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(lesson.ok());
    auto sampled = measureQuantity("fragment.texture.sampled", lesson->scene, lesson->settings, lesson->pick, nullptr, nullptr);
    ASSERT_TRUE(sampled.ok()) << sampled.error().message();
    EXPECT_EQ(*sampled, std::vector<double>{0.0});
    auto lambda = measureQuantity("fragment.texture.lambda", lesson->scene, lesson->settings, lesson->pick, nullptr, nullptr);
    ASSERT_FALSE(lambda.ok());
    EXPECT_NE(lambda.error().message().find("samples no texture"), std::string::npos) << lambda.error().message();
}

// [eq:texel-coords], [eq:rho], [eq:lambda-llvmpipe], [eq:lambda], [eq:mip-linear],
// [eq:mip-nearest] at the lesson's picked pixel, from the quad's uv alone.
TEST(LessonTextureEquations, TheTracesNumbersFollowFromTheQuad) {
    auto lesson = loadLesson(kLesson, lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    ASSERT_TRUE(lesson->pick);
    RenderResult keep, keepNearest, keepOff;
    const TextureRecord* t = pickedTexture(lesson->scene, lesson->settings, *lesson->pick, keep);
    ASSERT_TRUE(t && t->sampled);
    // [eq:quad-derivative]: the differences of the quad's uv.
    EXPECT_EQ(t->dUvDx, t->quadUv[1] - t->quadUv[0]);
    EXPECT_EQ(t->dUvDy, t->quadUv[2] - t->quadUv[0]);
    EXPECT_EQ(t->quadOrigin.x % 2, 0);
    EXPECT_EQ(t->quadOrigin.y % 2, 0);
    // [eq:texel-coords] with w_t = h_t = 256, then [eq:rho].
    const double ux = 256.0 * t->dUvDx.x, vx = 256.0 * t->dUvDx.y, uy = 256.0 * t->dUvDy.x, vy = 256.0 * t->dUvDy.y;
    const double rho = std::max(std::sqrt(ux * ux + vx * vx), std::sqrt(uy * uy + vy * vy));
    EXPECT_NEAR(std::sqrt(double(t->rhoSquared)), rho, 1e-5 * rho);
    EXPECT_GT(rho, 2.0) << "the pick is minified, several texels a pixel";
    // [eq:lambda-llvmpipe], and within 0.043 of [eq:lambda] (½ of fastlog2's 0.086).
    EXPECT_NEAR(t->lambda, 0.5 * fastLog2ByHand(rho * rho), 1e-5);
    EXPECT_NEAR(t->lambda, std::log2(rho), 0.044);
    EXPECT_LE(t->lambda, std::log2(rho) + 1e-6) << "fastlog2 never exceeds log2";
    // [eq:mip-linear] under LINEAR_MIPMAP_LINEAR: ⌊λ⌋ and ⌊λ⌋ + 1, weight λ − ⌊λ⌋; four texels each.
    EXPECT_FALSE(t->magnified);
    EXPECT_EQ(t->level0, uint32_t(std::floor(t->lambda)));
    EXPECT_EQ(t->level1, t->level0 + 1);
    EXPECT_NEAR(t->levelWeight, t->lambda - std::floor(t->lambda), 1e-6);
    EXPECT_EQ(t->texels.size(), 8u);
    double weights = 0.0;
    for (const TexelRecord& texel : t->texels) weights += texel.weight;
    EXPECT_NEAR(weights, 1.0, 1e-5);

    // [eq:mip-nearest] under LINEAR_MIPMAP_NEAREST: round(log2 ρ), one level, four texels.
    Scene s = lesson->scene;
    RenderSettings r = lesson->settings;
    ASSERT_TRUE(applyParameter(s, r, "texture.minFilter", "LINEAR_MIPMAP_NEAREST").ok());
    const TextureRecord* n = pickedTexture(s, r, *lesson->pick, keepNearest);
    ASSERT_TRUE(n && n->sampled);
    int e = 0;
    std::frexp(double(n->rhoSquared), &e);  // ρ² = m · 2^e, m in [0.5, 1): ⌊log2 ρ²⌋ = e − 1
    EXPECT_EQ(n->level0, uint32_t(e / 2)) << "⌊(⌊log2 ρ²⌋ + 1)/2⌋";
    EXPECT_EQ(n->level0, uint32_t(std::lround(std::log2(rho))));
    EXPECT_EQ(n->texels.size(), 4u);

    // Mipmaps off: λ is the same, but level 0 is all there is (clamped to the chain, §8.14.3).
    ASSERT_TRUE(applyParameter(s, r, "texture.mipmaps", "off").ok());
    ASSERT_TRUE(applyParameter(s, r, "texture.minFilter", "LINEAR_MIPMAP_LINEAR").ok());
    const TextureRecord* off = pickedTexture(s, r, *lesson->pick, keepOff);
    ASSERT_TRUE(off && off->sampled);
    EXPECT_FLOAT_EQ(off->lambda, t->lambda);
    EXPECT_EQ(off->level0, 0u);
    for (const TexelRecord& texel : off->texels)
        if (texel.weight > 0.0f) {
            EXPECT_EQ(texel.level, 0u);
        }
}

// The texture equations are quoted by the lesson, verbatim (loadLesson checks the text).
TEST(LessonTextureEquations, TheLessonQuotesEachOne) {
    auto lesson = loadLesson(kLesson, lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    auto tags = textTags(lesson->textMarkdown, lesson->textFile);
    ASSERT_TRUE(tags.ok());
    std::set<std::string> used;
    for (const TextTag& t : *tags)
        if (t.kind == "eq") used.insert(t.name);
    for (const char* name : {"texel-coords", "quad-derivative", "rho", "lambda", "lambda-llvmpipe", "magnify",
                             "mip-linear", "mip-nearest", "smooth", "noperspective"})
        EXPECT_TRUE(used.count(name)) << "lesson 11 does not show [eq:" << name << "]";
}

TEST(LessonTextureChecks, AWrongExpectationFails) {
    auto lesson = loadLesson(kLesson, lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    ASSERT_FALSE(lesson->tasks.empty());
    for (size_t i = 0; i < lesson->tasks.size(); ++i) {
        Lesson wrong = *lesson;
        nlohmann::json& check = wrong.tasks[i].check;
        const std::string test = check["test"];
        // Turn each expectation round: more for less, a value far off.
        if (test == "greater") check["test"] = "less";
        else if (test == "less") check["test"] = "greater";
        else if (test == "at-least") check["test"] = "at-most", check["value"] = check["value"].get<double>() / 2;
        else if (test == "at-most") check["test"] = "at-least", check["value"] = check["value"].get<double>() * 2 + 1;
        else if (test == "ratio") check["value"] = check["value"].get<double>() * 2;
        else check["value"] = check.value("value", 0.0) + 7.0;
        auto outcome = runTaskCheck(wrong, i);
        ASSERT_TRUE(outcome.ok()) << outcome.error().message();
        EXPECT_FALSE(outcome->passed) << "task " << i << " with " << check.dump() << ": " << outcome->detail;
    }
}

}  // namespace
