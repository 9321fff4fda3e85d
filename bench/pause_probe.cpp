// Probe (issue 16): the model's 1M-sphere frame back to back against the same
// frame after an idle pause, optionally with llvmpipe's draw in between, as
// bench --perf runs it. Prints each frame's wall time.
//   build/bench/pipelens_pause_probe MODE N [segments] [WxH]
//   MODE: b2b (back to back), sleep (40 ms before each), gl (gl draw, 40 ms, model)
#include <malloc.h>
#include <sys/resource.h>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fstream>
#include <map>
#include <string>
#include <thread>

#include "data_paths.h"
#include "gl/gl_engine.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "study/study.h"

using namespace pl;

// What one stretch of the process cost: wall and CPU time, page faults, switches.
struct Usage {
    double wallMs, cpuMs;
    long minflt, nvcsw, nivcsw;
};
Usage usageNow() {
    rusage r;
    getrusage(RUSAGE_SELF, &r);
    timespec c;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c);
    return {std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count(),
            c.tv_sec * 1e3 + c.tv_nsec / 1e6, r.ru_minflt, r.ru_nvcsw, r.ru_nivcsw};
}
// Nanoseconds each thread of this process has run (/proc/self/task/*/schedstat), by name and id.
std::map<std::string, double> threadRunNs() {
    std::map<std::string, double> out;
    DIR* d = opendir("/proc/self/task");
    if (!d) return out;
    while (dirent* e = readdir(d)) {
        if (e->d_name[0] == '.') continue;
        const std::string dir = std::string("/proc/self/task/") + e->d_name;
        std::string comm;
        double ns = 0;
        std::ifstream(dir + "/comm") >> comm;
        std::ifstream(dir + "/schedstat") >> ns;
        out[comm + "/" + e->d_name] = ns;
    }
    closedir(d);
    return out;
}
// Which threads ran during a stretch, and for how long (ms).
void printThreadsSince(const std::map<std::string, double>& a) {
    for (const auto& [name, ns] : threadRunNs()) {
        auto it = a.find(name);
        const double ms = (ns - (it == a.end() ? 0.0 : it->second)) / 1e6;
        if (ms > 0.05) std::printf("  %s %.2f", name.c_str(), ms);
    }
    std::printf("\n");
}
void printSince(const char* what, const Usage& a) {
    const Usage b = usageNow();
    std::printf("%s wall %.1f cpu %.1f faults %ld vcsw %ld ivcsw %ld\n", what, b.wallMs - a.wallMs, b.cpuMs - a.cpuMs,
                b.minflt - a.minflt, b.nvcsw - a.nvcsw, b.nivcsw - a.nivcsw);
}

int main(int argc, char** argv) {
    mallopt(M_MMAP_THRESHOLD, 256 << 20);
    mallopt(M_TRIM_THRESHOLD, 512 << 20);
    const std::string mode = argc > 1 ? argv[1] : "b2b";
    const int n = argc > 2 ? std::atoi(argv[2]) : 5;
    const int segments = argc > 3 ? std::atoi(argv[3]) : 1000;
    RenderSettings settings;
    settings.width = 1280;
    settings.height = 720;
    if (argc > 4) std::sscanf(argv[4], "%dx%d", &settings.width, &settings.height);
    auto sphere = loadScene("sphere");
    if (!sphere) return 1;
    const Scene scene = study::withSphereSegments(*sphere, segments);
    std::unique_ptr<GlEngine> gl;
    std::unique_ptr<GlEngine::PreparedDraw> draw;
    if (mode == "gl") {
        gl = std::move(*GlEngine::createHeadless(shaderDir()));
        draw = std::move(*gl->prepareDraw(scene, settings));
        (void)draw->draw();
    }
    (void)renderModel(scene, settings, TraceRequest::off());
    for (int i = 0; i < n; ++i) {
        if (mode == "gl") {
            std::this_thread::sleep_for(std::chrono::milliseconds(40));
            const Usage u = usageNow();
            (void)draw->draw();
            printSince("gl   ", u);
        }
        if (mode != "b2b") std::this_thread::sleep_for(std::chrono::milliseconds(40));
        const auto threads = threadRunNs();
        const Usage u = usageNow();
        auto r = renderModel(scene, settings, TraceRequest::off());
        printSince("model", u);
        printThreadsSince(threads);
    }
    draw.reset();
    gl.reset();
    return 0;
}
