// Internal to core/gl: GL programs built from GLSL pieces, with the driver's
// compile log mapped back to the file and line each message is about.
//
// A stage's source is "#version 450 core" and the defines (one generated piece),
// then files (probe.glsl, shading.glsl, lit.frag ...). Before each file the
// builder writes `#line 1 <piece number>`, so the driver reports
// "<piece>:<line>(<column>): error: ..." and the piece number names the file.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <glad/gl.h>

#include "render_settings.h"
#include "util/error.h"

namespace pl::gl {

struct SourcePiece {
    std::string name;  // shown in errors: "shaders/lit.frag", or "<defines>"
    std::string text;
};

struct StageSource {
    GLenum stage = GL_VERTEX_SHADER;
    std::vector<SourcePiece> pieces;  // pieces[0] starts with #version
};

// The text handed to glShaderSource.
std::string assembleSource(const std::vector<SourcePiece>& pieces);

// Rewrites Mesa's "piece:line(column): message" log lines as
// "name:line(column): message". `firstWhere` gets "name:line" of the first error.
std::string mapCompileLog(const std::string& log, const std::vector<SourcePiece>& pieces,
                          std::string* firstWhere);

// Compiles and links; `xfbVaryings` (may be empty) are captured interleaved.
Expected<GLuint> buildProgram(const std::vector<StageSource>& stages,
                              const std::vector<std::string>& xfbVaryings);

// A linked program and its uniform locations, looked up once by name.
class Program {
public:
    explicit Program(GLuint id) : id_(id) {}
    ~Program();
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    GLuint id() const { return id_; }
    GLint uniform(const std::string& name);  // −1 when the compiler removed it

private:
    GLuint id_ = 0;
    std::unordered_map<std::string, GLint> locations_;
};

// The transform-feedback layout every lit program captures: gl_Position then
// the varyings in render_settings.h order, interleaved, 4 + 15 floats a vertex.
constexpr int kXfbFloatsPerVertex = 4 + kVaryingFloats;
const std::vector<std::string>& litXfbVaryings();

// Which lit program: the frame's, with the fragment probe compiled in, or one
// whose fragments end at once (PROBE_COUNT_ONLY in probe.glsl: the same vertex
// stage, for counting the fragments the rasterizer makes with a query).
enum class LitVariant { Frame, Probe, CountOnly };

// The lit programs (shaders/lit.vert + lit.frag with shading.glsl and
// probe.glsl), one per define set, built on first use.
class LitProgramCache {
public:
    explicit LitProgramCache(std::string shaderDir);
    // The program for these settings, in the variant asked for.
    Expected<Program*> get(const RenderSettings& settings, LitVariant variant);
    // Forget every program, so edited shader files are read again.
    void clear() { programs_.clear(); }
    const std::string& shaderDir() const { return shaderDir_; }

private:
    Expected<Program*> getDefines(const std::string& defines);  // built with this define set
    std::string shaderDir_;
    std::string displayDir_;  // last component of shaderDir, e.g. "shaders"
    std::map<std::string, std::unique_ptr<Program>> programs_;
};

// Slots per probed pixel in the probe buffer (shaders/probe.glsl).
constexpr int kProbeCapacity = 64;

}  // namespace pl::gl
