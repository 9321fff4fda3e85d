// Where shaders/ and lessons/ are found at run time: $PIPELENS_DATA_DIR if set,
// else the source tree the program was built from.
#pragma once
#include <string>

namespace pl {
std::string dataDir();
std::string shaderDir();   // dataDir()/shaders
std::string lessonDir();   // dataDir()/lessons
}  // namespace pl
