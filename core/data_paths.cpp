#include "data_paths.h"

#include <cstdlib>
#include <filesystem>

namespace pl {

namespace {
// The installed data folder, relative to the folder the running program is in.
std::string installedDataDir() {
    std::error_code ec;
    // Linux: the program's own path (not argv[0], which may be a bare name).
    std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec || exe.empty()) return {};
    std::filesystem::path data = (exe.parent_path() / PIPELENS_INSTALL_DATA_FROM_BIN).lexically_normal();
    if (!std::filesystem::is_directory(data / "shaders", ec)) return {};
    return data.string();
}
}  // namespace

std::string dataDir() {
    if (const char* env = std::getenv("PIPELENS_DATA_DIR"); env && *env) return env;
    static const std::string installed = installedDataDir();
    if (!installed.empty()) return installed;
    return PIPELENS_SOURCE_DATA_DIR;
}
std::string shaderDir() { return dataDir() + "/shaders"; }
std::string lessonDir() { return dataDir() + "/lessons"; }

}  // namespace pl
