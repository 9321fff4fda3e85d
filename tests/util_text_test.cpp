// core/util's shared helpers: the JSON depth scan, the message escaping, the
// repeated-notes collapse and the folder test of the file fence.
#include <gtest/gtest.h>

#include "util/file_fence.h"
#include "util/json_depth.h"
#include "util/safe_text.h"

namespace pl {
namespace {

TEST(JsonDepth, CountsBracketsOutsideStringsOnly) {
    EXPECT_EQ(jsonNestingDepth("{}").depth, 1u);
    EXPECT_EQ(jsonNestingDepth("[[1, [2]], {\"a\": [3]}]").depth, 3u);
    // Brackets inside strings do not count, nor does an escaped quote end the string.
    EXPECT_EQ(jsonNestingDepth("{\"a\": \"[[[[\"}").depth, 1u);
    EXPECT_EQ(jsonNestingDepth("{\"a\": \"\\\"[[[[\"}").depth, 1u);
    EXPECT_EQ(jsonNestingDepth("[\"\\\\\", [[]]]").depth, 3u);  // "\\" ends the string, then two levels
    EXPECT_EQ(jsonNestingDepth("").depth, 0u);
}

TEST(JsonDepth, StopsPastTheLimitAndNamesTheLine) {
    std::string text = "{\n\"a\":\n" + std::string(200, '[') + std::string(200, ']') + "}";
    JsonDepth d = jsonNestingDepth(text, 128);
    EXPECT_EQ(d.depth, 129u);
    EXPECT_EQ(d.offset, 7u + 127u);  // "{\n\"a\":\n" is 7 bytes; the 128th '[' is depth 129
    Status status = checkJsonDepth(text, "f.json", 128);
    ASSERT_FALSE(status.ok());
    EXPECT_EQ(status.error->where, "f.json:3");
    EXPECT_NE(status.error->what.find("more than 128 levels"), std::string::npos);
    EXPECT_TRUE(checkJsonDepth(std::string(128, '[') + std::string(128, ']'), "f.json", 128).ok());
}

TEST(SafeText, ControlCharactersAreEscapedOnceOnly) {
    EXPECT_EQ(escapeForMessage("a\x1b[2Jb\n\t\x7f"), "a\\x1b[2Jb\\x0a\\x09\\x7f");
    EXPECT_EQ(escapeForMessage("π ≈ 3.14"), "π ≈ 3.14");  // UTF-8 untouched
    const std::string once = escapeForMessage("x\x01y");
    EXPECT_EQ(escapeForMessage(once), once);
}

TEST(SafeText, LongTextIsCutAtACharacterBoundary) {
    EXPECT_EQ(escapeForMessage("abcdef", 3), "abc…");
    // "ππ" is 4 bytes; a cut after 3 would split the second π.
    EXPECT_EQ(escapeForMessage("πππ", 3), "π…");
    EXPECT_EQ(escapeForMessage("abc", 3), "abc");
}

TEST(SafeText, RepeatsAreCollapsedWithTheirCount) {
    std::vector<std::string> lines = {"x", "y", "x", "x", "z"};
    EXPECT_EQ(collapseRepeats(lines), (std::vector<std::string>{"x (×3)", "y", "z"}));
    EXPECT_TRUE(collapseRepeats({}).empty());
}

TEST(FileFence, InsideMeansBelowTheFolderNotBesideIt) {
    EXPECT_TRUE(isInsideFolder("/a/b/c", "/a/b"));
    EXPECT_FALSE(isInsideFolder("/a/bc", "/a/b"));
    EXPECT_FALSE(isInsideFolder("/a/b", "/a/b"));
    EXPECT_FALSE(isInsideFolder("/a", "/a/b"));
    EXPECT_TRUE(isInsideFolder("/etc/passwd", "/"));
    EXPECT_EQ(byteSizeText(size_t(256) << 20), "256 MiB");
    EXPECT_EQ(byteSizeText(1000), "1000 bytes");
}

}  // namespace
}  // namespace pl
