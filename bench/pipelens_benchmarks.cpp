// Frame-time benchmarks (Google Benchmark): the model engine's whole frame on the
// built-in scenes at two sizes with each kind of recording, the same frame
// through drawWithShaders with the lit shaders' twin (shaders/…), and the GL
// engine (llvmpipe) on the same frames; interpreter/…: the same frame with
// shaders/lit.vert + lit.frag run by the GLSL interpreter through
// drawWithShaders (issue 11: target ≤ 3× the twin's model/…/off). Names read  engine/scene/WxH/recording, e.g.
//   build/bench/pipelens_benchmarks --benchmark_filter='model/sphere/1280x720'
//   build/bench/pipelens_benchmarks --benchmark_filter='/640x480/off$'   (model and GL side by side)
// Times are wall clock (UseRealTime): the model renders on a pool of threads, so
// the calling thread's CPU time would hide most of the work. items_per_second is
// pixels per second. `pipelens bench --perf` is the one-shot table of the same
// comparison; this is the tool for before/after a change, with repetitions and
// statistics (--benchmark_repetitions=N).
#include <malloc.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "data_paths.h"
#include "gl/gl_engine.h"
#include "lesson/lesson.h"
#include "model/lit_shaders.h"
#include "model/model_engine.h"
#include "model/scene_shaders.h"
#include "shader/lit_program.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_loader.h"
#include "study/study.h"

namespace {

using namespace pl;

struct Size {
    int width, height;
};
constexpr Size kSizes[] = {{640, 480}, {1280, 720}, {1920, 1080}};
const char* const kScenes[] = {"sphere", "checker-plane", "sphere-10k", "textured-plane", "triangle"};

struct Recording {
    const char* name;
    TraceRequest (*request)(int width, int height);
};
// off: one branch per fragment; pixel: the full record of the centre pixel;
// frame: a FragmentSummary for every fragment (and the centre pixel's record).
const Recording kRecordings[] = {
    {"off", [](int, int) { return TraceRequest::off(); }},
    {"pixel", [](int w, int h) { return TraceRequest::pixel(w / 2, h / 2); }},
    {"frame", [](int w, int h) { return TraceRequest::frame(w / 2, h / 2); }},
};

RenderSettings settingsFor(Size s) {
    RenderSettings r;
    r.width = s.width;
    r.height = s.height;
    return r;  // threads 0: one per core, as the app renders
}

void modelFrame(benchmark::State& state, const Scene& scene, Size size, Recording recording) {
    const RenderSettings settings = settingsFor(size);
    const TraceRequest request = recording.request(size.width, size.height);
    for (auto _ : state) {
        auto r = renderModel(scene, settings, request);
        if (!r) {
            state.SkipWithError(r.error().message().c_str());
            break;
        }
        benchmark::DoNotOptimize(r->frame.rgba8.data());
    }
    state.SetItemsProcessed(state.iterations() * int64_t(size.width) * size.height);
}

// The same frame through drawWithShaders with the lit shaders' C++ twin as its
// ShaderExecutor (model_shader_draw_test: the same bits): what the generic
// path costs against the engine's own, recording off.
void shaderDrawFrame(benchmark::State& state, const Scene& scene, Size size) {
    const RenderSettings settings = settingsFor(size);
    for (auto _ : state) {
        Frame frame = drawSceneWithLitShaders(scene, settings);
        benchmark::DoNotOptimize(frame.rgba8.data());
    }
    state.SetItemsProcessed(state.iterations() * int64_t(size.width) * size.height);
}

// The lit shaders on the GLSL interpreter (compiled once, outside the loop).
// threads 1: the frame to compare under load (interpreter-1thread/ against
// model-1thread/: CPU time of the one thread that does all the work).
void interpreterFrame(benchmark::State& state, const Scene& scene, Size size, int threads = 0) {
    RenderSettings settings = settingsFor(size);
    settings.threads = threads;
    auto lit = shader::makeLitInterpreter(shaderDir(), settings);
    if (!lit) {
        state.SkipWithError(lit.error().message().c_str());
        return;
    }
    for (auto _ : state) {
        auto frame = drawSceneWithInterpreter(scene, settings, **lit);
        if (!frame) {
            state.SkipWithError(frame.error().message().c_str());
            break;
        }
        benchmark::DoNotOptimize(frame->rgba8.data());
    }
    state.SetItemsProcessed(state.iterations() * int64_t(size.width) * size.height);
}

void glFrame(benchmark::State& state, GlEngine* gl, const Scene& scene, Size size) {
    const RenderSettings settings = settingsFor(size);
    for (auto _ : state) {
        auto r = gl->render(scene, settings, TraceRequest::off());  // draw + read back
        if (!r) {
            state.SkipWithError(r.error().message().c_str());
            break;
        }
        benchmark::DoNotOptimize(r->frame.rgba8.data());
    }
    state.SetItemsProcessed(state.iterations() * int64_t(size.width) * size.height);
}

std::string sizeName(Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

// The model on one thread (settings.threads = 1): the frame to profile
// (perf record … --benchmark_filter=model-1thread/sphere-1m), per-stage times
// without the pool's scheduling in them.
void modelFrameOneThread(benchmark::State& state, const Scene& scene, Size size) {
    RenderSettings settings = settingsFor(size);
    settings.threads = 1;
    for (auto _ : state) {
        auto r = renderModel(scene, settings, TraceRequest::off());
        if (!r) {
            state.SkipWithError(r.error().message().c_str());
            break;
        }
        benchmark::DoNotOptimize(r->frame.rgba8.data());
    }
    state.SetItemsProcessed(state.iterations() * int64_t(size.width) * size.height);
}

// llvmpipe's draw alone (issue 16's peer): uploaded once, then draw + glFinish,
// no stencil pass, no read-back — `bench --perf`'s "draw ms".
void glDrawFrame(benchmark::State& state, GlEngine* gl, const Scene& scene, Size size) {
    auto prepared = gl->prepareDraw(scene, settingsFor(size));
    if (!prepared) {
        state.SkipWithError(prepared.error().message().c_str());
        return;
    }
    for (auto _ : state)
        if (!(*prepared)->draw()) {
            state.SkipWithError("draw failed");
            break;
        }
    state.SetItemsProcessed(state.iterations() * int64_t(size.width) * size.height);
}

// Issue 16's frames with a scene's or lesson's own settings (size replaced):
// the model (all threads, recording off), llvmpipe's draw alone, and the model
// on one thread (the frame to profile: callgrind/perf with
// --benchmark_filter='model-1thread/14-flat-noperspective/1920x1080').
void modelFrameWith(benchmark::State& state, const Scene& scene, RenderSettings settings) {
    for (auto _ : state) {
        auto r = renderModel(scene, settings, TraceRequest::off());
        if (!r) {
            state.SkipWithError(r.error().message().c_str());
            break;
        }
        benchmark::DoNotOptimize(r->frame.rgba8.data());
    }
    state.SetItemsProcessed(state.iterations() * int64_t(settings.width) * settings.height);
}

void glDrawFrameWith(benchmark::State& state, GlEngine* gl, const Scene& scene, const RenderSettings& settings) {
    auto prepared = gl->prepareDraw(scene, settings);
    if (!prepared) {
        state.SkipWithError(prepared.error().message().c_str());
        return;
    }
    for (auto _ : state)
        if (!(*prepared)->draw()) {
            state.SkipWithError("draw failed");
            break;
        }
    state.SetItemsProcessed(state.iterations() * int64_t(settings.width) * settings.height);
}

// Every built-in scene and lesson `bench --perf` times, at 1280×720 and 1920×1080.
void registerIssue16Frames(GlEngine* gl) {
    std::vector<std::pair<std::string, std::pair<Scene, RenderSettings>>> frames;
    for (const BuiltinSceneInfo& info : builtinScenes())
        if (auto scene = loadScene(info.id)) frames.push_back({info.id, {std::move(*scene), RenderSettings{}}});
    for (const LessonInfo& info : listLessons(lessonDir()))
        if (auto lesson = loadLesson(info.id, lessonDir()))
            frames.push_back({info.id, {std::move(lesson->scene), lesson->settings}});
    for (const auto& [id, frame] : frames) {
        const bool registered = std::find(std::begin(kScenes), std::end(kScenes), id) != std::end(kScenes);
        for (Size size : {Size{1280, 720}, Size{1920, 1080}}) {
            RenderSettings settings = frame.second;
            settings.width = size.width;
            settings.height = size.height;
            settings.threads = 0;
            const Scene& scene = frame.first;
            const std::string at = "/" + id + "/" + sizeName(size) + "/off";
            if (!registered)
                benchmark::RegisterBenchmark(("model" + at).c_str(),
                                             [scene, settings](benchmark::State& st) { modelFrameWith(st, scene, settings); })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            if (gl)
                benchmark::RegisterBenchmark(("gl-draw" + at).c_str(), [gl, scene, settings](benchmark::State& st) {
                    glDrawFrameWith(st, gl, scene, settings);
                })->Unit(benchmark::kMillisecond)->UseRealTime();
            RenderSettings one = settings;
            one.threads = 1;
            if (!registered || size.width != 1280)
                benchmark::RegisterBenchmark(("model-1thread" + at).c_str(),
                                             [scene, one](benchmark::State& st) { modelFrameWith(st, scene, one); })
                    ->Unit(benchmark::kMillisecond);
        }
    }
}

// Issue 16 on real glTF files: every ../shared/gltf-real/<Name>/<Name>.gltf found
// at run time (none when the folder is absent), with the settings `bench` gives a
// .gltf (defaultSettingsFor: sRGB output on), as model/gltf-<Name>/WxH/off,
// gl-draw/… and model-1thread/… (the frame to profile).
void registerGltfRealFrames(GlEngine* gl) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::path(PIPELENS_SHARED_DIR) / "gltf-real";
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) return;
    std::vector<fs::path> files;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec)) {
        const fs::path file = e.path() / (e.path().filename().string() + ".gltf");
        if (fs::is_regular_file(file, ec)) files.push_back(file);
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
        auto scene = loadGltf(file.string());
        if (!scene) continue;  // `bench` reports a file that does not load; here it is left out
        const std::string name = "gltf-" + file.stem().string();
        for (Size size : {Size{1280, 720}, Size{1920, 1080}}) {
            RenderSettings settings = defaultSettingsFor(file.string());
            settings.width = size.width;
            settings.height = size.height;
            settings.threads = 0;
            const std::string at = "/" + name + "/" + sizeName(size) + "/off";
            const Scene& s = *scene;
            benchmark::RegisterBenchmark(("model" + at).c_str(),
                                         [s, settings](benchmark::State& st) { modelFrameWith(st, s, settings); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
            if (gl)
                benchmark::RegisterBenchmark(("gl-draw" + at).c_str(), [gl, s, settings](benchmark::State& st) {
                    glDrawFrameWith(st, gl, s, settings);
                })->Unit(benchmark::kMillisecond)->UseRealTime();
            RenderSettings one = settings;
            one.threads = 1;
            benchmark::RegisterBenchmark(("model-1thread" + at).c_str(),
                                         [s, one](benchmark::State& st) { modelFrameWith(st, s, one); })
                ->Unit(benchmark::kMillisecond);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    // As app/main.cpp: keep freed frame buffers in the heap, or every frame pays
    // fresh-page faults and the time depends on what ran before.
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

    // One GL engine for the whole run, destroyed at the end of main: tearing an
    // OSMesa context down during static destruction crashes inside Mesa.
    std::unique_ptr<GlEngine> gl;
    if (auto made = GlEngine::createHeadless(shaderDir())) gl = std::move(*made);
    else std::fprintf(stderr, "no GL engine (%s): GL benchmarks left out\n", made.error().message().c_str());

    for (const char* id : kScenes) {
        auto loaded = loadScene(id);
        if (!loaded) {
            std::fprintf(stderr, "%s: %s\n", id, loaded.error().message().c_str());
            return 1;
        }
        // Registered benchmarks keep a copy of the scene (the lambda owns it).
        const Scene scene = std::move(*loaded);
        for (Size size : kSizes) {
            for (const Recording& rec : kRecordings)
                benchmark::RegisterBenchmark(("model/" + std::string(id) + "/" + sizeName(size) + "/" + rec.name).c_str(),
                                             [scene, size, rec](benchmark::State& st) { modelFrame(st, scene, size, rec); })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            benchmark::RegisterBenchmark(("shaders/" + std::string(id) + "/" + sizeName(size) + "/off").c_str(),
                                         [scene, size](benchmark::State& st) { shaderDrawFrame(st, scene, size); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
            benchmark::RegisterBenchmark(("interpreter/" + std::string(id) + "/" + sizeName(size) + "/off").c_str(),
                                         [scene, size](benchmark::State& st) { interpreterFrame(st, scene, size); })
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime();
            if (gl)
                benchmark::RegisterBenchmark(("gl/" + std::string(id) + "/" + sizeName(size) + "/off").c_str(),
                                             [g = gl.get(), scene, size](benchmark::State& st) { glFrame(st, g, scene, size); })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
        }
        // Issue 11's ratio on one thread each: its CPU time holds up on a loaded machine.
        const Size hd{1280, 720};
        for (const char* engine : {"model-1thread/", "interpreter-1thread/"})
            benchmark::RegisterBenchmark((engine + std::string(id) + "/" + sizeName(hd) + "/off").c_str(),
                                         [scene, hd, engine](benchmark::State& st) {
                                             if (engine[0] == 'm') modelFrameOneThread(st, scene, hd);
                                             else interpreterFrame(st, scene, hd, 1);
                                         })
                ->Unit(benchmark::kMillisecond);
    }
    // The triangle-count end of `bench --perf --scaling`: the sphere scene
    // re-tessellated to about 100k and 1M triangles, recording off, 1280×720 and
    // 1920×1080; gl-draw/: llvmpipe's draw alone, the peer issue 16 is judged by.
    if (auto sphere = loadScene("sphere")) {
        for (auto [name, segments] : {std::pair<const char*, int>{"sphere-100k", 316}, {"sphere-1m", 1000}}) {
            const Scene scene = study::withSphereSegments(*sphere, segments);
            for (Size size : {Size{1280, 720}, Size{1920, 1080}}) {
                const std::string at = "/" + sizeName(size) + "/off";
                benchmark::RegisterBenchmark(("model/" + std::string(name) + at).c_str(),
                                             [scene, size](benchmark::State& st) { modelFrame(st, scene, size, kRecordings[0]); })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
                benchmark::RegisterBenchmark(("shaders/" + std::string(name) + at).c_str(),
                                             [scene, size](benchmark::State& st) { shaderDrawFrame(st, scene, size); })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
                if (gl)
                    benchmark::RegisterBenchmark(("gl/" + std::string(name) + at).c_str(),
                                                 [g = gl.get(), scene, size](benchmark::State& st) { glFrame(st, g, scene, size); })
                        ->Unit(benchmark::kMillisecond)
                        ->UseRealTime();
                if (gl)
                    benchmark::RegisterBenchmark(("gl-draw/" + std::string(name) + at).c_str(),
                                                 [g = gl.get(), scene, size](benchmark::State& st) { glDrawFrame(st, g, scene, size); })
                        ->Unit(benchmark::kMillisecond)
                        ->UseRealTime();
                benchmark::RegisterBenchmark(("model-1thread/" + std::string(name) + at).c_str(),
                                             [scene, size](benchmark::State& st) { modelFrameOneThread(st, scene, size); })
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime();
            }
        }
    }
    registerIssue16Frames(gl.get());
    registerGltfRealFrames(gl.get());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    gl.reset();
    return 0;
}
