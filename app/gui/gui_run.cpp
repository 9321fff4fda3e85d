#include "gui/gui_run.h"

#include <algorithm>
#include <cfloat>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>

#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include "cli_options.h"
#include "cli_scenes.h"
#include "data_paths.h"
#include "gl/gl_engine.h"
#include "gui/backend/fonts.h"
#include "gui/backend/gui_gl.h"
#include "gui/backend/osmesa_surface.h"
#include "gui/gui_app.h"
#include "gui/gui_window.h"
#include "gui/headless_ui.h"
#include "lesson/lesson.h"
#include "model/model_engine.h"
#include "util/png.h"

namespace pl::gui {

namespace {

constexpr const char* kDefaultScene = "sphere";

struct GuiOptions {
    cli::Options cli;
    std::string scene;
    GuiStart start;
    std::string screenshot, dumpInspector, dumpChart;
    int windowW = 1280, windowH = 720;
    int frames = 0;  // 0: run until closed (window); headless default 4
    bool printTimes = false;
    std::vector<std::string> drop;  // files to handle as if dropped (headless tests)
};

int fail(const std::string& message) {
    std::cerr << "pipelens gui: " << message << "\n";
    return 1;
}

Expected<GuiOptions> parseGuiOptions(const std::vector<std::string>& args) {
    GuiOptions o;
    std::vector<std::string> rest{"gui"};
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        auto value = [&]() -> std::optional<std::string> {
            if (i + 1 >= args.size()) return std::nullopt;
            return args[++i];
        };
        auto need = [&](const std::string& what) { return Error{a, "needs a value", what}; };
        if (a == "--pick") {
            auto v = value();
            if (!v) return need("e.g. --pick 380,200 (x from the left, y from the top)");
            auto p = cli::parsePair(*v, ',', "--pick");
            if (!p) return p.error();
            o.start.pickImage = *p;
        } else if (a == "--stage") {
            auto v = value();
            if (!v) return need("vertex, clip, viewport, raster, interpolate, fragment or output");
            auto s = parsePipelineStage(*v);
            if (!s) return Error{"--stage", "unknown stage '" + *v + "'", "use vertex, clip, viewport, raster, interpolate, fragment or output"};
            o.start.stage = *s;
        } else if (a == "--element") {
            auto v = value();
            if (!v) return need("an element index, e.g. --element 12");
            auto n = cli::parseWholeNumber(*v, "--element", 0, std::numeric_limits<int>::max());
            if (!n) return n.error();
            o.start.element = *n;
        } else if (a == "--tab") {
            auto v = value();
            auto t = v ? parseTab(*v) : std::nullopt;
            if (!t) return Error{"--tab", "unknown tab", "use fragment, vertices, raster, interpolation, parameters, chart, lesson or lines"};
            o.start.tab = *t;
        } else if (a == "--screenshot") {
            auto v = value();
            if (!v) return need("e.g. --screenshot out.png");
            o.screenshot = *v;
        } else if (a == "--dump-inspector") {
            auto v = value();
            if (!v) return need("e.g. --dump-inspector inspector.json");
            o.dumpInspector = *v;
        } else if (a == "--dump-chart") {
            auto v = value();
            if (!v) return need("e.g. --dump-chart chart.json");
            o.dumpChart = *v;
        } else if (a == "--apply-task") {
            auto v = value();
            if (!v) return need("a task of the lesson, numbered as in the Lesson tab: --apply-task 1");
            auto n = cli::parseWholeNumber(*v, "--apply-task", 1, 1000);
            if (!n) return n.error();
            o.start.applyTask = *n - 1;
        } else if (a == "--run-study") {
            o.start.runStudy = true;
        } else if (a == "--window") {
            auto v = value();
            if (!v) return need("e.g. --window 1600x900");
            auto p = cli::parsePair(*v, 'x', "--window");
            if (!p) return p.error();
            if (p->first < 1280 || p->second < 720 || p->first > 8192 || p->second > 8192)
                return Error{"--window", *v + " is too small or too large", "use at least 1280x720"};
            o.windowW = p->first;
            o.windowH = p->second;
        } else if (a == "--frames") {
            auto v = value();
            if (!v) return need("e.g. --frames 100");
            auto n = cli::parseWholeNumber(*v, "--frames", 1, 1000000);
            if (!n) return n.error();
            o.frames = *n;
        } else if (a == "--scale") {
            auto v = value();
            if (!v) return need("e.g. --scale 1.5");
            auto f = cli::parseFiniteNumber(*v, "--scale", 0.75, 2.0);
            if (!f) return f.error();
            o.start.scale = float(*f);
        } else if (a == "--presentation") {
            o.start.presentation = true;
        } else if (a == "--drop") {
            auto v = value();
            if (!v) return need("a .gltf/.glb file, as if dropped on the window");
            o.drop.push_back(*v);
        } else if (a == "--play") {
            o.start.play = true;
        } else if (a == "--speed") {
            auto v = value();
            if (!v) return need("steps per second, e.g. --speed 2000");
            auto f = cli::parseFiniteNumber(*v, "--speed", 1.0, 20000.0);
            if (!f) return f.error();
            o.start.speed = float(*f);
        } else if (a == "--print-times") {
            o.printTimes = true;
        } else {
            rest.push_back(a);
        }
    }
    auto parsed = cli::parseOptions(rest);
    if (!parsed) return parsed.error();
    o.cli = *parsed;
    if (o.cli.budget) o.start.budget = float(*o.cli.budget);
    if (o.cli.positional.size() > 1) return Error{o.cli.positional[1], "unexpected argument", "give one lesson or scene"};
    if (!o.cli.positional.empty()) {
        o.scene = o.cli.positional[0];
    } else {
        // The default: the first lesson that loads, else the sphere.
        o.scene = kDefaultScene;
        for (const LessonInfo& l : listLessons(lessonDir()))
            if (loadLesson(l.id, lessonDir())) {
                o.scene = l.id;
                break;
            }
    }
    return o;
}

void writeTimes(const GuiApp& app, const Session& s, int w, int h) {
    const FrameTimes& t = app.times();
    std::cout << "frame times at " << w << "x" << h << " over " << t.frames << " frames: UI build avg "
              << t.averageUiMs << " ms (last " << t.lastUiMs << "), ImGui draw + present avg " << t.averageRenderMs
              << " ms; last model render " << s.timings().modelMs << " ms, GL " << s.timings().glMs
              << " ms, qualifier re-runs " << s.timings().qualifierMs << " ms\n";
}

// Input → changed picture, as in the window (engines on the worker, no frames
// while it renders, one when the result is ready): a light's intensity nudged by
// 1% (both views), and a pick one pixel over (the inspector). After the screenshot.
void writeLatencies(HeadlessUi& ui) {
    using Clock = std::chrono::steady_clock;
    Session& session = ui.session();
    session.setSynchronous(false);
    auto shown = [&](const std::function<bool()>& done) {
        auto t0 = Clock::now();
        for (int frames = 0; frames < 100; ++frames) {
            ui.frame();
            session.waitForResult();
            if (done() && !session.busy()) break;
        }
        return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    };
    std::cout << "latency at " << ui.width() << "x" << ui.height() << ":";
    if (!session.scene().lights.empty()) {
        const uint64_t before = session.generation();
        session.editScene().lights[0].intensity *= 1.01f;
        const double ms = shown([&] { return session.generation() != before; });
        std::cout << " parameter change → both views " << ms << " ms (model " << session.timings().modelMs << ", GL "
                  << session.timings().glMs << ", what-ifs " << session.timings().qualifierMs << ");";
    }
    if (const auto& p = ui.app().selection().pick) {
        const Pick next{p->x > 0 ? p->x - 1 : p->x + 1, p->y};
        ui.app().pick(next);
        const double ms = shown([&] {
            const InspectorView& v = ui.app().inspectorView();
            return v.havePixel && v.windowX == next.x && v.windowY == next.y;
        });
        std::cout << " new pick → inspector " << ms << " ms;";
    }
    {
        // A Shader tab edit (a comment appended to the fragment shader): debounce, both compiles, both renders.
        ShaderEditor& editor = ui.app().shaderEditor();
        const uint64_t before = session.generation();
        editor.fragmentText += "// an edit\n";
        editor.edited(Clock::now());
        const double ms = shown([&] {
            return !editor.pending() && session.shaderStatus().serial == session.shaderPairSerial() &&
                   session.generation() != before;
        });
        std::cout << " shader edit → both views " << ms << " ms (" << kShaderDebounceMs << " debounce, compile "
                  << session.timings().shaderCompileMs << ");";
    }
    std::cout << " (engines on the worker thread; one UI frame before and one after)\n";
}

Status writeInspectorDump(GuiApp& app, const GuiOptions& o, const Session& session) {
    const Selection& sel = app.selection();
    int ix = -1, iy = -1;
    if (sel.pick) {
        ix = sel.pick->x;
        iy = session.settings().height - 1 - sel.pick->y;
    }
    nlohmann::json j = inspectorViewJson(app.inspectorView(), ix, iy);
    j["scene"] = session.scene().id;
    j["size"] = {session.settings().width, session.settings().height};
    j["stepping"] = sel.stepping;
    j["message"] = app.message();
    // The lesson task applied (numbered from 1, as in the Lesson tab), or null.
    j["applied_task"] = app.appliedTask() >= 0 ? nlohmann::json(app.appliedTask() + 1) : nlohmann::json(nullptr);
    if (sel.stepping) j["step"] = {{"stage", pipelineStageId(sel.step.stage)}, {"element", sel.step.element}};
    std::ofstream f(o.dumpInspector);
    if (!(f << j.dump(2) << "\n")) return Error{o.dumpInspector, "could not write the file", "check the folder exists"};
    return Status::success();
}

// What the chart panel shows, as JSON: the study's points and core's budget choice.
Status writeChartDump(const GuiApp& app, const std::string& path, const Session& session) {
    nlohmann::json j;
    j["scene"] = session.scene().id;
    j["budget"] = app.budget();
    const StudyRun* run = session.study();
    j["ran"] = run != nullptr;
    if (run) {
        j["reference"] = run->kind;
        j["size"] = {run->width, run->height};
        j["runs"] = run->runs;
        j["error"] = run->error;
    }
    if (const study::StudyResult* shown = app.shownStudy()) {
        j["study"] = shown->study;
        j["study_scene"] = shown->scene;
        j["error_name"] = shown->errorName;
        j["points"] = nlohmann::json::array();
        for (const study::StudyPoint& p : shown->points)
            j["points"].push_back({{"method", p.method.name}, {"engine", p.method.engine}, {"segments", p.method.segments},
                                   {"median_ms", p.time.medianMs}, {"error", p.error}, {"pareto", p.pareto}});
        study::BudgetChoice c = app.budgetChoice();
        j["choice"] = c.choice ? nlohmann::json(c.choice->method.name) : nlohmann::json(nullptr);
    }
    std::ofstream f(path);
    if (!(f << j.dump(2) << "\n")) return Error{path, "could not write the file", "check the folder exists"};
    return Status::success();
}

// A few frames with no display: OSMesa draws both the engine and the UI.
int runHeadless(GuiOptions& o, cli::ResolvedScene resolved) {
    auto made = HeadlessUi::create(o.windowW, o.windowH, std::move(resolved.scene), resolved.settings, o.scene, o.start);
    if (!made) return fail(made.error().message());
    HeadlessUi& ui = **made;
    GuiApp& app = ui.app();
    Session& session = ui.session();
    int code = 0;
    if (!o.drop.empty()) app.dropFiles(o.drop);
    const int frames = o.frames > 0 ? o.frames : 4;
    for (int i = 0; i < frames; ++i) ui.frame();
    if (!o.screenshot.empty()) {
        if (Status s = writePngBottomUp(o.screenshot, o.windowW, o.windowH, ui.pixels()); !s) {
            std::cerr << "pipelens gui: " << s.error->message() << "\n";
            code = 1;
        } else {
            std::cout << "wrote " << o.screenshot << " (" << o.windowW << "x" << o.windowH << ")\n";
        }
    }
    if (!o.dumpInspector.empty()) {
        if (Status s = writeInspectorDump(app, o, session); !s) {
            std::cerr << "pipelens gui: " << s.error->message() << "\n";
            code = 1;
        } else {
            std::cout << "wrote " << o.dumpInspector << "\n";
        }
    }
    if (!o.dumpChart.empty()) {
        if (Status s = writeChartDump(app, o.dumpChart, session); !s) {
            std::cerr << "pipelens gui: " << s.error->message() << "\n";
            code = 1;
        } else {
            std::cout << "wrote " << o.dumpChart << "\n";
        }
    }
    if (o.printTimes) {
        writeTimes(app, session, o.windowW, o.windowH);
        writeLatencies(ui);
    }
    return code;
}

}  // namespace

void printGuiHelp() {
    std::cout << "pipelens gui [LESSON|SCENE] [options]\n"
                 "The window: scene view (GL | model | difference), pipeline stepper, vertex table,\n"
                 "rasterizer close-up, fragment inspector, interpolation comparison, parameters, chart, lesson.\n"
                 "Needs a display (DISPLAY or WAYLAND_DISPLAY); with --screenshot or --dump-inspector it\n"
                 "renders a few frames headless through OSMesa instead.\n"
                 "  --pick X,Y              pick a pixel of the 640x480 frame (x from the left, y from the top)\n"
                 "  --stage S               start stepping at vertex|clip|viewport|raster|interpolate|fragment|output\n"
                 "  --element N             the element of that stage (default: the pick's)\n"
                 "  --tab T                 fragment|vertices|raster|interpolation|parameters|chart|lesson|shader|lines\n"
                 "  --apply-task N          apply the lesson's task N (1 = the first in the Lesson tab) on top of the lesson\n"
                 "  --run-study             run the chart's speed/accuracy study on the first frame\n"
                 "  --budget E              the chart's error budget (default 4)\n"
                 "  --dump-chart FILE       write what the chart panel shows (study points, budget choice), as JSON\n"
                 "  --screenshot FILE.png   render headless and write the UI as a PNG\n"
                 "  --dump-inspector FILE   write what the fragment inspector shows, as JSON\n"
                 "  --window WxH            window size (default 1280x720, at least that)\n"
                 "  --play, --speed N       start the stepper playing at N steps/s\n"
                 "  --frames N              quit after N frames;  --print-times  print frame times\n"
                 "  --presentation          large type, high contrast, fewer panels;  --scale F  UI scale\n"
                 "  and the method flags of 'pipelens render --help' (--brdf, --interpolation, …)\n";
}

bool displayAvailable() {
    const char* x = std::getenv("DISPLAY");
    const char* w = std::getenv("WAYLAND_DISPLAY");
    if (!(x && *x) && !(w && *w)) return false;
    return windowSystemAvailable();
}

int runGui(const std::vector<std::string>& args) {
    for (const std::string& a : args)
        if (a == "--help" || a == "-h") {
            printGuiHelp();
            return 0;
        }
    auto parsed = parseGuiOptions(args);
    if (!parsed) return fail(parsed.error().message());
    GuiOptions& o = *parsed;
    const bool headless = !o.screenshot.empty() || !o.dumpInspector.empty() || !o.dumpChart.empty();
    if (!headless && !displayAvailable()) {
        std::cerr << "pipelens gui: no display (DISPLAY/WAYLAND_DISPLAY unset or unusable); use the headless "
                     "commands — pipelens render|inspect|compare SCENE, or pipelens gui SCENE --screenshot out.png\n";
        return 1;
    }
    auto resolved = cli::resolveScene(o.scene, o.cli);
    if (!resolved) return fail(resolved.error().message());
    if (Status s = validateSettings(resolved->settings); !s) return fail(s.error->message());
    if (!o.start.pickImage && resolved->pick) o.start.pickImage = resolved->pick;
    if (auto lesson = loadLesson(o.scene, lessonDir())) {
        if (o.start.applyTask >= int(lesson->tasks.size()))
            return fail("--apply-task " + std::to_string(o.start.applyTask + 1) + ": the lesson " + lesson->id + " has " +
                        std::to_string(lesson->tasks.size()) + " task(s)");
        startWithLesson(o.start, std::make_shared<const Lesson>(std::move(*lesson)));
    } else if (o.start.applyTask >= 0) {
        return fail("--apply-task needs a lesson (" + o.scene + " is a scene without tasks)");
    }
    if (o.start.pickImage) {
        auto [x, y] = *o.start.pickImage;
        if (x < 0 || y < 0 || x >= resolved->settings.width || y >= resolved->settings.height)
            return fail("--pick " + std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                        std::to_string(resolved->settings.width) + "x" + std::to_string(resolved->settings.height) + " frame");
    }
    // A window keeps File ▸ open recent between sessions; a headless run only
    // when told where (tests), so a screenshot never edits the user's list.
    if (!headless || std::getenv("PIPELENS_CONFIG_DIR")) o.start.recentFilesPath = defaultRecentFilesPath();
    if (headless) return runHeadless(o, std::move(*resolved));
    WindowOptions w;
    w.width = o.windowW;
    w.height = o.windowH;
    w.frames = o.frames;
    w.printTimes = o.printTimes;
    w.label = o.scene;
    return runWindow(w, std::move(resolved->scene), resolved->settings, o.start);
}

}  // namespace pl::gui
