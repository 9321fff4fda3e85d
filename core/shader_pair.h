// A user's shader pair (pipelens render|inspect|compare --vertex FILE
// --fragment FILE, or a lesson's own files): the two files' text, read through
// the file fence, with the names errors are reported under. Both engines take
// it as is: the file's own #version, nothing prepended (issue 11, item 5).
#pragma once
#include <string>

#include "util/error.h"

namespace pl {

struct ShaderPairFiles {
    std::string vertexName, vertexText;      // the name as given, for "FILE:LINE: error" messages
    std::string fragmentName, fragmentText;
};

// GLSL sources are small; 256 KiB is far above any lesson's shader.
constexpr size_t kMaxShaderFileBytes = 256 * 1024;

// Reads both files through the fence (regular files, size-capped; inside
// `folder` after links when it is not empty). An Error names the file.
Expected<ShaderPairFiles> readShaderPair(const std::string& vertexPath, const std::string& fragmentPath,
                                         const std::string& folder = "");

}  // namespace pl
