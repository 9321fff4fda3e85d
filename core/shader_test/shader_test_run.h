// Running a parsed shader test on an engine, as shader_runner runs it: the
// requirements checked against what the engine offers, the shaders compiled
// and linked, then the [test] commands in order. The probes are the same code
// for both engines (they read the engine's rgba8 colour buffer), so a verdict
// differs only when the pixels do.
//
// Verdicts (piglit's): pass; fail (a probe outside its tolerance, a compile or
// link failure, a link that should have failed, a uniform the program lacks);
// skip (a requirement the engine does not meet, or a part of the format this
// runner does not cover); error (a bad file, or an engine that could not run).
#pragma once
#include <map>
#include <set>
#include <string>
#include <vector>

#include "shader_test/shader_test.h"

namespace pl::shadertest {

enum class Verdict { Pass, Fail, Skip, Error };
const char* verdictName(Verdict v);

struct RunResult {
    Verdict verdict = Verdict::Pass;
    std::string reason;  // the first failed probe with expected and observed, the skip's cause …
};

// What an engine offers, for [require].
struct EngineCapabilities {
    int glVersion = 45;          // GL 4.5
    int glslVersion = 450;       // GLSL 4.50
    std::set<std::string> extensions;
    std::map<std::string, int> limits;  // GL_MAX_VERTEX_ATTRIBS …; a limit not listed skips the test
};

// The window as shader_runner leaves it after a command: rgba8, row 0 the bottom
// (GL window coordinates), width · height · 4 bytes.
struct ColorImage {
    int width = 0, height = 0;
    std::vector<uint8_t> rgba8;
};

// One engine's side. begin() builds the program; the runner then calls the
// others in the order of the [test] commands.
class ShaderTestEngine {
public:
    enum class BuildOutcome { Built, CompileFailed, LinkFailed, Skipped, EngineError };
    struct Build {
        BuildOutcome outcome = BuildOutcome::Built;
        std::string message;  // the compile/link log's first line, or why skipped / what broke
    };
    virtual ~ShaderTestEngine() = default;
    virtual const char* name() const = 0;  // "gl", "model"
    // Creates the window (width × height, a depth buffer if asked) and builds
    // the program; `capabilities` are valid after this returns Built (or when
    // the requirements alone decide).
    virtual Build begin(const ShaderTest& test) = 0;
    virtual const EngineCapabilities& capabilities() const = 0;
    // Each returns an empty string or what failed (the runner's verdict: fail).
    virtual std::string setUniform(const Command& uniform) = 0;
    virtual void clear(bool color, const std::array<float, 4>& rgba, bool depth, double z) = 0;
    virtual std::string drawRect(const std::array<float, 4>& xywhNdc) = 0;
    virtual std::string drawArrays(DrawMode mode, int first, int count) = 0;
    virtual void setDepthTest(bool enabled) = 0;
    virtual std::string ortho(double left, double right, double bottom, double top) = 0;
    virtual ColorImage readColor() = 0;
    virtual void end() = 0;  // releases the window and the program
    // Set when a command needs something this engine does not do (a uniform
    // inside a uniform block …): the runner stops and reports skip with it.
    const std::string& skipReason() const { return skipReason_; }

protected:
    std::string skipReason_;
};

// Whether `caps` meet the requirements; a skip reason otherwise. (The engine's
// begin() calls this before compiling, with its own capabilities.)
std::string unmetRequirement(const Requirements& r, const EngineCapabilities& caps);

// Runs the whole test. An `unsupported` test is a skip without touching the engine.
RunResult runShaderTest(const ShaderTest& test, ShaderTestEngine& engine);

// The probe rules of piglit-util-gl.c, on an rgba8 image:
//  - one pixel (probe rgb/rgba, relative probe rgb/rgba): read as floats
//    (unorm8 / 255), pass when |observed − expected| ≤ tolerance per channel;
//  - a rectangle (probe rect, probe all, relative probe rect): compared as
//    bytes, the expected value truncated (f · 255 cast to GLubyte, as
//    array_float_to_ubyte) and the tolerance rounded up (ceil(t · 255)),
//    pass when |observed − expected| ≤ tolerance.
// Returns an empty string, or the first failing pixel with expected and observed.
std::string probeImage(const ColorImage& image, const ProbeRegion& probe, const std::array<float, 4>& tolerance);

}  // namespace pl::shadertest
