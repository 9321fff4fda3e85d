#include "shader_test/model_seam_link.h"

#include <regex>

#include "shader/interpreter.h"

namespace pl::shadertest {

namespace {

// The interpreter (core/shader) as the program a shader test runs on the model.
class InterpretedProgram final : public ModelShaderProgram {
public:
    explicit InterpretedProgram(std::unique_ptr<shader::GlslInterpreter> s) : s_(std::move(s)) {}

    const VaryingLayout& varyingLayout() const override { return s_->varyingLayout(); }
    uint32_t attributesRead() const override { return s_->attributesRead(); }
    uint32_t colorOutputsWritten() const override { return s_->colorOutputsWritten(); }
    bool writesFragDepth() const override { return s_->writesFragDepth(); }
    bool usesDiscard() const override { return s_->usesDiscard(); }
    void runVertices(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out) override {
        s_->runVertices(in, count, out);
    }
    void runFragments(const ShaderFragmentInput& in, ShaderFragmentOutput& out) override {
        s_->runFragments(in, out);
    }
    int attributeLocation(const std::string& name) const override { return s_->attributeLocation(name); }

    Status setUniform(const std::string& name, const UniformValue& v) override {
        // The compatibility matrices arrive whether or not the program reads them.
        if (name.rfind("gl_", 0) == 0 && !s_->hasUniform(name)) return {};
        switch (v.base) {
            case UniformBase::Float: return s_->setUniform(name, v.floats.data(), int(v.floats.size()));
            case UniformBase::Double: return s_->setUniform(name, v.doubles.data(), int(v.doubles.size()));
            case UniformBase::Int: return s_->setUniform(name, v.ints.data(), int(v.ints.size()));
            case UniformBase::Uint: return s_->setUniform(name, v.uints.data(), int(v.uints.size()));
        }
        return Error{name, "unknown uniform type", ""};
    }

private:
    std::unique_ptr<shader::GlslInterpreter> s_;
};

// A stage's sources as the interpreter's pieces. Several sources of one stage
// are separate compilation units in GL (shader_runner attaches a shader object
// per section), so each source starts a unit of its own. Sections of one file
// share its name, so a piece is named "<file>@<k>" (k counts the vertex
// sources, then the fragment ones) until atFileLine maps its lines back.
std::vector<shader::SourcePiece> piecesOf(const std::vector<ShaderSourceText>& sources, size_t firstIndex) {
    std::vector<shader::SourcePiece> pieces;
    for (const ShaderSourceText& s : sources)
        pieces.push_back({s.fileName + "@" + std::to_string(firstIndex + pieces.size()), s.text, !pieces.empty()});
    return pieces;
}

// "<file>@<k>:L" with L a line of the text handed to the compiler, rewritten
// to "<file>:<line of the .shader_test file>" (the section's first line, less
// the #version line the runner put in front), in `where` and in the message.
Error atFileLine(Error e, const std::vector<ShaderSourceText>& vertex, const std::vector<ShaderSourceText>& fragment) {
    std::vector<const ShaderSourceText*> sources;
    for (const auto* stage : {&vertex, &fragment})
        for (const ShaderSourceText& s : *stage) sources.push_back(&s);
    auto mapped = [&](const std::string& text) {
        static const std::regex kWhere(R"(@(\d+)(?::(\d+))?)");
        std::string out;
        auto at = text.cbegin();
        for (std::sregex_iterator it(text.begin(), text.end(), kWhere), end; it != end; ++it) {
            const std::smatch& m = *it;
            out.append(at, m[0].first);
            at = m[0].second;
            const size_t k = std::stoul(m[1].str());
            if (k >= sources.size()) {
                out += m[0].str();
            } else if (m[2].matched) {
                const ShaderSourceText& s = *sources[k];
                const long line = std::stol(m[2].str()) - s.prependedLines + s.firstLine - 1;
                out += ":" + std::to_string(std::max(1L, line));
            }
        }
        out.append(at, text.cend());
        return out;
    };
    e.where = mapped(e.where);
    e.what = mapped(e.what);
    return e;
}

// A compatibility program may leave out a stage; the fixed-function stage
// takes its place (GL 4.6 compat §11.1 "vertex shaders are optional",
// §15.1). Here with texturing, lighting and fog off, as shader_runner leaves
// them: the vertex stage transforms gl_Vertex by the current matrices (GL 4.6
// compat §12.1; ftransform() is that product, GLSL 1.10 §8.5) and passes the
// colour on; the fragment stage writes the interpolated primary colour
// (§14.9.1, the colour sum with no secondary colour enabled). The colour it
// passes is gl_Color, the current colour when no colour array is set.
const char* const kFixedFunctionVertexStage =
    "#version 110\n"
    "void main() {\n"
    "    gl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;\n"
    "    gl_FrontColor = gl_Color;\n"
    "}\n";
const char* const kFixedFunctionFragmentStage =
    "#version 110\n"
    "void main() { gl_FragColor = gl_Color; }\n";

ModelCompileResult compileWithInterpreter(const ShaderPairSource& source) {
    ModelCompileResult result;
    std::vector<shader::SourcePiece> vertex = piecesOf(source.vertex, 0),
                                    fragment = piecesOf(source.fragment, source.vertex.size());
    if (source.compatibilityProfile && vertex.empty())
        vertex.push_back({"<fixed-function vertex stage>", kFixedFunctionVertexStage});
    if (source.compatibilityProfile && fragment.empty())
        fragment.push_back({"<fixed-function fragment stage>", kFixedFunctionFragmentStage});
    auto made = shader::GlslInterpreter::create(std::move(vertex), std::move(fragment), false);
    if (!made) {
        Error e = atFileLine(made.error(), source.vertex, source.fragment);
        // compileAndLink says "link failed" for the link step (glsl_front_end.cpp).
        if (e.what.rfind("link failed", 0) == 0) result.linkError = e;
        else result.compileError = e;
        return result;
    }
    for (const auto& [name, location] : source.attributeBindings) (*made)->bindAttributeLocation(name, location);
    result.program = std::make_unique<InterpretedProgram>(std::move(*made));
    return result;
}

}  // namespace

ModelShaderSeam linkedModelSeam() {
    ModelShaderSeam seam;
    seam.compile = compileWithInterpreter;
    seam.draw = drawWithShaders;
    return seam;
}

EngineCapabilities modelCapabilities() {
    EngineCapabilities caps;
    caps.glVersion = 45;
    caps.glslVersion = 450;
    caps.limits["GL_MAX_VERTEX_ATTRIBS"] = kMaxVertexAttributes;
    caps.limits["GL_MAX_DRAW_BUFFERS"] = kMaxColorOutputs;
    // drawWithShaders carries up to 128 varying slots (shader_draw.h), llvmpipe's
    // GL_MAX_VARYING_COMPONENTS too.
    caps.limits["GL_MAX_VARYING_COMPONENTS"] = 128;
    caps.limits["GL_MAX_VARYING_FLOATS"] = 128;
    // glslang parses arrays of arrays (GLSL 4.30 core) and the interpreter runs
    // them (tests/shader_control_test.cpp).
    caps.extensions.insert("GL_ARB_arrays_of_arrays");
    // Its layout(location) on varyings, in one linked program (the interpreter
    // matches varyings by name, then by location); program pipelines are commands
    // the runner does not cover (shader_test.cpp).
    caps.extensions.insert("GL_ARB_separate_shader_objects");
    caps.extensions.insert("GL_ARB_explicit_attrib_location");  // layout(location), core in 3.30
    return caps;
}

}  // namespace pl::shadertest
