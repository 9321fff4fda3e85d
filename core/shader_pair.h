// A user's shader pair (pipelens render|inspect|compare --vertex FILE
// --fragment FILE, or a lesson's own files): the two files' text, read through
// the file fence, with the names errors are reported under. Both engines take
// it as is: the file's own #version, nothing prepended (issue 11, item 5).
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "util/error.h"

namespace pl {

struct ShaderPairFiles {
    std::string vertexName, vertexText;      // the name as given, for "FILE:LINE: error" messages
    std::string fragmentName, fragmentText;
};

// A value the user gives a uniform of their own pair (the GUI's reflected
// sliders): set on both engines by name, as glUniform{1,2,3,4}{f,i}v would —
// GlEngine::setUserUniforms, GlslInterpreter::setUniform. Only for uniforms
// the program does not set from the scene (docs/shader-uniforms.md).
struct UserUniformValue {
    std::string name;        // GL's leaf name ("tint", "stripes[1]")
    bool integer = false;    // int/ivecN/bool (the i form); else float/vecN
    int components = 1;      // 1–4
    std::array<float, 4> f{};
    std::array<int32_t, 4> i{};
};

// GLSL sources are small; 256 KiB is far above any lesson's shader.
constexpr size_t kMaxShaderFileBytes = 256 * 1024;

// Reads both files through the fence (regular files, size-capped; inside
// `folder` after links when it is not empty). An Error names the file.
Expected<ShaderPairFiles> readShaderPair(const std::string& vertexPath, const std::string& fragmentPath,
                                         const std::string& folder = "");

}  // namespace pl
