// The model engine's side of a piglit shader test, as two narrow seams the
// GLSL interpreter (core/shader) plugs into:
//   - ModelShaderProgram: a compiled and linked shader pair — a ShaderExecutor
//     (what the fixed stages run) that also takes uniforms by name
//     (ShaderUniformSink) and names its attribute locations;
//   - ModelShaderSeam: the function that compiles a pair into one, and the
//     model's draw entry point (core/model/shader_draw.h).
// Both functions are empty until the interpreter is linked in; the model
// engine's verdict is then `skip` with kModelNotLinkedReason, never a guess.
// Wiring (after the interpreter lands) is these few lines:
//     ModelShaderSeam seam;
//     seam.compile = [](const ShaderPairSource& s) { return <interpreter>::compileForModel(s); };
//     seam.draw = drawWithShaders;
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/shader_draw.h"
#include "shader/shader_executor.h"
#include "util/error.h"

namespace pl::shadertest {

inline constexpr const char* kModelNotLinkedReason = "the model engine's GLSL interpreter is not linked in";

// A uniform value as glUniform* takes it (GL 4.6 §7.6.1): a base type and a
// shape. A vector has columns 1 and rows n; a matrix columns × rows values in
// column-major order (transpose false). Exactly one of the four arrays is
// filled, the one of `base`, with columns · rows values. GLSL bool uniforms
// are set with Int or Float values (glUniform1i / glUniform1f are both legal
// for a bool: §7.6.1, "0 or 0.0f is false, anything else true"): piglit's
// files set them with `uniform int`, so the sink converts.
enum class UniformBase { Float, Double, Int, Uint };
struct UniformValue {
    UniformBase base = UniformBase::Float;
    int columns = 1;
    int rows = 1;
    std::vector<float> floats;
    std::vector<double> doubles;
    std::vector<int32_t> ints;
    std::vector<uint32_t> uints;
    int count() const { return columns * rows; }
};

// Takes uniforms by their GLSL name, as glGetUniformLocation + glUniform* would:
// "u", "s.member", "a[2]" (an array element; "a" alone is element 0), "a[1].b".
// Returns an Error naming the uniform when there is no such active uniform or
// the value's type does not match its declaration (GL would give
// GL_INVALID_OPERATION).
//
// The compatibility profile's built-in matrix state (set by the `ortho`
// command) arrives through the same call under the built-in names:
// gl_ModelViewMatrix, gl_ProjectionMatrix, gl_ModelViewProjectionMatrix (4×4
// Float); a program that does not read one ignores it without an error.
class ShaderUniformSink {
public:
    virtual ~ShaderUniformSink() = default;
    virtual Status setUniform(const std::string& name, const UniformValue& value) = 0;
};

// A linked program as the model runs it.
class ModelShaderProgram : public ShaderExecutor, public ShaderUniformSink {
public:
    // The location of the active vertex attribute `name` (glGetAttribLocation),
    // −1 when there is none. In a compatibility-profile program the built-in
    // gl_Vertex answers too (with the location the interpreter gives it), so
    // `draw rect` can feed it as piglit feeds it through glVertexPointer.
    virtual int attributeLocation(const std::string& name) const = 0;
};

// One shader source as the file holds it: `text` is what glShaderSource gets
// (a "#version" line put in front when the file has none, as shader_runner
// does), `firstLine` the file line of its first text line, for messages.
struct ShaderSourceText {
    std::string text;
    std::string fileName;
    int firstLine = 1;
    int prependedLines = 0;  // lines put in front of the file's text (the #version)
};
struct ShaderPairSource {
    std::vector<ShaderSourceText> vertex, fragment;  // several per stage are linked together
    // glBindAttribLocation before linking: piglit_vertex → 0, piglit_texcoord → 1.
    std::vector<std::pair<std::string, int>> attributeBindings;
    bool compatibilityProfile = false;  // the context the test asks for (gl_Vertex, gl_FragColor …)
};

// What compiling and linking gave: a program, or where it failed. A compile
// error and a link error are told apart because a test can expect the second.
struct ModelCompileResult {
    std::unique_ptr<ModelShaderProgram> program;
    std::optional<Error> compileError;  // "file:line: …" of the first message
    std::optional<Error> linkError;
};

struct ModelShaderSeam {
    std::function<ModelCompileResult(const ShaderPairSource&)> compile;
    std::function<void(const ShaderDrawCall&, ShaderExecutor&, const ShaderDrawState&, const RenderSettings&,
                       Frame&)>
        draw;
    bool linked() const { return compile && draw; }
};

}  // namespace pl::shadertest
