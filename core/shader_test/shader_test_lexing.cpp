// Reading the pieces of a .shader_test line (shader_test_lexing.h).
#include "shader_test/shader_test_lexing.h"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace pl::shadertest::lexing {

// The text with leading spaces and tabs removed.
std::string_view skipSpace(std::string_view s) {
    size_t i = 0;
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    return s.substr(i);
}
std::string_view trim(std::string_view s) {
    s = skipSpace(s);
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
    return s;
}
// If `s` starts with `word`, the rest after it (parse_str in shader_runner).
bool startsWith(std::string_view s, std::string_view word, std::string_view* rest) {
    if (s.substr(0, word.size()) != word) return false;
    if (rest) *rest = s.substr(word.size());
    return true;
}

// Numbers in a command: separated by spaces, tabs, commas and parentheses, so
// "( 0.5 , 0.5 ) ( 1.0 , 0.0 , 0.0 )" and "0.5 0.5 1 0 0" read the same.
std::vector<std::string> numberTokens(std::string_view s) {
    std::vector<std::string> tokens;
    std::string current;
    for (char c : s) {
        if (c == ' ' || c == '\t' || c == ',' || c == '(' || c == ')') {
            if (!current.empty()) tokens.push_back(current), current.clear();
        } else {
            current += c;
        }
    }
    if (!current.empty()) tokens.push_back(current);
    return tokens;
}

// strtof_hex / strtod_hex / strtol_hex of piglit-util.h: "0x…" is an exact bit
// pattern; otherwise a decimal (a float is parsed as a double and then
// rounded, as piglit's strtod_inf does). A token parses when its start does;
// text after the number ("2.0;") ends the list (see numberList).
thread_local bool gTrailingText = false;  // set by the last parse: the token had text after its number
bool finishToken(const char* s, const char* end) {
    if (!end || end == s) return false;
    gTrailingText = *end != '\0';
    return true;
}
bool parseFloatToken(const std::string& t, float& out) {
    const char* s = t.c_str();
    char* end = nullptr;
    errno = 0;
    if (std::strncmp(s, "0x", 2) == 0) {
        unsigned long bits = std::strtoul(s, &end, 16);
        if (bits > 0xFFFFFFFFul) return false;
        uint32_t u = static_cast<uint32_t>(bits);
        std::memcpy(&out, &u, 4);
    } else {
        out = static_cast<float>(std::strtod(s, &end));
    }
    return finishToken(s, end);
}
bool parseDoubleToken(const std::string& t, double& out) {
    const char* s = t.c_str();
    char* end = nullptr;
    errno = 0;
    if (std::strncmp(s, "0x", 2) == 0) {
        uint64_t u = std::strtoull(s, &end, 16);
        std::memcpy(&out, &u, 8);
    } else {
        out = std::strtod(s, &end);
    }
    return finishToken(s, end);
}
bool parseIntToken(const std::string& t, int32_t& out) {
    const char* s = t.c_str();
    char* end = nullptr;
    errno = 0;
    if (std::strncmp(s, "0x", 2) == 0) {
        unsigned long bits = std::strtoul(s, &end, 16);
        if (bits > 0xFFFFFFFFul) return false;
        out = static_cast<int32_t>(static_cast<uint32_t>(bits));
    } else {
        long v = std::strtol(s, &end, 0);
        if (errno == ERANGE || v < INT32_MIN || v > INT32_MAX) return false;
        out = static_cast<int32_t>(v);
    }
    return finishToken(s, end);
}
bool parseUintToken(const std::string& t, uint32_t& out) {
    const char* s = t.c_str();
    char* end = nullptr;
    errno = 0;
    if (s[0] == '-') return false;
    unsigned long v = std::strtoul(s, &end, 0);
    if (errno == ERANGE || v > 0xFFFFFFFFul) return false;
    out = static_cast<uint32_t>(v);
    return finishToken(s, end);
}

// The tokens parse_floats would read: all of them, or up to and including the
// first one with text after its number.
std::vector<std::string> numberList(std::string_view s) {
    std::vector<std::string> tokens = numberTokens(s);
    for (size_t i = 0; i < tokens.size(); ++i) {
        double ignored;
        if (parseDoubleToken(tokens[i], ignored) && gTrailingText) {
            tokens.resize(i + 1);
            break;
        }
    }
    return tokens;
}

// "name[i]/gltype/glsltype[/column]" (piglit-vbo.cpp's column header).
std::optional<VertexColumn> parseColumn(const std::string& header, std::string& why) {
    VertexColumn c;
    size_t s1 = header.find('/');
    if (s1 == std::string::npos || s1 == 0) return why = "needs name/gltype/glsltype", std::nullopt;
    c.name = header.substr(0, s1);
    if (c.name.back() == ']') {
        size_t open = c.name.find('[');
        if (open == std::string::npos) return why = "an array index without '['", std::nullopt;
        int32_t index = 0;
        if (!parseIntToken(c.name.substr(open + 1, c.name.size() - open - 2), index) || index < 0 || index > 15)
            return why = "an array index that is not 0..15", std::nullopt;
        c.arrayIndex = index;
        c.name.resize(open);
    }
    size_t s2 = header.find('/', s1 + 1);
    if (s2 == std::string::npos) return why = "needs name/gltype/glsltype", std::nullopt;
    c.glType = header.substr(s1 + 1, s2 - s1 - 1);
    std::string glsl = header.substr(s2 + 1);
    std::string columnText;
    if (size_t s3 = glsl.find('/'); s3 != std::string::npos) {
        columnText = glsl.substr(s3 + 1);
        glsl.resize(s3);
    }
    static const char* const intTypes[] = {"byte", "ubyte", "short", "ushort", "int", "uint"};
    bool glInteger = false, known = c.glType == "float" || c.glType == "double";
    for (const char* t : intTypes)
        if (c.glType == t) glInteger = known = true;
    if (!known) return why = "GL type '" + c.glType + "' (float, double, int, uint, byte, ubyte, short, ushort)", std::nullopt;
    auto digit = [](char ch) { return ch >= '1' && ch <= '4' ? ch - '0' : 0; };
    if (!glsl.empty() && std::isdigit(static_cast<unsigned char>(glsl[0]))) {
        // The old form "name/float/3": a component count; the base follows the GL type.
        c.rows = digit(glsl[0]);
        if (glsl.size() != 1 || c.rows == 0) return why = "a component count that is not 1..4", std::nullopt;
        c.glslBase = c.glType == "float"    ? UniformBase::Float
                     : c.glType == "double" ? UniformBase::Double
                     : (c.glType[0] == 'u') ? UniformBase::Uint : UniformBase::Int;
    } else {
        struct Base { const char* prefix; UniformBase base; bool vector; bool matrix; };
        static const Base bases[] = {{"dvec", UniformBase::Double, true, false}, {"dmat", UniformBase::Double, false, true},
                                     {"double", UniformBase::Double, false, false},
                                     {"ivec", UniformBase::Int, true, false},  {"uvec", UniformBase::Uint, true, false},
                                     {"vec", UniformBase::Float, true, false}, {"mat", UniformBase::Float, false, true},
                                     {"int", UniformBase::Int, false, false},  {"uint", UniformBase::Uint, false, false},
                                     {"float", UniformBase::Float, false, false}};
        const Base* found = nullptr;
        for (const Base& b : bases)
            if (glsl.rfind(b.prefix, 0) == 0) { found = &b; break; }
        if (!found) return why = "GLSL type '" + glsl + "'", std::nullopt;
        std::string tail = glsl.substr(std::strlen(found->prefix));
        c.glslBase = found->base;
        if (found->vector) {
            if (tail.size() != 1 || digit(tail[0]) < 2) return why = "GLSL type '" + glsl + "'", std::nullopt;
            c.rows = digit(tail[0]);
        } else if (found->matrix) {
            if (tail.size() == 1 && digit(tail[0]) >= 2) c.cols = c.rows = digit(tail[0]);
            else if (tail.size() == 3 && tail[1] == 'x' && digit(tail[0]) >= 2 && digit(tail[2]) >= 2)
                c.cols = digit(tail[0]), c.rows = digit(tail[2]);
            else return why = "GLSL type '" + glsl + "'", std::nullopt;
        } else if (!tail.empty()) {
            return why = "GLSL type '" + glsl + "'", std::nullopt;
        }
        if ((c.glslBase == UniformBase::Int || c.glslBase == UniformBase::Uint) && !glInteger)
            return why = "an integer GLSL type needs an integer GL type", std::nullopt;
        if ((c.glslBase == UniformBase::Double) != (c.glType == "double"))
            return why = "a double GLSL type goes with GL type double, and only it (glVertexAttribLPointer)", std::nullopt;
    }
    if (!columnText.empty()) {
        int32_t column = 0;
        if (!parseIntToken(columnText, column) || column < 0 || column > 3)
            return why = "a matrix column that is not 0..3", std::nullopt;
        c.matrixColumn = column;
    }
    return c;
}

}  // namespace pl::shadertest::lexing
