#include "shader/glsl_front_end.h"

#include <mutex>
#include <regex>
#include <sstream>

#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

namespace pl::shader {

namespace {

// glslang's process-wide tables are built once and never torn down (their
// teardown is not thread-safe against other users in the process).
void initializeGlslangOnce() {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
}

std::string joinPieces(const std::vector<SourcePiece>& pieces) {
    // GLSL 4.50 §3.4 "#line L S": the next line is line L of source string S;
    // before GLSL 3.30 it was line L + 1 (the 1.10–3.20 specs), and glslang
    // follows the shader's version. So the first line of each piece is line 1
    // either way, "#line 0" is written for versions below 330.
    static const std::regex kVersion(R"((?:^|\n)[ \t]*#[ \t]*version[ \t]+(\d+))");
    std::smatch m;
    int version = 110;
    for (const SourcePiece& p : pieces)
        if (std::regex_search(p.text, m, kVersion)) {
            version = std::stoi(m[1]);
            break;
        }
    const char* firstLine = version < 330 ? "0" : "1";
    std::string text;
    for (size_t i = 0; i < pieces.size(); ++i) {
        // Piece 0 holds #version, which must come first, so it gets no #line.
        if (i > 0) text += std::string("#line ") + firstLine + " " + std::to_string(i) + "\n";
        text += pieces[i].text;
        if (!text.empty() && text.back() != '\n') text += '\n';
    }
    return text;
}

// GL_ARB_arrays_of_arrays makes arrays of arrays legal from GLSL 1.20 on; glslang
// (12.0) knows no such extension — it rejects `#extension … : require` and
// allows arrays of arrays only from #version 430, where they are core. A
// shader of version 400–420 that enables the extension is handed to glslang
// as version 430 with the #extension line commented out (same line numbers).
// Nothing else between 4.00 and 4.30 changes what a valid shader means.
// Older versions keep glslang's error (piglit has no such test in the selection).
std::string withArraysOfArrays(std::string text) {
    static const std::regex kExtension(R"(#[ \t]*extension[ \t]+GL_ARB_arrays_of_arrays\b)");
    static const std::regex kVersion4(R"(((?:^|\n)[ \t]*#[ \t]*version[ \t]+)4[012]0\b)");
    if (!std::regex_search(text, kExtension) || !std::regex_search(text, kVersion4)) return text;
    text = std::regex_replace(text, kVersion4, "$01430", std::regex_constants::format_first_only);
    return std::regex_replace(text, kExtension, "// $&");
}

}  // namespace

std::string mapGlslangLog(const std::string& log, const std::vector<SourcePiece>& pieces,
                          std::string* firstWhere) {
    // glslang writes "ERROR: S:L: 'token' : message" (S the source string after #line).
    static const std::regex kLine(R"(^(ERROR|WARNING): (\d+):(\d+): (.*)$)");
    std::istringstream in(log);
    std::string line, out;
    bool haveWhere = false;
    while (std::getline(in, line)) {
        if (line.empty() || line.find("compilation terminated") != std::string::npos) continue;
        if (line.rfind("ERROR: ", 0) == 0 && line.find("compilation errors") != std::string::npos) continue;
        std::smatch m;
        if (std::regex_match(line, m, kLine)) {
            size_t piece = std::stoul(m[2]);
            std::string name = piece < pieces.size() ? pieces[piece].name : "<source " + m[2].str() + ">";
            std::string where = name + ":" + m[3].str();
            if (firstWhere && !haveWhere && m[1] == "ERROR") {
                *firstWhere = where;
                haveWhere = true;
            }
            line = where + ": " + (m[1] == "WARNING" ? "warning: " : "") + m[4].str();
        }
        if (!out.empty()) out += '\n';
        out += line;
    }
    return out;
}

LinkedShaders::~LinkedShaders() = default;
glslang::TIntermediate* LinkedShaders::vertex() const { return program_->getIntermediate(EShLangVertex); }
glslang::TIntermediate* LinkedShaders::fragment() const { return program_->getIntermediate(EShLangFragment); }

Expected<std::unique_ptr<LinkedShaders>> compileAndLink(std::vector<SourcePiece> vertex,
                                                        std::vector<SourcePiece> fragment) {
    initializeGlslangOnce();
    std::unique_ptr<LinkedShaders> linked(new LinkedShaders);
    linked->vertexPieces_ = std::move(vertex);
    linked->fragmentPieces_ = std::move(fragment);
    linked->program_ = std::make_unique<glslang::TProgram>();
    auto compile = [&](EShLanguage stage, const std::vector<SourcePiece>& pieces,
                       std::unique_ptr<glslang::TShader>& shader) -> std::optional<Error> {
        shader = std::make_unique<glslang::TShader>(stage);
        std::string text = withArraysOfArrays(joinPieces(pieces));
        const char* strings[] = {text.c_str()};
        shader->setStrings(strings, 1);
        // No setEnvClient/setEnvTarget: plain OpenGL GLSL as a GL driver compiles it
        // (glslangValidator without -G/-V). Setting EShClientOpenGL would apply
        // ARB_gl_spirv's rules (explicit locations, no compatibility profile),
        // which piglit's GLSL 1.10 tests would fail.
        const EShMessages messages = EShMsgDefault;
        // Default #version 110 (GLSL 4.50 §3.3: a shader without #version is 1.10).
        if (!shader->parse(GetDefaultResources(), 110, ENoProfile, false, false, messages)) {
            std::string where = pieces.empty() ? "" : pieces.back().name;
            std::string what = mapGlslangLog(shader->getInfoLog(), pieces, &where);
            if (what.rfind(where + ": ", 0) == 0) what.erase(0, where.size() + 2);  // Error::message adds it
            return Error{where, what.empty() ? "shader failed to compile" : what, "fix the shader at that line"};
        }
        linked->program_->addShader(shader.get());
        return std::nullopt;
    };
    if (auto e = compile(EShLangVertex, linked->vertexPieces_, linked->vs_)) return *e;
    if (auto e = compile(EShLangFragment, linked->fragmentPieces_, linked->fs_)) return *e;
    if (!linked->program_->link(EShMsgDefault)) {
        std::string names = (linked->vertexPieces_.empty() ? "?" : linked->vertexPieces_.back().name) + " + " +
                            (linked->fragmentPieces_.empty() ? "?" : linked->fragmentPieces_.back().name);
        return Error{names, std::string("link failed: ") + linked->program_->getInfoLog(),
                     "make the stages' in/out declarations agree"};
    }
    return linked;
}

}  // namespace pl::shader
