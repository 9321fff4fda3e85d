#include "data_paths.h"

#include <cstdlib>

namespace pl {

std::string dataDir() {
    if (const char* env = std::getenv("PIPELENS_DATA_DIR"); env && *env) return env;
    return PIPELENS_SOURCE_DATA_DIR;
}
std::string shaderDir() { return dataDir() + "/shaders"; }
std::string lessonDir() { return dataDir() + "/lessons"; }

}  // namespace pl
