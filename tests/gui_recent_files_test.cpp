// File ▸ open recent kept between sessions (issue 13, desktop controls).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "gui/recent_files.h"

namespace fs = std::filesystem;
using pl::gui::RecentFiles;

namespace {

struct TempFolder {
    fs::path path;
    TempFolder() {
        char pattern[] = "/tmp/pipelens-recent-XXXXXX";
        path = mkdtemp(pattern);
    }
    ~TempFolder() { fs::remove_all(path); }
};

std::string readAll(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(f), {});
}

}  // namespace

TEST(RecentFiles, KeptBetweenSessionsNewestFirstWithoutDuplicates) {
    TempFolder t;
    const std::string list = (t.path / "config" / "recent-files").string();  // folder made on the first save
    {
        RecentFiles r(list);
        EXPECT_TRUE(r.paths().empty());
        ASSERT_TRUE(r.add("/models/a.gltf").ok());
        ASSERT_TRUE(r.add("/models/b.glb").ok());
        ASSERT_TRUE(r.add("/models/a.gltf").ok());
    }
    EXPECT_EQ(readAll(list), "/models/a.gltf\n/models/b.glb\n");
    RecentFiles again(list);
    ASSERT_EQ(again.paths().size(), 2u);
    EXPECT_EQ(again.paths()[0], "/models/a.gltf");
    EXPECT_EQ(again.paths()[1], "/models/b.glb");
}

TEST(RecentFiles, RelativePathsAreStoredAbsoluteAndTheListHoldsEight) {
    TempFolder t;
    RecentFiles r((t.path / "recent-files").string());
    for (int i = 0; i < 12; ++i) ASSERT_TRUE(r.add("m" + std::to_string(i) + ".gltf").ok());
    ASSERT_EQ(r.paths().size(), 8u);
    EXPECT_EQ(r.paths()[0], (fs::current_path() / "m11.gltf").string());
    EXPECT_EQ(r.paths()[7], (fs::current_path() / "m4.gltf").string());
}

TEST(RecentFiles, ABrokenListIsReadAsFarAsItMakesSense) {
    TempFolder t;
    const fs::path list = t.path / "recent-files";
    {
        std::ofstream f(list, std::ios::binary);
        f << "/ok/one.gltf\nrelative.gltf\n\x01\x02 binary\n/ok/one.gltf\n\n/ok/two.glb";  // no final newline
    }
    RecentFiles r(list.string());
    ASSERT_EQ(r.paths().size(), 2u);
    EXPECT_EQ(r.paths()[0], "/ok/one.gltf");
    EXPECT_EQ(r.paths()[1], "/ok/two.glb");

    // Over the 64 KiB cap, or not a regular file: an empty list, no error.
    { std::ofstream f(list, std::ios::binary); f << std::string(70000, '/'); }
    EXPECT_TRUE(RecentFiles(list.string()).paths().empty());
    EXPECT_TRUE(RecentFiles(t.path.string()).paths().empty());
}

TEST(RecentFiles, AFailedSaveIsReportedAndTheSessionListStillUpdates) {
    RecentFiles r("/dev/full");
    pl::Status s = r.add("/models/a.gltf");
    EXPECT_FALSE(s.ok());
    ASSERT_EQ(r.paths().size(), 1u);
    RecentFiles sessionOnly;
    EXPECT_TRUE(sessionOnly.add("/models/a.gltf").ok());
    EXPECT_EQ(sessionOnly.paths().size(), 1u);
}

TEST(RecentFiles, WhereTheListLivesFollowsTheXdgRule) {
    const std::string home = std::getenv("HOME") ? std::getenv("HOME") : "";
    ::setenv("PIPELENS_CONFIG_DIR", "/cfg/pl", 1);
    EXPECT_EQ(pl::gui::defaultRecentFilesPath(), "/cfg/pl/recent-files");
    ::unsetenv("PIPELENS_CONFIG_DIR");
    ::setenv("XDG_CONFIG_HOME", "/xdg", 1);
    EXPECT_EQ(pl::gui::defaultRecentFilesPath(), "/xdg/pipelens/recent-files");
    ::unsetenv("XDG_CONFIG_HOME");
    ::setenv("HOME", "/home/u", 1);
    EXPECT_EQ(pl::gui::defaultRecentFilesPath(), "/home/u/.config/pipelens/recent-files");
    ::setenv("HOME", home.c_str(), 1);
}
