#include "gui/recent_files.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>

#include "util/file_fence.h"
#include "util/write_file.h"

namespace pl::gui {

namespace {

// Eight paths of PATH_MAX (4096) each fit many times over.
constexpr size_t kMaxListBytes = 64 * 1024;

bool printablePath(const std::string& line) {
    if (line.empty() || line[0] != '/') return false;
    return std::none_of(line.begin(), line.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; });
}

}  // namespace

std::string defaultRecentFilesPath() {
    auto env = [](const char* name) -> std::string {
        const char* v = std::getenv(name);
        return v && *v ? v : "";
    };
    std::string folder = env("PIPELENS_CONFIG_DIR");
    if (folder.empty() && !env("XDG_CONFIG_HOME").empty()) folder = env("XDG_CONFIG_HOME") + "/pipelens";
    if (folder.empty() && !env("HOME").empty()) folder = env("HOME") + "/.config/pipelens";
    return folder.empty() ? "" : folder + "/recent-files";
}

RecentFiles::RecentFiles(std::string path) : file_(std::move(path)) {
    if (file_.empty()) return;
    auto text = readFenced(file_, FileFence{"", kMaxListBytes, "recent-files list"});
    if (!text) return;
    size_t start = 0;
    while (start < text->size() && paths_.size() < kMaxRecentFiles) {
        size_t end = text->find('\n', start);
        if (end == std::string::npos) end = text->size();
        std::string line = text->substr(start, end - start);
        if (printablePath(line) && std::find(paths_.begin(), paths_.end(), line) == paths_.end())
            paths_.push_back(line);
        start = end + 1;
    }
}

Status RecentFiles::add(const std::string& path) {
    std::error_code ec;
    std::string absolute = std::filesystem::absolute(path, ec).lexically_normal().string();
    if (ec || !printablePath(absolute)) absolute = path;
    paths_.erase(std::remove(paths_.begin(), paths_.end(), absolute), paths_.end());
    paths_.insert(paths_.begin(), absolute);
    if (paths_.size() > kMaxRecentFiles) paths_.resize(kMaxRecentFiles);
    if (file_.empty()) return {};
    std::filesystem::create_directories(std::filesystem::path(file_).parent_path(), ec);
    if (ec) return Error{file_, "cannot create its folder: " + ec.message(), "the recent list is kept for this session only"};
    std::string text;
    for (const std::string& p : paths_)
        if (printablePath(p)) text += p + "\n";
    return writeWholeFile(file_, text);
}

}  // namespace pl::gui
