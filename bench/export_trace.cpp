// File ▸ export frame trace from the command line, to time it and read its peak
// memory (/usr/bin/time -v) on a large scene (issue 13: a 1M-triangle frame's
// export took 46 s and 3.4 GB through nlohmann's tree):
//   build/bench/pipelens_export_trace SCENE|FILE.glb|sphere-1m OUT.json [--tree]
// renders the model's frame trace at 1280x720 (pick at the centre) and writes it
// with writeFrameTraceJson (app/gui/export.cpp), or with --tree as nlohmann's
// whole tree (frameTraceJson, then its text), the export before session 8.
// Prints the render and write times. Not a test.
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "gui/export.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "study/study.h"

int main(int argc, char** argv) {
    using namespace pl;
    using Clock = std::chrono::steady_clock;
    if (argc < 3) {
        std::fprintf(stderr, "usage: %s SCENE|FILE.glb|sphere-1m OUT.json [--tree]\n", argv[0]);
        return 2;
    }
    const std::string id = argv[1], out = argv[2];
    const bool tree = argc > 3 && std::string(argv[3]) == "--tree";
    auto loaded = id == "sphere-1m" ? loadScene("sphere") : loadScene(id);
    if (!loaded) {
        std::fprintf(stderr, "%s: %s\n", id.c_str(), loaded.error().message().c_str());
        return 1;
    }
    const auto scene =
        std::make_shared<const Scene>(id == "sphere-1m" ? study::withSphereSegments(*loaded, 1000) : std::move(*loaded));
    RenderSettings s;
    s.width = 1280;
    s.height = 720;
    auto t0 = Clock::now();
    auto r = renderModel(scene, s, TraceRequest::frame(640, 360));
    if (!r) {
        std::fprintf(stderr, "%s\n", r.error().message().c_str());
        return 1;
    }
    const double renderMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    t0 = Clock::now();
    const Status written = tree ? gui::writeJsonFile(out, gui::frameTraceJson(r->trace)) : gui::writeFrameTraceJson(out, r->trace);
    const double writeMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (!written) {
        std::fprintf(stderr, "%s\n", written.error->message().c_str());
        return 1;
    }
    std::printf("%s: %zu triangles, %zu vertices, %zu primitives, %zu fragments; render %.0f ms, %s %.0f ms\n",
                id.c_str(), scene->triangleCount(), r->trace.vertexCount(), r->trace.primitiveCount(),
                r->trace.frameFragments.size(), renderMs, tree ? "tree + text" : "writeFrameTraceJson", writeMs);
    return 0;
}
