// The lesson loader against hostile and careless folders (issue 15): lesson.json,
// lesson.md and scene.file go through the same file fence as the glTF loader's
// files (regular, inside the lesson's folder after links, size-capped), the JSON's
// depth is checked before parsing, and file text in messages is escaped. Each
// case is made here, in a fresh folder, from a minimal valid lesson.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

#include "data_paths.h"
#include "lesson/lesson.h"

using namespace pl;
namespace fs = std::filesystem;

namespace {

const char* kMinimalLesson = R"({
  "title": "Minimal",
  "scene": {"kind": "builtin", "id": "sphere"},
  "shaders": {"vertex": "lit.vert", "fragment": "lit.frag"}
})";

class LessonHostile : public ::testing::Test {
protected:
    void SetUp() override {
        root_ = fs::temp_directory_path() / ("pipelens_lesson_hostile_" + std::to_string(::getpid()) + "_" +
                                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(root_);
        folder_ = root_ / "99-hostile";
        fs::create_directories(folder_);
        put("lesson.json", kMinimalLesson);
        put("lesson.md", "# Minimal\n\nA lesson made by a test.\n");
    }
    void TearDown() override { fs::remove_all(root_); }

    void put(const std::string& name, const std::string& text) const {
        std::ofstream(folder_ / name, std::ios::binary) << text;
    }
    std::string at(const std::string& name) const { return (folder_ / name).string(); }
    // The lesson must fail; its message must name `file` and say `phrase`.
    void expectRefused(const std::string& file, const std::string& phrase) const {
        auto lesson = loadLesson(folder_.string(), lessonDir());
        ASSERT_FALSE(lesson.ok()) << "loaded, but should fail with " << phrase;
        const std::string message = lesson.error().message();
        EXPECT_NE(message.find(file), std::string::npos) << "should name " << file << ": " << message;
        EXPECT_NE(message.find(phrase), std::string::npos) << "should say '" << phrase << "': " << message;
        EXPECT_EQ(message.find('\x1b'), std::string::npos) << "raw ESC in: " << message;
    }

    fs::path root_, folder_;
};

TEST_F(LessonHostile, TheMinimalLessonLoads) {
    auto lesson = loadLesson(folder_.string(), lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    EXPECT_EQ(lesson->title, "Minimal");
}

TEST_F(LessonHostile, FifoLessonFilesAreRefusedWithoutBlocking) {
    fs::remove(at("lesson.md"));
    ASSERT_EQ(::mkfifo(at("lesson.md").c_str(), 0600), 0);
    expectRefused("lesson.md", "FIFO");
    fs::remove(at("lesson.json"));
    ASSERT_EQ(::mkfifo(at("lesson.json").c_str(), 0600), 0);
    expectRefused("lesson.json", "FIFO");
    // `check` finds it (listed as a lesson folder) rather than skipping it.
    std::vector<std::string> folders = lessonFolders(root_.string());
    EXPECT_EQ(folders.size(), 1u);
}

TEST_F(LessonHostile, LinksToDevicesAndOutsideFilesAreRefused) {
    fs::remove(at("lesson.md"));
    fs::create_symlink("/dev/zero", at("lesson.md"));
    expectRefused("lesson.md", "character device");
    fs::remove(at("lesson.md"));
    // A regular file, but outside the folder: /etc/passwd was read and checked OK.
    fs::create_symlink("/etc/passwd", at("lesson.md"));
    expectRefused("lesson.md", "outside");
}

TEST_F(LessonHostile, SizeIsCappedBeforeReading) {
    fs::resize_file(at("lesson.md"), size_t(2) << 20);  // sparse, never read
    expectRefused("lesson.md", "more than the 1 MiB");
}

TEST_F(LessonHostile, DeepJsonIsRefusedBeforeParsing) {
    // 100,000 levels: nlohmann's parse and lesson.raw's copy recursed per level.
    put("lesson.json", "{\"comment\": " + std::string(100000, '[') + std::string(100000, ']') + "}");
    expectRefused("lesson.json:1", "nested more than 128 levels");
}

TEST_F(LessonHostile, SceneFileMayNotLeaveTheFolderThroughLinks) {
    const std::string triangle = std::string(PIPELENS_TEST_DATA) + "/gltf/Triangle.gltf";
    fs::copy_file(triangle, root_ / "outside.gltf");
    fs::create_directories(root_ / "elsewhere");
    fs::copy_file(triangle, root_ / "elsewhere" / "model.gltf");
    auto lessonWithScene = [&](const std::string& file) {
        std::string text = kMinimalLesson;
        text.replace(text.find("{\"kind\": \"builtin\", \"id\": \"sphere\"}"),
                     std::string("{\"kind\": \"builtin\", \"id\": \"sphere\"}").size(),
                     "{\"kind\": \"gltf\", \"file\": \"" + file + "\"}");
        put("lesson.json", text);
    };
    // A file inside loads.
    fs::copy_file(triangle, at("inside.gltf"));
    lessonWithScene("inside.gltf");
    auto ok = loadLesson(folder_.string(), lessonDir());
    ASSERT_TRUE(ok.ok()) << ok.error().message();
    // A link to a file outside, and a file in a linked folder: both refused.
    fs::create_symlink(root_ / "outside.gltf", at("link.gltf"));
    lessonWithScene("link.gltf");
    expectRefused("scene.file", "outside");
    fs::create_directory_symlink(root_ / "elsewhere", at("models"));
    lessonWithScene("models/model.gltf");
    expectRefused("scene.file", "outside");
}

TEST_F(LessonHostile, ControlCharactersAreEscapedInTitlesAndMessages) {
    put("lesson.json", R"({
  "title": "Clear \u001b[2J screen",
  "scene": {"kind": "builtin", "id": "sphere"},
  "shaders": {"vertex": "lit.vert", "fragment": "lit.frag"}
})");
    auto lesson = loadLesson(folder_.string(), lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    EXPECT_EQ(lesson->title, "Clear \\x1b[2J screen");
    std::vector<LessonInfo> listed = listLessons(root_.string());
    ASSERT_EQ(listed.size(), 1u);
    EXPECT_EQ(listed[0].title, "Clear \\x1b[2J screen");

    // A bad value quoted in a message.
    put("lesson.json", R"({
  "title": "t",
  "scene": {"kind": "builtin", "id": "\u001b[2J"},
  "shaders": {"vertex": "lit.vert", "fragment": "lit.frag"}
})");
    expectRefused("scene.id", "'\\x1b[2J' is not a built-in scene");
    // A JSON syntax error whose parser message quotes the raw bytes.
    put("lesson.json", "{\"title\": \x1b\x1b\x1b}");
    expectRefused("lesson.json:1", "not valid JSON");
}

}  // namespace
