// The .shader_test parser: sections, [require], [vertex data] and [test] lines,
// following piglit's tests/shaders/shader_runner.c (process_test_script,
// process_requirement, set_uniform, the [test] command list) and
// tests/util/piglit-vbo.cpp (the column format).
#include "shader_test/shader_test.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "shader_test/shader_test_lexing.h"
#include "util/file_fence.h"
#include "util/safe_text.h"

namespace pl::shadertest {

bool compareInts(int left, Comparison cmp, int right) {
    switch (cmp) {
    case Comparison::Equal: return left == right;
    case Comparison::NotEqual: return left != right;
    case Comparison::Less: return left < right;
    case Comparison::LessEqual: return left <= right;
    case Comparison::Greater: return left > right;
    case Comparison::GreaterEqual: return left >= right;
    }
    return false;
}

const char* comparisonText(Comparison cmp) {
    switch (cmp) {
    case Comparison::Equal: return "==";
    case Comparison::NotEqual: return "!=";
    case Comparison::Less: return "<";
    case Comparison::LessEqual: return "<=";
    case Comparison::Greater: return ">";
    case Comparison::GreaterEqual: return ">=";
    }
    return "?";
}

// required_gl_version_from_glsl_version in shader_runner.c.
static int glVersionForGlsl(int glsl) {
    switch (glsl) {
    case 100: return 20;
    case 110: return 20;
    case 120: return 21;
    case 130: return 30;
    case 140: return 31;
    case 150: return 32;
    case 330: return 33;
    case 400: return 40;
    case 410: return 41;
    case 420: return 42;
    case 430: return 43;
    case 440: return 44;
    case 450: return 45;
    case 460: return 46;
    default: return 0;
    }
}

int requiredGlVersion(const Requirements& r) {
    int gl = r.gl && (r.glComparison == Comparison::GreaterEqual || r.glComparison == Comparison::Greater ||
                      r.glComparison == Comparison::Equal)
                 ? r.gl->number
                 : 10;
    if (r.glsl && !r.glsl->es) gl = std::max(gl, glVersionForGlsl(r.glsl->number));
    return gl;
}

bool wantsCoreProfile(const Requirements& r) {
    bool compatOnly = r.gl && r.gl->compat;
    return requiredGlVersion(r) >= 31 && !compatOnly;
}

namespace {

using namespace lexing;


class Parser {
public:
    Parser(const std::string& text, const std::string& path) : text_(text), path_(path) {}
    Expected<ShaderTest> run();

private:
    enum class Section { None, Require, Vertex, Passthrough, Fragment, VertexData, Test, Other };

    Error errorAt(int line, const std::string& what, const std::string& hint = "") const {
        return Error{path_ + ":" + std::to_string(line), what, hint};
    }
    void markUnsupported(int line, const std::string& why) {
        if (test_.unsupported.empty()) test_.unsupported = "line " + std::to_string(line) + ": " + why;
    }
    void closeShader();
    std::optional<Error> requirementLine(std::string_view line, int lineNumber);
    std::optional<Error> vertexDataLine(std::string_view line, int lineNumber);
    std::optional<Error> testLine(std::string_view line, int lineNumber);
    std::optional<Error> uniformCommand(std::string_view rest, Command& c);
    std::optional<Error> numbers(std::string_view rest, int wanted, int atMost, Command& c, const char* form);

    const std::string& text_;
    std::string path_;
    ShaderTest test_;
    Section section_ = Section::None;
    // The shader section being read: where its text starts in the file.
    size_t shaderStart_ = 0;
    int shaderFirstLine_ = 0;
    size_t lineStart_ = 0;  // where the line being read starts
};

std::optional<Error> parseVersion(std::string_view s, Comparison& cmp, Version& v, bool glsl, int line,
                                  const std::string& path) {
    s = skipSpace(s);
    v.core = startsWith(s, "CORE", &s);
    s = skipSpace(s);
    v.compat = startsWith(s, "COMPAT", &s);
    s = skipSpace(s);
    v.es = startsWith(s, "ES", &s);
    s = skipSpace(s);
    static const std::pair<const char*, Comparison> ops[] = {
        {"==", Comparison::Equal},     {"!=", Comparison::NotEqual},    {"<=", Comparison::LessEqual},
        {">=", Comparison::GreaterEqual}, {"<", Comparison::Less},     {">", Comparison::Greater}};
    bool found = false;
    for (auto& [text, op] : ops)
        if (startsWith(s, text, &s)) {
            cmp = op;
            found = true;
            break;
        }
    Error bad{path + ":" + std::to_string(line), "a version requirement needs a comparison and a version",
              glsl ? "e.g. GLSL >= 1.30" : "e.g. GL >= 3.1"};
    if (!found) return bad;
    s = trim(s);
    size_t dot = s.find('.');
    if (dot == std::string_view::npos || dot == 0 || dot + 1 >= s.size()) return bad;
    int major = 0, minor = 0;
    for (size_t i = 0; i < dot; ++i) {
        if (!std::isdigit(static_cast<unsigned char>(s[i])) || major > 99) return bad;
        major = major * 10 + (s[i] - '0');
    }
    for (size_t i = dot + 1; i < s.size(); ++i) {
        if (!std::isdigit(static_cast<unsigned char>(s[i])) || minor > 999) return bad;
        minor = minor * 10 + (s[i] - '0');
    }
    v.number = glsl ? major * 100 + minor : major * 10 + minor;
    return std::nullopt;
}

std::optional<Error> Parser::requirementLine(std::string_view line, int n) {
    // As process_requirement: lines it does not know are ignored (some piglit
    // files carry comments there without '#').
    std::string_view rest;
    if (startsWith(line, "GLSL", &rest)) {
        Comparison cmp;
        Version v;
        if (auto e = parseVersion(rest, cmp, v, true, n, path_)) return e;
        if (cmp != Comparison::GreaterEqual) {
            markUnsupported(n, "a GLSL requirement other than >= (shader_runner fails it)");
            return std::nullopt;
        }
        test_.require.glsl = v;
        if (v.es) markUnsupported(n, "GLSL ES");
    } else if (startsWith(line, "GL_MAX_", nullptr) || startsWith(line, "GL_NUM_", nullptr)) {
        size_t space = line.find_first_of(" \t<>=!");
        Requirements::Limit limit;
        limit.name = std::string(line.substr(0, space));
        limit.line = n;
        std::string_view tail = skipSpace(line.substr(space == std::string_view::npos ? line.size() : space));
        static const std::pair<const char*, Comparison> ops[] = {
            {"==", Comparison::Equal},        {"!=", Comparison::NotEqual}, {"<=", Comparison::LessEqual},
            {">=", Comparison::GreaterEqual}, {"<", Comparison::Less},     {">", Comparison::Greater}};
        bool found = false;
        for (auto& [text, op] : ops)
            if (startsWith(tail, text, &tail)) {
                limit.comparison = op;
                found = true;
                break;
            }
        auto tokens = numberTokens(tail);
        if (!found || tokens.size() != 1 || !parseIntToken(tokens[0], limit.value))
            return errorAt(n, "a limit needs a comparison and a number", "e.g. GL_MAX_VERTEX_ATTRIBS >= 16");
        test_.require.limits.push_back(limit);
    } else if (startsWith(line, "GL_", nullptr)) {
        test_.require.extensions.push_back(std::string(trim(line.substr(0, line.find_first_of(" \t")))));
    } else if (startsWith(line, "!GL_", nullptr)) {
        test_.require.absentExtensions.push_back(std::string(trim(line.substr(1, line.find_first_of(" \t") - 1))));
    } else if (startsWith(line, "GL", &rest)) {
        Comparison cmp;
        Version v;
        if (auto e = parseVersion(rest, cmp, v, false, n, path_)) return e;
        test_.require.gl = v;
        test_.require.glComparison = cmp;
        if (v.es) markUnsupported(n, "GL ES");
    } else if (startsWith(line, "SIZE", &rest)) {
        auto tokens = numberTokens(rest);
        int32_t w = 0, h = 0;
        if (tokens.size() != 2 || !parseIntToken(tokens[0], w) || !parseIntToken(tokens[1], h) || w < 1 ||
            h < 1 || w > kMaxWindowSize || h > kMaxWindowSize)
            return errorAt(n, "SIZE needs a width and a height, 1 to " + std::to_string(kMaxWindowSize),
                           "e.g. SIZE 256 256");
        test_.require.width = w;
        test_.require.height = h;
    } else if (startsWith(line, "depthbuffer", nullptr)) {
        test_.require.depthBuffer = true;
    } else if (startsWith(line, "SSO", nullptr) || startsWith(line, "SEPARABLE PROGRAM", nullptr)) {
        markUnsupported(n, "separate shader objects (" + std::string(line) + ")");
    } else if (startsWith(line, "SPIRV", nullptr)) {
        markUnsupported(n, "SPIR-V (" + std::string(line) + ")");
    } else if (startsWith(line, "INT ", nullptr)) {
        markUnsupported(n, "an INT requirement (" + std::string(line) + ")");
    }
    return std::nullopt;
}


std::optional<Error> Parser::vertexDataLine(std::string_view line, int n) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) return std::nullopt;
    if (!test_.vertexData) {
        test_.vertexData.emplace();
        test_.vertexData->line = n;
        for (const std::string& header : numberTokens(line)) {
            if (header.find("/half/") != std::string::npos) {
                markUnsupported(n, "a half-float vertex attribute (" + header + ")");
                test_.vertexData->columns.clear();
                return std::nullopt;
            }
            std::string why;
            auto column = parseColumn(header, why);
            if (!column)
                return errorAt(n, "vertex data column '" + escapeForMessage(header, 80) + "': " + why,
                               "columns are name[index]/gltype/glsltype[/matrix column], e.g. piglit_vertex/float/vec4");
            test_.vertexData->columns.push_back(*column);
        }
        return std::nullopt;
    }
    if (!test_.unsupported.empty() && test_.vertexData->columns.empty()) return std::nullopt;
    if (test_.vertexData->values.size() >= kMaxVertexRows)
        return errorAt(n, "more than " + std::to_string(kMaxVertexRows) + " rows of vertex data", "");
    auto tokens = numberList(line);
    std::vector<double> row;
    size_t t = 0;
    for (const VertexColumn& c : test_.vertexData->columns) {
        for (int k = 0; k < c.rows; ++k, ++t) {
            if (t >= tokens.size())
                return errorAt(n, "a vertex data row with too few numbers",
                               "each row needs one number per component of every column");
            if (c.glType == "float") {
                float f;
                if (!parseFloatToken(tokens[t], f)) return errorAt(n, "'" + escapeForMessage(tokens[t], 40) + "' is not a float");
                row.push_back(f);
            } else if (c.glType == "double") {
                double d;
                if (!parseDoubleToken(tokens[t], d)) return errorAt(n, "'" + escapeForMessage(tokens[t], 40) + "' is not a double");
                row.push_back(d);
            } else if (c.glType == "uint" || c.glType == "ubyte" || c.glType == "ushort") {
                uint32_t u;
                uint32_t max = c.glType == "uint" ? 0xFFFFFFFFu : c.glType == "ushort" ? 0xFFFFu : 0xFFu;
                if (!parseUintToken(tokens[t], u) || u > max)
                    return errorAt(n, "'" + escapeForMessage(tokens[t], 40) + "' is not a " + c.glType);
                row.push_back(u);
            } else {
                int32_t i;
                int32_t lo = c.glType == "int" ? INT32_MIN : c.glType == "short" ? -32768 : -128;
                int32_t hi = c.glType == "int" ? INT32_MAX : c.glType == "short" ? 32767 : 127;
                if (!parseIntToken(tokens[t], i) || i < lo || i > hi)
                    return errorAt(n, "'" + escapeForMessage(tokens[t], 40) + "' is not a " + c.glType);
                row.push_back(i);
            }
        }
    }
    test_.vertexData->values.push_back(std::move(row));
    return std::nullopt;
}

std::optional<Error> Parser::numbers(std::string_view rest, int wanted, int atMost, Command& c, const char* form) {
    auto tokens = numberList(rest);
    if (int(tokens.size()) < wanted)
        return errorAt(c.line, "expected " + std::to_string(wanted) + (atMost > wanted ? " or more" : "") +
                                   " numbers", std::string("the form is: ") + form);
    if (int(tokens.size()) > atMost) tokens.resize(size_t(atMost));  // parse_floats reads no more
    c.numberCount = int(tokens.size());
    for (size_t i = 0; i < tokens.size(); ++i)
        if (!parseDoubleToken(tokens[i], c.numbers[i]))
            return errorAt(c.line, "'" + escapeForMessage(tokens[i], 40) + "' is not a number", std::string("the form is: ") + form);
    return std::nullopt;
}

std::optional<Error> Parser::uniformCommand(std::string_view rest, Command& c) {
    auto tokens = numberTokens(rest);
    if (tokens.size() < 2) return errorAt(c.line, "a uniform command needs a type, a name and values", "e.g. uniform vec4 color 1 0 0 1");
    c.uniformType = tokens[0];
    c.uniformName = tokens[1];
    const std::string& type = c.uniformType;
    UniformValue& v = c.uniform;
    auto digit = [](char ch) { return ch >= '2' && ch <= '4' ? ch - '0' : 0; };
    std::string shape;
    if (type == "float" || type == "double" || type == "int" || type == "uint") {
        v.base = type == "float" ? UniformBase::Float : type == "double" ? UniformBase::Double
                 : type == "int" ? UniformBase::Int : UniformBase::Uint;
    } else {
        struct Prefix { const char* text; UniformBase base; bool matrix; };
        static const Prefix prefixes[] = {{"dmat", UniformBase::Double, true}, {"mat", UniformBase::Float, true},
                                          {"dvec", UniformBase::Double, false}, {"ivec", UniformBase::Int, false},
                                          {"uvec", UniformBase::Uint, false},  {"vec", UniformBase::Float, false}};
        const Prefix* found = nullptr;
        for (const Prefix& p : prefixes)
            if (type.rfind(p.text, 0) == 0) { found = &p; break; }
        if (!found) {
            markUnsupported(c.line, "uniform type '" + escapeForMessage(type, 40) + "'");
            return std::nullopt;
        }
        shape = type.substr(std::strlen(found->text));
        v.base = found->base;
        if (!found->matrix) {
            if (shape.size() != 1 || !digit(shape[0])) return errorAt(c.line, "uniform type '" + escapeForMessage(type, 40) + "' is not a GLSL type");
            v.rows = digit(shape[0]);
        } else if (shape.size() == 1 && digit(shape[0])) {
            v.columns = v.rows = digit(shape[0]);
        } else if (shape.size() == 3 && shape[1] == 'x' && digit(shape[0]) && digit(shape[2])) {
            v.columns = digit(shape[0]);  // matCxR: C columns of R rows
            v.rows = digit(shape[2]);
        } else {
            return errorAt(c.line, "uniform type '" + escapeForMessage(type, 40) + "' is not a GLSL type");
        }
    }
    size_t count = size_t(v.count());
    {
        size_t afterType = rest.find(tokens[0]) + tokens[0].size();
        std::vector<std::string> values = numberList(rest.substr(rest.find(tokens[1], afterType) + tokens[1].size()));
        tokens.resize(2);
        tokens.insert(tokens.end(), values.begin(), values.end());
    }
    if (tokens.size() - 2 < count)
        return errorAt(c.line, "uniform " + type + " needs " + std::to_string(count) + " values, the line has " +
                                   std::to_string(tokens.size() - 2));
    for (size_t i = 0; i < count; ++i) {
        const std::string& t = tokens[i + 2];
        bool ok = false;
        switch (v.base) {
        case UniformBase::Float: { float f; ok = parseFloatToken(t, f); v.floats.push_back(f); break; }
        case UniformBase::Double: { double d; ok = parseDoubleToken(t, d); v.doubles.push_back(d); break; }
        case UniformBase::Int: { int32_t x; ok = parseIntToken(t, x); v.ints.push_back(x); break; }
        case UniformBase::Uint: { uint32_t x; ok = parseUintToken(t, x); v.uints.push_back(x); break; }
        }
        if (!ok) return errorAt(c.line, "'" + escapeForMessage(t, 40) + "' is not a value of uniform type " + type);
    }
    return std::nullopt;
}

std::optional<Error> Parser::testLine(std::string_view raw, int n) {
    std::string_view line = trim(raw);
    if (line.empty() || line[0] == '#') return std::nullopt;
    // A comment after a command ends it (no command here takes a '#').
    line = trim(line.substr(0, line.find('#')));
    // Once the test is a skip, what follows is not read (it may use commands
    // this runner does not know the forms of).
    if (!test_.unsupported.empty()) return std::nullopt;
    if (test_.commands.size() >= kMaxCommands)
        return errorAt(n, "more than " + std::to_string(kMaxCommands) + " commands in [test]");
    Command c;
    c.line = n;
    std::string_view rest;
    auto unsupported = [&](const std::string& why) {
        markUnsupported(n, "command '" + escapeForMessage(std::string(line), 60) + "'" + (why.empty() ? "" : " (" + why + ")"));
        return std::nullopt;
    };
    if (startsWith(line, "clear color", &rest)) {
        c.kind = CommandKind::ClearColor;
        if (auto e = numbers(rest, 4, 4, c, "clear color r g b a")) return e;
    } else if (startsWith(line, "clear depth", &rest)) {
        c.kind = CommandKind::ClearDepth;
        if (auto e = numbers(rest, 1, 1, c, "clear depth d")) return e;
    } else if (line == "clear") {
        c.kind = CommandKind::Clear;
    } else if (startsWith(line, "draw rect", &rest)) {
        rest = skipSpace(rest);
        c.kind = CommandKind::DrawRect;
        if (startsWith(rest, "ortho", &rest)) {
            c.orthoRect = true;
            rest = skipSpace(rest);
        }
        if (startsWith(rest, "tex", nullptr) || startsWith(rest, "patch", nullptr)) return unsupported("");
        if (auto e = numbers(rest, 4, 4, c, "draw rect [ortho] x y w h")) return e;
    } else if (startsWith(line, "draw arrays", &rest)) {
        rest = skipSpace(rest);
        if (startsWith(rest, "instanced", nullptr)) return unsupported("instancing");
        auto tokens = numberTokens(rest);
        if (tokens.size() != 3) return errorAt(n, "draw arrays needs a mode, first and count", "e.g. draw arrays GL_TRIANGLE_FAN 0 4");
        c.kind = CommandKind::DrawArrays;
        if (tokens[0] == "GL_TRIANGLES") c.mode = DrawMode::Triangles;
        else if (tokens[0] == "GL_TRIANGLE_STRIP") c.mode = DrawMode::TriangleStrip;
        else if (tokens[0] == "GL_TRIANGLE_FAN") c.mode = DrawMode::TriangleFan;
        else return unsupported("the model draws triangles, strips and fans");
        int32_t first = 0, count = 0;
        if (!parseIntToken(tokens[1], first) || !parseIntToken(tokens[2], count) || first < 0 || count <= 0 ||
            size_t(first) + size_t(count) > kMaxVertexRows)
            return errorAt(n, "draw arrays needs first ≥ 0 and count > 0 within the vertex data");
        c.first = first;
        c.count = count;
    } else if (startsWith(line, "probe", nullptr) || startsWith(line, "relative probe", nullptr)) {
        c.kind = CommandKind::Probe;
        ProbeRegion& p = c.probe;
        rest = line;
        p.relative = startsWith(rest, "relative ", &rest);
        startsWith(rest, "probe ", &rest);
        rest = skipSpace(rest);
        if (startsWith(rest, "all ", &rest)) p.all = true;
        else if (startsWith(rest, "rect ", &rest)) p.rect = true;
        rest = skipSpace(rest);
        if (startsWith(rest, "rgba", &rest)) p.components = 4;
        else if (startsWith(rest, "rgb", &rest)) p.components = 3;
        else return unsupported("");
        if (!rest.empty() && rest[0] != ' ' && rest[0] != '\t' && rest[0] != '(') return unsupported("");
        if (p.all && p.relative) return unsupported("");
        int area = p.all ? 0 : p.rect ? 4 : 2;
        auto tokens = numberList(rest);
        if (int(tokens.size()) < area + p.components)
            return errorAt(n, "this probe needs " + std::to_string(area) + " coordinates and " +
                                  std::to_string(p.components) + " colour values",
                           "e.g. probe rgba 10 10 1.0 0.0 0.0 1.0");
        for (int i = 0; i < area; ++i)
            if (!parseDoubleToken(tokens[i], p.area[i]))
                return errorAt(n, "'" + escapeForMessage(tokens[i], 40) + "' is not a number");
        for (int i = 0; i < p.components; ++i)
            if (!parseFloatToken(tokens[area + i], p.expected[i]))
                return errorAt(n, "'" + escapeForMessage(tokens[area + i], 40) + "' is not a number");
    } else if (startsWith(line, "tolerance", &rest)) {
        c.kind = CommandKind::Tolerance;
        if (auto e = numbers(rest, 1, 4, c, "tolerance t [t t t]")) return e;
    } else if (startsWith(line, "uniform ", &rest)) {
        c.kind = CommandKind::Uniform;
        if (auto e = uniformCommand(rest, c)) return e;
    } else if (startsWith(line, "enable ", &rest) || startsWith(line, "disable ", &rest)) {
        c.kind = CommandKind::Enable;
        c.enable = line[0] == 'e';
        c.capability = std::string(trim(rest));
        if (c.capability != "GL_DEPTH_TEST") return unsupported("");
    } else if (startsWith(line, "ortho", &rest)) {
        c.kind = CommandKind::Ortho;
        if (!trim(rest).empty())
            if (auto e = numbers(rest, 4, 4, c, "ortho [left right bottom top]")) return e;
    } else if (line == "link success") {
        c.kind = CommandKind::LinkSuccess;
    } else if (line == "link error") {
        c.kind = CommandKind::LinkError;
    } else {
        return unsupported("");
    }
    test_.commands.push_back(std::move(c));
    return std::nullopt;
}

void Parser::closeShader() {
    if (section_ != Section::Vertex && section_ != Section::Fragment) return;
    ShaderSourceText source;
    source.fileName = path_;
    source.firstLine = shaderFirstLine_;
    // A section header on the file's last line, without a newline, opens an empty section.
    source.text = shaderStart_ < lineStart_ ? text_.substr(shaderStart_, lineStart_ - shaderStart_) : "";
    (section_ == Section::Vertex ? test_.vertex : test_.fragment).push_back(std::move(source));
}

Expected<ShaderTest> Parser::run() {
    test_.path = path_;
    if (text_.size() > kMaxFileBytes)
        return Error{path_, "the file is larger than " + byteSizeText(kMaxFileBytes), "piglit's largest is 326 KB"};
    if (text_.find('\0') != std::string::npos)
        return Error{path_, "the file holds a NUL byte: not a text file", ""};
    bool sawRequire = false;
    int lineNumber = 0;
    size_t pos = 0;
    while (pos <= text_.size()) {
        if (pos == text_.size()) break;
        size_t end = text_.find('\n', pos);
        if (end == std::string::npos) end = text_.size();
        ++lineNumber;
        lineStart_ = pos;
        std::string_view line(text_.data() + pos, end - pos);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        pos = end + 1;
        if (!line.empty() && line[0] == '[') {
            closeShader();
            size_t close = line.find(']');
            if (close == std::string_view::npos)
                return errorAt(lineNumber, "a section name without its closing ']'", "e.g. [fragment shader]");
            std::string name(line.substr(1, close - 1));
            if (name == "require") section_ = Section::Require, sawRequire = true;
            else if (name == "vertex shader") section_ = Section::Vertex;
            else if (name == "vertex shader passthrough") section_ = Section::Passthrough, test_.passthroughVertex = true;
            else if (name == "fragment shader") section_ = Section::Fragment;
            else if (name == "vertex data") {
                if (test_.vertexData) return errorAt(lineNumber, "a second [vertex data] section");
                section_ = Section::VertexData;
            } else if (name == "test") {
                section_ = Section::Test;
                test_.hasTestSection = true;
            } else {
                section_ = Section::Other;
                markUnsupported(lineNumber, "section [" + escapeForMessage(name, 60) + "]");
            }
            shaderStart_ = pos;
            shaderFirstLine_ = lineNumber + 1;
            continue;
        }
        std::optional<Error> e;
        switch (section_) {
        case Section::Require: {
            std::string_view t = trim(line);
            if (!t.empty() && t[0] != '#') e = requirementLine(t, lineNumber);
            break;
        }
        case Section::VertexData: e = vertexDataLine(line, lineNumber); break;
        case Section::Test: e = testLine(line, lineNumber); break;
        default: break;
        }
        if (e) return *e;
    }
    lineStart_ = text_.size();
    closeShader();
    if (!sawRequire) return Error{path_, "no [require] section", "shader_runner needs one, e.g. [require] GLSL >= 1.10"};
    if (!test_.require.glsl && test_.unsupported.empty() && (!test_.vertex.empty() || !test_.fragment.empty()))
        return Error{path_, "no GLSL requirement in [require]", "shader_runner needs one to compile, e.g. GLSL >= 1.10"};
    if (test_.vertex.empty() && !test_.passthroughVertex && test_.fragment.empty())
        markUnsupported(1, "no vertex or fragment shader");
    if (test_.vertexData && test_.unsupported.empty())
        for (const Command& c : test_.commands)
            if (c.kind == CommandKind::DrawArrays && size_t(c.first) + size_t(c.count) > test_.vertexData->values.size())
                return errorAt(c.line, "draw arrays reaches past the " + std::to_string(test_.vertexData->values.size()) +
                                           " rows of [vertex data]");
    for (const Command& c : test_.commands)
        if (c.kind == CommandKind::DrawArrays && !test_.vertexData && test_.unsupported.empty())
            return errorAt(c.line, "draw arrays without a [vertex data] section");
    return std::move(test_);
}

}  // namespace

Expected<ShaderTest> parseShaderTest(const std::string& text, const std::string& path) {
    return Parser(text, path).run();
}

Expected<ShaderTest> loadShaderTest(const std::string& path) {
    auto text = readFenced(path, FileFence{"", kMaxFileBytes, "shader test"});
    if (!text) return text.error();
    return parseShaderTest(*text, path);
}

// shader_runner's passthrough vertex shader ([vertex shader passthrough]).
static const char* const kPassthroughVertexShader =
    "#if __VERSION__ >= 130\n"
    "in vec4 piglit_vertex;\n"
    "#else\n"
    "attribute vec4 piglit_vertex;\n"
    "#endif\n"
    "void main() { gl_Position = piglit_vertex; }\n";

std::vector<ShaderSourceText> stageSources(const ShaderTest& test, bool vertexStage) {
    std::vector<ShaderSourceText> sources = vertexStage ? test.vertex : test.fragment;
    if (vertexStage && test.passthroughVertex) {
        ShaderSourceText passthrough;
        passthrough.text = kPassthroughVertexShader;
        passthrough.fileName = "<vertex shader passthrough>";
        sources.push_back(passthrough);
    }
    int glsl = test.require.glsl ? test.require.glsl->number : 110;
    for (ShaderSourceText& s : sources) {
        // compile_glsl: "#version N" is added when the text has no "#version ".
        if (s.text.find("#version ") == std::string::npos) {
            std::string version = "#version " + std::to_string(glsl);
            if (test.require.glsl && test.require.glsl->es && glsl != 100) version += " es";
            s.text = version + "\n" + s.text;
            s.prependedLines = 1;
        }
    }
    return sources;
}

ShaderPairSource pairSource(const ShaderTest& test) {
    ShaderPairSource pair;
    pair.vertex = stageSources(test, true);
    pair.fragment = stageSources(test, false);
    pair.attributeBindings = {{"piglit_vertex", 0}, {"piglit_texcoord", 1}};
    pair.compatibilityProfile = !wantsCoreProfile(test.require);
    return pair;
}

}  // namespace pl::shadertest
