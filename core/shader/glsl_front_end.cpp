#include "shader/glsl_front_end.h"

#include <algorithm>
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

int versionOf(const std::vector<SourcePiece>& pieces, size_t first, size_t end) {
    static const std::regex kVersion(R"((?:^|\n)[ \t]*#[ \t]*version[ \t]+(\d+))");
    std::smatch m;
    for (size_t i = first; i < end; ++i)
        if (std::regex_search(pieces[i].text, m, kVersion)) return std::stoi(m[1]);
    return 110;
}

// Pieces [first, end) (one compilation unit) as one string. GLSL 4.50 §3.4
// "#line L S": the next line is line L of source string S; before GLSL 3.30 it
// was line L + 1 (the 1.10–3.20 specs), and glslang follows the shader's
// version. So every piece after the first starts with "#line 1 <its index>"
// ("#line 0" below 330): a message's string number is the piece's index in the
// stage's list. The unit's first piece holds #version, which must come first
// (comments may precede it): there the #line goes after the #version line.
std::string joinPieces(const std::vector<SourcePiece>& pieces, size_t first, size_t end) {
    static const std::regex kVersionLine(R"((?:^|\n)[ \t]*#[ \t]*version[^\n]*\n)");
    const bool before330 = versionOf(pieces, first, end) < 330;
    auto lineDirective = [&](long nextLine, size_t piece) {
        return "#line " + std::to_string(before330 ? nextLine - 1 : nextLine) + " " + std::to_string(piece) + "\n";
    };
    std::string text;
    for (size_t i = first; i < end; ++i) {
        std::string piece = pieces[i].text;
        if (!piece.empty() && piece.back() != '\n') piece += '\n';
        if (i > first) {
            text += lineDirective(1, i);
        } else if (i > 0) {
            std::smatch m;
            if (std::regex_search(piece, m, kVersionLine)) {
                const size_t after = size_t(m.position(0) + m.length(0));
                const long nextLine = 1 + long(std::count(piece.begin(), piece.begin() + long(after), '\n'));
                piece.insert(after, lineDirective(nextLine, i));
            } else {
                piece = lineDirective(1, i) + piece;
            }
        }
        text += piece;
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
    auto compileUnit = [&](EShLanguage stage, const std::vector<SourcePiece>& pieces, size_t first,
                           size_t end) -> std::optional<Error> {
        auto shader = std::make_unique<glslang::TShader>(stage);
        std::string text = withArraysOfArrays(joinPieces(pieces, first, end));
        const char* strings[] = {text.c_str()};
        shader->setStrings(strings, 1);
        // ftransform() (GLSL 1.10 §8.5: the vertex transformed exactly as the fixed
        // function does it, gl_ModelViewProjectionMatrix · gl_Vertex) is a call glslang
        // declares but gives no body, so the interpreter would run nothing for it:
        // here it is that product, as a macro before the text (a preamble keeps the
        // shader's own line numbers). Where the compatibility built-ins do not exist
        // the expansion fails to compile, as ftransform() itself must.
        if (stage == EShLangVertex) shader->setPreamble("#define ftransform() (gl_ModelViewProjectionMatrix * gl_Vertex)\n");
        // No setEnvClient/setEnvTarget: plain OpenGL GLSL as a GL driver compiles it
        // (glslangValidator without -G/-V). Setting EShClientOpenGL would apply
        // ARB_gl_spirv's rules (explicit locations, no compatibility profile),
        // which piglit's GLSL 1.10 tests would fail.
        const EShMessages messages = EShMsgDefault;
        // Default #version 110 (GLSL 4.50 §3.3: a shader without #version is 1.10).
        if (!shader->parse(GetDefaultResources(), 110, ENoProfile, false, false, messages)) {
            std::string where = pieces[end - 1].name;
            std::string what = mapGlslangLog(shader->getInfoLog(), pieces, &where);
            if (what.rfind(where + ": ", 0) == 0) what.erase(0, where.size() + 2);  // Error::message adds it
            return Error{where, what.empty() ? "shader failed to compile" : what, "fix the shader at that line"};
        }
        linked->program_->addShader(shader.get());
        linked->units_.push_back(std::move(shader));
        return std::nullopt;
    };
    auto compile = [&](EShLanguage stage, const std::vector<SourcePiece>& pieces) -> std::optional<Error> {
        if (pieces.empty()) return compileUnit(stage, {SourcePiece{}}, 0, 1);
        size_t first = 0;
        for (size_t i = 1; i <= pieces.size(); ++i)
            if (i == pieces.size() || pieces[i].newUnit) {
                if (auto e = compileUnit(stage, pieces, first, i)) return e;
                first = i;
            }
        return std::nullopt;
    };
    if (auto e = compile(EShLangVertex, linked->vertexPieces_)) return *e;
    if (auto e = compile(EShLangFragment, linked->fragmentPieces_)) return *e;
    if (!linked->program_->link(EShMsgDefault)) {
        std::string names = (linked->vertexPieces_.empty() ? "?" : linked->vertexPieces_.back().name) + " + " +
                            (linked->fragmentPieces_.empty() ? "?" : linked->fragmentPieces_.back().name);
        return Error{names, std::string("link failed: ") + linked->program_->getInfoLog(),
                     "make the stages' in/out declarations agree"};
    }
    return linked;
}

}  // namespace pl::shader
