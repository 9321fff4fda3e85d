// Hashes of the model engine's frames (colour, depth, coverage, counts, and a
// frame trace's records) over every built-in scene and lesson, setting
// variants, thread counts, the 1M-triangle sphere and any glTF files given:
// run before and after a change that must not alter a frame, and diff.
//   build/bench/pipelens_frame_hashes [FILE.gltf|.glb ...] > hashes.txt
// Not a test (it asserts nothing by itself): a tool for proving "bit-identical".
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "data_paths.h"
#include "lesson/lesson.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "study/study.h"

namespace {

using namespace pl;

// FNV-1a, 64 bits.
struct Hash {
    uint64_t h = 1469598103934665603ull;
    void bytes(const void* p, size_t n) {
        const auto* b = static_cast<const uint8_t*>(p);
        for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
    }
    template <class T>
    void value(const T& v) { bytes(&v, sizeof v); }
};

void report(const std::string& name, const Scene& scene, const RenderSettings& settings, bool recordFrame) {
    auto r = recordFrame ? renderModel(scene, settings, TraceRequest::frame(settings.width / 2, settings.height / 2))
                         : renderModel(scene, settings, TraceRequest::off());
    if (!r) {
        std::printf("%s error %s\n", name.c_str(), r.error().message().c_str());
        return;
    }
    Hash colour, depth, coverage, records;
    colour.bytes(r->frame.rgba8.data(), r->frame.rgba8.size());
    depth.bytes(r->frame.depth24.data(), r->frame.depth24.size() * 4);
    coverage.bytes(r->frame.coverage.data(), r->frame.coverage.size());
    const Trace::Counts& c = r->trace.counts;
    for (uint64_t v : {uint64_t(c.trianglesSubmitted), uint64_t(c.trianglesRasterized), uint64_t(c.clippedAway),
                       uint64_t(c.nonFinite), uint64_t(c.zeroArea), uint64_t(c.culled), uint64_t(c.fragmentsShaded),
                       uint64_t(c.fragmentsPassedDepth)})
        records.value(v);
    // Through the accessor: a frame trace makes its records on demand (Trace::recordSource).
    for (size_t i = 0; i < r->trace.primitiveCount(); ++i) {
        const PrimitiveRecord p = r->trace.primitive(i);
        records.value(p.snapped);
        records.value(uint8_t(p.fate));
        records.value(p.fragmentCount);
    }
    for (const FragmentSummary& f : r->trace.frameFragments) {
        records.value(f.primitive);
        records.value(f.x);
        records.value(f.y);
        records.value(f.depth24);
        records.value(f.rgba8);
        records.value(uint8_t(f.depthTest));
    }
    std::printf("%-48s %016llx %016llx %016llx %016llx\n", name.c_str(), (unsigned long long)colour.h,
                (unsigned long long)depth.h, (unsigned long long)coverage.h, (unsigned long long)records.h);
    std::fflush(stdout);
}

// The scene at its own settings, at 1 and 2 threads, and recording a frame.
void threadsAndRecording(const std::string& name, const Scene& scene, RenderSettings s) {
    report(name, scene, s, false);
    for (int t : {1, 2}) {
        s.threads = t;
        report(name + " threads=" + std::to_string(t), scene, s, false);
    }
    s.threads = 0;
    report(name + " frame-trace", scene, s, true);
}

// Settings that change setup and coverage.
void variants(const std::string& name, const Scene& scene, const RenderSettings& base) {
    auto with = [&](const char* what, auto change) {
        RenderSettings s = base;
        change(s);
        report(name + " " + what, scene, s, false);
    };
    with("subpixel=4", [](RenderSettings& s) { s.subpixelBits = 4; });
    with("subpixel=16", [](RenderSettings& s) { s.subpixelBits = 16; });
    with("cull=back", [](RenderSettings& s) { s.cull = CullMode::Back; });
    with("cull=front", [](RenderSettings& s) { s.cull = CullMode::Front; });
    with("provoking=first", [](RenderSettings& s) { s.provoking = ProvokingVertex::First; });
    with("precision=float", [](RenderSettings& s) { s.precision = Precision::Float; });
    with("flat", [](RenderSettings& s) { s.setAllQualifiers(Qualifier::Flat); });
    with("noperspective", [](RenderSettings& s) { s.setAllQualifiers(Qualifier::NoPerspective); });
    with("per-vertex", [](RenderSettings& s) { s.shadingRate = ShadingRate::PerVertex; });
    with("1920x1080", [](RenderSettings& s) { s.width = 1920; s.height = 1080; });
}

}  // namespace

// --profile N SCENE|FILE|sphere-1m: N untraced frames at 1280x720 on one thread
// and nothing else, for a profiler (valgrind --tool=callgrind
// --toggle-collect='pl::renderModel*' counts the frames' instructions alone).
int profileFrames(int frames, const std::string& id) {
    auto scene = id == "sphere-1m" ? loadScene("sphere") : loadScene(id);
    if (!scene) {
        std::fprintf(stderr, "%s: %s\n", id.c_str(), scene.error().message().c_str());
        return 1;
    }
    if (id == "sphere-1m") *scene = study::withSphereSegments(*scene, 1000);
    RenderSettings s = defaultSettingsFor(id == "sphere-1m" ? "sphere" : id);
    s.width = 1280;
    s.height = 720;
    s.threads = 1;
    for (int i = 0; i < frames; ++i)
        if (!renderModel(*scene, s, TraceRequest::off())) return 1;
    return 0;
}

int main(int argc, char** argv) {
    if (argc == 4 && std::string(argv[1]) == "--profile") return profileFrames(std::atoi(argv[2]), argv[3]);
    for (const BuiltinSceneInfo& info : builtinScenes()) {
        auto scene = loadScene(info.id);
        if (!scene) continue;
        const RenderSettings s = defaultSettingsFor(info.id);
        threadsAndRecording(info.id, *scene, s);
        variants(info.id, *scene, s);
    }
    for (const LessonInfo& l : listLessons(lessonDir())) {
        auto lesson = loadLesson(l.id, lessonDir());
        if (!lesson) continue;
        threadsAndRecording(l.id, lesson->scene, lesson->settings);
    }
    if (auto sphere = loadScene("sphere")) {
        const Scene big = study::withSphereSegments(*sphere, 1000);
        RenderSettings s = defaultSettingsFor("sphere");
        for (auto [w, h] : {std::pair{1280, 720}, std::pair{1920, 1080}}) {
            s.width = w;
            s.height = h;
            threadsAndRecording("sphere-1m " + std::to_string(w), big, s);
        }
    }
    for (int i = 1; i < argc; ++i) {
        auto scene = loadScene(argv[i]);
        if (!scene) {
            std::printf("%s error %s\n", argv[i], scene.error().message().c_str());
            continue;
        }
        RenderSettings s = defaultSettingsFor(argv[i]);
        s.width = 1280;
        s.height = 720;
        threadsAndRecording(argv[i], *scene, s);
        s.cull = CullMode::Back;
        report(std::string(argv[i]) + " cull=back", *scene, s, false);
    }
    return 0;
}
