// The lesson panel's Markdown marks (app/gui/panels/lesson_markdown.h): the
// expected strings are the lessons' own sentences as a reader should see them.
#include "gui/panels/lesson_markdown.h"

#include <gtest/gtest.h>

using pl::gui::withoutEmphasisMarks;

TEST(LessonMarkdown, SingleStarEmphasisLosesItsMarks) {
    // lessons/09-perspective-correct: "f/w and 1/w *are* linear".
    EXPECT_EQ(withoutEmphasisMarks("f/w and 1/w *are* linear in window space"), "f/w and 1/w are linear in window space");
    // lessons/11-texture-mapping, a span over words and a closing bracket after it.
    EXPECT_EQ(withoutEmphasisMarks("down to 1 × 1 (the *mip chain*), and"), "down to 1 × 1 (the mip chain), and");
    EXPECT_EQ(withoutEmphasisMarks("*helper*"), "helper");
    EXPECT_EQ(withoutEmphasisMarks("(*this*)"), "(this)");
}

TEST(LessonMarkdown, StrongAndCodeLoseTheirMarks) {
    EXPECT_EQ(withoutEmphasisMarks("the **frame** and `gl_FragCoord.w`"), "the frame and gl_FragCoord.w");
}

TEST(LessonMarkdown, ProductsKeepTheirStar) {
    EXPECT_EQ(withoutEmphasisMarks("L = a * b"), "L = a * b");
    EXPECT_EQ(withoutEmphasisMarks("2*x + 3*y"), "2*x + 3*y");
    EXPECT_EQ(withoutEmphasisMarks("a *b"), "a *b");  // an opener without a closer
    EXPECT_EQ(withoutEmphasisMarks("x * *"), "x * *");
}
