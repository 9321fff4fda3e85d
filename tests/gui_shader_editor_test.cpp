// The Shader tab (issue 14): the whole front end headless (OSMesa), input through
// ImGuiIO as the window gets it. Typing an error marks it at its line on both
// engines and keeps the frames; a fixed pair draws; a pair loaded from files
// draws exactly what core's drawSceneWithInterpreter draws, and GL within 1/255;
// a reflected uniform's value reaches both engines; a lesson's own pair opens in
// the window.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <fstream>
#include <thread>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>

#include "compare/frame_compare.h"
#include "data_paths.h"
#include "gui/headless_ui.h"
#include "gui/shader_editor.h"
#include "lesson/lesson.h"
#include "model/scene_shaders.h"
#include "scene/builtin_scenes.h"

namespace pl::gui {
namespace {

const std::string kData = PIPELENS_TEST_DATA;

std::unique_ptr<HeadlessUi> makeUi(const std::string& lessonId, const std::string& lessonRoot = lessonDir()) {
    auto lesson = loadLesson(lessonId, lessonRoot);
    if (!lesson) {
        ADD_FAILURE() << lesson.error().message();
        return nullptr;
    }
    Scene scene = lesson->scene;
    RenderSettings settings = lesson->settings;
    GuiStart start;
    if (lesson->pick) start.pickImage = lesson->pick;
    startWithLesson(start, std::make_shared<const Lesson>(std::move(*lesson)));
    start.tab = Tab::Shader;
    auto ui = HeadlessUi::create(1280, 720, std::move(scene), settings, lessonId, std::move(start));
    if (!ui) {
        ADD_FAILURE() << ui.error().message();
        return nullptr;
    }
    return std::move(*ui);
}

// Frames (the session is synchronous in a HeadlessUi) until the debounce has
// passed and the session has compiled the newest pair on both engines.
void untilCompiled(HeadlessUi& ui) {
    for (int i = 0; i < 100; ++i) {
        ui.frame();
        const Session& s = ui.session();
        if (!ui.app().shaderEditor().pending() && s.shaderStatus().serial == s.shaderPairSerial() && !s.busy()) {
            ui.frame();  // the result taken and drawn
            return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ADD_FAILURE() << "the pair was not compiled within 100 frames";
}

// The child window ImGui made for one of the Shader tab's editors.
ImGuiWindow* editorWindow(const char* which) {
    ImGuiContext& g = *ImGui::GetCurrentContext();
    for (ImGuiWindow* w : g.Windows)
        if (std::string(w->Name).find(std::string("/") + which + "_") != std::string::npos && w->Active) return w;
    return nullptr;
}

int lineOf(const std::string& text, const std::string& needle) {
    const size_t at = text.find(needle);
    return at == std::string::npos ? -1 : 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'));
}

std::vector<uint8_t> readFile(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(f), {}};
}

// Typed into the fragment editor: an undeclared name at the end. Both engines
// report it at that line, the frames stay; a fixed pair then draws.
TEST(ShaderTab, TypedErrorAtItsLineThenFixed) {
    auto ui = makeUi("05-point-lights");
    ASSERT_TRUE(ui);
    ui->frame();
    ui->frame();
    ShaderEditor& editor = ui->app().shaderEditor();
    ASSERT_EQ(editor.fragmentName, "starter.frag");  // the course's pair: the starter is offered
    ASSERT_FALSE(ui->session().shaderPair().has_value());
    // First a harmless edit (a trailing comment): the starter itself draws on both engines.
    editor.fragmentText += "// mine\n";
    editor.edited(std::chrono::steady_clock::now());
    untilCompiled(*ui);
    ASSERT_TRUE(ui->session().drawsUserPair()) << ui->session().shaderStatus().modelError
                                               << ui->session().shaderStatus().glError;
    const Frame goodModel = ui->session().model().frame;
    ASSERT_NE(ui->session().gl(), nullptr);
    const Frame goodGl = ui->session().gl()->frame;
    const std::vector<uint8_t> goodPixels = ui->pixels();

    // Click into the fragment editor, Ctrl+End, type a line with an error.
    ImGuiWindow* w = editorWindow("fragment");
    ASSERT_NE(w, nullptr);
    const ImVec2 inside(w->Pos.x + w->Size.x * 0.5f, w->Pos.y + 10.0f);
    ui->frame([&](ImGuiIO& io) {
        io.MousePos = inside;
        io.MouseDown[0] = true;
    });
    ui->frame([&](ImGuiIO& io) { io.MouseDown[0] = false; });
    ui->frame([&](ImGuiIO& io) {
        io.KeyCtrl = true;
        io.KeysDown[GLFW_KEY_END] = true;
    });
    ui->frame([&](ImGuiIO& io) {
        io.KeyCtrl = false;
        io.KeysDown[GLFW_KEY_END] = false;
    });
    const std::string typed = "float broken = nope;\n";
    ui->frame([&](ImGuiIO& io) {
        for (char c : typed) io.AddInputCharacter(ImWchar(c));
    });
    ASSERT_NE(editor.fragmentText.find(typed), std::string::npos) << editor.fragmentText;
    const int badLine = lineOf(editor.fragmentText, "nope");
    EXPECT_FALSE(ui->app().presentation()) << "typing 'p' reached the app's shortcut";
    untilCompiled(*ui);
    const ShaderPairStatus& status = ui->session().shaderStatus();
    const std::string where = "starter.frag:" + std::to_string(badLine);
    EXPECT_NE(status.modelError.find(where), std::string::npos) << status.modelError;
    EXPECT_NE(status.glError.find(where), std::string::npos) << status.glError;
    // What the editor marks: that line, once from each engine.
    auto marked = errorLinesOf(status.modelError, "starter.frag", "model");
    auto markedGl = errorLinesOf(status.glError, "starter.frag", "GL");
    ASSERT_FALSE(marked.empty());
    ASSERT_FALSE(markedGl.empty());
    EXPECT_EQ(marked[0].line, badLine);
    EXPECT_EQ(markedGl[0].line, badLine);
    // The last good pair still draws on both engines: the same frames.
    EXPECT_TRUE(ui->session().drawsUserPair());
    EXPECT_EQ(ui->session().model().frame.rgba8, goodModel.rgba8);
    EXPECT_EQ(ui->session().gl()->frame.rgba8, goodGl.rgba8);

    // Fixed: `nope` declared. A pair with a visible change (colours halved) draws on both.
    std::string fixed = editor.fragmentText;
    fixed.replace(fixed.find(typed), typed.size(), "");
    fixed.replace(fixed.find("fragColor = vec4(radiance, 1.0);"), 32, "fragColor = vec4(0.5 * radiance, 1.0);");
    editor.setTexts({editor.vertexName, editor.vertexText, editor.fragmentName, fixed});
    editor.edited(std::chrono::steady_clock::now());
    untilCompiled(*ui);
    EXPECT_TRUE(ui->session().shaderStatus().modelError.empty()) << ui->session().shaderStatus().modelError;
    EXPECT_TRUE(ui->session().shaderStatus().glError.empty()) << ui->session().shaderStatus().glError;
    EXPECT_NE(ui->session().model().frame.rgba8, goodModel.rgba8);
    EXPECT_NE(ui->session().gl()->frame.rgba8, goodGl.rgba8);
    EXPECT_NE(ui->pixels(), goodPixels);
    FrameComparison c = compareFrames(ui->session().model().frame, ui->session().gl()->frame);
    EXPECT_EQ(c.coveredOnlyA + c.coveredOnlyB, 0u);
    EXPECT_LE(c.maxDelta, 1);
}

// The toon pair loaded through the path fields: the model's frame is
// drawSceneWithInterpreter's for the same scene and pair, GL's within 1/255.
TEST(ShaderTab, ToonPairLoadedFromFilesOnBothEngines) {
    auto ui = makeUi("05-point-lights");
    ASSERT_TRUE(ui);
    ui->frame();
    ShaderEditor& editor = ui->app().shaderEditor();
    editor.vertexPath = kData + "/shaders/no-such.vert";
    editor.fragmentPath = kData + "/shaders/toon.frag";
    Status bad = editor.load(ui->session());
    ASSERT_FALSE(bad.ok());
    EXPECT_NE(bad.error->message().find("no-such.vert"), std::string::npos) << bad.error->message();
    editor.vertexPath = kData + "/shaders/toon.vert";
    ASSERT_TRUE(editor.load(ui->session()).ok());
    untilCompiled(*ui);
    ASSERT_TRUE(ui->session().drawsUserPair()) << ui->session().shaderStatus().modelError;

    auto pair = readShaderPair(kData + "/shaders/toon.vert", kData + "/shaders/toon.frag");
    ASSERT_TRUE(pair.ok());
    auto shaders = makeSceneInterpreter(*pair);
    ASSERT_TRUE(shaders.ok()) << shaders.error().message();
    auto expected = drawSceneWithInterpreter(ui->session().scene(), ui->session().settings(), **shaders);
    ASSERT_TRUE(expected.ok());
    const Frame& model = ui->session().model().frame;
    EXPECT_EQ(model.rgba8, expected->rgba8);
    EXPECT_EQ(model.depth24, expected->depth24);
    ASSERT_NE(ui->session().gl(), nullptr);
    FrameComparison c = compareFrames(model, ui->session().gl()->frame);
    EXPECT_EQ(c.coveredOnlyA + c.coveredOnlyB, 0u);
    EXPECT_EQ(c.depthMismatches, 0u);
    EXPECT_LE(c.maxDelta, 1);

    // Saved and read back: the same two files' text.
    const std::string dir = ::testing::TempDir();
    editor.vertexPath = dir + "/pl-saved.vert";
    editor.fragmentPath = dir + "/pl-saved.frag";
    ASSERT_TRUE(editor.save().ok());
    EXPECT_EQ(readFile(dir + "/pl-saved.frag"), readFile(kData + "/shaders/toon.frag"));
    editor.vertexPath = "/nonexistent-folder/x.vert";
    EXPECT_FALSE(editor.save().ok());

    // Reset: back to the lit shaders (lesson 05 has no pair of its own).
    editor.reset(ui->session());
    untilCompiled(*ui);
    EXPECT_FALSE(ui->session().drawsUserPair());
    EXPECT_FALSE(ui->session().model().trace.fragments.empty());  // the twin's records again at the pick
}

// A uniform of the pair's own, found by reflection, set as its slider would:
// both frames change, to the value worked out by hand, and keep it across a recompile.
TEST(ShaderTab, ReflectedUniformReachesBothEngines) {
    auto ui = makeUi("05-point-lights");
    ASSERT_TRUE(ui);
    ui->frame();
    ShaderEditor& editor = ui->app().shaderEditor();
    editor.vertexText = "#version 330 core\nin vec3 inPosObject;\nuniform mat4 worldFromObject, viewFromWorld, "
                        "clipFromView;\nvoid main() { gl_Position = clipFromView * (viewFromWorld * (worldFromObject * "
                        "vec4(inPosObject, 1.0))); }\n";
    editor.fragmentText = "#version 330 core\nuniform vec3 tintColor;\nuniform float gain;\nuniform int bands;\n"
                          "out vec4 fragColor;\nvoid main() { fragColor = vec4(tintColor * gain + float(bands) * 0.1, 1.0); }\n";
    editor.edited(std::chrono::steady_clock::now());
    ui->app().showTab(Tab::Parameters);
    untilCompiled(*ui);
    ASSERT_TRUE(ui->session().drawsUserPair()) << ui->session().shaderStatus().modelError;
    std::vector<std::string> names;
    for (const ShaderUniformInfo& u : ui->session().shaderUniforms())
        if (!u.documented) names.push_back(u.name);
    EXPECT_EQ(names, (std::vector<std::string>{"tintColor", "gain", "bands"}));
    EXPECT_TRUE(nameSaysColour("tintColor"));
    EXPECT_FALSE(nameSaysColour("gain"));

    const auto pick = ui->app().selection().pick;
    ASSERT_TRUE(pick.has_value());
    auto at = [&](const Frame& f) {
        const uint8_t* p = f.pixel(pick->x, pick->y);
        return std::array<int, 3>{p[0], p[1], p[2]};
    };
    // Unset: 0 on both engines (black where covered).
    ASSERT_TRUE(ui->session().model().frame.coverage[size_t(pick->y) * size_t(ui->session().model().frame.width) + size_t(pick->x)]);
    EXPECT_EQ(at(ui->session().model().frame), (std::array<int, 3>{0, 0, 0}));
    ASSERT_TRUE(editor.setUniformValue(ui->session(), "tintColor", {1.0f, 0.5f, 0.25f}));
    ASSERT_TRUE(editor.setUniformValue(ui->session(), "gain", {0.8f}));
    ASSERT_TRUE(editor.setUniformValue(ui->session(), "bands", {1.0f}));
    EXPECT_FALSE(editor.setUniformValue(ui->session(), "viewFromWorld", {1.0f}));  // the program's: read-only
    for (int i = 0; i < 3; ++i) ui->frame();
    // By hand: (1·0.8 + 0.1, 0.5·0.8 + 0.1, 0.25·0.8 + 0.1) = (0.9, 0.5, 0.3) → unorm8 round(x·255) = 230, 128, 77.
    const std::array<int, 3> expected{230, 128, 77};
    for (const Frame* f : {&ui->session().model().frame, &ui->session().gl()->frame}) {
        auto c = at(*f);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[size_t(k)], expected[size_t(k)], 1) << k;
    }
    // A recompile (a comment added) keeps the values by name and type.
    editor.fragmentText += "// again\n";
    editor.edited(std::chrono::steady_clock::now());
    untilCompiled(*ui);
    for (int i = 0; i < 2; ++i) ui->frame();
    for (const Frame* f : {&ui->session().model().frame, &ui->session().gl()->frame}) {
        auto c = at(*f);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(c[size_t(k)], expected[size_t(k)], 1) << k;
    }
}

// A lesson with its own pair (tests/data/lessons/own-shaders: toon) opens with it on both engines.
TEST(ShaderTab, LessonsOwnPairOpensInTheWindow) {
    auto ui = makeUi("own-shaders", kData + "/lessons");
    ASSERT_TRUE(ui);
    untilCompiled(*ui);
    ASSERT_TRUE(ui->session().drawsUserPair()) << ui->session().shaderStatus().modelError;
    const Lesson* lesson = ui->session().lesson();
    ASSERT_TRUE(lesson && lesson->shaders);
    EXPECT_EQ(ui->app().shaderEditor().fragmentText, lesson->shaders->fragmentText);
    auto shaders = makeSceneInterpreter(*lesson->shaders);
    ASSERT_TRUE(shaders.ok());
    auto expected = drawSceneWithInterpreter(ui->session().scene(), ui->session().settings(), **shaders);
    ASSERT_TRUE(expected.ok());
    EXPECT_EQ(ui->session().model().frame.rgba8, expected->rgba8);
    // The inspector shows the pick's plain facts, not the lit shaders' records.
    EXPECT_TRUE(ui->session().model().trace.fragments.empty());
}

}  // namespace
}  // namespace pl::gui
