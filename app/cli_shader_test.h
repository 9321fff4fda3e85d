// pipelens shader-test: piglit's .shader_test files on both engines.
#pragma once
#include <string>
#include <vector>

namespace pl::cli {

// args: what follows "shader-test" on the command line. Exit code 0, 1 when a
// file's verdict is error (or an output could not be written), 2 on bad usage.
int runShaderTestCommand(const std::vector<std::string>& args);

}  // namespace pl::cli
