// File > export frame trace (app/gui/export.*): written record by record by its
// own writer, the text is nlohmann's dump(2) of the whole tree (frameTraceJson)
// byte for byte, and it parses back to that tree — for a model frame trace whose
// records are made on demand, one that keeps them, and a pixel trace; every
// float read back is the trace's to the bit (NaN and ±Inf as null, −0 kept).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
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

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// A float as the file holds it: a number read back as a double, then the float
// it was made from; null for NaN and ±Inf (JSON has neither).
bool readsBackAs(const nlohmann::json& j, float v) {
    if (!std::isfinite(v)) return j.is_null();
    return j.is_number_float() && sameBits(float(j.get<double>()), v) && j.get<double>() == double(v);
}

TEST(GuiExport, EveryNumberReadsBackAsTheTracesValue) {
    // A trace made by hand: the floats a mesh can give (tiny, huge, −0, the
    // shortest and longest decimals, NaN, ±Inf), a note needing escapes.
    Trace trace;
    trace.engine = "model";
    trace.width = 7;
    trace.height = 5;
    trace.request = TraceRequest::frame();
    const float inf = std::numeric_limits<float>::infinity();
    const float values[] = {0.0f, -0.0f, 0.1f, 1.0f / 3.0f, 1e-38f, 1.4e-45f, 3.4028235e38f, -123456.789f,
                            16777217.0f, std::nanf(""), inf, -inf, 2.5f, 1e7f, 1e-5f, 0.3f};
    const size_t n = sizeof values / sizeof values[0];
    for (size_t i = 0; i < n; ++i) {
        VertexRecord v;
        v.mesh = uint32_t(i % 3);
        v.index = uint32_t(4000000000u - i);
        v.posClip = {values[i], values[(i + 1) % n], values[(i + 2) % n], values[(i + 3) % n]};
        v.posNdc = {values[(i + 4) % n], values[(i + 5) % n], values[(i + 6) % n]};
        v.posObject = {values[(i + 7) % n], values[(i + 8) % n], values[(i + 9) % n]};
        v.posWindow = {values[(i + 10) % n], values[(i + 11) % n], values[(i + 12) % n]};
        trace.keptVertices().push_back(v);
    }
    PrimitiveRecord p;
    p.vertexRecords = {1, 2, 4000000000u};
    p.fanIndex = 2;
    p.fanCount = 3;
    p.fate = PrimitiveFate::CulledBack;
    p.frontFacing = false;
    p.fragmentCount = 7;
    trace.keptPrimitives().push_back(p);
    trace.frameFragments.push_back({0, 6, 4, 0xFFFFFFu, {255, 0, 128, 255}, DepthResult::Discarded, false});
    trace.notes = {"a \"quoted\" note\twith a tab, a backslash \\ and ü", "second"};
    const std::string path = testing::TempDir() + "/pl-numbers.json";
    ASSERT_TRUE(writeFrameTraceJson(path, trace).ok());
    const std::string text = readText(path);
    EXPECT_EQ(text, frameTraceJson(trace).dump(2) + "\n");
    const nlohmann::json j = nlohmann::json::parse(text);
    ASSERT_EQ(j["vertices"].size(), n);
    for (size_t i = 0; i < n; ++i) {
        const VertexRecord v = trace.vertex(i);
        const nlohmann::json& r = j["vertices"][i];
        EXPECT_EQ(r["mesh"].get<uint32_t>(), v.mesh);
        EXPECT_EQ(r["index"].get<uint32_t>(), v.index);
        for (int k = 0; k < 4; ++k) EXPECT_TRUE(readsBackAs(r["clip"][k], v.posClip[k])) << i << " clip " << k;
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(readsBackAs(r["ndc"][k], v.posNdc[k])) << i << " ndc " << k;
            EXPECT_TRUE(readsBackAs(r["object"][k], v.posObject[k])) << i << " object " << k;
            EXPECT_TRUE(readsBackAs(r["window"][k], v.posWindow[k])) << i << " window " << k;
        }
    }
    const nlohmann::json& q = j["primitives"][0];
    EXPECT_EQ(q["vertices"], nlohmann::json({1, 2, 4000000000u}));
    EXPECT_EQ(q["fan"], nlohmann::json({2, 3}));
    EXPECT_EQ(q["fate"], "culled: back-facing");
    EXPECT_EQ(q["front_facing"], false);
    EXPECT_EQ(q["fragments"], 7);
    const nlohmann::json& f = j["fragments"][0];
    EXPECT_EQ(f["pixel"], nlohmann::json({6, 4}));
    EXPECT_EQ(f["depth24"], 16777215);
    EXPECT_EQ(f["rgba8"], nlohmann::json({255, 0, 128, 255}));
    EXPECT_EQ(f["depth_test"], "discarded");
    EXPECT_EQ(f["shaded"], false);
    EXPECT_EQ(j["notes"][0].get<std::string>(), trace.notes[0]);
    EXPECT_EQ(j["size"], nlohmann::json({7, 5}));
    // −0 stays −0 (nlohmann writes "-0.0").
    EXPECT_TRUE(std::signbit(j["vertices"][1]["clip"][0].get<double>()));
}

// A model frame trace's records read back from the file equal the trace's own.
TEST(GuiExport, AModelFrameTracesRecordsReadBackBitForBit) {
    auto scene = loadScene("textured-plane");
    ASSERT_TRUE(scene);
    RenderSettings settings;
    settings.width = 40;
    settings.height = 30;
    auto r = renderModel(std::make_shared<const Scene>(*scene), settings, TraceRequest::frame(20, 15));
    ASSERT_TRUE(r);
    const Trace& trace = r->trace;
    const std::string path = testing::TempDir() + "/pl-model-trace.json";
    ASSERT_TRUE(writeFrameTraceJson(path, trace).ok());
    const nlohmann::json j = nlohmann::json::parse(readText(path));
    ASSERT_EQ(j["vertices"].size(), trace.vertexCount());
    ASSERT_GT(trace.vertexCount(), 0u);
    for (size_t i = 0; i < trace.vertexCount(); ++i) {
        const VertexRecord v = trace.vertex(i);
        for (int k = 0; k < 4; ++k) ASSERT_TRUE(readsBackAs(j["vertices"][i]["clip"][k], v.posClip[k])) << i;
        for (int k = 0; k < 3; ++k) ASSERT_TRUE(readsBackAs(j["vertices"][i]["window"][k], v.posWindow[k])) << i;
    }
    ASSERT_EQ(j["primitives"].size(), trace.primitiveCount());
    for (size_t i = 0; i < trace.primitiveCount(); ++i) {
        const PrimitiveRecord p = trace.primitive(i);
        ASSERT_EQ(j["primitives"][i]["fragments"].get<uint32_t>(), p.fragmentCount) << i;
        ASSERT_EQ(j["primitives"][i]["fate"].get<std::string>(), primitiveFateName(p.fate)) << i;
    }
    ASSERT_EQ(j["fragments"].size(), trace.frameFragments.size());
    for (size_t i = 0; i < trace.frameFragments.size(); ++i) {
        const FragmentSummary& f = trace.frameFragments[i];
        ASSERT_EQ(j["fragments"][i]["depth24"].get<uint32_t>(), f.depth24) << i;
        ASSERT_EQ(j["fragments"][i]["primitive"].get<uint32_t>(), f.primitive) << i;
    }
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
