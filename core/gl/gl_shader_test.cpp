// Piglit's shader_runner on llvmpipe: the GL calls of shader_runner.c
// (compile_glsl, link_and_use_shaders, set_uniform, the [test] commands) and
// piglit-vbo.cpp (the [vertex data] arrays), against a context made per test.
#include "gl/gl_shader_test.h"

#include <glad/gl.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "gl/gl_context.h"

namespace pl::shadertest {

namespace {

// Compatibility-profile entry points and enums, which glad's core-only table
// lacks; loaded through the context's getProcAddress when the context is one.
constexpr GLenum kGlVertexArray = 0x8074;  // GL_VERTEX_ARRAY (client state)
constexpr GLenum kGlModelview = 0x1700;    // GL_MODELVIEW
constexpr GLenum kGlProjection = 0x1701;   // GL_PROJECTION
struct CompatFunctions {
    void (*vertexPointer)(GLint, GLenum, GLsizei, const void*) = nullptr;
    void (*enableClientState)(GLenum) = nullptr;
    void (*matrixMode)(GLenum) = nullptr;
    void (*loadIdentity)() = nullptr;
    void (*ortho)(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble) = nullptr;
    bool loaded() const { return vertexPointer && enableClientState && matrixMode && loadIdentity && ortho; }
};
template <class F>
void loadInto(F& f, GlProcLoader load, const char* name) {
    f = reinterpret_cast<F>(load(name));
}

const char* stageName(GLenum stage) { return stage == GL_VERTEX_SHADER ? "vertex shader" : "fragment shader"; }

// Mesa's log line "0:LINE(COLUMN): error: …" as "file:line: …", the line
// counted in the file (the section's first line, less a #version put in front).
std::string mappedFirstLogLine(const std::string& log, const ShaderSourceText& source) {
    std::string first = log.substr(0, log.find('\n'));
    int string = 0, line = 0;
    if (std::sscanf(first.c_str(), "%d:%d(", &string, &line) == 2 && line > 0) {
        int fileLine = source.firstLine + (line - 1) - source.prependedLines;
        size_t colon = first.find("): ");
        std::string message = colon == std::string::npos ? first : first.substr(colon + 3);
        return source.fileName + ":" + std::to_string(fileLine) + ": " + message;
    }
    return source.fileName + ":" + std::to_string(source.firstLine) + ": " + first;
}

GLenum glTypeOf(const std::string& t) {
    if (t == "byte") return GL_BYTE;
    if (t == "ubyte") return GL_UNSIGNED_BYTE;
    if (t == "short") return GL_SHORT;
    if (t == "ushort") return GL_UNSIGNED_SHORT;
    if (t == "int") return GL_INT;
    if (t == "uint") return GL_UNSIGNED_INT;
    if (t == "double") return GL_DOUBLE;
    return GL_FLOAT;
}
size_t glTypeSize(GLenum t) {
    switch (t) {
    case GL_BYTE: case GL_UNSIGNED_BYTE: return 1;
    case GL_SHORT: case GL_UNSIGNED_SHORT: return 2;
    case GL_DOUBLE: return 8;
    default: return 4;
    }
}
// One number of a [vertex data] row, stored as the column's GL type.
void appendDatum(std::vector<uint8_t>& out, GLenum type, double v) {
    uint8_t bytes[8];
    switch (type) {
    case GL_BYTE: { int8_t x = int8_t(v); std::memcpy(bytes, &x, 1); break; }
    case GL_UNSIGNED_BYTE: { uint8_t x = uint8_t(v); std::memcpy(bytes, &x, 1); break; }
    case GL_SHORT: { int16_t x = int16_t(v); std::memcpy(bytes, &x, 2); break; }
    case GL_UNSIGNED_SHORT: { uint16_t x = uint16_t(v); std::memcpy(bytes, &x, 2); break; }
    case GL_INT: { int32_t x = int32_t(v); std::memcpy(bytes, &x, 4); break; }
    case GL_UNSIGNED_INT: { uint32_t x = uint32_t(v); std::memcpy(bytes, &x, 4); break; }
    case GL_DOUBLE: std::memcpy(bytes, &v, 8); break;
    default: { float x = float(v); std::memcpy(bytes, &x, 4); break; }
    }
    out.insert(out.end(), bytes, bytes + glTypeSize(type));
}

}  // namespace

struct GlShaderTestEngine::State {
    std::unique_ptr<GlContext> context;
    CompatFunctions compat;
    bool compatibility = false;
    const ShaderTest* test = nullptr;
    GLuint program = 0, fbo = 0, colorBuffer = 0, depthBuffer = 0;
    GLuint rectVao = 0, rectBuffer = 0;
    GLuint dataVao = 0;
    std::vector<GLuint> dataBuffers;
    std::vector<GLuint> uniformBuffers;  // one per active uniform block, at binding = block index
    bool dataReady = false;

    ~State() {
        if (!context || !context->makeCurrent()) return;
        if (program) glDeleteProgram(program);
        if (!dataBuffers.empty()) glDeleteBuffers(GLsizei(dataBuffers.size()), dataBuffers.data());
        if (!uniformBuffers.empty()) glDeleteBuffers(GLsizei(uniformBuffers.size()), uniformBuffers.data());
        for (GLuint* vao : {&rectVao, &dataVao})
            if (*vao) glDeleteVertexArrays(1, vao);
        if (rectBuffer) glDeleteBuffers(1, &rectBuffer);
        if (fbo) glDeleteFramebuffers(1, &fbo);
        for (GLuint* rb : {&colorBuffer, &depthBuffer})
            if (*rb) glDeleteRenderbuffers(1, rb);
    }
};

GlShaderTestEngine::GlShaderTestEngine() = default;
GlShaderTestEngine::~GlShaderTestEngine() = default;

ShaderTestEngine::Build GlShaderTestEngine::begin(const ShaderTest& test) {
    skipReason_.clear();
    state_ = std::make_unique<State>();
    State& s = *state_;
    s.test = &test;
    s.compatibility = !wantsCoreProfile(test.require);
    auto context = s.compatibility ? GlContext::createHeadlessCompatibility() : GlContext::createHeadless();
    if (!context) return {BuildOutcome::EngineError, context.error().message()};
    s.context = std::move(*context);
    renderer_ = s.context->renderer();
    if (s.compatibility) {
        GlProcLoader load = s.context->procLoader();
        loadInto(s.compat.vertexPointer, load, "glVertexPointer");
        loadInto(s.compat.enableClientState, load, "glEnableClientState");
        loadInto(s.compat.matrixMode, load, "glMatrixMode");
        loadInto(s.compat.loadIdentity, load, "glLoadIdentity");
        loadInto(s.compat.ortho, load, "glOrtho");
        if (!s.compat.loaded()) return {BuildOutcome::EngineError, "the compatibility profile's entry points are missing"};
    }

    // What the context offers, for [require] (process_requirement's queries).
    caps_ = EngineCapabilities{};
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    caps_.glVersion = major * 10 + minor;
    const char* glsl = reinterpret_cast<const char*>(glGetString(GL_SHADING_LANGUAGE_VERSION));
    int glslMajor = 0, glslMinor = 0;
    if (glsl && std::sscanf(glsl, "%d.%d", &glslMajor, &glslMinor) == 2) caps_.glslVersion = glslMajor * 100 + glslMinor;
    GLint extensionCount = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &extensionCount);
    for (GLint i = 0; i < extensionCount; ++i)
        if (const GLubyte* e = glGetStringi(GL_EXTENSIONS, GLuint(i))) caps_.extensions.insert(reinterpret_cast<const char*>(e));
    const std::pair<const char*, GLenum> limits[] = {
        {"GL_MAX_VERTEX_OUTPUT_COMPONENTS", GL_MAX_VERTEX_OUTPUT_COMPONENTS},
        {"GL_MAX_FRAGMENT_UNIFORM_COMPONENTS", GL_MAX_FRAGMENT_UNIFORM_COMPONENTS},
        {"GL_MAX_VERTEX_UNIFORM_COMPONENTS", GL_MAX_VERTEX_UNIFORM_COMPONENTS},
        {"GL_MAX_VERTEX_ATTRIBS", GL_MAX_VERTEX_ATTRIBS},
        {"GL_MAX_VARYING_COMPONENTS", GL_MAX_VARYING_COMPONENTS},
        {"GL_NUM_PROGRAM_BINARY_FORMATS", GL_NUM_PROGRAM_BINARY_FORMATS}};
    for (auto [name, pname] : limits) {
        GLint value = 0;
        glGetIntegerv(pname, &value);
        if (glGetError() == GL_NO_ERROR) caps_.limits[name] = value;
    }
    if (std::string unmet = unmetRequirement(test.require, caps_); !unmet.empty()) return {BuildOutcome::Skipped, unmet};

    // The window: an rgba8 colour buffer (and a 24-bit depth buffer if asked).
    const int w = test.require.width, h = test.require.height;
    glGenFramebuffers(1, &s.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
    glGenRenderbuffers(1, &s.colorBuffer);
    glBindRenderbuffer(GL_RENDERBUFFER, s.colorBuffer);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, s.colorBuffer);
    if (test.require.depthBuffer) {
        glGenRenderbuffers(1, &s.depthBuffer);
        glBindRenderbuffer(GL_RENDERBUFFER, s.depthBuffer);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, s.depthBuffer);
    }
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        return {BuildOutcome::EngineError, "the " + std::to_string(w) + "x" + std::to_string(h) + " framebuffer is incomplete"};
    glViewport(0, 0, w, h);

    // Compile each source, attach, bind piglit's attributes, link.
    ShaderPairSource pair = pairSource(test);
    s.program = glCreateProgram();
    for (GLenum stage : {GL_VERTEX_SHADER, GL_FRAGMENT_SHADER}) {
        for (const ShaderSourceText& source : stage == GL_VERTEX_SHADER ? pair.vertex : pair.fragment) {
            GLuint shader = glCreateShader(stage);
            const char* text = source.text.c_str();
            GLint length = GLint(source.text.size());
            glShaderSource(shader, 1, &text, &length);
            glCompileShader(shader);
            GLint ok = GL_FALSE;
            glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
            if (!ok) {
                GLint size = 0;
                glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &size);
                std::string log(size_t(std::max(size, 1)), '\0');
                glGetShaderInfoLog(shader, size, nullptr, log.data());
                glDeleteShader(shader);
                return {BuildOutcome::CompileFailed,
                        std::string(stageName(stage)) + " failed to compile: " + mappedFirstLogLine(log.c_str(), source)};
            }
            glAttachShader(s.program, shader);
            glDeleteShader(shader);  // freed with the program
        }
    }
    for (auto& [name, location] : pair.attributeBindings) glBindAttribLocation(s.program, GLuint(location), name.c_str());
    glLinkProgram(s.program);
    GLint linked = GL_FALSE;
    glGetProgramiv(s.program, GL_LINK_STATUS, &linked);
    if (!linked) {
        GLint size = 0;
        glGetProgramiv(s.program, GL_INFO_LOG_LENGTH, &size);
        std::string log(size_t(std::max(size, 1)), '\0');
        glGetProgramInfoLog(s.program, size, nullptr, log.data());
        std::string first = std::string(log.c_str());
        return {BuildOutcome::LinkFailed, "link failed: " + first.substr(0, first.find('\n'))};
    }
    glUseProgram(s.program);
    // setup_ubos: a zero-filled buffer of GL_UNIFORM_BLOCK_DATA_SIZE per active
    // block, block i bound to binding point i (GL 4.6 §7.6.2-7.6.3).
    GLint blocks = 0;
    glGetProgramiv(s.program, GL_ACTIVE_UNIFORM_BLOCKS, &blocks);
    s.uniformBuffers.resize(size_t(std::max(blocks, 0)));
    if (blocks > 0) glGenBuffers(blocks, s.uniformBuffers.data());
    for (GLint i = 0; i < blocks; ++i) {
        GLint size = 0;
        glGetActiveUniformBlockiv(s.program, GLuint(i), GL_UNIFORM_BLOCK_DATA_SIZE, &size);
        const std::vector<uint8_t> zeros(size_t(std::max(size, 1)), 0);
        glBindBuffer(GL_UNIFORM_BUFFER, s.uniformBuffers[size_t(i)]);
        glBufferData(GL_UNIFORM_BUFFER, GLsizeiptr(zeros.size()), zeros.data(), GL_STATIC_DRAW);
        glUniformBlockBinding(s.program, GLuint(i), GLuint(i));
        glBindBufferBase(GL_UNIFORM_BUFFER, GLuint(i), s.uniformBuffers[size_t(i)]);
    }
    return {BuildOutcome::Built, ""};
}

// set_ubo_uniform: a uniform-block member is written into its block's buffer
// at the offset and strides GL reports for it (std140 or shared alike, GL 4.6
// §7.3.1.1 GL_UNIFORM_OFFSET, _ARRAY_STRIDE, _MATRIX_STRIDE, _IS_ROW_MAJOR).
// An element "a[n]" of an array of basic type is not an active name of its
// own: it is a[0]'s offset plus n array strides (Mesa would match "a[n]" to
// the array and report a[0]'s offset). "" when written, else why not.
std::string GlShaderTestEngine::setBlockMember(const Command& c) {
    const State& s = *state_;
    std::string name = c.uniformName;
    long element = 0;
    GLuint index = GL_INVALID_INDEX;
    if (!name.empty() && name.back() == ']') {
        const size_t open = name.rfind('[');
        const std::string first = name.substr(0, open) + "[0]";
        const char* firstName = first.c_str();
        glGetUniformIndices(s.program, 1, &firstName, &index);
        if (index != GL_INVALID_INDEX) element = std::strtol(name.c_str() + open + 1, nullptr, 10);
    }
    if (index == GL_INVALID_INDEX) {
        const char* asked = name.c_str();
        glGetUniformIndices(s.program, 1, &asked, &index);
    }
    if (index == GL_INVALID_INDEX) return "cannot get location of uniform \"" + c.uniformName + "\"";
    GLint block = -1, offset = 0, arrayStride = 0, matrixStride = 0, rowMajor = 0;
    glGetActiveUniformsiv(s.program, 1, &index, GL_UNIFORM_BLOCK_INDEX, &block);
    if (block < 0 || size_t(block) >= s.uniformBuffers.size())
        return "cannot get location of uniform \"" + c.uniformName + "\"";
    glGetActiveUniformsiv(s.program, 1, &index, GL_UNIFORM_OFFSET, &offset);
    glGetActiveUniformsiv(s.program, 1, &index, GL_UNIFORM_ARRAY_STRIDE, &arrayStride);
    glGetActiveUniformsiv(s.program, 1, &index, GL_UNIFORM_MATRIX_STRIDE, &matrixStride);
    glGetActiveUniformsiv(s.program, 1, &index, GL_UNIFORM_IS_ROW_MAJOR, &rowMajor);
    const UniformValue& v = c.uniform;
    const size_t scalar = v.base == UniformBase::Double ? 8 : 4;
    const size_t base = size_t(offset) + size_t(element) * size_t(arrayStride);
    glBindBuffer(GL_UNIFORM_BUFFER, s.uniformBuffers[size_t(block)]);
    for (int col = 0; col < v.columns; ++col)
        for (int row = 0; row < v.rows; ++row) {
            // Column-major: column col at col · matrix stride; row-major swaps the roles.
            size_t at = base;
            if (v.columns > 1)
                at += rowMajor ? size_t(row) * size_t(matrixStride) + size_t(col) * scalar
                               : size_t(col) * size_t(matrixStride) + size_t(row) * scalar;
            else
                at += size_t(row) * scalar;
            const size_t k = size_t(col * v.rows + row);
            const void* value = v.base == UniformBase::Float    ? static_cast<const void*>(&v.floats[k])
                                : v.base == UniformBase::Double ? static_cast<const void*>(&v.doubles[k])
                                : v.base == UniformBase::Int    ? static_cast<const void*>(&v.ints[k])
                                                                : static_cast<const void*>(&v.uints[k]);
            glBufferSubData(GL_UNIFORM_BUFFER, GLintptr(at), GLsizeiptr(scalar), value);
        }
    return "";
}

std::string GlShaderTestEngine::setUniform(const Command& c) {
    const State& s = *state_;
    GLint loc = -1;
    if (std::isdigit(static_cast<unsigned char>(c.uniformName[0]))) {
        loc = GLint(std::strtol(c.uniformName.c_str(), nullptr, 0));
    } else {
        loc = glGetUniformLocation(s.program, c.uniformName.c_str());
        if (loc < 0) {
            // Not a default-block uniform: a uniform-block member (set_ubo_uniform).
            return setBlockMember(c);
        }
    }
    const UniformValue& v = c.uniform;
    const int cols = v.columns, rows = v.rows;
    if (cols == 1) {  // scalars and vectors
        switch (v.base) {
        case UniformBase::Float:
            if (rows == 1) glUniform1fv(loc, 1, v.floats.data());
            else if (rows == 2) glUniform2fv(loc, 1, v.floats.data());
            else if (rows == 3) glUniform3fv(loc, 1, v.floats.data());
            else glUniform4fv(loc, 1, v.floats.data());
            break;
        case UniformBase::Double:
            if (rows == 1) glUniform1dv(loc, 1, v.doubles.data());
            else if (rows == 2) glUniform2dv(loc, 1, v.doubles.data());
            else if (rows == 3) glUniform3dv(loc, 1, v.doubles.data());
            else glUniform4dv(loc, 1, v.doubles.data());
            break;
        case UniformBase::Int:
            if (rows == 1) glUniform1iv(loc, 1, v.ints.data());
            else if (rows == 2) glUniform2iv(loc, 1, v.ints.data());
            else if (rows == 3) glUniform3iv(loc, 1, v.ints.data());
            else glUniform4iv(loc, 1, v.ints.data());
            break;
        case UniformBase::Uint:
            if (rows == 1) glUniform1uiv(loc, 1, v.uints.data());
            else if (rows == 2) glUniform2uiv(loc, 1, v.uints.data());
            else if (rows == 3) glUniform3uiv(loc, 1, v.uints.data());
            else glUniform4uiv(loc, 1, v.uints.data());
            break;
        }
        return "";
    }
    // Matrices, column-major (transpose false): glUniformMatrix{C}x{R}.
    const int shape = cols * 10 + rows;
    if (v.base == UniformBase::Float) {
        const float* f = v.floats.data();
        switch (shape) {
        case 22: glUniformMatrix2fv(loc, 1, GL_FALSE, f); break;
        case 23: glUniformMatrix2x3fv(loc, 1, GL_FALSE, f); break;
        case 24: glUniformMatrix2x4fv(loc, 1, GL_FALSE, f); break;
        case 32: glUniformMatrix3x2fv(loc, 1, GL_FALSE, f); break;
        case 33: glUniformMatrix3fv(loc, 1, GL_FALSE, f); break;
        case 34: glUniformMatrix3x4fv(loc, 1, GL_FALSE, f); break;
        case 42: glUniformMatrix4x2fv(loc, 1, GL_FALSE, f); break;
        case 43: glUniformMatrix4x3fv(loc, 1, GL_FALSE, f); break;
        default: glUniformMatrix4fv(loc, 1, GL_FALSE, f); break;
        }
    } else {
        const double* d = v.doubles.data();
        switch (shape) {
        case 22: glUniformMatrix2dv(loc, 1, GL_FALSE, d); break;
        case 23: glUniformMatrix2x3dv(loc, 1, GL_FALSE, d); break;
        case 24: glUniformMatrix2x4dv(loc, 1, GL_FALSE, d); break;
        case 32: glUniformMatrix3x2dv(loc, 1, GL_FALSE, d); break;
        case 33: glUniformMatrix3dv(loc, 1, GL_FALSE, d); break;
        case 34: glUniformMatrix3x4dv(loc, 1, GL_FALSE, d); break;
        case 42: glUniformMatrix4x2dv(loc, 1, GL_FALSE, d); break;
        case 43: glUniformMatrix4x3dv(loc, 1, GL_FALSE, d); break;
        default: glUniformMatrix4dv(loc, 1, GL_FALSE, d); break;
        }
    }
    return "";
}

void GlShaderTestEngine::clear(bool color, const std::array<float, 4>& rgba, bool depth, double z) {
    glClearColor(rgba[0], rgba[1], rgba[2], rgba[3]);
    glClearDepth(z);
    GLbitfield bits = (color ? GL_COLOR_BUFFER_BIT : 0) | (depth ? GL_DEPTH_BUFFER_BIT : 0);
    if (bits) glClear(bits);
}

std::string GlShaderTestEngine::drawRect(const std::array<float, 4>& r) {
    State& s = *state_;
    // piglit_draw_rect_custom's four corners, drawn as a triangle strip.
    const float verts[4][4] = {{r[0], r[1], 0, 1}, {r[0] + r[2], r[1], 0, 1}, {r[0], r[1] + r[3], 0, 1},
                               {r[0] + r[2], r[1] + r[3], 0, 1}};
    if (!s.rectVao) {
        glGenVertexArrays(1, &s.rectVao);
        glGenBuffers(1, &s.rectBuffer);
    }
    glBindVertexArray(s.rectVao);
    glBindBuffer(GL_ARRAY_BUFFER, s.rectBuffer);
    glBufferData(GL_ARRAY_BUFFER, sizeof verts, verts, GL_STREAM_DRAW);
    GLint location = glGetAttribLocation(s.program, "piglit_vertex");
    if (location >= 0) {
        glVertexAttribPointer(GLuint(location), 4, GL_FLOAT, GL_FALSE, 0, nullptr);
        glEnableVertexAttribArray(GLuint(location));
    } else if (s.compatibility) {
        // piglit_draw_rect_from_arrays' fixed-function path: gl_Vertex.
        s.compat.vertexPointer(4, GL_FLOAT, 0, nullptr);
        s.compat.enableClientState(kGlVertexArray);
    }
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    glBindVertexArray(0);
    return "";
}

std::string GlShaderTestEngine::drawArrays(DrawMode mode, int first, int count) {
    State& s = *state_;
    const VertexData& data = *s.test->vertexData;
    if (!s.dataReady) {
        // piglit-vbo.cpp's setup: each column at its attribute's location (+ matrix
        // column + array index · columns), float GLSL types through
        // glVertexAttribPointer (not normalized), integer ones through
        // glVertexAttribIPointer, double ones through glVertexAttribLPointer.
        // One buffer per column, tightly packed.
        glGenVertexArrays(1, &s.dataVao);
        glBindVertexArray(s.dataVao);
        size_t k = 0;
        for (const VertexColumn& c : data.columns) {
            GLint location = std::isdigit(static_cast<unsigned char>(c.name[0]))
                                 ? GLint(std::atoi(c.name.c_str()))
                                 : glGetAttribLocation(s.program, c.name.c_str());
            if (location < 0) return "unexpected vbo column name '" + c.name + "' (not an active attribute)";
            GLuint index = GLuint(location + c.matrixColumn + c.arrayIndex * c.cols);
            GLenum type = glTypeOf(c.glType);
            std::vector<uint8_t> bytes;
            for (const std::vector<double>& row : data.values)
                for (int n = 0; n < c.rows; ++n) appendDatum(bytes, type, row[k + size_t(n)]);
            k += size_t(c.rows);
            GLuint buffer = 0;
            glGenBuffers(1, &buffer);
            s.dataBuffers.push_back(buffer);
            glBindBuffer(GL_ARRAY_BUFFER, buffer);
            glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes.size()), bytes.data(), GL_STATIC_DRAW);
            if (c.glslBase == UniformBase::Float) glVertexAttribPointer(index, c.rows, type, GL_FALSE, 0, nullptr);
            else if (c.glslBase == UniformBase::Double) glVertexAttribLPointer(index, c.rows, GL_DOUBLE, 0, nullptr);
            else glVertexAttribIPointer(index, c.rows, type, 0, nullptr);
            glEnableVertexAttribArray(index);
        }
        s.dataReady = true;
    }
    glBindVertexArray(s.dataVao);
    GLenum glMode = mode == DrawMode::Triangles       ? GL_TRIANGLES
                    : mode == DrawMode::TriangleStrip ? GL_TRIANGLE_STRIP
                                                      : GL_TRIANGLE_FAN;
    glDrawArrays(glMode, first, count);
    glBindVertexArray(0);
    return "";
}

void GlShaderTestEngine::setDepthTest(bool enabled) {
    if (enabled) glEnable(GL_DEPTH_TEST);
    else glDisable(GL_DEPTH_TEST);
}

std::string GlShaderTestEngine::ortho(double left, double right, double bottom, double top) {
    State& s = *state_;
    if (!s.compatibility) {
        skipReason_ = "ortho needs the compatibility profile's matrices";
        return "";
    }
    // piglit_gen_ortho_projection(l, r, b, t, -1, 1, GL_FALSE).
    s.compat.matrixMode(kGlProjection);
    s.compat.loadIdentity();
    s.compat.ortho(left, right, bottom, top, -1.0, 1.0);
    s.compat.matrixMode(kGlModelview);
    s.compat.loadIdentity();
    return "";
}

ColorImage GlShaderTestEngine::readColor() {
    ColorImage image;
    image.width = state_->test->require.width;
    image.height = state_->test->require.height;
    image.rgba8.resize(size_t(image.width) * image.height * 4);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba8.data());
    return image;
}

void GlShaderTestEngine::end() { state_.reset(); }

}  // namespace pl::shadertest
