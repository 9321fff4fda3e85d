// What the window shows, written to files (File ▸ export): the views as PNG, the
// fragment inspector as JSON, the model's whole-frame trace as JSON. Plain data
// out; no pipeline math.
#pragma once
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "engine.h"
#include "util/error.h"

namespace pl::gui {

// The model's Frame-granularity trace: vertices (clip, NDC, window), primitives
// (fate, fragment count), every fragment's summary (pixel, primitive, depth24,
// colour, depth test). Pixels in GL window coordinates (origin bottom-left).
nlohmann::json frameTraceJson(const Trace& trace);
// The same JSON written to `path` record by record, never held whole (the text
// of writeJsonFile(path, frameTraceJson(trace)), byte for byte).
Status writeFrameTraceJson(const std::string& path, const Trace& trace);
// Write JSON / a frame as PNG; a failed write (full disk, no folder) is an Error.
Status writeJsonFile(const std::string& path, const nlohmann::json& j);
Status writeFramePng(const std::string& path, const Frame& frame);
// Where File ▸ export writes for a scene labelled `label`: the working folder's
// absolute path + "pipelens-" + the label with '/', '\\' and ' ' as '_' (the
// window's message names the whole path, so the files can be found).
std::string exportPrefix(const std::string& label);

// An export run off the UI thread (File ▸ export frame trace: a million-triangle
// frame takes seconds to render and write, and the window must not freeze):
// start() runs `work` on a thread of its own; the UI asks takeResult() each
// frame and shows "exporting…" while running() holds.
class BackgroundExport {
public:
    BackgroundExport() = default;
    BackgroundExport(const BackgroundExport&) = delete;
    BackgroundExport& operator=(const BackgroundExport&) = delete;
    ~BackgroundExport();  // waits for an export still running
    bool running() const { return thread_.joinable() && !done_; }
    // False (nothing started) while another export runs.
    bool start(std::function<Status()> work);
    // The finished export's status, once; nullopt while it runs or when none ran.
    std::optional<Status> takeResult();

private:
    std::thread thread_;
    std::atomic<bool> done_{false};
    Status result_;  // written by the thread before done_, read after
};

}  // namespace pl::gui
