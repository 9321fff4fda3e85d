// The engine-independent half of a shader test run: requirements, the command
// loop of shader_runner.c's piglit_display, and the probes of piglit-util-gl.c.
#include "shader_test/shader_test_run.h"

#include <cmath>
#include <cstdio>

namespace pl::shadertest {

const char* verdictName(Verdict v) {
    switch (v) {
    case Verdict::Pass: return "pass";
    case Verdict::Fail: return "fail";
    case Verdict::Skip: return "skip";
    case Verdict::Error: return "error";
    }
    return "?";
}

std::string unmetRequirement(const Requirements& r, const EngineCapabilities& caps) {
    auto versionText = [](int n, bool glsl) {
        char text[32];
        if (glsl) std::snprintf(text, sizeof text, "%d.%02d", n / 100, n % 100);
        else std::snprintf(text, sizeof text, "%d.%d", n / 10, n % 10);
        return std::string(text);
    };
    if (r.gl && !compareInts(caps.glVersion, r.glComparison, r.gl->number))
        return "needs GL " + std::string(comparisonText(r.glComparison)) + " " + versionText(r.gl->number, false) +
               ", the engine offers " + versionText(caps.glVersion, false);
    if (r.glsl && caps.glslVersion < r.glsl->number)
        return "needs GLSL >= " + versionText(r.glsl->number, true) + ", the engine offers " +
               versionText(caps.glslVersion, true);
    for (const std::string& e : r.extensions)
        if (!caps.extensions.count(e)) return "needs " + e;
    for (const std::string& e : r.absentExtensions)
        if (caps.extensions.count(e)) return "needs " + e + " to be absent";
    for (const Requirements::Limit& limit : r.limits) {
        auto it = caps.limits.find(limit.name);
        if (it == caps.limits.end()) return "line " + std::to_string(limit.line) + ": limit " + limit.name + " is not known";
        // process_requirement: compare(test value, driver value, cmp) holds when
        // "driver value cmp test value" (shader_runner.c's compare()).
        if (!compareInts(it->second, limit.comparison, limit.value))
            return "needs " + limit.name + " " + comparisonText(limit.comparison) + " " +
                   std::to_string(limit.value) + ", the engine has " + std::to_string(it->second);
    }
    return "";
}

namespace {

std::string fmt(float v) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

// (int) of a probe coordinate, as shader_runner's `(int) c[0]`; NaN and values
// far outside the window end up outside it (and fail the bounds check).
int pixelCoordinate(double v) {
    if (!(v > -1e6 && v < 1e6)) return -1000000;
    return static_cast<int>(v);
}

}  // namespace

std::string probeImage(const ColorImage& image, const ProbeRegion& probe, const std::array<float, 4>& tolerance) {
    const int n = probe.components;
    int x = 0, y = 0, w = 1, h = 1;
    if (probe.all) {
        w = image.width;
        h = image.height;
    } else if (probe.relative) {
        // relative probe: x = c · read_width (an int conversion), held inside the window.
        x = pixelCoordinate(probe.area[0] * image.width);
        y = pixelCoordinate(probe.area[1] * image.height);
        if (probe.rect) {
            w = pixelCoordinate(probe.area[2] * image.width);
            h = pixelCoordinate(probe.area[3] * image.height);
        } else {
            if (x >= image.width) x = image.width - 1;
            if (y >= image.height) y = image.height - 1;
        }
    } else {
        x = pixelCoordinate(probe.area[0]);
        y = pixelCoordinate(probe.area[1]);
        if (probe.rect) {
            w = pixelCoordinate(probe.area[2]);
            h = pixelCoordinate(probe.area[3]);
        }
    }
    if (x < 0 || y < 0 || w < 0 || h < 0 || x + w > image.width || y + h > image.height)
        return "probe at (" + std::to_string(x) + "," + std::to_string(y) + ") size " + std::to_string(w) + "x" +
               std::to_string(h) + " is outside the " + std::to_string(image.width) + "x" +
               std::to_string(image.height) + " window";
    const bool asBytes = probe.rect || probe.all;
    std::array<int, 4> expectedByte{}, toleranceByte{};
    for (int c = 0; c < n; ++c) {
        // array_float_to_ubyte: b = f · 255 converted to GLubyte (truncation);
        // held to 0..255 here, where C would leave an out-of-range value undefined.
        float scaled = probe.expected[c] * 255.0f;
        expectedByte[c] = scaled >= 255.0f ? 255 : scaled > 0.0f ? int(scaled) : 0;
        toleranceByte[c] = int(std::ceil(tolerance[c] * 255.0f));  // array_float_to_ubyte_roundup
    }
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const uint8_t* p = &image.rgba8[(size_t(y + j) * image.width + (x + i)) * 4];
            bool ok = true;
            for (int c = 0; c < n && ok; ++c) {
                if (asBytes) ok = std::abs(int(p[c]) - expectedByte[c]) <= toleranceByte[c];
                else ok = std::fabs(p[c] / 255.0f - probe.expected[c]) <= tolerance[c];
            }
            if (ok) continue;
            std::string text = "probe at (" + std::to_string(x + i) + "," + std::to_string(y + j) + "): expected";
            for (int c = 0; c < n; ++c) text += " " + (asBytes ? std::to_string(expectedByte[c]) : fmt(probe.expected[c]));
            text += ", observed";
            for (int c = 0; c < n; ++c) text += " " + (asBytes ? std::to_string(p[c]) : fmt(p[c] / 255.0f));
            if (asBytes) text += " (bytes)";
            return text;
        }
    return "";
}

RunResult runShaderTest(const ShaderTest& test, ShaderTestEngine& engine) {
    if (!test.unsupported.empty()) return {Verdict::Skip, test.unsupported};
    ShaderTestEngine::Build build = engine.begin(test);
    using Outcome = ShaderTestEngine::BuildOutcome;
    bool expectsLinkError = false;
    for (const Command& c : test.commands)
        if (c.kind == CommandKind::LinkError) expectsLinkError = true;
    switch (build.outcome) {
    case Outcome::Built: break;
    case Outcome::Skipped: engine.end(); return {Verdict::Skip, build.message};
    case Outcome::EngineError: engine.end(); return {Verdict::Error, build.message};
    case Outcome::CompileFailed: engine.end(); return {Verdict::Fail, build.message};
    case Outcome::LinkFailed:
        engine.end();
        // shader_runner carries on without a program; `link error` makes that a
        // pass, anything that needs the program (or nothing at all) a fail.
        if (expectsLinkError) return {Verdict::Pass, ""};
        return {Verdict::Fail, build.message};
    }
    RunResult result;
    auto failAt = [&](const Command& c, const std::string& why) {
        if (result.verdict == Verdict::Pass) result = {Verdict::Fail, "line " + std::to_string(c.line) + ": " + why};
    };
    std::array<float, 4> tolerance{0.01f, 0.01f, 0.01f, 0.01f};  // piglit_tolerance's initial value
    std::array<float, 4> clearColor{0, 0, 0, 0};
    double clearDepth = 1.0;
    bool clearColorBit = false, clearDepthBit = false;
    ColorImage image;
    bool imageValid = false;
    const float width = float(test.require.width), height = float(test.require.height);
    for (const Command& c : test.commands) {
        std::string failure;
        switch (c.kind) {
        case CommandKind::ClearColor:
            for (int i = 0; i < 4; ++i) clearColor[i] = float(c.numbers[i]);
            clearColorBit = true;
            break;
        case CommandKind::ClearDepth:
            clearDepth = c.numbers[0];
            clearDepthBit = true;
            break;
        case CommandKind::Clear:
            // glClear(clear_bits): only the buffers an earlier "clear color/depth" named.
            engine.clear(clearColorBit, clearColor, clearDepthBit, clearDepth);
            imageValid = false;
            break;
        case CommandKind::DrawRect: {
            std::array<float, 4> r{float(c.numbers[0]), float(c.numbers[1]), float(c.numbers[2]), float(c.numbers[3])};
            if (c.orthoRect)  // window coordinates to NDC, as shader_runner's "draw rect ortho"
                r = {-1.0f + 2.0f * (r[0] / width), -1.0f + 2.0f * (r[1] / height), 2.0f * (r[2] / width),
                     2.0f * (r[3] / height)};
            failure = engine.drawRect(r);
            imageValid = false;
            break;
        }
        case CommandKind::DrawArrays:
            failure = engine.drawArrays(c.mode, c.first, c.count);
            imageValid = false;
            break;
        case CommandKind::Probe:
            if (!imageValid) image = engine.readColor(), imageValid = true;
            failure = probeImage(image, c.probe, tolerance);
            break;
        case CommandKind::Tolerance:
            for (int i = 0; i < c.numberCount; ++i) tolerance[i] = float(c.numbers[i]);
            break;
        case CommandKind::Uniform: failure = engine.setUniform(c); break;
        case CommandKind::Enable: engine.setDepthTest(c.enable); break;
        case CommandKind::Ortho:
            failure = c.numberCount == 4 ? engine.ortho(c.numbers[0], c.numbers[1], c.numbers[2], c.numbers[3])
                                         : engine.ortho(0, width, 0, height);  // piglit_ortho_projection
            break;
        case CommandKind::LinkSuccess: break;
        case CommandKind::LinkError: failure = "a link error was expected, but the program linked"; break;
        }
        if (!failure.empty()) failAt(c, failure);
        if (!engine.skipReason().empty()) {
            result = {Verdict::Skip, "line " + std::to_string(c.line) + ": " + engine.skipReason()};
            break;
        }
    }
    engine.end();
    return result;
}

}  // namespace pl::shadertest
