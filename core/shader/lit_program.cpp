#include "shader/lit_program.h"

#include <fstream>
#include <sstream>

#include <glm/gtc/type_ptr.hpp>

namespace pl::shader {

Expected<std::vector<SourcePiece>> litPieces(const std::string& shaderDir, const RenderSettings& settings,
                                             bool vertexStage) {
    std::string defines = "#version 450 core\n";
    for (int v = 0; v < kVaryingCount; ++v)
        defines += std::string("#define QUALIFIER_") + varyingName(Varying(v)) + " " +
                   qualifierName(settings.qualifier(Varying(v))) + "\n";
    if (settings.shadingRate == ShadingRate::PerVertex) defines += "#define GOURAUD\n";
    defines += vertexStage ? "#define STAGE_VERTEX\n" : "#define STAGE_FRAGMENT\n";
    std::vector<SourcePiece> pieces{{"<defines>", defines}};
    for (const char* name : {"probe.glsl", "shading.glsl", vertexStage ? "lit.vert" : "lit.frag"}) {
        std::ifstream in(shaderDir + "/" + name, std::ios::binary);
        if (!in)
            return Error{"shaders/" + std::string(name), "cannot read shader file " + shaderDir + "/" + name,
                         "set PIPELENS_DATA_DIR to the folder that holds shaders/"};
        std::ostringstream text;
        text << in.rdbuf();
        pieces.push_back({"shaders/" + std::string(name), text.str()});
    }
    return pieces;
}

Expected<std::unique_ptr<GlslInterpreter>> makeLitInterpreter(const std::string& shaderDir,
                                                              const RenderSettings& settings) {
    Expected<std::vector<SourcePiece>> vs = litPieces(shaderDir, settings, true);
    if (!vs) return vs.error();
    Expected<std::vector<SourcePiece>> fs = litPieces(shaderDir, settings, false);
    if (!fs) return fs.error();
    return GlslInterpreter::create(std::move(*vs), std::move(*fs));
}

Status setLitUniforms(GlslInterpreter& s, const FrameUniforms& f, const MeshUniforms& m) {
    // A uniform the linked pair does not use is not active (GL gives it no
    // location); setting it is then a no-op, as glUniform* on location −1.
    auto set = [&](const std::string& name, const auto* values, int count) -> Status {
        if (!s.hasUniform(name)) return Status::success();
        return s.setUniform(name, values, count);
    };
    int32_t lightCount = f.lightCount, brdf = int32_t(f.brdf);
    int32_t alphaMode = int32_t(m.material.alphaMode), doubleSided = m.material.doubleSided ? 1 : 0;
    for (Status st : {set("viewFromWorld", glm::value_ptr(f.viewFromWorld), 16),
                      set("clipFromView", glm::value_ptr(f.clipFromView), 16),
                      set("eyeWorld", glm::value_ptr(f.eyeWorld), 3), set("ambient", glm::value_ptr(f.ambient), 3),
                      set("lightCount", &lightCount, 1),
                      set("lightPositionWorld", glm::value_ptr(f.lightPositionWorld[0]), 3 * kMaxLights),
                      set("lightPhi", glm::value_ptr(f.lightPhi[0]), 3 * kMaxLights), set("brdf", &brdf, 1),
                      set("worldFromObject", glm::value_ptr(m.worldFromObject), 16),
                      set("normalWorldFromObject", glm::value_ptr(m.normalWorldFromObject), 9),
                      set("Cd", glm::value_ptr(m.material.Cd), 3), set("Cs", glm::value_ptr(m.material.Cs), 3),
                      set("rho", &m.material.rho, 1), set("alpha", &m.material.alpha, 1),
                      set("checkerCount", &m.material.checkerCount, 1),
                      set("checkerCd2", glm::value_ptr(m.material.checkerCd2), 3),
                      set("lightType", f.lightType.data(), kMaxLights),
                      set("lightDirectionWorld", glm::value_ptr(f.lightDirectionWorld[0]), 3 * kMaxLights),
                      set("lightRange", f.lightRange.data(), kMaxLights),
                      set("lightSpotScale", f.lightSpotScale.data(), kMaxLights),
                      set("lightSpotOffset", f.lightSpotOffset.data(), kMaxLights),
                      set("exposure", &f.exposure, 1), set("emissive", glm::value_ptr(m.material.emissive), 3),
                      set("alphaMode", &alphaMode, 1), set("alphaCutoff", &m.material.alphaCutoff, 1),
                      set("baseAlpha", &m.material.baseAlpha, 1), set("doubleSided", &doubleSided, 1)})
        if (!st) return st;
    return Status::success();
}

}  // namespace pl::shader
