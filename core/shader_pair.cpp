#include "shader_pair.h"

#include "util/file_fence.h"

namespace pl {

Expected<ShaderPairFiles> readShaderPair(const std::string& vertexPath, const std::string& fragmentPath,
                                         const std::string& folder) {
    ShaderPairFiles pair;
    Expected<std::string> vs = readFenced(vertexPath, FileFence{folder, kMaxShaderFileBytes, "vertex shader"});
    if (!vs) return vs.error();
    Expected<std::string> fs = readFenced(fragmentPath, FileFence{folder, kMaxShaderFileBytes, "fragment shader"});
    if (!fs) return fs.error();
    pair.vertexName = vertexPath;
    pair.vertexText = std::move(*vs);
    pair.fragmentName = fragmentPath;
    pair.fragmentText = std::move(*fs);
    return pair;
}

}  // namespace pl
