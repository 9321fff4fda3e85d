#include "shader/compatibility_state.h"

#include <map>

namespace pl::shader {

// Values: the initial state tables of the GL 2.1 specification (Table 2.11 for
// lighting; §2.12 texgen planes; §3.10 fog; §3.4 points; §2.11.1 depth range),
// each measured on llvmpipe by a fragment shader writing it out (the shader_test
// tests/data/shader_test/compatibility_state.shader_test holds them). Where
// llvmpipe differs from the spec's table its value is used: spotCosCutoff reads
// 0, not cos 180° = −1, and halfVector reads 0 (Mesa derives both only for the
// fixed-function lighting path); gl_Point.sizeMax is llvmpipe's limit, 255.
std::vector<double> initialStateValue(const std::string& name) {
    // gl_LightSource[i]: light 0 is white, the others black (Table 2.11).
    if (name.rfind("gl_LightSource[", 0) == 0) {
        const bool first = name.rfind("gl_LightSource[0]", 0) == 0;
        const std::string member = name.substr(name.find("].") + 2);
        if (member == "ambient") return {0, 0, 0, 1};
        if (member == "diffuse" || member == "specular") return first ? std::vector<double>{1, 1, 1, 1}
                                                                      : std::vector<double>{0, 0, 0, 1};
        if (member == "position") return {0, 0, 1, 0};
        if (member == "spotDirection") return {0, 0, -1};
        if (member == "spotCutoff") return {180};
        if (member == "constantAttenuation") return {1};
        return {};
    }
    // The products GL 2.1 §2.14.1 precomputes: acm·acli, dcm·dcli, scm·scli, and
    // the scene colour ecm + acm·acs (alpha: the material's diffuse alpha).
    if (name.rfind("gl_FrontLightProduct[", 0) == 0 || name.rfind("gl_BackLightProduct[", 0) == 0) {
        const bool first = name.find("[0]") != std::string::npos;
        const std::string member = name.substr(name.find("].") + 2);
        if (member == "diffuse" && first) return {0.8, 0.8, 0.8, 1};
        return {0, 0, 0, 1};
    }
    static const std::map<std::string, std::vector<double>> plain = {
        {"gl_LightModel.ambient", {0.2, 0.2, 0.2, 1}},
        {"gl_FrontLightModelProduct.sceneColor", {0.04, 0.04, 0.04, 1}},
        {"gl_BackLightModelProduct.sceneColor", {0.04, 0.04, 0.04, 1}},
        {"gl_FrontMaterial.ambient", {0.2, 0.2, 0.2, 1}},
        {"gl_FrontMaterial.diffuse", {0.8, 0.8, 0.8, 1}},
        {"gl_FrontMaterial.specular", {0, 0, 0, 1}},
        {"gl_FrontMaterial.emission", {0, 0, 0, 1}},
        {"gl_BackMaterial.ambient", {0.2, 0.2, 0.2, 1}},
        {"gl_BackMaterial.diffuse", {0.8, 0.8, 0.8, 1}},
        {"gl_BackMaterial.specular", {0, 0, 0, 1}},
        {"gl_BackMaterial.emission", {0, 0, 0, 1}},
        {"gl_Fog.density", {1}},
        {"gl_Fog.end", {1}},
        {"gl_Fog.scale", {1}},  // 1 / (end − start)
        {"gl_Point.size", {1}},
        {"gl_Point.sizeMax", {255}},
        {"gl_Point.fadeThresholdSize", {1}},
        {"gl_Point.distanceConstantAttenuation", {1}},
        {"gl_NormalScale", {1}},
        {"gl_DepthRange.far", {1}},
        {"gl_DepthRange.diff", {1}},
    };
    if (auto it = plain.find(name); it != plain.end()) return it->second;
    // Texture-coordinate generation planes: s = x, t = y, r = q = 0 (GL 2.1 §2.12.4).
    for (const char* prefix : {"gl_EyePlane", "gl_ObjectPlane"}) {
        const std::string p = prefix;
        if (name.rfind(p + "S[", 0) == 0) return {1, 0, 0, 0};
        if (name.rfind(p + "T[", 0) == 0) return {0, 1, 0, 0};
    }
    return {};
}

}  // namespace pl::shader
