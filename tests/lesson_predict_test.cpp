// Predict, then reveal (issue 14, item 4) as data: guesses read and scored by
// hand-worked numbers, the inspector rows a prediction hides, the flow of one
// guess (hidden → wrong input → scored → a new pick hides it again), and the
// actual value read from a trace against a hand computation.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/glm.hpp>

#include "data_paths.h"
#include "lesson/lesson.h"
#include "lesson/lesson_check.h"
#include "lesson/predict.h"
#include "model/model_engine.h"

using namespace pl;

TEST(Predict, GuessesAreRead) {
    auto one = parseGuess("0.25", 1);
    ASSERT_TRUE(one.ok());
    EXPECT_EQ((*one)[0], 0.25);
    auto three = parseGuess(" (0.1, 0.2 ,0.7) ", 3);
    ASSERT_TRUE(three.ok()) << three.error().message();
    EXPECT_EQ(*three, (std::vector<double>{0.1, 0.2, 0.7}));
    EXPECT_TRUE(parseGuess("[1 2]", 2).ok());
    EXPECT_FALSE(parseGuess("", 1).ok());
    EXPECT_FALSE(parseGuess("abc", 1).ok());
    EXPECT_FALSE(parseGuess("0.5x", 1).ok());
    EXPECT_FALSE(parseGuess("nan", 1).ok());
    auto count = parseGuess("1, 2", 3);
    ASSERT_FALSE(count.ok());
    EXPECT_NE(count.error().message().find("the quantity has 3"), std::string::npos) << count.error().message();
}

TEST(Predict, ScoreIsAbsoluteAndRelative) {
    // 0.5 for 0.4: off by 0.1, that is 25% of 0.4.
    GuessScore s = scoreGuess({0.5}, {0.4}, 0.05);
    EXPECT_NEAR(s.maxAbsolute, 0.1, 1e-15);
    ASSERT_TRUE(s.maxRelative);
    EXPECT_NEAR(*s.maxRelative, 0.25, 1e-15);
    EXPECT_FALSE(s.close);
    EXPECT_NE(s.text.find("25%"), std::string::npos) << s.text;
    // Within 5%: (2.0, 0.98) for (2.0, 1.0) is 2% off at most.
    s = scoreGuess({2.0, 0.98}, {2.0, 1.0}, 0.05);
    EXPECT_TRUE(s.close);
    EXPECT_NEAR(*s.maxRelative, 0.02, 1e-15);
    // Against 0 there is no relative error; the tolerance is then absolute.
    s = scoreGuess({0.01}, {0.0}, 0.05);
    EXPECT_FALSE(s.relative[0].has_value());
    EXPECT_FALSE(s.maxRelative);
    EXPECT_TRUE(s.close);
    EXPECT_FALSE(scoreGuess({0.1}, {0.0}, 0.05).close);
}

TEST(Predict, RowsThatShowTheQuantity) {
    const std::string beta = "fragment.light[0].beta.r";
    EXPECT_TRUE(keyShowsQuantity("shading.lights[0].beta", beta));
    EXPECT_TRUE(keyShowsQuantity("gl.shading.lights[0].beta", beta));
    EXPECT_FALSE(keyShowsQuantity("shading.lights[1].beta", beta));
    EXPECT_FALSE(keyShowsQuantity("shading.lights[0].phi", beta));
    EXPECT_FALSE(keyShowsQuantity("", beta));
    const std::string uv = "fragment.varying.uv";
    EXPECT_TRUE(keyShowsQuantity("varyings.uv.value", uv));
    EXPECT_TRUE(keyShowsQuantity("under.flat.varyings.uv.value", uv));
    EXPECT_FALSE(keyShowsQuantity("varyings.color.value", uv));
    EXPECT_TRUE(keyShowsQuantity("shading.lights[2].n_dot_l", "fragment.light[2].nDotL"));
    EXPECT_TRUE(keyShowsQuantity("barycentric.perspective", "fragment.baryPerspective.y"));
    EXPECT_TRUE(inspectorKeysOf("frame.covered").empty());
}

TEST(Predict, SessionFlow) {
    PredictSession p;
    p.setPredictions({{"fragment.light[0].beta.r", "β?", 0.05}, {"fragment.varying.uv", "uv?", 0.1}});
    p.setPick(std::make_pair(10, 20));
    ASSERT_EQ(p.entries().size(), 2u);
    EXPECT_TRUE(p.hidden(0));
    EXPECT_TRUE(p.hidesKey("shading.lights[0].beta"));
    EXPECT_TRUE(p.hidesKey("varyings.uv.value"));
    EXPECT_FALSE(p.hidesKey("shading.color"));
    // Input that is no number keeps it hidden and says why.
    p.submit(0, "a lot", std::vector<double>{0.8});
    EXPECT_TRUE(p.hidden(0));
    EXPECT_FALSE(p.entries()[0].error.empty());
    // A guess is scored and the row shown: 0.6 for 0.8 is 25% off.
    p.submit(0, "0.6", std::vector<double>{0.8});
    EXPECT_FALSE(p.hidden(0));
    EXPECT_TRUE(p.entries()[0].error.empty());
    ASSERT_TRUE(p.entries()[0].score);
    EXPECT_NEAR(*p.entries()[0].score->maxRelative, 0.25, 1e-12);
    EXPECT_FALSE(p.hidesKey("shading.lights[0].beta"));
    EXPECT_TRUE(p.hidesKey("varyings.uv.value"));
    // No value at this pixel (nothing covers it): said, still hidden.
    p.submit(1, "0.5 0.5", Error{"fragment.varying.uv", "no fragment is visible at this pixel", ""});
    EXPECT_TRUE(p.hidden(1));
    EXPECT_NE(p.entries()[1].error.find("no fragment"), std::string::npos);
    p.reveal(1);
    EXPECT_FALSE(p.hidden(1));
    EXPECT_FALSE(p.entries()[1].score);
    // The same pick changes nothing; another pick asks again.
    p.setPick(std::make_pair(10, 20));
    EXPECT_FALSE(p.hidden(0));
    p.setPick(std::make_pair(11, 20));
    EXPECT_TRUE(p.hidden(0));
    EXPECT_TRUE(p.hidden(1));
    EXPECT_FALSE(p.entries()[0].score);
}

// The value a guess is scored against, from the trace the inspector shows: at
// lesson 12's pick, l·n against n = X/|X| (the unit sphere at the origin; the
// mesh's interpolated normal differs from it by well under 1%) and l from the
// lesson's light at (3, 1.5, 1).
TEST(Predict, ActualValueFromTheTrace) {
    auto lesson = loadLesson("12-write-lambert", lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    ASSERT_FALSE(lesson->predictions.empty());
    EXPECT_EQ(lesson->predictions[0].quantity, "fragment.light[0].nDotL");
    const int x = lesson->pick->first, y = lesson->settings.height - 1 - lesson->pick->second;
    auto r = renderModel(lesson->scene, lesson->settings, TraceRequest::pixel(x, y));
    ASSERT_TRUE(r.ok());
    auto nDotL = fragmentQuantityAt("fragment.light[0].nDotL", r->trace, x, y);
    auto position = fragmentQuantityAt("fragment.position", r->trace, x, y);
    ASSERT_TRUE(nDotL.ok() && position.ok());
    const glm::dvec3 X((*position)[0], (*position)[1], (*position)[2]);
    EXPECT_NEAR(glm::length(X), 1.0, 0.01) << "on the unit sphere";
    const glm::dvec3 n = glm::normalize(X), l = glm::normalize(glm::dvec3(3, 1.5, 1) - X);
    EXPECT_NEAR((*nDotL)[0], glm::dot(n, l), 0.01);
    EXPECT_FALSE(fragmentQuantityAt("fragment.light[0].nDotL", r->trace, 0, 0).ok()) << "the corner shows the clear colour";
    EXPECT_FALSE(fragmentQuantityAt("frame.covered", r->trace, x, y).ok());
}
