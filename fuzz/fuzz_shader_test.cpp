// Fuzz target: the .shader_test parser (core/shader_test) on one file, read
// through the file fence as `pipelens shader-test` reads it, then the sources
// each engine would compile built from it. Any input must give a ShaderTest or
// an Error naming file:line — never a crash, a hang or a sanitizer report.
#include <string>

#include "fuzz_input.h"
#include "shader_test/shader_test.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const std::string path = pl::fuzz::scratchDir("shader_test") + "/input.shader_test";
    pl::fuzz::writeInput(path, data, size);
    auto test = pl::shadertest::loadShaderTest(path);
    if (!test) {
        (void)test.error().message().size();
        return 0;
    }
    pl::shadertest::ShaderPairSource pair = pl::shadertest::pairSource(*test);
    (void)pair.vertex.size();
    return 0;
}
