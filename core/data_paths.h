// Where shaders/ and lessons/ are found at run time, first match wins:
//  1. $PIPELENS_DATA_DIR, if set;
//  2. the installed data beside the program: <bin>/../share/pipelens (the
//     relative path is fixed at configure time from the install directories),
//     if it holds shaders/;
//  3. the source tree the program was built from (a build-tree run).
#pragma once
#include <string>

namespace pl {
std::string dataDir();
std::string shaderDir();   // dataDir()/shaders
std::string lessonDir();   // dataDir()/lessons
}  // namespace pl
