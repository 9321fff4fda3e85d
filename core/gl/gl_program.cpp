#include "gl/gl_program.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

namespace pl::gl {

namespace {

Expected<std::string> readFile(const std::string& path, const std::string& shownAs) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        return Error{shownAs, "cannot read shader file " + path,
                     "set PIPELENS_DATA_DIR to the folder that holds shaders/"};
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::string lastComponent(std::string dir) {
    while (dir.size() > 1 && dir.back() == '/') dir.pop_back();
    size_t slash = dir.find_last_of('/');
    return slash == std::string::npos ? dir : dir.substr(slash + 1);
}

std::string stageName(GLenum stage) {
    return stage == GL_VERTEX_SHADER ? "vertex" : stage == GL_FRAGMENT_SHADER ? "fragment" : "shader";
}

std::string shaderLog(GLuint shader) {
    GLint length = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetShaderInfoLog(shader, length, nullptr, log.data());
    log.resize(std::char_traits<char>::length(log.c_str()));
    return log;
}

std::string programLog(GLuint program) {
    GLint length = 0;
    glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    glGetProgramInfoLog(program, length, nullptr, log.data());
    log.resize(std::char_traits<char>::length(log.c_str()));
    return log;
}

}  // namespace

std::string assembleSource(const std::vector<SourcePiece>& pieces) {
    std::string text;
    for (size_t i = 0; i < pieces.size(); ++i) {
        // GLSL 4.50 §3.4: after "#line L S" the next line is line L of source
        // string S (C semantics; tests/gl_engine_test.cpp checks Mesa agrees).
        // Piece 0 holds #version, which must come first, so it gets no #line.
        if (i > 0) text += "#line 1 " + std::to_string(i) + "\n";
        text += pieces[i].text;
        if (!text.empty() && text.back() != '\n') text += '\n';
    }
    return text;
}

std::string mapCompileLog(const std::string& log, const std::vector<SourcePiece>& pieces,
                          std::string* firstWhere) {
    // Mesa writes "S:L(C): error: message" (S the source string, L the line).
    static const std::regex kLine(R"(^(\d+):(\d+)\((\d+)\): (.*)$)");
    std::istringstream in(log);
    std::string line, out;
    bool haveWhere = false;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::smatch m;
        if (std::regex_match(line, m, kLine)) {
            size_t piece = std::stoul(m[1]);
            std::string name = piece < pieces.size() ? pieces[piece].name : "<source " + m[1].str() + ">";
            std::string where = name + ":" + m[2].str();
            if (firstWhere && !haveWhere && m[4].str().find("error") != std::string::npos) {
                *firstWhere = where;
                haveWhere = true;
            }
            line = where + "(" + m[3].str() + "): " + m[4].str();
        }
        if (!out.empty()) out += '\n';
        out += line;
    }
    return out;
}

Expected<GLuint> buildProgram(const std::vector<StageSource>& stages,
                              const std::vector<std::string>& xfbVaryings) {
    GLuint program = glCreateProgram();
    std::vector<GLuint> shaders;
    auto cleanUp = [&] {
        for (GLuint s : shaders) glDeleteShader(s);
        glDeleteProgram(program);
    };
    for (const StageSource& stage : stages) {
        GLuint shader = glCreateShader(stage.stage);
        shaders.push_back(shader);
        std::string text = assembleSource(stage.pieces);
        const char* source = text.c_str();
        glShaderSource(shader, 1, &source, nullptr);
        glCompileShader(shader);
        GLint ok = GL_FALSE;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            std::string where = stage.pieces.empty() ? "" : stage.pieces.back().name;
            std::string what = mapCompileLog(shaderLog(shader), stage.pieces, &where);
            cleanUp();
            return Error{where, what.empty() ? stageName(stage.stage) + " shader failed to compile" : what,
                         "fix the shader at that line"};
        }
        glAttachShader(program, shader);
    }
    if (!xfbVaryings.empty()) {
        // Captured by name at link time: STACK.md found layout(xfb_offset) on a
        // redeclared gl_Position silently ignored by Mesa 22.3.
        std::vector<const char*> names;
        for (const std::string& v : xfbVaryings) names.push_back(v.c_str());
        glTransformFeedbackVaryings(program, GLsizei(names.size()), names.data(), GL_INTERLEAVED_ATTRIBS);
    }
    glLinkProgram(program);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        std::string names;
        for (const StageSource& stage : stages)
            names += (names.empty() ? "" : " + ") + (stage.pieces.empty() ? "?" : stage.pieces.back().name);
        std::string log = programLog(program);
        cleanUp();
        return Error{names, "link failed: " + log, "make the stages' in/out declarations agree"};
    }
    for (GLuint s : shaders) {
        glDetachShader(program, s);
        glDeleteShader(s);
    }
    return program;
}

Program::~Program() {
    if (id_) glDeleteProgram(id_);
}

GLint Program::uniform(const std::string& name) {
    auto it = locations_.find(name);
    if (it != locations_.end()) return it->second;
    GLint location = glGetUniformLocation(id_, name.c_str());
    locations_.emplace(name, location);
    return location;
}

const std::vector<std::string>& litXfbVaryings() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n{"gl_Position"};
        for (int v = 0; v < kVaryingCount; ++v) n.push_back(varyingName(Varying(v)));
        return n;
    }();
    return names;
}

LitProgramCache::LitProgramCache(std::string shaderDir)
    : shaderDir_(std::move(shaderDir)), displayDir_(lastComponent(shaderDir_)) {}

Expected<Program*> LitProgramCache::get(const RenderSettings& settings, LitVariant variant) {
    // The define set, shared by both stages; it is also the cache key.
    auto qualifierDefines = [](const RenderSettings& s) {
        std::string d;
        for (int v = 0; v < kVaryingCount; ++v)
            d += std::string("#define QUALIFIER_") + varyingName(Varying(v)) + " " +
                 qualifierName(s.qualifier(Varying(v))) + "\n";
        return d;
    };
    // The count-only program is one for all settings (the default qualifiers,
    // no GOURAUD): they change what the vertex stage hands on, not gl_Position,
    // and its fragments end at once — one compile, not one more per variant.
    if (variant == LitVariant::CountOnly) return getDefines(qualifierDefines(RenderSettings{}) + "#define PROBE_COUNT_ONLY\n");
    std::string defines = qualifierDefines(settings);
    if (settings.shadingRate == ShadingRate::PerVertex) defines += "#define GOURAUD\n";
    if (variant == LitVariant::Probe)
        defines += "#define PROBE\n#define PROBE_CAPACITY " + std::to_string(kProbeCapacity) + "\n";
    return getDefines(defines);
}

Expected<Program*> LitProgramCache::getDefines(const std::string& defines) {
    if (auto it = programs_.find(defines); it != programs_.end()) return it->second.get();

    auto file = [&](const std::string& name) -> Expected<SourcePiece> {
        std::string shown = displayDir_ + "/" + name;
        Expected<std::string> text = readFile(shaderDir_ + "/" + name, shown);
        if (!text) return text.error();
        return SourcePiece{shown, *text};
    };
    Expected<SourcePiece> probeGlsl = file("probe.glsl");
    Expected<SourcePiece> shading = file("shading.glsl");
    Expected<SourcePiece> vert = file("lit.vert");
    Expected<SourcePiece> frag = file("lit.frag");
    for (const auto* piece : {&probeGlsl, &shading, &vert, &frag})
        if (!*piece) return piece->error();

    // Each stage: version and defines, probe.glsl (its hooks, or empty macros),
    // shading.glsl, then the stage's own file.
    const std::string version = "#version 450 core\n";
    StageSource vs{GL_VERTEX_SHADER,
                   {{"<defines>", version + defines + "#define STAGE_VERTEX\n"}, *probeGlsl, *shading, *vert}};
    StageSource fs{GL_FRAGMENT_SHADER,
                   {{"<defines>", version + defines + "#define STAGE_FRAGMENT\n"}, *probeGlsl, *shading, *frag}};
    Expected<GLuint> id = buildProgram({vs, fs}, litXfbVaryings());
    if (!id) return id.error();
    auto& slot = programs_[defines];
    slot = std::make_unique<Program>(*id);
    return slot.get();
}

}  // namespace pl::gl
