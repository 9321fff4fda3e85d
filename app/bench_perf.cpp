// pipelens bench --perf (issues 6, 16): the model engine's frame time against two
// GL peers (llvmpipe), in one process, as ratios: the GL engine as the project uses
// it (upload, draw with the stencil count, three read-backs) and llvmpipe's draw
// alone (GlEngine::prepareDraw: buffers uploaded beforehand, draw + glFinish);
// recording off, one pixel, whole frame.
// With --scaling: how both engines' frame times grow with the triangle count
// (the sphere re-tessellated, 1k … 1M triangles) and with the pixel count
// (320×240 … 1920×1080), as a table, a CSV and two charts (study/chart.h).
#include "bench.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <functional>
#include <iostream>
#include <memory>
#include <thread>
#include <vector>

#include "cli_scenes.h"
#include "data_paths.h"
#include "gl/gl_engine.h"
#include "lesson/lesson.h"
#include "model/model_engine.h"
#include "model/parallel.h"
#include "scene/builtin_scenes.h"
#include "study/chart.h"
#include "study/study.h"
#include "trace/trace.h"
#include "util/write_file.h"

namespace pl::cli {

namespace {

struct Timing {
    double median = 0, min = 0, max = 0;  // milliseconds
};

Timing summarize(std::vector<double> ms) {
    std::sort(ms.begin(), ms.end());
    return {ms[ms.size() / 2], ms.front(), ms.back()};
}

// A sample is the time per frame over a batch of back-to-back frames, after
// llvmpipe's worker threads (which keep spinning for a while after a frame and on
// two cores would be timed as part of whatever runs next) have settled, and
// after as many untimed frames of the same variant.
// One frame a sample read a few-millisecond scene's m/draw anywhere in ±30% from
// run to run on a quiet machine (the frame right after the 40 ms pause pays for
// cold caches and sleeping threads, and a single 5 ms reading is at the mercy of
// one scheduler tick); a batch of at least kSampleMs holds it within a few percent.
// The untimed frames: whichever engine ran first after the other paid for the
// switch over its next few frames (TextureCoordinateTest at 1280×720, medians of
// five: the model 7.30 ms right after llvmpipe's draw against 5.64 after its own
// frames; llvmpipe's draw 7.42 ms right after the model against 6.06 after the GL
// engine), and the rounds' fixed order had the model always right after
// llvmpipe's draw and llvmpipe's draw always right after the GL engine. A quarter
// of a batch untimed still left TwoSidedPlane's model at 2.40 ms after the draw
// against 2.09 after its own frames; a whole batch untimed, both engines read
// faster (TwoSidedPlane at 1280×720: llvmpipe's draw 2.6–2.9 → 2.0–2.1 ms).
constexpr double kSampleMs = 40.0;
constexpr int kMaxFramesPerSample = 64;

template <class Render>
double timeBatch(Render&& render, int frames) {
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    for (int f = 0; f < frames; ++f) render();
    auto start = std::chrono::steady_clock::now();
    for (int f = 0; f < frames; ++f) render();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() / frames;
}

// One untimed warm-up of each variant and one timed frame that sets its batch
// size, then `runs` rounds that time every variant once, in turn: on a shared
// machine whose speed drifts, interleaving keeps the ratios honest. Each round
// starts one variant later than the one before, so no variant is always timed
// first in a round (before this, recording one pixel often came out 10–20%
// faster than recording none, which does less); the order within a round stays
// the same, which timeBatch's untimed frames make harmless.
template <size_t N>
std::array<Timing, N> timeInterleaved(int runs, const std::array<std::function<void()>, N>& variants) {
    std::array<int, N> frames{};
    for (size_t i = 0; i < N; ++i) {
        variants[i]();
        const double once = timeBatch(variants[i], 1);
        frames[i] = std::clamp(int(std::ceil(kSampleMs / std::max(once, 1e-3))), 1, kMaxFramesPerSample);
    }
    std::array<std::vector<double>, N> ms;
    for (int r = 0; r < runs; ++r)
        for (size_t k = 0; k < N; ++k) {
            const size_t i = (size_t(r) + k) % N;
            ms[i].push_back(timeBatch(variants[i], frames[i]));
        }
    std::array<Timing, N> out;
    for (size_t i = 0; i < N; ++i) out[i] = summarize(ms[i]);
    return out;
}

// llvmpipe's draw alone, as one timed variant: prepared once (upload, program),
// then every call is clear + draw + glFinish. Null (message printed) on an error.
std::function<void()> glDrawAlone(GlEngine& gl, const Scene& scene, const RenderSettings& settings, bool& failed,
                                  std::unique_ptr<GlEngine::PreparedDraw>& holder) {
    auto prepared = gl.prepareDraw(scene, settings);
    if (!prepared) {
        std::cerr << "pipelens: " << prepared.error().message() << "\n";
        return nullptr;
    }
    holder = std::move(*prepared);
    GlEngine::PreparedDraw* draw = holder.get();
    return [draw, &failed] { failed |= !draw->draw(); };
}

std::vector<std::string> sceneIds(const Options& o) {
    if (!o.positional.empty() && o.positional[0] != "all") return o.positional;
    std::vector<std::string> ids;
    for (const BuiltinSceneInfo& s : builtinScenes()) ids.push_back(s.id);
    for (const LessonInfo& l : listLessons(lessonDir())) ids.push_back(l.id);
    return ids;
}

// FILE.svg → FILE-<suffix>.svg (same extension: writeChart picks SVG or PNG by it).
std::string withSuffix(const std::string& path, const std::string& suffix) {
    size_t dot = path.find_last_of('.');
    size_t slash = path.find_last_of('/');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + "-" + suffix;
    return path.substr(0, dot) + "-" + suffix + path.substr(dot);
}

// One measured point of a scaling sweep.
struct ScalingPoint {
    std::string sweep;  // "triangles" or "pixels"
    size_t triangles = 0;
    int width = 0, height = 0;
    Timing gl, glDraw, model;   // recording off; glDraw: llvmpipe's draw alone
};

// Segments of the UV sphere for about 1k, 10k, 100k and 1M triangles: makeUvSphere
// makes s × s/2 quads of two triangles, less one triangle of each quad at the two
// poles, so s² − 2s triangles (960, 9 800, 99 224, 998 000).
constexpr int kScalingSegments[] = {32, 100, 316, 1000};
constexpr std::pair<int, int> kScalingSizes[] = {{320, 240}, {640, 480}, {1280, 720}, {1920, 1080}};

int runScaling(const Options& o, GlEngine& gl, bool sizeGiven) {
    // Fewer runs by default than a scene's 7: every point times three peers,
    // llvmpipe's 1M-triangle frames take a good part of a second, and a median
    // of 3 moved ±30% on a shared machine (the model's own 1M frame is ~60 ms
    // since it keeps its buffers between renders, FrameScratch).
    const int runs = o.runs > 0 ? o.runs : 5;
    auto resolved = resolveScene("sphere", o);
    if (!resolved) {
        std::cerr << "pipelens: " << resolved.error().message() << "\n";
        return 1;
    }
    RenderSettings base = resolved->settings;
    if (!sizeGiven) {
        base.width = 1280;
        base.height = 720;
    }
    std::vector<ScalingPoint> points;
    auto measure = [&](const std::string& sweep, const Scene& scene, const RenderSettings& settings) -> bool {
        bool failed = false;
        std::unique_ptr<GlEngine::PreparedDraw> prepared;
        std::function<void()> drawAlone = glDrawAlone(gl, scene, settings, failed, prepared);
        if (!drawAlone) return false;
        std::array<Timing, 3> t = timeInterleaved<3>(
            runs, {[&] { failed |= !gl.render(scene, settings, TraceRequest::off()); }, drawAlone,
                   [&] { failed |= !renderModel(scene, settings, TraceRequest::off()); }});
        if (failed) {
            std::cerr << "pipelens: the sphere at " << scene.triangleCount() << " triangles, " << settings.width << "x"
                      << settings.height << ": a render failed\n";
            return false;
        }
        points.push_back({sweep, scene.triangleCount(), settings.width, settings.height, t[0], t[1], t[2]});
        const ScalingPoint& p = points.back();
        std::printf("%-10s %9zu %5dx%-5d %10.2f %10.2f %10.2f %7.2f %7.2f\n", sweep.c_str(), p.triangles, p.width,
                    p.height, p.gl.median, p.glDraw.median, p.model.median, p.model.median / p.gl.median,
                    p.model.median / p.glDraw.median);
        std::fflush(stdout);
        return true;
    };
    std::printf("%-10s %9s %11s %10s %10s %10s %7s %7s\n", "sweep", "tris", "size", "gl ms", "draw ms", "model ms",
                "m/gl", "m/draw");
    for (int segments : kScalingSegments)
        if (!measure("triangles", study::withSphereSegments(resolved->scene, segments), base)) return 1;
    for (auto [w, h] : kScalingSizes) {
        RenderSettings s = base;
        s.width = w;
        s.height = h;
        if (!measure("pixels", resolved->scene, s)) return 1;
    }
    std::printf("medians of %d interleaved runs after a warm-up (per frame over at least %.0f ms of back-to-back "
                "frames, after as many untimed), recording off; draw = llvmpipe's draw alone "
                "(uploaded, draw + glFinish); triangles at %dx%d, pixels with the sphere scene's %zu triangles\n",
                runs, kSampleMs, base.width, base.height, resolved->scene.triangleCount());

    if (!o.csv.empty()) {
        std::ostringstream f;
        f << "sweep,triangles,width,height,pixels,gl_median_ms,gl_min_ms,gl_max_ms,model_median_ms,model_min_ms,"
             "model_max_ms,model_over_gl,gl_draw_median_ms,gl_draw_min_ms,gl_draw_max_ms,model_over_gl_draw\n";
        for (const ScalingPoint& p : points)
            f << p.sweep << ',' << p.triangles << ',' << p.width << ',' << p.height << ',' << size_t(p.width) * p.height
              << ',' << p.gl.median << ',' << p.gl.min << ',' << p.gl.max << ',' << p.model.median << ','
              << p.model.min << ',' << p.model.max << ',' << p.model.median / p.gl.median << ',' << p.glDraw.median
              << ',' << p.glDraw.min << ',' << p.glDraw.max << ',' << p.model.median / p.glDraw.median << '\n';
        if (Status s = writeWholeFile(o.csv, f.str()); !s) {
            std::cerr << "pipelens: " << s.error->message() << "\n";
            return 1;
        }
        std::printf("wrote %s\n", o.csv.c_str());
    }
    if (!o.chart.empty()) {
        // Log–log: a cost proportional to the triangle (or pixel) count is a line of slope 1.
        for (const char* sweep : {"triangles", "pixels"}) {
            study::Chart chart;
            const bool tris = std::string(sweep) == "triangles";
            chart.title = tris ? "frame time against triangle count (UV sphere, " + std::to_string(base.width) + "x" +
                                     std::to_string(base.height) + ")"
                               : "frame time against pixel count (sphere scene)";
            chart.xLabel = tris ? "triangles" : "pixels";
            chart.yLabel = "frame time, median (ms)";
            const std::pair<const char*, Timing ScalingPoint::*> engines[] = {
                {"model", &ScalingPoint::model},
                {"gl (llvmpipe)", &ScalingPoint::gl},
                {"gl draw alone (llvmpipe)", &ScalingPoint::glDraw}};
            for (auto [engine, timing] : engines) {
                study::ChartSeries series;
                series.name = engine;
                series.joined = true;
                for (const ScalingPoint& p : points) {
                    if (p.sweep != sweep) continue;
                    double x = tris ? double(p.triangles) : double(p.width) * p.height;
                    series.points.push_back({x, (p.*timing).median});
                    series.labels.push_back(tris ? std::to_string(p.triangles)
                                                 : std::to_string(p.width) + "x" + std::to_string(p.height));
                }
                chart.series.push_back(std::move(series));
            }
            chart.notes.push_back("medians of " + std::to_string(runs) + " interleaved runs, recording off, model threads " +
                                  std::to_string(resolveThreadCount(base.threads)));
            // FILE itself holds the triangle sweep; FILE-triangles and FILE-pixels beside it.
            std::vector<std::string> paths{withSuffix(o.chart, sweep)};
            if (tris) paths.insert(paths.begin(), o.chart);
            for (const std::string& path : paths) {
                if (Status s = study::writeChart(chart, path); !s) {
                    std::cerr << "pipelens: " << s.error->message() << "\n";
                    return 1;
                }
                std::printf("wrote %s\n", path.c_str());
            }
        }
    }
    return 0;
}

}  // namespace

int runBenchPerf(const Options& given) {
    Options o = given;
    // The yardstick is 1280×720 unless a size is given.
    bool sizeGiven = false;
    for (const auto& f : o.methodFlags) sizeGiven |= f.first == "--size";
    const int runs = o.runs > 0 ? o.runs : 7;
    auto glMade = GlEngine::createHeadless(shaderDir());
    if (!glMade) {
        std::cerr << "pipelens: " << glMade.error().message() << "\n";
        return 1;
    }
    std::unique_ptr<GlEngine> gl = std::move(*glMade);
    if (o.scaling) {
        if (!o.positional.empty()) {
            std::cerr << "pipelens: bench --perf --scaling measures the UV sphere; it takes no scene (got '"
                      << o.positional[0] << "')\n";
            return 2;
        }
        int code = runScaling(o, *gl, sizeGiven);
        gl.reset();
        return code;
    }

    std::string csv =
        "scene,triangles,width,height,threads,fragments,gl_median_ms,gl_min_ms,gl_max_ms,gl_draw_median_ms,"
        "gl_draw_min_ms,gl_draw_max_ms,model_median_ms,model_min_ms,model_max_ms,model_over_gl,model_over_gl_draw,"
        "pixel_median_ms,pixel_over_off,frame_median_ms,frame_over_off,"
        "frame_bytes_per_fragment\n";
    std::printf("%-26s %7s %9s %9s %9s %7s %7s %9s %7s %9s %7s\n", "scene", "tris", "gl ms", "draw ms", "model ms",
                "m/gl", "m/draw", "pixel ms", "px/off", "frame ms", "fr/off");
    int scenes = 0, offWithin = 0, offWithinDraw = 0, pixelWithin = 0, frameWithin = 0;
    double maxBytes = 0.0;
    for (const std::string& id : sceneIds(o)) {
        auto resolved = resolveScene(id, o);
        if (!resolved) {
            std::cerr << "pipelens: " << resolved.error().message() << "\n";
            return 1;
        }
        RenderSettings settings = resolved->settings;
        if (!sizeGiven) {
            settings.width = 1280;
            settings.height = 720;
        }
        const Scene& scene = resolved->scene;
        // Shared, as the GUI's jobs share their snapshot: a frame trace makes its records from it on demand.
        const auto shared = std::make_shared<const Scene>(scene);
        const int px = settings.width / 2, py = settings.height / 2;
        size_t fragments = 0, recordBytes = 0;
        bool failed = false;
        auto model = [&](TraceRequest request) {
            return [&, request] {
                // A trace is drawn from the shared scene, as the window's jobs draw it
                // (its records made on demand); recording off from the scene itself.
                auto r = request.any() ? renderModel(shared, settings, request) : renderModel(scene, settings, request);
                if (!r) failed = true;
                else if (request.wantsFrame()) {
                    fragments = r->trace.frameFragments.size();
                    recordBytes = r->trace.recordBytes();
                }
            };
        };
        std::unique_ptr<GlEngine::PreparedDraw> prepared;
        std::function<void()> drawAlone = glDrawAlone(*gl, scene, settings, failed, prepared);
        if (!drawAlone) return 1;
        std::array<Timing, 5> t = timeInterleaved<5>(
            runs, {[&] {
                       if (!gl->render(scene, settings, TraceRequest::off())) failed = true;
                   },
                   drawAlone, model(TraceRequest::off()), model(TraceRequest::pixel(px, py)),
                   model(TraceRequest::frame(px, py))});
        const Timing& glTime = t[0];
        const Timing& glDraw = t[1];
        const Timing& off = t[2];
        const Timing& pixel = t[3];
        const Timing& frame = t[4];
        if (failed) {
            std::cerr << "pipelens: " << id << ": a render failed\n";
            return 1;
        }
        // Every record of the whole-frame trace (vertices and primitives too) per fragment.
        const double bytes = fragments > 0 ? double(recordBytes) / double(fragments) : 0.0;
        maxBytes = std::max(maxBytes, bytes);
        char row[512];
        std::snprintf(row, sizeof row,
                      "%s,%zu,%d,%d,%d,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,"
                      "%.0f\n",
                      id.c_str(), scene.triangleCount(), settings.width, settings.height,
                      resolveThreadCount(settings.threads), fragments, glTime.median, glTime.min, glTime.max,
                      glDraw.median, glDraw.min, glDraw.max, off.median, off.min, off.max, off.median / glTime.median,
                      off.median / glDraw.median, pixel.median,
                      pixel.median / off.median, frame.median, frame.median / off.median, bytes);
        csv += row;
        std::printf("%-26s %7zu %9.2f %9.2f %9.2f %7.2f %7.2f %9.2f %7.2f %9.2f %7.2f\n", id.c_str(),
                    scene.triangleCount(), glTime.median, glDraw.median, off.median, off.median / glTime.median,
                    off.median / glDraw.median, pixel.median, pixel.median / off.median, frame.median,
                    frame.median / off.median);
        std::fflush(stdout);
        ++scenes;
        offWithin += off.median <= glTime.median;
        offWithinDraw += off.median <= glDraw.median;
        pixelWithin += pixel.median <= 1.05 * off.median;
        frameWithin += frame.median <= 3.0 * off.median;
    }
    std::printf("medians of %d interleaved runs after a warm-up, each the time per frame over back-to-back frames "
                "(at least %.0f ms of them, after as many untimed); m/gl = model (recording off) over the GL engine "
                "(llvmpipe: upload, draw with the stencil count, read-backs), m/draw = over llvmpipe's draw alone "
                "(uploaded beforehand, draw + glFinish), same process; px/off, fr/off = model recording one pixel / "
                "the whole frame over recording off\n",
                runs, kSampleMs);
    // Issues 6 and 16's targets, counted over the scenes above.
    std::printf("within the targets: m/draw <= 1.0 on %d of %d scenes, m/gl <= 1.0 on %d, px/off <= 1.05 on %d, "
                "fr/off <= 3 on %d (a frame trace's records: up to %.0f bytes per fragment, %zu of them its "
                "FragmentSummary)\n",
                offWithinDraw, scenes, offWithin, pixelWithin, frameWithin, maxBytes, sizeof(FragmentSummary));
    if (!o.csv.empty()) {
        if (Status s = writeWholeFile(o.csv, csv); !s) {
            std::cerr << "pipelens: " << s.error->message() << "\n";
            return 1;
        }
        std::printf("wrote %s\n", o.csv.c_str());
    }
    gl.reset();
    return 0;
}

}  // namespace pl::cli
