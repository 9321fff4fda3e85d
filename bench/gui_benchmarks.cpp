// The front end's update path, headless at 1280x720 (OSMesa draws the engines and
// the UI, as under Xvfb): how long from an input to the changed picture, with the
// engines on the session's worker thread as in the window. Manual times: from the
// input to the end of the first frame that shows its result (glFinish included).
// Counters: ui_frame_max_ms, the longest UI frame while waiting (the UI must not
// block), and frames, how many frames that took.
// What it does not measure: the window draws frames for input while a job runs
// (a drag's mouse moves, at most one per 50 ms), and each costs CPU the job
// needs; here no frame is drawn until the result is ready. (Headless, the UI and
// the engine also share OSMesa's one llvmpipe rasterizer, which the window no
// longer does: glx_engine_context.h.) The window's figure is
// bench/window_latency.sh, under Xvfb, from the X input event to the screen.
//   build/bench/pipelens_gui_benchmarks [--benchmark_filter=…]
#include <benchmark/benchmark.h>
#include <malloc.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <memory>
#include <thread>

#include "data_paths.h"
#include "gl/gl_engine.h"
#include "gui/export.h"
#include "gui/headless_ui.h"
#include "gui/line_record.h"
#include "shader/interpreter.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "study/study.h"
#include "lesson/lesson.h"

using namespace pl;
using namespace pl::gui;

namespace {

std::unique_ptr<HeadlessUi> openLesson(const std::string& id, GuiStart start = {}) {
    auto lesson = loadLesson(id, lessonDir());
    if (!lesson) return nullptr;
    Scene scene = lesson->scene;
    RenderSettings settings = lesson->settings;
    if (lesson->pick) start.pickImage = lesson->pick;
    startWithLesson(start, std::make_shared<const Lesson>(std::move(*lesson)));
    auto ui = HeadlessUi::create(1280, 720, std::move(scene), settings, id, std::move(start));
    if (!ui) return nullptr;
    (*ui)->session().setSynchronous(false);
    return std::move(*ui);
}

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// As the window does: a frame for the input (it starts the render and shows the
// last picture marked "updating…"), no frames while the worker renders (the
// window sleeps until the worker wakes it), a frame when the result is ready.
// UI frames from an input until its first result is shown, and with
// `followUps` until the worker is idle too (a stepper's frame trace, the what-ifs).
void framesUntilShown(HeadlessUi& ui, uint64_t generationBefore, int& frames, double& maxFrameMs, bool followUps = true) {
    frames = 0;
    maxFrameMs = 0;
    do {
        maxFrameMs = std::max(maxFrameMs, ui.frame());
        ++frames;
        if (followUps || ui.session().generation() == generationBefore) ui.session().waitForResult();
    } while ((ui.session().generation() == generationBefore || (followUps && ui.session().busy())) && frames < 1000);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

// The last result's engine times (worker thread), for where the time goes.
void reportEngineTimes(benchmark::State& state, HeadlessUi& ui) {
    const Timings& t = ui.session().timings();
    state.counters["model_ms"] = t.modelMs;
    state.counters["gl_ms"] = t.glMs;
    state.counters["whatif_ms"] = t.qualifierMs;
    state.counters["ui_frame_avg_ms"] = ui.app().times().averageUiMs + ui.app().times().averageRenderMs;
    // Where a UI frame goes: building it (ImGui, the inspector) and drawing it through OSMesa.
    state.counters["ui_build_avg_ms"] = ui.app().times().averageUiMs;
    state.counters["ui_draw_avg_ms"] = ui.app().times().averageRenderMs;
}

void settle(HeadlessUi& ui) {
    for (int i = 0; i < 3 || ui.session().busy(); ++i) ui.frame();
}

// A light's intensity changes (a drag step): both views and the inspector re-render.
void BM_ParameterChange(benchmark::State& state, const char* lesson, Tab tab) {
    auto ui = openLesson(lesson);
    if (!ui) return state.SkipWithError("could not open the lesson");
    ui->app().showTab(tab);
    settle(*ui);
    if (ui->session().scene().lights.empty()) return state.SkipWithError("the lesson has no light");
    double maxFrame = 0, frames = 0;
    std::vector<double> allMs, viewsMsAll;
    int n = 0;
    for (auto _ : state) {
        const uint64_t before = ui->session().generation();
        auto t0 = Clock::now();
        ui->session().editScene().lights[0].intensity *= (n++ % 2) ? 1.0f / 1.01f : 1.01f;
        int f = 0;
        double m = 0;
        // Both views change with the first result of the new inputs (the frame
        // that takes it draws it); GL's probe for the inspector's GL rows and a
        // stepper's frame trace may follow: `all_ms` waits for those too.
        framesUntilShown(*ui, before, f, m, false);
        const double viewsMs = msSince(t0);
        int g = 0;
        double mAll = 0;
        framesUntilShown(*ui, before, g, mAll);
        allMs.push_back(msSince(t0));
        viewsMsAll.push_back(viewsMs);
        state.SetIterationTime(viewsMs / 1000.0);
        maxFrame = std::max({maxFrame, m, mAll});
        frames += f;
    }
    std::sort(allMs.begin(), allMs.end());
    state.counters["all_ms_median"] = allMs.empty() ? 0.0 : allMs[allMs.size() / 2];
    state.counters["views_ms_median"] = median(viewsMsAll);  // the target is a median (issue 13)
    state.counters["ui_frame_max_ms"] = maxFrame;
    state.counters["frames"] = frames / double(state.iterations());
    reportEngineTimes(state, *ui);
}

// The first switch of uv to noperspective in lesson 09 (a new GL program variant),
// after the window has been open for `idleSeconds` (0: at once).
void BM_QualifierSwitch(benchmark::State& state, int idleSeconds) {
    for (auto _ : state) {
        state.PauseTiming();
        auto ui = openLesson("09-perspective-correct");
        if (!ui) return state.SkipWithError("could not open the lesson");
        settle(*ui);
        std::this_thread::sleep_for(std::chrono::seconds(idleSeconds));
        const uint64_t before = ui->session().generation();
        state.ResumeTiming();
        auto t0 = Clock::now();
        ui->session().editSettings().qualifiers[size_t(Varying::Uv)] = Qualifier::NoPerspective;
        int f = 0;
        double m = 0;
        framesUntilShown(*ui, before, f, m);
        state.SetIterationTime(msSince(t0) / 1000.0);
        state.counters["gl_ms"] = ui->session().timings().glMs;
    }
}

// A new pick (a click in the GL view): the inspector shows the new pixel's
// fragments. Timed from the click's frame to the end of the first frame whose
// inspector is the new pick's (rows_ms_median; one frame when the pick's job ends
// within the frame's bounded wait).
void BM_NewPick(benchmark::State& state, const char* lesson, bool stepping) {
    auto ui = openLesson(lesson);
    if (!ui) return state.SkipWithError("could not open the lesson");
    ui->app().showTab(Tab::Fragment);
    settle(*ui);
    // Stepping keeps a whole-frame trace, which a new pick renders again; not
    // stepping, the pick's records come from a pixel-only run.
    if (ui->app().selection().stepping != stepping) {
        ui->frame([](ImGuiIO& io) { io.AddInputCharacter('s'); });
        settle(*ui);
    }
    double maxFrame = 0, frames = 0, withGl = 0;
    std::vector<double> rowsMs;
    int n = 0;
    for (auto _ : state) {
        // A click in the GL view, as in the window: the frame that sees it picks
        // the pixel under the mouse (the layout of 1280x720 at scale 1, as
        // bench/window_latency.sh clicks), and the pick's job starts from there.
        const ImVec2 at(150.0f + float(n % 2) * 4.0f, 200.0f + float(n % 3) * 4.0f);
        ++n;
        ui->frame([&](ImGuiIO& io) { io.MousePos = at; });  // hovered first, as a real pointer is
        auto t0 = Clock::now();
        double m = ui->frame([&](ImGuiIO& io) {
            io.MousePos = at;
            io.MouseDown[0] = true;
        });
        int f = 1;
        if (!ui->app().selection().pick) return state.SkipWithError("the click picked nothing");
        const Pick p = *ui->app().selection().pick;
        double modelRows = -1;
        for (;;) {
            // The inspector drawn by the last frame (inspectedPick: before inspectorView() builds anew).
            if (modelRows < 0 && ui->app().inspectedPick() == p && ui->app().inspectorView().havePixel)
                modelRows = msSince(t0);
            if ((modelRows >= 0 && ui->app().inspectorView().haveGl && !ui->session().busy()) || f >= 1000) break;
            ui->session().waitForResult();
            m = std::max(m, ui->frame([&](ImGuiIO& io) {
                io.MousePos = at;
                io.MouseDown[0] = false;
            }));
            ++f;
        }
        // The manual time: the model's rows (the inspector filled); the counter: with GL's rows too.
        state.SetIterationTime(modelRows / 1000.0);
        rowsMs.push_back(modelRows);
        withGl += msSince(t0);
        maxFrame = std::max(maxFrame, m);
        frames += f;
    }
    state.counters["with_gl_rows_ms"] = withGl / double(state.iterations());
    state.counters["rows_ms_median"] = median(rowsMs);
    state.counters["ui_frame_max_ms"] = maxFrame;
    state.counters["frames"] = frames / double(state.iterations());
    reportEngineTimes(state, *ui);
}

// An edit in the Shader tab (issue 14, item 5): the starter's fragment shader
// with a new constant each time (a real compile on both engines: no cache hit),
// from the keystroke to the first frame showing both views drawn with it — the
// ~150 ms debounce, both compiles and both renders included, the window waking
// when the debounce is due as gui_window.cpp does.
void BM_ShaderEdit(benchmark::State& state, const char* lesson) {
    auto ui = openLesson(lesson);
    if (!ui) return state.SkipWithError("could not open the lesson");
    ui->app().showTab(Tab::Shader);
    settle(*ui);
    ShaderEditor& editor = ui->app().shaderEditor();
    const std::string base = editor.fragmentText;
    const std::string line = "fragColor = vec4(radiance, 1.0);";
    if (base.find(line) == std::string::npos) return state.SkipWithError("not the starter's fragment shader");
    double maxFrame = 0, frames = 0, compile = 0, debounce = 0, glFirst = 0;
    int n = 0;
    for (auto _ : state) {
        std::string text = base;
        text.replace(text.find(line), line.size(),
                     "fragColor = vec4(radiance * " + std::to_string(0.5 + 0.001 * (n++ % 400)) + ", 1.0);");
        const uint64_t before = ui->session().generation();
        auto t0 = Clock::now();
        editor.fragmentText = text;
        editor.edited(t0);
        int f = 0;
        double m = 0, sent = -1, glShown = -1;
        do {
            m = std::max(m, ui->frame());
            ++f;
            if (sent < 0 && !editor.pending()) sent = msSince(t0);
            // The GL view comes first (its job compiles both), the model's frame follows.
            if (glShown < 0 && ui->session().generation() != before &&
                ui->session().shaderStatus().serial == ui->session().shaderPairSerial())
                glShown = msSince(t0);
            if (editor.pending()) std::this_thread::sleep_for(std::chrono::duration<double>(editor.secondsUntilDue(Clock::now())));
            else ui->session().waitForResult();
        } while ((editor.pending() || ui->session().generation() == before || ui->session().busy() ||
                  ui->session().shaderStatus().serial != ui->session().shaderPairSerial()) && f < 1000);
        if (!ui->session().drawsUserPair() || !ui->session().shaderStatus().glError.empty())
            return state.SkipWithError("the edit did not compile");
        state.SetIterationTime(msSince(t0) / 1000.0);
        maxFrame = std::max(maxFrame, m);
        frames += f;
        compile += ui->session().timings().shaderCompileMs;
        debounce += sent;
        glFirst += glShown;
    }
    state.counters["gl_view_ms"] = glFirst / double(state.iterations());
    state.counters["debounce_ms"] = debounce / double(state.iterations());
    state.counters["compile_both_ms"] = compile / double(state.iterations());
    state.counters["ui_frame_max_ms"] = maxFrame;
    state.counters["frames"] = frames / double(state.iterations());
    reportEngineTimes(state, *ui);
}

// One step of the stepper (→): the partial frame and the overlay change in that frame.
void BM_Step(benchmark::State& state, const char* lesson) {
    GuiStart start;
    start.stage = PipelineStage::Fragment;
    auto ui = openLesson(lesson, start);
    if (!ui) return state.SkipWithError("could not open the lesson");
    settle(*ui);
    for (auto _ : state) {
        auto t0 = Clock::now();
        ui->frame([](ImGuiIO& io) {
            io.MousePos = ImVec2(-1e9f, -1e9f);
            io.KeysDown[262] = true;  // GLFW_KEY_RIGHT
        });
        ui->frame([](ImGuiIO& io) { io.KeysDown[262] = false; });
        state.SetIterationTime(msSince(t0) / 2000.0);  // per frame: the step shows in the first
    }
}

// The GL engine alone on a lesson's scene: untraced, and with the pick's probe
// (what the front end asks for), for where a parameter change's time goes.
void BM_GlRender(benchmark::State& state, const char* lessonId, bool probe) {
    auto lesson = loadLesson(lessonId, lessonDir());
    auto gl = GlEngine::createHeadless(shaderDir());
    if (!lesson || !gl) return state.SkipWithError("no lesson or no GL engine");
    const auto [px, py] = lesson->pick.value_or(std::pair{320, 240});
    const TraceRequest request = probe ? TraceRequest::pixel(px, lesson->settings.height - 1 - py) : TraceRequest::off();
    (*gl)->render(lesson->scene, lesson->settings, request);  // compile and warm up
    for (auto _ : state) {
        auto r = (*gl)->render(lesson->scene, lesson->settings, request);
        benchmark::DoNotOptimize(r);
    }
}

// The first render after a qualifier switch (a new program variant) against the
// second: what compiling ahead saves.
void BM_GlVariantSwitch(benchmark::State& state, bool warmed) {
    auto lesson = loadLesson("09-perspective-correct", lessonDir());
    if (!lesson) return state.SkipWithError("no lesson");
    const auto [px, py] = lesson->pick.value_or(std::pair{320, 240});
    const TraceRequest request = TraceRequest::pixel(px, lesson->settings.height - 1 - py);
    RenderSettings switched = lesson->settings;
    switched.qualifiers[size_t(Varying::Uv)] = Qualifier::NoPerspective;
    for (auto _ : state) {
        state.PauseTiming();
        auto gl = GlEngine::createHeadless(shaderDir());
        if (!gl) return state.SkipWithError("no GL engine");
        (*gl)->render(lesson->scene, lesson->settings, request);
        if (warmed) (*gl)->render(lesson->scene, switched, request);
        state.ResumeTiming();
        auto r = (*gl)->render(lesson->scene, switched, request);
        benchmark::DoNotOptimize(r);
        state.PauseTiming();
        gl->reset();
        state.ResumeTiming();
    }
}

// The recording paths on the sphere re-tessellated (1000 segments: ~1M
// triangles; 316: ~100k) at 1280x720, against an untraced frame (issue 13): a
// one-pixel run (renderModelPixel, the what-ifs; target <= 0.1x), the frame's
// Pixel trace (<= 1.05x) and a whole-frame trace (<= 3x, <= 64 bytes per
// fragment). One warm-up render of each first (the first frame at 1M pays for
// fresh pages and the workers' start); then every iteration renders the four in
// turn, so the ratios are medians from one run at one load. The benchmark's own
// time is the untraced frame's.
void BM_ModelRecording(benchmark::State& state, int segments) {
    // Freed frame buffers kept, as main.cpp sets malloc for the program itself
    // (otherwise every render here pays fresh-page faults the program does not).
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    auto sphere = loadScene("sphere");
    if (!sphere) return state.SkipWithError("no sphere scene");
    const Scene scene = study::withSphereSegments(*sphere, segments);
    // The traces' records are made on demand from the scene, shared as the GUI's jobs share their snapshot.
    const auto shared = std::make_shared<const Scene>(scene);
    RenderSettings s;
    s.width = 1280;
    s.height = 720;
    const int x = 640, y = 360;
    double bytesPerFragment = 0.0;
    auto run = [&](int mode) {
        auto r = mode == 0   ? renderModel(scene, s, TraceRequest::off())
                 : mode == 1 ? renderModelPixel(scene, s, x, y)
                 : mode == 2 ? renderModel(shared, s, TraceRequest::pixel(x, y))  // vertex records on demand
                             : renderModel(shared, s, TraceRequest::frame(x, y));
        if (r && mode == 3 && !r->trace.frameFragments.empty())
            bytesPerFragment = double(r->trace.recordBytes()) / double(r->trace.frameFragments.size());
        benchmark::DoNotOptimize(r);
    };
    std::array<std::vector<double>, 4> ms;
    for (int mode = 0; mode < 4; ++mode) run(mode);
    for (auto _ : state) {
        for (int mode = 0; mode < 4; ++mode) {
            const auto t0 = Clock::now();
            run(mode);
            ms[size_t(mode)].push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
        }
        state.SetIterationTime(ms[0].back() / 1000.0);
    }
    std::array<double, 4> median{};
    for (int mode = 0; mode < 4; ++mode) {
        std::vector<double> v = ms[size_t(mode)];
        std::sort(v.begin(), v.end());
        median[size_t(mode)] = v.empty() ? 0.0 : v[v.size() / 2];
    }
    state.counters["triangles"] = double(scene.triangleCount());
    state.counters["off_ms"] = median[0];
    state.counters["pixel_only_ms"] = median[1];
    state.counters["pixel_only_over_off"] = median[1] / median[0];
    state.counters["pixel_trace_over_off"] = median[2] / median[0];
    state.counters["frame_trace_over_off"] = median[3] / median[0];
    state.counters["frame_bytes_per_fragment"] = bytesPerFragment;
}

// Views that read many records of a model frame trace, whose records are made
// on demand (Trace::recordSource reruns stage 1 for a vertex, stages 1-4 for a
// primitive): Export > frame trace JSON (every vertex, primitive and fragment:
// frameTraceJson, then the text written) and the scene view's vertex overlay
// while stepping (drawStepOverlay: up to 4,000 vertex records a UI frame), on
// the sphere at 1280x720, against the untraced frame in the same run.
// records_ms: every vertex(i) and primitive(i) alone, as the export reads them;
// json_ms + text_ms: the export as it was (the whole nlohmann tree, then its
// text); streamed_ms: writeFrameTraceJson, the same text record by record.
void BM_ManyRecords(benchmark::State& state, int segments) {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    auto sphere = loadScene("sphere");
    if (!sphere) return state.SkipWithError("no sphere scene");
    const auto shared = std::make_shared<const Scene>(study::withSphereSegments(*sphere, segments));
    RenderSettings s;
    s.width = 1280;
    s.height = 720;
    auto traced = renderModel(shared, s, TraceRequest::frame(640, 360));
    if (!traced) return state.SkipWithError("no frame trace");
    const Trace& trace = traced->trace;
    std::array<std::vector<double>, 6> ms;  // off, records, json, text, overlay, streamed
    size_t textBytes = 0;
    for (auto _ : state) {
        auto t0 = Clock::now();
        auto off = renderModel(*shared, s, TraceRequest::off());
        benchmark::DoNotOptimize(off);
        ms[0].push_back(msSince(t0));

        t0 = Clock::now();
        uint64_t sum = 0;
        for (size_t i = 0; i < trace.vertexCount(); ++i) sum += trace.vertex(i).index;
        for (size_t i = 0; i < trace.primitiveCount(); ++i) sum += trace.primitive(i).fragmentCount;
        benchmark::DoNotOptimize(sum);
        ms[1].push_back(msSince(t0));

        t0 = Clock::now();
        nlohmann::json j = frameTraceJson(trace);
        ms[2].push_back(msSince(t0));
        t0 = Clock::now();
        const std::string text = j.dump(2);
        textBytes = text.size();
        ms[3].push_back(msSince(t0));
        // What File > export frame trace writes now: the same text, record by record.
        t0 = Clock::now();
        if (!writeFrameTraceJson("/dev/null", trace)) return state.SkipWithError("could not write /dev/null");
        ms[5].push_back(msSince(t0));

        // The overlay at the stepper's last vertex: the 4,001 records it draws.
        t0 = Clock::now();
        const size_t last = trace.vertexCount() - 1, first = last > 4000 ? last - 4000 : 0;
        float x = 0.0f;
        for (size_t i = first; i <= last; ++i) x += trace.vertex(i).posWindow.x;
        benchmark::DoNotOptimize(x);
        ms[4].push_back(msSince(t0));
        state.SetIterationTime((ms[1].back() + ms[2].back() + ms[3].back()) / 1000.0);
    }
    std::array<double, 6> median{};
    for (size_t k = 0; k < ms.size(); ++k) {
        std::vector<double> v = ms[k];
        std::sort(v.begin(), v.end());
        median[k] = v.empty() ? 0.0 : v[v.size() / 2];
    }
    state.counters["triangles"] = double(shared->triangleCount());
    state.counters["vertices"] = double(trace.vertexCount());
    state.counters["fragments"] = double(trace.frameFragments.size());
    state.counters["off_ms"] = median[0];
    state.counters["records_ms"] = median[1];
    state.counters["records_over_off"] = median[1] / median[0];
    state.counters["json_ms"] = median[2];
    state.counters["text_ms"] = median[3];
    state.counters["export_over_off"] = (median[2] + median[3]) / median[0];
    state.counters["text_MB"] = double(textBytes) / 1e6;
    state.counters["streamed_ms"] = median[5];
    state.counters["streamed_over_off"] = median[5] / median[0];
    state.counters["overlay_ms"] = median[4];
    state.counters["overlay_over_off"] = median[4] / median[0];
}

// The Line by line tab's record (issue 14 item 2) at lesson 05's pick, 1280x720,
// the lit pair compiled once: recordLineAt (only the pick's tile drawn, every
// fragment there and its triangle's vertices recorded) against the same pair
// drawing the whole frame with the pick recorded, and the twin's untraced frame.
void BM_LineRecord(benchmark::State& state, int mode) {
    auto lesson = loadLesson("05-point-lights", lessonDir());
    if (!lesson || !lesson->pick) return state.SkipWithError("could not open lesson 05");
    RenderSettings s = lesson->settings;
    s.width = 1280;
    s.height = 720;
    const int x = lesson->pick->first * s.width / lesson->settings.width;
    const int y = s.height - 1 - lesson->pick->second * s.height / lesson->settings.height;
    LineShaderCache cache;
    if (!recordLineAt(lesson->scene, s, x, y, std::nullopt, cache).error.empty()) return state.SkipWithError("no record");
    for (auto _ : state) {
        if (mode == 0) {
            benchmark::DoNotOptimize(recordLineAt(lesson->scene, s, x, y, std::nullopt, cache));
        } else if (mode == 1) {
            std::vector<RecordedFragment> picked;
            benchmark::DoNotOptimize(drawSceneWithInterpreter(lesson->scene, s, *cache.shaders, x, y, &picked));
        } else {
            benchmark::DoNotOptimize(renderModel(lesson->scene, s, TraceRequest::off()));
        }
    }
}

}  // namespace

BENCHMARK_CAPTURE(BM_LineRecord, lesson05_line_record_tile, 0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LineRecord, lesson05_interpreter_frame_with_pick, 1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_LineRecord, lesson05_twin_frame_off, 2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_ModelRecording, sphere1m, 1000)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK_CAPTURE(BM_ModelRecording, sphere100k, 316)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(9);
BENCHMARK_CAPTURE(BM_ManyRecords, sphere1m, 1000)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ManyRecords, sphere100k, 316)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_GlVariantSwitch, first, false)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_GlVariantSwitch, second, true)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_GlRender, lesson05_off, "05-point-lights", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GlRender, lesson05_pixel, "05-point-lights", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ParameterChange, lesson05_fragment_tab, "05-point-lights", Tab::Fragment)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK_CAPTURE(BM_ParameterChange, lesson09_interpolation_tab, "09-perspective-correct", Tab::Interpolation)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK_CAPTURE(BM_ParameterChange, lesson10_fragment_tab, "10-per-vertex-shading", Tab::Fragment)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK_CAPTURE(BM_QualifierSwitch, at_once, 0)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_QualifierSwitch, after_10s_open, 10)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK_CAPTURE(BM_NewPick, lesson05_stepping, "05-point-lights", true)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK_CAPTURE(BM_NewPick, lesson05_not_stepping, "05-point-lights", false)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK_CAPTURE(BM_NewPick, lesson09_not_stepping, "09-perspective-correct", false)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);
BENCHMARK_CAPTURE(BM_Step, lesson05, "05-point-lights")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(20);

BENCHMARK_CAPTURE(BM_ShaderEdit, lesson05, "05-point-lights")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);
BENCHMARK_CAPTURE(BM_ShaderEdit, lesson09, "09-perspective-correct")->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);

BENCHMARK_MAIN();
