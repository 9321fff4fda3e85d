#include "gl/gl_user_program.h"

#include <algorithm>

#include "gl/gl_program.h"
#include "uniforms.h"

namespace pl::gl {

namespace {

std::string infoLog(GLuint object, bool program) {
    GLint length = 0;
    if (program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    if (program) glGetProgramInfoLog(object, length, nullptr, log.data());
    else glGetShaderInfoLog(object, length, nullptr, log.data());
    log.resize(std::char_traits<char>::length(log.c_str()));
    return log;
}

}  // namespace

Expected<GLuint> buildUserProgram(const ShaderPairFiles& pair) {
    GLuint program = glCreateProgram();
    std::vector<GLuint> shaders;
    auto cleanUp = [&] {
        for (GLuint s : shaders) glDeleteShader(s);
        glDeleteProgram(program);
    };
    const struct {
        GLenum stage;
        const std::string& name;
        const std::string& text;
    } stages[] = {{GL_VERTEX_SHADER, pair.vertexName, pair.vertexText},
                  {GL_FRAGMENT_SHADER, pair.fragmentName, pair.fragmentText}};
    for (const auto& stage : stages) {
        GLuint shader = glCreateShader(stage.stage);
        shaders.push_back(shader);
        // One source string (number 0): Mesa's "0:L(C): error" is line L of the file.
        const std::vector<SourcePiece> pieces{{stage.name, stage.text}};
        const std::string text = assembleSource(pieces);
        const char* source = text.c_str();
        glShaderSource(shader, 1, &source, nullptr);
        glCompileShader(shader);
        GLint ok = GL_FALSE;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            std::string where = stage.name;
            std::string what = mapCompileLog(infoLog(shader, false), pieces, &where);
            cleanUp();
            return Error{where, what.empty() ? "the shader failed to compile" : what, "fix the shader"};
        }
        glAttachShader(program, shader);
    }
    for (GLuint location = 0; location < 4; ++location)
        glBindAttribLocation(program, location, kAttributeNames[location]);
    glLinkProgram(program);
    GLint ok = GL_FALSE;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        std::string log = infoLog(program, true);
        cleanUp();
        return Error{pair.vertexName + " + " + pair.fragmentName, "link failed: " + log,
                     "make the stages' in/out declarations agree"};
    }
    for (GLuint s : shaders) {
        glDetachShader(program, s);
        glDeleteShader(s);
    }
    return program;
}

}  // namespace pl::gl
