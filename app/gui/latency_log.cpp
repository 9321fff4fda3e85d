#include "gui/latency_log.h"

#include <time.h>

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <thread>

namespace pl::gui {

namespace {
struct Log {
    std::FILE* file = nullptr;
    std::mutex mutex;
    Log() {
        const char* path = std::getenv("PIPELENS_LATENCY_LOG");
        if (!path || !*path) return;
        file = std::strcmp(path, "-") == 0 ? stderr : std::fopen(path, "w");
    }
};
Log& log() {
    static Log instance;  // opened on first use, from whichever thread
    return instance;
}
}  // namespace

bool latencyLogOn() { return log().file != nullptr; }

void latencyMark(const char* format, ...) {
    Log& l = log();
    if (!l.file) return;
    timespec now{};
    clock_gettime(CLOCK_MONOTONIC, &now);
    char what[256];
    va_list args;
    va_start(args, format);
    std::vsnprintf(what, sizeof what, format, args);
    va_end(args);
    const size_t thread = std::hash<std::thread::id>{}(std::this_thread::get_id()) % 1000;
    std::lock_guard<std::mutex> lock(l.mutex);
    std::fprintf(l.file, "%.3f %03zu %s\n", double(now.tv_sec) * 1e3 + double(now.tv_nsec) / 1e6, thread, what);
    std::fflush(l.file);
}

}  // namespace pl::gui
