// File > export frame trace (app/gui/export.*): written record by record, the
// text is nlohmann's dump(2) of the whole tree (frameTraceJson) byte for byte,
// and it parses back to that tree — for a model frame trace whose records are
// made on demand, one that keeps them, and a pixel trace.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "gui/export.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"

namespace pl::gui {
namespace {

std::string readText(const std::string& path) {
    std::ifstream f(path);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

TEST(GuiExport, FrameTraceWrittenRecordByRecordIsTheTreesText) {
    const std::string dir = testing::TempDir();
    RenderSettings settings;
    settings.width = 48;
    settings.height = 36;
    TraceRequest kept = TraceRequest::frame(24, 18);
    kept.keepAllRecords = true;
    int cases = 0;
    for (const char* id : {"cube", "depth-stress", "textured-plane"}) {
        auto scene = loadScene(id);
        ASSERT_TRUE(scene) << id;
        const auto shared = std::make_shared<const Scene>(*scene);
        for (const TraceRequest& request : {TraceRequest::frame(24, 18), kept, TraceRequest::pixel(24, 18)}) {
            auto r = renderModel(shared, settings, request);
            ASSERT_TRUE(r) << id;
            const std::string tree = dir + "/pl-tree.json", streamed = dir + "/pl-streamed.json";
            const nlohmann::json j = frameTraceJson(r->trace);
            ASSERT_TRUE(writeJsonFile(tree, j).ok());
            ASSERT_TRUE(writeFrameTraceJson(streamed, r->trace).ok());
            const std::string a = readText(tree), b = readText(streamed);
            ASSERT_FALSE(a.empty());
            EXPECT_EQ(a, b) << id;
            EXPECT_EQ(nlohmann::json::parse(b), j) << id;
            EXPECT_GT(j["primitives"].size(), 0u) << id;
            ++cases;
        }
    }
    EXPECT_EQ(cases, 9);
}

TEST(GuiExport, AFrameTraceThatCannotBeWrittenIsAnError) {
    auto scene = loadScene("cube");
    ASSERT_TRUE(scene);
    RenderSettings settings;
    settings.width = 16;
    settings.height = 12;
    auto r = renderModel(*scene, settings, TraceRequest::frame());
    ASSERT_TRUE(r);
    const Status s = writeFrameTraceJson("/nonexistent-folder/trace.json", r->trace);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error->message().find("/nonexistent-folder/trace.json"), std::string::npos);
    if (std::filesystem::exists("/dev/full")) {
        EXPECT_FALSE(writeFrameTraceJson("/dev/full", r->trace).ok()) << "a full disk is an Error";
    }
}

// Issue 13: the window's "wrote …" message named a bare file name, so the files
// could not be found from it; the prefix is the working folder's absolute path.
TEST(GuiExport, ExportPrefixIsTheWorkingFoldersAbsolutePath) {
    const std::string prefix = exportPrefix("lessons/05-point-lights");
    EXPECT_TRUE(std::filesystem::path(prefix).is_absolute()) << prefix;
    EXPECT_EQ(std::filesystem::path(prefix).parent_path(), std::filesystem::current_path());
    EXPECT_EQ(std::filesystem::path(prefix).filename().string(), "pipelens-lessons_05-point-lights");
}

}  // namespace
}  // namespace pl::gui
