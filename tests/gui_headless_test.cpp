// The whole front end, headless (OSMesa draws the engines and the UI): presentation
// mode toggled every frame, random input thrown at the window, and every panel of
// every lesson looked at for text cut off by its window, its table column or its tab.
// An ImGui assertion aborts the test program, so "did not abort" is checked by
// the test finishing at all; the checks after each run say the UI still works.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <cctype>
#include <cfloat>
#include <iterator>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include <GLFW/glfw3.h>  // key codes, as imgui_impl_glfw fills io.KeysDown
#include <imgui.h>
#include <imgui_internal.h>

#include "data_paths.h"
#include "gui/headless_ui.h"
#include "gui/panels/panels.h"
#include "lesson/lesson.h"
#include "lesson/lesson_check.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_loader.h"

namespace pl::gui {
namespace {

std::unique_ptr<HeadlessUi> makeUi(const std::string& lessonId, int w, int h, GuiStart start = {}) {
    auto lesson = loadLesson(lessonId, lessonDir());
    if (!lesson) {
        ADD_FAILURE() << lesson.error().message();
        return nullptr;
    }
    Scene scene = lesson->scene;
    RenderSettings settings = lesson->settings;
    if (!start.pickImage && lesson->pick) start.pickImage = lesson->pick;
    startWithLesson(start, std::make_shared<const Lesson>(std::move(*lesson)));
    auto ui = HeadlessUi::create(w, h, std::move(scene), settings, lessonId, std::move(start));
    if (!ui) {
        ADD_FAILURE() << ui.error().message();
        return nullptr;
    }
    return std::move(*ui);
}

// Issue 13: P flipped the mode between PushFont and PopFont (abort). A press in
// frame k must take effect in frame k+1, with the font pushed and popped alike.
TEST(GuiHeadless, PresentationToggledEveryFrame) {
    for (bool startPresenting : {false, true}) {
        GuiStart start;
        start.presentation = startPresenting;
        auto ui = makeUi("01-vertex-shader", 1280, 720, start);
        ASSERT_TRUE(ui);
        for (int k = 0; k < 100; ++k) {
            ui->frame([](ImGuiIO& io) {
                io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
                io.AddInputCharacter('p');
            });
            // The press of frame k applies when frame k+1 starts.
            ASSERT_EQ(ui->app().presentation(), startPresenting != (k % 2 == 1)) << "frame " << k;
        }
    }
}

// Issue 15 item 5: random clicks, drags, wheel turns, keys and dropped files for a
// fixed number of frames (seeded), over lessons that start stepping or not.
TEST(GuiHeadless, RandomInputNeverAborts) {
    const std::string data = PIPELENS_TEST_DATA;
    const std::vector<std::string> drops = {data + "/gltf/Box.gltf", data + "/gltf/bad/bad_json.gltf",
                                            data + "/gltf/bad/index_out_of_range.gltf", data + "/no-such-file.glb",
                                            data + "/gltf/README.md"};
    const int keys[] = {GLFW_KEY_LEFT, GLFW_KEY_RIGHT, GLFW_KEY_UP, GLFW_KEY_DOWN, GLFW_KEY_HOME, GLFW_KEY_END,
                        GLFW_KEY_SPACE, GLFW_KEY_ESCAPE, GLFW_KEY_TAB, GLFW_KEY_ENTER, GLFW_KEY_BACKSPACE,
                        GLFW_KEY_Z, GLFW_KEY_Y, GLFW_KEY_PAGE_UP, GLFW_KEY_PAGE_DOWN, GLFW_KEY_F1};
    const std::string chars = "pPsS?h+-=1234 xq0.9e-";
    for (const char* lessonId : {"05-point-lights", "09-perspective-correct", "01-vertex-shader"}) {
        std::mt19937 rng(1234);
        auto ui = makeUi(lessonId, 1280, 720);
        ASSERT_TRUE(ui);
        ImVec2 mouse(640, 360);
        bool down[3] = {false, false, false};
        int heldKey = -1;
        // What the input reached, so the test cannot pass by doing nothing.
        std::set<int> tabsSeen;
        int picks = 0, steppingFrames = 0, presentationFrames = 0;
        std::optional<Pick> lastPick = ui->app().selection().pick;
        for (int frame = 0; frame < 300; ++frame) {
            const int what = int(rng() % 100);
            if (what < 2) ui->app().dropFiles({drops[rng() % drops.size()]});
            ui->frame([&](ImGuiIO& io) {
                // Mostly small moves (drags), sometimes a jump anywhere (or off the window).
                if (rng() % 4 == 0) mouse = ImVec2(float(rng() % 1400) - 60.0f, float(rng() % 800) - 40.0f);
                else mouse = ImVec2(mouse.x + float(int(rng() % 41) - 20), mouse.y + float(int(rng() % 41) - 20));
                io.MousePos = mouse;
                for (int b = 0; b < 3; ++b)
                    if (rng() % (b == 0 ? 4 : 20) == 0) down[b] = !down[b];
                for (int b = 0; b < 3; ++b) io.MouseDown[b] = down[b];
                io.MouseWheel = rng() % 10 == 0 ? float(int(rng() % 5) - 2) : 0.0f;
                if (heldKey >= 0) io.KeysDown[heldKey] = false;
                heldKey = -1;
                if (rng() % 3 == 0) {
                    heldKey = keys[rng() % (sizeof keys / sizeof keys[0])];
                    io.KeysDown[heldKey] = true;
                }
                io.KeyCtrl = rng() % 6 == 0;
                io.KeyShift = rng() % 6 == 0;
                if (rng() % 5 == 0) io.AddInputCharacter(ImWchar(chars[rng() % chars.size()]));
            });
            const Selection& sel = ui->app().selection();
            tabsSeen.insert(int(ui->app().tab()));
            if (sel.pick && sel.pick != lastPick) ++picks;
            lastPick = sel.pick;
            steppingFrames += sel.stepping;
            presentationFrames += ui->app().presentation();
        }
        EXPECT_GE(tabsSeen.size(), 2u) << lessonId;
        EXPECT_GT(picks, 0) << lessonId;
        EXPECT_GT(steppingFrames, 0) << lessonId;
        EXPECT_GT(presentationFrames, 0) << lessonId;
        // Still a working UI: an image on both sides, and a few quiet frames draw.
        for (int i = 0; i < 3; ++i) ui->frame();
        EXPECT_GT(ui->session().model().frame.width, 0) << lessonId;
        EXPECT_EQ(ui->session().model().frame.rgba8.size(), size_t(ui->session().model().frame.width) *
                                                                 size_t(ui->session().model().frame.height) * 4)
            << lessonId;
    }
}

// Text that does not fit where ImGui put it, from ImGui's own records of this
// frame: a window whose content runs past its visible right edge (it has no
// horizontal scrollbar), a table column whose content runs past the column, a
// tab whose label is wider than the tab.
std::vector<std::string> clippedText() {
    ImGuiContext& g = *ImGui::GetCurrentContext();
    std::vector<std::string> found;
    const float slack = 1.0f;
    for (ImGuiWindow* w : g.Windows) {
        if (!w->WasActive || w->Hidden || (w->Flags & (ImGuiWindowFlags_Tooltip | ImGuiWindowFlags_Popup))) continue;
        if (w->ScrollbarX) continue;
        // The Shader tab's code editors (InputTextMultiline's own child): long lines
        // scroll sideways with the caret, as in any code editor, rather than wrap.
        if (std::string(w->Name).find("/##text_") != std::string::npos) continue;
        // One type size in a whole window: a child of a child drew presentation mode's
        // large font unscaled (ImGui 1.86 multiplies a window's scale by its parent's only).
        if (std::fabs(w->CalcFontSize() - w->RootWindow->CalcFontSize()) > 0.5f)
            found.push_back(std::string("window '") + w->Name + "': type " + std::to_string(w->CalcFontSize()) +
                            " px, its window's " + std::to_string(w->RootWindow->CalcFontSize()));
        // The main menu bar lays out in its bar, not its (empty) inner rectangle.
        const float right = (w->Flags & ImGuiWindowFlags_MenuBar) ? w->Pos.x + w->Size.x : w->InnerClipRect.Max.x;
        if (w->DC.CursorMaxPos.x > right + slack) {
            std::ostringstream m;
            m << "window '" << w->Name << "': content reaches x=" << w->DC.CursorMaxPos.x << ", visible to x=" << right;
            found.push_back(m.str());
        }
    }
    for (int n = 0; n < g.Tables.GetMapSize(); ++n) {
        ImGuiTable* t = g.Tables.TryGetMapData(n);
        if (!t || t->LastFrameActive != g.FrameCount) continue;
        for (int c = 0; c < t->ColumnsCount; ++c) {
            const ImGuiTableColumn& col = t->Columns[c];
            if (!col.IsEnabled) continue;
            const float content = std::max({col.ContentMaxXFrozen, col.ContentMaxXUnfrozen, col.ContentMaxXHeadersUsed});
            const bool hasContent = content > col.WorkMinX + slack;
            if (!hasContent) continue;
            if (!col.IsVisibleX || content > col.ClipRect.Max.x + slack) {
                std::ostringstream m;
                m << "table in '" << (t->OuterWindow ? t->OuterWindow->Name : "?") << "', column '"
                  << ImGui::TableGetColumnName(t, c) << "': content reaches x=" << content << ", visible to x="
                  << (col.IsVisibleX ? col.ClipRect.Max.x : col.MinX);
                found.push_back(m.str());
            }
        }
    }
    // A word wider than its line, which ImGui's wrap breaks inside ("gl_FragCoord." / "xyz").
    for (const std::string& word : wordsSplitByWrap()) found.push_back("'" + word + "' is wider than its line: split inside");
    wordsSplitByWrap().clear();
    for (int n = 0; n < g.TabBars.GetMapSize(); ++n) {
        ImGuiTabBar* bar = g.TabBars.TryGetMapData(n);
        if (!bar || bar->CurrFrameVisible != g.FrameCount - 1) continue;
        for (const ImGuiTabItem& tab : bar->Tabs)
            if (tab.Width + slack < tab.ContentWidth) found.push_back(std::string("tab '") + bar->GetTabName(&tab) +
                                                                      "' is narrower than its label");
    }
    return found;
}

// Issue 13 point 4: undo/redo by keyboard, another lesson from the menu, a dropped
// file replacing the lesson, exports that hold what the window shows.
TEST(GuiHeadless, DesktopControls) {
    auto ui = makeUi("05-point-lights", 1280, 720);
    ASSERT_TRUE(ui);
    ui->frame();
    GuiApp& app = ui->app();
    const Scene loaded = ui->session().scene();
    const RenderSettings loadedSettings = ui->session().settings();
    ASSERT_TRUE(app.applyTask(0).ok());
    ui->frame();
    const Scene tasked = ui->session().scene();
    const RenderSettings taskedSettings = ui->session().settings();
    auto same = [](const Scene& a, const RenderSettings& as, const Scene& b, const RenderSettings& bs) {
        if (a.lights.size() != b.lights.size() || as.brdf != bs.brdf || as.qualifiers != bs.qualifiers) return false;
        for (size_t i = 0; i < a.lights.size(); ++i)
            if (a.lights[i].intensity != b.lights[i].intensity || a.lights[i].positionWorld != b.lights[i].positionWorld)
                return false;
        return a.camera.eyeWorld == b.camera.eyeWorld && a.ambient == b.ambient;
    };
    ASSERT_FALSE(same(loaded, loadedSettings, tasked, taskedSettings)) << "task 1 of lesson 05 changes nothing";
    auto key = [&](int glfwKey, bool shift) {
        ui->frame([&](ImGuiIO& io) {
            io.KeyCtrl = true;
            io.KeyShift = shift;
            io.KeysDown[glfwKey] = true;
        });
        ui->frame([&](ImGuiIO& io) {
            io.KeyCtrl = io.KeyShift = false;
            io.KeysDown[glfwKey] = false;
        });
    };
    key(GLFW_KEY_Z, false);  // Ctrl+Z
    EXPECT_TRUE(same(ui->session().scene(), ui->session().settings(), loaded, loadedSettings));
    EXPECT_EQ(app.redoDepth(), 1u);
    key(GLFW_KEY_Z, true);  // Ctrl+Shift+Z
    EXPECT_TRUE(same(ui->session().scene(), ui->session().settings(), tasked, taskedSettings));
    EXPECT_EQ(app.redoDepth(), 0u);
    // A tap the window saw but that was over before the frame (ImGui 1.86 would miss it).
    app.keyPressed(GLFW_KEY_Z, true, false);
    ui->frame();
    EXPECT_TRUE(same(ui->session().scene(), ui->session().settings(), loaded, loadedSettings));
    app.keyPressed(GLFW_KEY_Y, true, false);
    ui->frame();
    EXPECT_TRUE(same(ui->session().scene(), ui->session().settings(), tasked, taskedSettings));

    // Exports: the files hold what the engines returned.
    const std::string dir = ::testing::TempDir();
    ASSERT_TRUE(app.exportViews(dir + "/pl-views").ok());
    EXPECT_TRUE(std::filesystem::file_size(dir + "/pl-views-model.png") > 100);
    EXPECT_TRUE(std::filesystem::exists(dir + "/pl-views-gl.png"));
    ASSERT_TRUE(app.exportInspector(dir + "/pl-inspector.json").ok());
    ASSERT_TRUE(app.exportFrameTrace(dir + "/pl-trace.json").ok());
    auto read = [](const std::string& path) {
        std::ifstream f(path);
        return nlohmann::json::parse(f);
    };
    const nlohmann::json trace = read(dir + "/pl-trace.json");
    // The File menu's export runs off the UI thread: frames go on while it runs,
    // then the message names the file, which holds the same text.
    app.startFrameTraceExport(dir + "/pl-trace-background.json");
    for (int i = 0; i < 2000 && app.exportRunning(); ++i) {
        ui->frame();
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ui->frame();  // the frame that takes the result
    EXPECT_FALSE(app.exportRunning());
    EXPECT_EQ(app.message(), "wrote " + dir + "/pl-trace-background.json");
    EXPECT_EQ(read(dir + "/pl-trace-background.json"), trace);
    auto whole = renderModel(ui->session().scene(), ui->session().settings(), TraceRequest::frame());
    ASSERT_TRUE(whole.ok());
    EXPECT_EQ(trace["fragments"].size(), whole->trace.frameFragments.size());
    EXPECT_EQ(trace["vertices"].size(), whole->trace.vertexCount());
    const nlohmann::json inspector = read(dir + "/pl-inspector.json");
    const auto pick = ui->app().selection().pick;
    ASSERT_TRUE(pick.has_value());
    EXPECT_EQ(inspector["pixel"][0], pick->x);
    EXPECT_EQ(app.exportInspector("/nonexistent-folder/x.json").ok(), false);

    // Another lesson from the menu, then a dropped file: the Lesson tab follows.
    ASSERT_TRUE(app.openLesson("09-perspective-correct").ok());
    ui->frame();
    EXPECT_EQ(ui->session().label(), "09-perspective-correct");
    ASSERT_NE(ui->session().lesson(), nullptr);
    const std::string lesson09Title = ui->session().lesson()->title;
    EXPECT_EQ(app.lessonTitle(), lesson09Title);
    app.dropFiles({std::string(PIPELENS_TEST_DATA) + "/gltf/Box.gltf"});
    ui->frame();
    EXPECT_EQ(ui->session().lesson(), nullptr);
    EXPECT_NE(app.lessonTitle(), lesson09Title);
    ASSERT_FALSE(app.recentFiles().empty());
    EXPECT_NE(app.recentFiles()[0].find("Box.gltf"), std::string::npos);
}

// Issue 13: at 1280x720 in presentation mode the inspector's key column was 30% of
// the panel and wrapped "gl_FragCoord.xyz" at its '.'. Every section's key column is
// at least as wide as that name (measured in the panel's own type size, same font file).
TEST(GuiHeadless, InspectorKeyColumnHoldsTheWidestName) {
    for (bool presentation : {false, true}) {
        auto ui = makeUi("05-point-lights", 1280, 720);
        ASSERT_TRUE(ui);
        ui->app().requestPresentation(presentation);
        ui->app().showTab(Tab::Fragment);
        for (int i = 0; i < 3; ++i) ui->frame();
        ASSERT_FALSE(ui->app().inspectorView().fragments.empty());
        ImGuiContext& g = *ImGui::GetCurrentContext();
        int tables = 0;
        for (int n = 0; n < g.Tables.GetMapSize(); ++n) {
            ImGuiTable* t = g.Tables.TryGetMapData(n);
            if (!t || t->LastFrameActive != g.FrameCount || !t->OuterWindow) continue;
            if (std::string(t->OuterWindow->Name).find("/frag") == std::string::npos) continue;
            ++tables;
            // CalcFontSize counts the base font; presentation mode draws with the large one (Fonts[1]).
            const ImVector<ImFont*>& fonts = g.IO.Fonts->Fonts;
            const float type = t->OuterWindow->CalcFontSize() *
                               (presentation && fonts.Size > 1 ? fonts[1]->FontSize / fonts[0]->FontSize : 1.0f);
            const float need = fonts[0]->CalcTextSizeA(type, FLT_MAX, 0, "gl_FragCoord.xyz").x;
            const ImGuiTableColumn& key = t->Columns[0];
            EXPECT_GE(key.WorkMaxX - key.WorkMinX + 1.0f, need)
                << (presentation ? "presentation: " : "") << "key column " << (key.WorkMaxX - key.WorkMinX) << " px";
        }
        EXPECT_GT(tables, 0);
    }
}

// Issue 13, seen in the window: File > export's "wrote <path>-gl.png and <path>-model.png"
// ran past the scene view's edge in presentation mode, its "ok" button cut off.
// A long message (here a dropped file that is no glTF) wraps and keeps "ok" inside.
TEST(GuiHeadless, ALongMessageWrapsWithItsOkButton) {
    for (bool presentation : {false, true}) {
        auto ui = makeUi("05-point-lights", 1280, 720);
        ASSERT_TRUE(ui);
        ui->app().requestPresentation(presentation);
        ui->frame();
        ui->app().dropFiles({"/work/a-rather-long-folder-name/with-another-long-folder/and-a-third-one/notes.txt"});
        ASSERT_NE(ui->app().message().find("not a .gltf"), std::string::npos) << ui->app().message();
        for (int i = 0; i < 2; ++i) ui->frame();
        wordsSplitByWrap().clear();
        ui->frame();
        for (const std::string& p : clippedText()) ADD_FAILURE() << (presentation ? "presentation: " : "") << p;
    }
}

// Issue 13: the lesson text's quoted values follow the pick. Lesson 05 quotes
// light 0's distance at its pick (the number written in the text, with its
// tolerance); another pick on the sphere is another distance.
TEST(GuiHeadless, QuotedValuesFollowThePick) {
    GuiStart start;
    start.tab = Tab::Lesson;
    auto ui = makeUi("05-point-lights", 1280, 720, start);
    ASSERT_TRUE(ui);
    for (int i = 0; i < 3; ++i) ui->frame();
    const Session& session = ui->session();
    ASSERT_FALSE(session.quotedQuantities().empty());
    EXPECT_EQ(session.quotedQuantities()[0], "fragment.light[0].distance");
    ASSERT_EQ(session.quotedValues().size(), session.quotedQuantities().size());
    // The text's own number and tolerance for it.
    const std::string& text = session.lesson()->textMarkdown;
    const size_t tag = text.find("<!-- value fragment.light[0].distance = ");
    ASSERT_NE(tag, std::string::npos);
    double written = 0, tolerance = 0;
    ASSERT_EQ(std::sscanf(text.c_str() + tag, "<!-- value fragment.light[0].distance = %lf ± %lf", &written, &tolerance), 2);
    ASSERT_FALSE(session.quotedValues()[0].empty());
    EXPECT_NEAR(session.quotedValues()[0][0], written, tolerance);
    // Ten pixels to the left (GL window coordinates), still on the sphere.
    const Pick lessonPick = *ui->app().selection().pick;
    ui->app().pick(Pick{lessonPick.x - 10, lessonPick.y});
    for (int i = 0; i < 2; ++i) ui->frame();
    ASSERT_FALSE(session.quotedValues()[0].empty());
    const double moved = session.quotedValues()[0][0];
    EXPECT_GT(std::abs(moved - written), tolerance);
    auto direct = measureQuantity("fragment.light[0].distance", session.scene(), session.settings(),
                                  std::pair{lessonPick.x - 10, session.settings().height - 1 - lessonPick.y}, nullptr, nullptr);
    ASSERT_TRUE(direct.ok());
    EXPECT_EQ(moved, (*direct)[0]);
}

// As the window runs (engines on the worker, results taken when ready): a new pick
// while not stepping takes the model's records from a pixel-only run merged into
// the last result — the image and vertex records stay, the pick's fragments are
// the whole frame's — and the GL engine's probe follows.
TEST(GuiHeadless, AsynchronousNewPickKeepsTheImage) {
    auto ui = makeUi("05-point-lights", 1280, 720);
    ASSERT_TRUE(ui);
    for (int i = 0; i < 3; ++i) ui->frame();
    if (ui->app().selection().stepping) ui->frame([](ImGuiIO& io) { io.AddInputCharacter('s'); });
    for (int i = 0; i < 3; ++i) ui->frame();
    Session& session = ui->session();
    ASSERT_FALSE(session.modelHasFrameTrace());
    session.setSynchronous(false);
    const Pick next{ui->app().selection().pick->x - 7, ui->app().selection().pick->y + 3};
    ui->app().pick(next);
    for (int i = 0; i < 50 && (session.busy() || !session.glMatchesPick() || session.renderedPick() != next); ++i) {
        ui->frame();
        session.waitForResult();
    }
    ui->frame();
    ASSERT_EQ(session.renderedPick(), next);
    EXPECT_TRUE(session.glMatchesPick());
    auto whole = renderModel(session.scene(), session.settings(), TraceRequest::pixel(next.x, next.y));
    ASSERT_TRUE(whole.ok());
    const RenderResult& shown = session.model();
    EXPECT_EQ(shown.frame.rgba8, whole->frame.rgba8);  // the image, not the pixel-only run's blank frame
    EXPECT_EQ(shown.trace.vertexCount(), whole->trace.vertexCount());
    auto a = shown.trace.fragmentsAt(next.x, next.y), b = whole->trace.fragmentsAt(next.x, next.y);
    ASSERT_EQ(a.size(), b.size());
    ASSERT_FALSE(a.empty());
    for (size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i]->depth24, b[i]->depth24);
        EXPECT_EQ(a[i]->rgba8, b[i]->rgba8);
    }
    EXPECT_TRUE(ui->app().inspectorView().haveGl);
}

// Issue 13: "⁻ᵀ" of lesson 01 showed as '?'. Every character of every lesson's
// text, title and tasks, and of the shortcut help, has a glyph in the UI font.
TEST(GuiHeadless, EveryLessonCharacterHasAGlyph) {
    auto ui = makeUi("01-vertex-shader", 1280, 720);
    ASSERT_TRUE(ui);
    ui->frame();  // the font atlas is built
    ImFont* font = ImGui::GetIO().Fonts->Fonts[0];
    std::set<unsigned> missing;
    auto check = [&](const std::string& text) {
        for (const char* p = text.c_str(); *p;) {
            unsigned c = 0;
            p += ImTextCharFromUtf8(&c, p, nullptr);
            if (c >= 0x20 && !font->FindGlyphNoFallback(ImWchar(c))) missing.insert(c);
        }
    };
    for (const LessonInfo& info : listLessons(lessonDir())) {
        auto lesson = loadLesson(info.id, lessonDir());
        ASSERT_TRUE(lesson) << info.id;
        check(lesson->title);
        check(lesson->textMarkdown);
        for (const LessonTask& t : lesson->tasks) check(t.title + t.instruction + t.expectation);
    }
    for (const Shortcut& s : shortcuts()) check(std::string(s.keys) + s.what);
    for (unsigned c : missing) ADD_FAILURE() << "no glyph for U+" << std::hex << c;
}

const Tab kTabs[] = {Tab::Fragment, Tab::Vertices, Tab::Raster, Tab::Interpolation, Tab::Parameters, Tab::Chart,
                     Tab::Lesson, Tab::Shader, Tab::LineByLine};
const char* tabName(Tab t) {
    const char* names[] = {"fragment", "vertices", "raster", "interpolation", "parameters", "chart", "lesson", "shader",
                           "lines"};
    return names[int(t)];
}

// Issue 13 point 3: at 1280×720 and 1920×1080, UI scales 1 and 2 (presentation
// mode at its own type size, scale 1), stepping and not, every tab: nothing cut off.
class GuiClipping : public ::testing::TestWithParam<std::string> {};

TEST_P(GuiClipping, NothingClippedInAnyPanel) {
    const std::pair<int, int> sizes[] = {{1280, 720}, {1920, 1080}};
    struct Mode {
        float scale;
        bool presentation;
    };
    const Mode modes[] = {{1.0f, false}, {2.0f, false}, {1.0f, true}};
    std::set<std::string> problems;
    int looked = 0;
    for (auto [w, h] : sizes) {
        auto ui = makeUi(GetParam(), w, h);
        ASSERT_TRUE(ui);
        for (bool stepping : {false, true}) {
            if (ui->app().selection().stepping != stepping) ui->frame([](ImGuiIO& io) {
                    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
                    io.AddInputCharacter('s');
                });
            for (Mode mode : modes)
                for (Tab tab : kTabs) {
                    ui->app().requestScale(mode.scale);
                    ui->app().requestPresentation(mode.presentation);
                    ui->app().showTab(tab);
                    // Layout settles over two frames (tables and tabs size from the last frame).
                    for (int i = 0; i < 2; ++i) ui->frame();
                    wordsSplitByWrap().clear();
                    ui->frame();
                    ASSERT_EQ(ui->app().tab(), tab);
                    ASSERT_EQ(ui->app().selection().stepping, stepping);
                    ++looked;
                    for (const std::string& p : clippedText()) {
                        std::ostringstream where;
                        where << w << "x" << h << " scale " << mode.scale << (mode.presentation ? " presentation" : "")
                              << (stepping ? " stepping" : "") << " tab " << tabName(tab) << ": " << p;
                        problems.insert(where.str());
                    }
                }
        }
    }
    EXPECT_EQ(looked, 2 * 2 * 3 * int(std::size(kTabs)));
    for (const std::string& p : problems) ADD_FAILURE() << GetParam() << " " << p;
}

// Issue 14 item 2: the Line by line tab records the pick on the interpreter
// when it opens; ] and [ step the cursor through the statements as executed;
// a loop's iteration chosen shows that iteration's values, GL's probe beside
// them (the course's pair); nothing is cut off.
TEST(GuiHeadless, LineByLineStepsAndSelectsAnIteration) {
    GuiStart start;
    start.tab = Tab::LineByLine;
    auto ui = makeUi("05-point-lights", 1280, 720, start);
    ASSERT_TRUE(ui);
    for (int i = 0; i < 3; ++i) ui->frame();
    GuiApp& app = ui->app();
    ASSERT_EQ(app.tab(), Tab::LineByLine);
    const LineRecord* record = ui->session().lineRecord();
    ASSERT_NE(record, nullptr) << "the open tab asks for the record";
    ASSERT_TRUE(record->error.empty()) << record->error;
    ASSERT_FALSE(record->fragments.empty());
    EXPECT_TRUE(record->litPair);
    auto press = [&](char c) {
        ui->frame([c](ImGuiIO& io) {
            io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
            io.AddInputCharacter(ImWchar(c));
        });
    };
    EXPECT_EQ(app.lineViewState().cursor, -1);
    for (int i = 0; i < 3; ++i) press(']');
    EXPECT_EQ(app.lineViewState().cursor, 2);
    LineView view = app.lineView();
    int current = 0;
    for (const LineSection& s : view.sections)
        for (const LineRow& r : s.rows) current += r.current;
    EXPECT_EQ(current, 1) << "one line is the cursor's";
    EXPECT_EQ(view.cursorText.rfind("step 3 of", 0), 0u) << view.cursorText;
    press('[');
    EXPECT_EQ(app.lineViewState().cursor, 1);

    // The light loop (shadePoint's, in shading.glsl): show iteration 1.
    const LineLoop* lights = nullptr;
    for (const LineLoop& l : view.loops)
        if (l.where.find("shading.glsl") != std::string::npos) lights = &l;
    ASSERT_NE(lights, nullptr);
    ASSERT_GE(lights->iterations, 2) << "lesson 05 has two lights";
    app.lineViewState().iterations[lights->site] = 1;
    ui->frame();
    view = app.lineView();
    const LineValue* beta = nullptr;
    for (const LineSection& s : view.sections)
        for (const LineRow& r : s.rows)
            for (const LineValue& v : r.values)
                if (v.name == "b") beta = &v;
    ASSERT_NE(beta, nullptr);
    EXPECT_EQ(beta->loopIterations, std::vector<int>{1});
    EXPECT_TRUE(beta->haveGl) << "GL's probe value of light 1's β beside the model's";
    for (const std::string& p : clippedText()) ADD_FAILURE() << p;

    // A user's pair (as the Shader tab sets it): recorded with it, and GL's side said plainly.
    const std::string shaders = std::string(PIPELENS_TEST_DATA) + "/shaders/";
    auto pair = readShaderPair(shaders + "loop_nan.vert", shaders + "loop_nan.frag");
    ASSERT_TRUE(pair.ok()) << pair.error().message();
    ui->session().setShaderPair(*pair);
    for (int i = 0; i < 3; ++i) ui->frame();
    record = ui->session().lineRecord();
    ASSERT_NE(record, nullptr);
    EXPECT_FALSE(record->litPair);
    view = app.lineView();
    ASSERT_TRUE(view.haveRecord);
    EXPECT_NE(view.glNote.find("no per-line values"), std::string::npos) << view.glNote;
    ASSERT_EQ(view.sections.size(), 1u);
    EXPECT_EQ(view.sections[0].name, "loop_nan.frag");  // the tab shows the file name
    for (const std::string& p : clippedText()) ADD_FAILURE() << p;
}

std::vector<std::string> lessonIds() {
    std::vector<std::string> ids;
    for (const LessonInfo& l : listLessons(lessonDir())) ids.push_back(l.id);
    return ids;
}
INSTANTIATE_TEST_SUITE_P(EveryLesson, GuiClipping, ::testing::ValuesIn(lessonIds()),
                         [](const ::testing::TestParamInfo<std::string>& i) {
                             std::string n = i.param;
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return "lesson_" + n;
                         });

// Issue 12 item 4: what a glTF file holds that is not drawn is said once per
// feature, and the notes are readable in the Lesson tab: wrapped, not clipped.
TEST(GuiHeadless, GltfSceneNotesAreWrappedInTheLessonTab) {
    const std::string fox = std::string(PIPELENS_SHARED_DIR) + "/gltf-real/Fox/Fox.gltf";
    if (!std::filesystem::exists(fox)) GTEST_SKIP() << "no " << fox;
    auto scene = loadGltf(fox);
    ASSERT_TRUE(scene.ok()) << scene.error().message();
    auto count = [&](const std::string& prefix) {
        int n = 0;
        for (const std::string& note : scene->notes) n += note.rfind(prefix, 0) == 0 ? 1 : 0;
        return n;
    };
    EXPECT_EQ(count("skins:"), 1);
    EXPECT_EQ(count("animations:"), 1);
    for (auto [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
        auto ui = HeadlessUi::create(w, h, *scene, RenderSettings{}, "Fox", GuiStart{});
        ASSERT_TRUE(ui.ok()) << ui.error().message();
        (*ui)->app().showTab(Tab::Lesson);
        for (int i = 0; i < 3; ++i) (*ui)->frame();
        ASSERT_EQ((*ui)->app().tab(), Tab::Lesson);
        for (const std::string& p : clippedText()) ADD_FAILURE() << w << "x" << h << " Fox, lesson tab: " << p;
    }
}

}  // namespace
}  // namespace pl::gui
