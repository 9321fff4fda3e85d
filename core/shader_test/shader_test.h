// piglit's .shader_test files (the format of piglit's tests/shaders/shader_runner.c),
// the subset that vertex + fragment tests use, parsed into plain data. No GL here:
// both engines run the parsed test through shader_test_run.h.
//
// A file is sections, each opened by a "[name]" line:
//   [require]                  GL/GLSL versions, extensions, GL_MAX_* limits, SIZE, depthbuffer
//   [vertex shader]            GLSL (several sections per stage are linked together)
//   [vertex shader passthrough]  shader_runner's own: gl_Position = piglit_vertex
//   [fragment shader]          GLSL
//   [vertex data]              attribute columns "name[i]/gltype/glsltype[/column]", then rows
//   [test]                     commands, one a line (Command below)
// What this subset does not cover (another stage, a texture, a clip plane …)
// does not make the file bad: the test is marked `unsupported` with the reason,
// naming the section or command and its line, and both engines report skip.
// What is malformed in the covered subset (a probe with too few numbers, an
// unknown GL type in a column header, a section never closed) is an Error
// naming file:line. Numbers are read as shader_runner's parse_floats reads
// them: one after another until one does not parse, so "2.0;" is 2.0 and
// values beyond those a command takes are ignored; too few is an error.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "shader_test/model_seam.h"
#include "util/error.h"

namespace pl::shadertest {

// shader_runner's window when [require] gives no SIZE (DEFAULT_WINDOW_WIDTH/HEIGHT).
constexpr int kDefaultWindowSize = 250;
// Caps on what a file may ask for, so a hostile file stays bounded in time and memory.
constexpr size_t kMaxFileBytes = 1 << 20;      // the largest piglit file is 326 KB
constexpr int kMaxWindowSize = 4096;
constexpr size_t kMaxVertexRows = 1 << 16;
constexpr size_t kMaxCommands = 1 << 18;       // generated fp64 tests have ~10^4 lines

enum class Comparison { Equal, NotEqual, Less, LessEqual, Greater, GreaterEqual };
bool compareInts(int left, Comparison cmp, int right);  // left cmp right
const char* comparisonText(Comparison cmp);

// A GL or GLSL version: GL 3.2 is 32, GLSL 1.40 is 140 (shader_runner's numbering).
struct Version {
    int number = 0;
    bool core = false, compat = false, es = false;  // "GL CORE >= 3.2", "GLSL ES >= 3.00"
};

struct Requirements {
    std::optional<Version> gl;        // the GL requirement, with its comparison
    Comparison glComparison = Comparison::GreaterEqual;
    std::optional<Version> glsl;      // always ">=" (shader_runner allows no other)
    std::vector<std::string> extensions;         // GL_ARB_… that must be present
    std::vector<std::string> absentExtensions;   // !GL_ARB_… that must not be
    struct Limit {
        std::string name;             // GL_MAX_VERTEX_ATTRIBS …
        Comparison comparison = Comparison::GreaterEqual;
        int value = 0;
        int line = 0;
    };
    std::vector<Limit> limits;        // "GL_MAX_VARYING_COMPONENTS >= 64": the driver's value cmp 64
    int width = kDefaultWindowSize, height = kDefaultWindowSize;
    bool depthBuffer = false;         // "depthbuffer": the window has a depth buffer (else none)
};

// The context shader_runner asks for (get_required_config): GL ≥ 3.1 not
// marked COMPAT gives a core profile (piglit tries core first), anything
// lower a compatibility one. The GL version is raised to what the GLSL
// requirement needs (GLSL 1.40 → GL 3.1 …).
int requiredGlVersion(const Requirements& r);
bool wantsCoreProfile(const Requirements& r);

struct VertexColumn {
    std::string name;       // attribute name, or a location number
    int arrayIndex = 0;     // "name[2]/…"
    std::string glType;     // byte ubyte short ushort int uint float double (half: unsupported)
    UniformBase glslBase = UniformBase::Float;  // the GLSL type's base: Float, Double, Int or Uint
    int rows = 1;           // components per attribute (1..4)
    int cols = 1;           // matrix columns (1 for a vector)
    int matrixColumn = 0;   // which column of a matrix this is
};
struct VertexData {
    std::vector<VertexColumn> columns;
    // Each row: for each column, `rows` numbers as the text gave them,
    // converted to the column's GL type (exact in a double: a double, or at most 32 bits).
    std::vector<std::vector<double>> values;
    int line = 0;
};

enum class CommandKind {
    ClearColor,     // clear color r g b a
    ClearDepth,     // clear depth d
    Clear,          // clear (the buffers named by earlier clear color / clear depth)
    DrawRect,       // draw rect [ortho] x y w h: a triangle strip of 4 at z = 0
    DrawArrays,     // draw arrays MODE first count
    Probe,          // probe [rect|all|relative…] rgb|rgba …
    Tolerance,      // tolerance t0 [t1 t2 t3]
    Uniform,        // uniform TYPE NAME values…
    Enable,         // enable / disable GL_DEPTH_TEST
    Ortho,          // ortho [l r b t]: the compatibility projection matrix
    LinkSuccess,    // link success
    LinkError,      // link error: linking must fail
};

enum class DrawMode { Triangles, TriangleStrip, TriangleFan };

struct ProbeRegion {
    bool all = false;       // probe all: the whole window
    bool relative = false;  // coordinates are fractions of the window
    bool rect = false;      // x y w h; otherwise one pixel x y
    std::array<double, 4> area{};  // x y [w h], as written
    int components = 4;     // rgb: 3, rgba: 4
    std::array<float, 4> expected{};
};

struct Command {
    CommandKind kind = CommandKind::Clear;
    int line = 0;
    std::array<double, 4> numbers{};   // clear colour, depth, rect x y w h, ortho l r b t, tolerance
    int numberCount = 0;
    bool orthoRect = false;            // draw rect ortho: window coordinates
    DrawMode mode = DrawMode::Triangles;
    int first = 0, count = 0;          // draw arrays
    ProbeRegion probe;
    std::string uniformName;
    std::string uniformType;           // as written: vec4, dmat3x2 …
    UniformValue uniform;
    std::string capability;            // enable/disable: GL_DEPTH_TEST
    bool enable = true;
};

struct ShaderTest {
    std::string path;                  // as given, for messages
    Requirements require;
    std::vector<ShaderSourceText> vertex, fragment;  // text without a #version added
    bool passthroughVertex = false;    // [vertex shader passthrough]
    std::optional<VertexData> vertexData;
    std::vector<Command> commands;
    bool hasTestSection = false;
    // Why neither engine can run it here, naming the line; empty if both can.
    std::string unsupported;
};

// Parses a whole file's text; `path` names it in messages.
Expected<ShaderTest> parseShaderTest(const std::string& text, const std::string& path);
// Reads `path` through the file fence (regular file, kMaxFileBytes) and parses it.
Expected<ShaderTest> loadShaderTest(const std::string& path);

// The sources a stage's glShaderSource gets, as shader_runner builds them: a
// "#version N" line (from the GLSL requirement) in front of a text that has
// no "#version " of its own; the passthrough vertex shader when the file
// asks for it.
std::vector<ShaderSourceText> stageSources(const ShaderTest& test, bool vertexStage);
ShaderPairSource pairSource(const ShaderTest& test);

}  // namespace pl::shadertest
