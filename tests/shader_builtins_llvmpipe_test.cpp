// The built-in table against llvmpipe itself: each function evaluated by the
// real GLSL in a vertex shader (Mesa 22.3.6, llvmpipe through OSMesa; results
// read back exactly by transform feedback, rasterizer off) and by the table on
// the same inputs, lane for lane. Functions the table claims exact must give
// llvmpipe's bits; the others must stay within the ulps measured here and
// recorded in docs/glsl-builtins.md. Prints each function's measured distance.
//
// Vertex shaders run through llvmpipe's draw module, which compiles NIR with
// the same gallivm code as fragment shaders (src/gallium/auxiliary/gallivm).
#include <glad/gl.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gl/gl_context.h"
#include "gl/gl_objects.h"
#include "gl/gl_program.h"
#include "shader_builtins_values.h"

namespace pl::shader {
namespace {
using namespace testing_support;

std::unique_ptr<GlContext>& contextSlot() {
    static std::unique_ptr<GlContext> context;
    return context;
}
GlContext* context() {
    static bool tried = false;
    if (!tried) {
        tried = true;
        auto made = GlContext::createHeadless();
        if (made && (*made)->makeCurrent()) contextSlot() = std::move(*made);
        else if (!made) std::fprintf(stderr, "no GL: %s\n", made.error().message().c_str());
    }
    return contextSlot().get();
}
// OSMesa must be torn down before static destruction (tests/shared_gl_engine.h).
class ReleaseContext : public ::testing::Environment {
public:
    void TearDown() override { contextSlot().reset(); }
};
const auto* const kReleaseContext = ::testing::AddGlobalTestEnvironment(new ReleaseContext);

// One function under test: the GLSL expression over inputs a, b, c (vec4
// attributes, sliced to `width` components), and the table's operator.
struct Case {
    const char* name;
    glslang::TOperator op;
    std::string glsl;  // e.g. "pow($A, $B)": $A, $B, $C stand for the sliced inputs
    int argCount;
    int width = 4;          // components of each argument
    int resultWidth = 0;    // 0: same as width
    BasicType resultType = BasicType::Float;
    std::vector<BasicType> argTypes = {};  // default: float
    // Matrices: matrixArg = n gives the table one n×n argument whose column j is
    // input j; resultMatrix = n means an n×n result, of which column
    // resultColumn is compared (GLSL: "inverse(mat3($A, $B, $C))[1]").
    int matrixArg = 0;
    int resultMatrix = 0;
    int resultColumn = 0;
    // ≥ 0: compare what the table wrote to this (out) argument instead of the
    // result (GLSL: a helper of the prelude returns that out parameter).
    int compareArg = -1;
};

// llvmpipe's results for inputs a, b, c (4 floats each, per vertex): the shader
// computes r = the expression, padded to a vec4; int results as their bits.
std::vector<float> runOnLlvmpipe(const Case& c, const std::vector<float>& inputs, int vertices, std::string* error) {
    auto swz = [&](const char* name, int k) {
        const char* s[] = {"", ".x", ".xy", ".xyz", ""};
        BasicType t = k < int(c.argTypes.size()) ? c.argTypes[k] : BasicType::Float;
        std::string v = std::string(name) + s[c.width];
        std::string vec = c.width == 1 ? "" : std::to_string(c.width);
        if (t == BasicType::Int) return (c.width == 1 ? "int" : "ivec" + vec) + "(floatBitsToInt(" + v + "))";
        if (t == BasicType::Uint) return (c.width == 1 ? "uint" : "uvec" + vec) + "(floatBitsToUint(" + v + "))";
        if (t == BasicType::Bool) return (c.width == 1 ? "bool" : "bvec" + vec) + "(notEqual(floatBitsToUint(" + v + "), uvec4(0))" + s[c.width] + ")";
        if (t == BasicType::Double) return (c.width == 1 ? "double" : "dvec" + vec) + "(" + v + ")";
        return v;
    };
    // A double result (scalar) comes back as its two 32-bit words.
    std::string expr = c.resultType == BasicType::Double ? "unpackDouble2x32(" + c.glsl + ")" : c.glsl;
    auto replace = [&](const std::string& from, const std::string& to) {
        for (size_t p; (p = expr.find(from)) != std::string::npos;) expr.replace(p, from.size(), to);
    };
    replace("$A", swz("a", 0));
    replace("$B", swz("b", 1));
    replace("$C", swz("c", 2));
    std::string source =
        "#version 450 core\n"
        "layout(location = 0) in vec4 a;\nlayout(location = 1) in vec4 b;\nlayout(location = 2) in vec4 c;\n"
        "out vec4 r;\n"
        "vec4 pad(float x) { return vec4(x, 0, 0, 0); }\nvec4 pad(vec2 x) { return vec4(x, 0, 0); }\n"
        "vec4 pad(vec3 x) { return vec4(x, 0); }\nvec4 pad(vec4 x) { return x; }\n"
        "vec4 pad(int x) { return pad(intBitsToFloat(x)); }\nvec4 pad(ivec2 x) { return pad(intBitsToFloat(x)); }\n"
        "vec4 pad(ivec3 x) { return pad(intBitsToFloat(x)); }\nvec4 pad(ivec4 x) { return intBitsToFloat(x); }\n"
        "vec4 pad(uint x) { return pad(uintBitsToFloat(x)); }\nvec4 pad(uvec2 x) { return pad(uintBitsToFloat(x)); }\n"
        "vec4 pad(uvec3 x) { return pad(uintBitsToFloat(x)); }\nvec4 pad(uvec4 x) { return uintBitsToFloat(x); }\n"
        "vec4 pad(bool x) { return pad(uint(x)); }\nvec4 pad(bvec2 x) { return pad(uvec2(x)); }\n"
        "vec4 pad(bvec3 x) { return pad(uvec3(x)); }\nvec4 pad(bvec4 x) { return pad(uvec4(x)); }\n"
        "vec4 frexpMantissa(vec4 x) { ivec4 e; return frexp(x, e); }\n"
        "ivec4 frexpExponent(vec4 x) { ivec4 e; frexp(x, e); return e; }\n"
        "uvec4 carryOf(uvec4 x, uvec4 y) { uvec4 c; uaddCarry(x, y, c); return c; }\n"
        "uvec4 borrowOf(uvec4 x, uvec4 y) { uvec4 b; usubBorrow(x, y, b); return b; }\n"
        "uvec4 umulMsb(uvec4 x, uvec4 y) { uvec4 m, l; umulExtended(x, y, m, l); return m; }\n"
        "uvec4 umulLsb(uvec4 x, uvec4 y) { uvec4 m, l; umulExtended(x, y, m, l); return l; }\n"
        "ivec4 imulMsb(ivec4 x, ivec4 y) { ivec4 m, l; imulExtended(x, y, m, l); return m; }\n"
        "ivec4 imulLsb(ivec4 x, ivec4 y) { ivec4 m, l; imulExtended(x, y, m, l); return l; }\n"
        "void main() { r = pad(" + expr + "); gl_Position = vec4(0.0); }\n";
    gl::StageSource vs{GL_VERTEX_SHADER, {{c.name, source}}};
    Expected<GLuint> program = gl::buildProgram({vs}, {"r"});
    if (!program) {
        *error = program.error().message();
        return {};
    }
    gl::VertexArray vao;
    gl::Buffer in, captured;
    glBindVertexArray(vao.id);
    glBindBuffer(GL_ARRAY_BUFFER, in.id);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(inputs.size() * sizeof(float)), inputs.data(), GL_STATIC_DRAW);
    for (int k = 0; k < 3; ++k) {
        glEnableVertexAttribArray(k);
        glVertexAttribPointer(k, 4, GL_FLOAT, GL_FALSE, 12 * sizeof(float), reinterpret_cast<void*>(k * 4 * sizeof(float)));
    }
    glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, captured.id);
    glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, GLsizeiptr(vertices * 4 * sizeof(float)), nullptr, GL_STREAM_READ);
    glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, captured.id);
    glUseProgram(*program);
    glEnable(GL_RASTERIZER_DISCARD);
    glBeginTransformFeedback(GL_POINTS);
    glDrawArrays(GL_POINTS, 0, vertices);
    glEndTransformFeedback();
    glDisable(GL_RASTERIZER_DISCARD);
    std::vector<float> out(size_t(vertices) * 4);
    glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, GLsizeiptr(out.size() * sizeof(float)), out.data());
    glUseProgram(0);
    glDeleteProgram(*program);
    return out;
}

// The table's results for the same inputs, eight vertices at a time.
std::vector<float> runOnTable(const Case& c, const std::vector<float>& inputs, int vertices) {
    std::vector<float> out(size_t(vertices) * 4, 0.0f);
    const int width = c.width, resultWidth = c.resultWidth ? c.resultWidth : c.width;
    for (int base = 0; base < vertices; base += kLanes) {
        std::vector<Value> args;
        if (c.matrixArg) {
            const int n = c.matrixArg;
            Value m(shapeOf(BasicType::Float, n, n));
            for (int column = 0; column < n; ++column)
                for (int row = 0; row < n; ++row)
                    for (int lane = 0; lane < kLanes; ++lane)
                        m.f(column * n + row, lane) = inputs[size_t(base + lane) * 12 + column * 4 + row];
            args.push_back(std::move(m));
        }
        for (int k = 0; k < c.argCount && !c.matrixArg; ++k) {
            // A fourth argument repeats the third input (bitfieldInsert($A, $B, $C, $C)).
            const int input = std::min(k, 2);
            BasicType t = k < int(c.argTypes.size()) ? c.argTypes[k] : c.argTypes.empty() ? BasicType::Float : c.argTypes.back();
            Value v(shapeOf(t, width));
            for (int comp = 0; comp < width; ++comp)
                for (int lane = 0; lane < kLanes; ++lane) {
                    float x = inputs[size_t(base + lane) * 12 + input * 4 + comp];
                    if (t == BasicType::Double) v.d(comp, lane) = double(x);
                    else std::memcpy(&v.components[comp].u[lane], &x, 4);
                    if (t == BasicType::Bool) v.u(comp, lane) = v.u(comp, lane) != 0;
                }
            args.push_back(std::move(v));
        }
        std::vector<BuiltinArgument> a;
        for (Value& v : args) a.push_back(v.arg());
        const int n = c.resultMatrix;
        Value result(n ? shapeOf(BasicType::Float, n, n) : shapeOf(c.resultType, resultWidth));
        EXPECT_TRUE(evaluateBuiltin(c.op, a.data(), int(a.size()), result.arg(), allActive())) << c.name;
        if (c.resultType == BasicType::Double) {  // the two words of component 0, low first
            for (int lane = 0; lane < kLanes; ++lane) {
                uint64_t bits;
                std::memcpy(&bits, &result.d(0, lane), 8);
                const uint32_t words[2] = {uint32_t(bits), uint32_t(bits >> 32)};
                std::memcpy(&out[size_t(base + lane) * 4], words, 8);
            }
            continue;
        }
        for (int comp = 0; comp < resultWidth; ++comp)
            for (int lane = 0; lane < kLanes; ++lane) {
                uint32_t bits = c.compareArg >= 0 ? args[size_t(c.compareArg)].u(comp, lane)
                                                  : result.u(n * c.resultColumn + comp, lane);
                std::memcpy(&out[size_t(base + lane) * 4 + comp], &bits, 4);
            }
    }
    return out;
}

// Distance in ulps between two floats (both NaN: 0; one NaN: huge).
int64_t ulps(float x, float y) {
    if (std::isnan(x) || std::isnan(y)) return std::isnan(x) && std::isnan(y) ? 0 : INT64_MAX / 4;
    auto ordered = [](float f) {
        int32_t i;
        std::memcpy(&i, &f, 4);
        return i < 0 ? int64_t(INT32_MIN) - int64_t(i) : int64_t(i);
    };
    return std::llabs(ordered(x) - ordered(y));
}

struct Measured {
    int64_t maxUlps = 0;
    int differing = 0;
    int values = 0;
    std::string worst;
};

// Inputs: `vertices` rows of a, b, c; random in [lo, hi], the first rows special.
std::vector<float> makeInputs(int vertices, float lo, float hi, const std::vector<std::array<float, 3>>& special,
                              unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> uniform(lo, hi);
    std::vector<float> in(size_t(vertices) * 12);
    for (int v = 0; v < vertices; ++v)
        for (int k = 0; k < 3; ++k)
            for (int comp = 0; comp < 4; ++comp)
                in[size_t(v) * 12 + k * 4 + comp] =
                    v < int(special.size()) ? special[v][k] : uniform(random);
    return in;
}

Measured measure(const Case& c, const std::vector<float>& inputs, int vertices, bool bitsCompare) {
    std::string error;
    std::vector<float> gl = runOnLlvmpipe(c, inputs, vertices, &error);
    EXPECT_TRUE(error.empty()) << c.name << ": " << error;
    std::vector<float> table = runOnTable(c, inputs, vertices);
    Measured m;
    if (gl.empty()) return m;
    // PIPELENS_BUILTIN_DUMP=DIR: each case's inputs and llvmpipe's results as
    // hex words, one vertex a line (for working out llvmpipe's rules offline).
    if (const char* dir = std::getenv("PIPELENS_BUILTIN_DUMP")) {
        if (FILE* f = std::fopen((std::string(dir) + "/" + c.name + ".txt").c_str(), "w")) {
            for (int v = 0; v < vertices; ++v) {
                for (int k = 0; k < 12; ++k) std::fprintf(f, "%08x ", bitsOf(inputs[size_t(v) * 12 + k]));
                for (int k = 0; k < 4; ++k) std::fprintf(f, "%08x ", bitsOf(gl[size_t(v) * 4 + k]));
                std::fprintf(f, "\n");
            }
            std::fclose(f);
        }
    }
    const int resultWidth = c.resultType == BasicType::Double ? 2 : c.resultWidth ? c.resultWidth : c.width;
    for (int v = 0; v < vertices; ++v)
        for (int comp = 0; comp < resultWidth; ++comp) {
            float g = gl[size_t(v) * 4 + comp], t = table[size_t(v) * 4 + comp];
            uint32_t gb, tb;
            std::memcpy(&gb, &g, 4);
            std::memcpy(&tb, &t, 4);
            int64_t d = bitsCompare ? (gb == tb ? 0 : INT64_MAX / 4) : ulps(g, t);
            if (!bitsCompare && c.resultType == BasicType::Float && gb != tb && !(std::isnan(g) && std::isnan(t))) d = std::max<int64_t>(d, 1);
            ++m.values;
            if (d > 0) ++m.differing;
            if (d > m.maxUlps) {
                m.maxUlps = d;
                char text[200];
                const float* x = &inputs[size_t(v) * 12];
                std::snprintf(text, sizeof text, "a=%.9g b=%.9g c=%.9g (comp %d): llvmpipe %.9g (%08x), table %.9g (%08x)",
                              x[comp], x[4 + comp], x[8 + comp], comp, g, gb, t, tb);
                m.worst = text;
            }
        }
    return m;
}

using BT = BasicType;
constexpr float kMaxF = 3.4028235e38f;

// Every case: the function, its input range, its special inputs, and the most
// ulps it may differ from llvmpipe (0: the same bits; otherwise twice the
// most measured, as a guard).
// llvmpipe's own rule for a function where the table keeps the C++ twin's
// order instead: r[0 … 3] from the inputs a, b, c (4 floats each).
using Rule = std::function<void(const float* a, const float* b, const float* c, float* r)>;

struct FunctionRun {
    Case c;
    float lo, hi;
    std::vector<std::array<float, 3>> special;
    int64_t allowedUlps;
    Rule llvmpipeRule = nullptr;  // when given: llvmpipe must equal it bit for bit
    // Integer arguments: the k-th argument's bits are an int uniform in
    // intRanges[k] (the first rows: 0, −1, INT_MIN, INT_MAX, 1, 32, 31 for each).
    std::vector<std::pair<int64_t, int64_t>> intRanges = {};
};

void makeIntegerInputs(std::vector<float>& inputs, int vertices, const std::vector<std::pair<int64_t, int64_t>>& ranges,
                       unsigned seed) {
    std::mt19937 random(seed);
    const int32_t special[] = {0, -1, INT32_MIN, INT32_MAX, 1, 32, 31};
    for (size_t k = 0; k < ranges.size(); ++k) {
        std::uniform_int_distribution<int64_t> uniform(ranges[k].first, ranges[k].second);
        for (int v = 0; v < vertices; ++v)
            for (int comp = 0; comp < 4; ++comp) {
                int32_t x = v < 7 * 7 ? special[k == 0 ? v % 7 : v / 7] : int32_t(uint32_t(uniform(random)));
                std::memcpy(&inputs[size_t(v) * 12 + k * 4 + comp], &x, 4);
            }
    }
}

// dot as llvmpipe sums it: right to left, x0·y0 + (x1·y1 + (x2·y2 + x3·y3)), no FMA.
float dotRightToLeft(const float* x, const float* y, int n) {
    float sum = x[n - 1] * y[n - 1];
    for (int k = n - 2; k >= 0; --k) sum = x[k] * y[k] + sum;
    return sum;
}
const Rule kDot3Rule = [](const float* a, const float* b, const float*, float* r) { r[0] = dotRightToLeft(a, b, 3); };
const Rule kDot4Rule = [](const float* a, const float* b, const float*, float* r) { r[0] = dotRightToLeft(a, b, 4); };
// mix as llvmpipe computes it: x + a·(y − x).
const Rule kMixRule = [](const float* a, const float* b, const float* c, float* r) {
    for (int k = 0; k < 4; ++k) r[k] = a[k] + c[k] * (b[k] - a[k]);
};
const Rule kNormalizeRule = [](const float* a, const float*, const float*, float* r) {
    float inverseLength = 1.0f / std::sqrt(dotRightToLeft(a, a, 3));
    for (int k = 0; k < 3; ++k) r[k] = a[k] * inverseLength;
};
const Rule kLengthRule = [](const float* a, const float*, const float*, float* r) { r[0] = std::sqrt(dotRightToLeft(a, a, 3)); };
const Rule kReflectRule = [](const float* a, const float* b, const float*, float* r) {
    float twiceDot = 2.0f * dotRightToLeft(b, a, 3);
    for (int k = 0; k < 3; ++k) r[k] = a[k] - twiceDot * b[k];
};

// llvmpipe against a rule computed here (bits; NaN = NaN).
Measured measureRule(const Case& c, const Rule& rule, const std::vector<float>& inputs, int vertices) {
    std::string error;
    std::vector<float> gl = runOnLlvmpipe(c, inputs, vertices, &error);
    Measured m;
    const int resultWidth = c.resultWidth ? c.resultWidth : c.width;
    for (int v = 0; v < vertices && !gl.empty(); ++v) {
        const float* x = &inputs[size_t(v) * 12];
        float r[4] = {0, 0, 0, 0};
        rule(x, x + 4, x + 8, r);
        for (int comp = 0; comp < resultWidth; ++comp) {
            const float g = gl[size_t(v) * 4 + comp];
            ++m.values;
            if (bitsOf(g) != bitsOf(r[comp]) && !(std::isnan(g) && std::isnan(r[comp]))) {
                ++m.differing;
                m.maxUlps = std::max(m.maxUlps, ulps(g, r[comp]));
                m.worst = "llvmpipe " + std::to_string(g) + ", rule " + std::to_string(r[comp]);
            }
        }
    }
    return m;
}


std::vector<FunctionRun> runs() {
    const std::vector<std::array<float, 3>> edges = {
        {0.0f, 0.0f, 0.0f},   {-0.0f, 1.0f, 0.5f},  {1.0f, 0.0f, -1.0f},     {-1.0f, -1.0f, 2.0f},
        {kNan, 1.0f, 0.0f},   {1.0f, kNan, 0.5f},   {kInf, -kInf, 1.0f},     {-kInf, 2.0f, kNan},
        {0.5f, 0.5f, 0.5f},   {-0.5f, 1.5f, 2.5f},  {2.5f, -2.5f, 0.5f},     {1e-9f, -1e-9f, 1.0f},
        {kMaxF, 2.0f, 0.5f},  {1e-30f, 3.0f, 0.25f}, {-7.0f, 3.0f, 1.0f},    {7.0f, -3.0f, 0.0f},
        {0.3f, 0.7f, 0.2f},   {4.0f, 2.0f, -4.0f},
    };
    const std::vector<std::array<float, 3>> none;
    std::vector<FunctionRun> r = {
        // §8.3, claimed exact.
        {{"abs", glslang::EOpAbs, "abs($A)", 1}, -100, 100, edges, 0},
        {{"sign", glslang::EOpSign, "sign($A)", 1}, -2, 2, edges, 0},
        {{"floor", glslang::EOpFloor, "floor($A)", 1}, -100, 100, edges, 0},
        {{"ceil", glslang::EOpCeil, "ceil($A)", 1}, -100, 100, edges, 0},
        {{"trunc", glslang::EOpTrunc, "trunc($A)", 1}, -100, 100, edges, 0},
        {{"round", glslang::EOpRound, "round($A)", 1}, -10, 10, edges, 0},
        {{"roundEven", glslang::EOpRoundEven, "roundEven($A)", 1}, -10, 10, edges, 0},
        {{"fract", glslang::EOpFract, "fract($A)", 1}, -100, 100, edges, 0},
        {{"mod", glslang::EOpMod, "mod($A, $B)", 2}, -100, 100, edges, 0},
        {{"min", glslang::EOpMin, "min($A, $B)", 2}, -100, 100, edges, 0},
        {{"max", glslang::EOpMax, "max($A, $B)", 2}, -100, 100, edges, 0},
        {{"clamp", glslang::EOpClamp, "clamp($A, $B, $C)", 3}, -2, 2, edges, 0},
        // The twin's order (x·(1 − a) + y·a) against llvmpipe's x + a·(y − x).
        {{"mix", glslang::EOpMix, "mix($A, $B, $C)", 3}, -100, 100, none, 2700, kMixRule},
        {{"mix01", glslang::EOpMix, "mix($A, $B, $C)", 3}, 0, 1, none, 100, kMixRule},
        {{"step", glslang::EOpStep, "step($A, $B)", 2}, -2, 2, edges, 0},
        {{"smoothstep", glslang::EOpSmoothStep, "smoothstep($A, $B, $C)", 3}, -2, 2, edges, 0},
        {{"isnan", glslang::EOpIsNan, "isnan($A)", 1, 4, 0, BT::Bool}, -1, 1, edges, 0},
        {{"isinf", glslang::EOpIsInf, "isinf($A)", 1, 4, 0, BT::Bool}, -1, 1, edges, 0},
        {{"fma", glslang::EOpFma, "fma($A, $B, $C)", 3}, -100, 100, edges, 0},
        {{"ldexp", glslang::EOpLdexp, "ldexp($A, $B)", 2, 4, 0, BT::Float, {BT::Float, BT::Int}}, -100, 100, none, 0},
        // §8.2 and §8.5, claimed exact.
        {{"sqrt", glslang::EOpSqrt, "sqrt($A)", 1}, 0, 1000, edges, 0},
        {{"inversesqrt", glslang::EOpInverseSqrt, "inversesqrt($A)", 1}, 0, 1000, edges, 0},
        // The twin's dot sums left to right, llvmpipe right to left: so do the
        // functions built on dot. Each is exact to llvmpipe with its order (the rule).
        {{"dot2", glslang::EOpDot, "dot($A, $B)", 2, 2, 1}, -100, 100, edges, 0},
        {{"dot", glslang::EOpDot, "dot($A, $B)", 2, 3, 1}, -100, 100, none, 4096, kDot3Rule},
        {{"dot4", glslang::EOpDot, "dot($A, $B)", 2, 4, 1}, -100, 100, none, 4096, kDot4Rule},
        {{"length", glslang::EOpLength, "length($A)", 1, 3, 1}, -100, 100, none, 4, kLengthRule},
        {{"distance", glslang::EOpDistance, "distance($A, $B)", 2, 3, 1}, -100, 100, none, 2},
        {{"normalize", glslang::EOpNormalize, "normalize($A)", 1, 3}, -100, 100, none, 6, kNormalizeRule},
        {{"cross", glslang::EOpCross, "cross($A, $B)", 2, 3}, -100, 100, edges, 0},
        {{"reflect", glslang::EOpReflect, "reflect($A, $B)", 2, 3}, -2, 2, none, 1024, kReflectRule},
        {{"refract", glslang::EOpRefract, "refract($A, $B, $C.x)", 3, 3}, -1, 1, none, 512},
        {{"faceforward", glslang::EOpFaceForward, "faceforward($A, $B, $C)", 3, 3}, -1, 1, edges, 0},
        {{"radians", glslang::EOpRadians, "radians($A)", 1}, -720, 720, edges, 0},
        {{"degrees", glslang::EOpDegrees, "degrees($A)", 1}, -10, 10, edges, 0},
        // §8.7.
        {{"lessThan", glslang::EOpLessThan, "lessThan($A, $B)", 2, 4, 0, BT::Bool}, -2, 2, edges, 0},
        {{"notEqual", glslang::EOpVectorNotEqual, "notEqual($A, $B)", 2, 4, 0, BT::Bool}, -2, 2, edges, 0},
        // §8.6 (columns from the inputs; one column of a matrix result at a time).
        {{"determinant2", glslang::EOpDeterminant, "determinant(mat2($A, $B))", 1, 2, 1, BT::Float, {}, 2}, -10, 10, none, 0},
        {{"determinant3", glslang::EOpDeterminant, "determinant(mat3($A, $B, $C))", 1, 3, 1, BT::Float, {}, 3}, -10, 10, none, 0},
        {{"inverse2[0]", glslang::EOpMatrixInverse, "inverse(mat2($A, $B))[0]", 1, 2, 2, BT::Float, {}, 2, 2, 0}, -10, 10, none, 0},
        {{"inverse2[1]", glslang::EOpMatrixInverse, "inverse(mat2($A, $B))[1]", 1, 2, 2, BT::Float, {}, 2, 2, 1}, -10, 10, none, 0},
        {{"inverse3[0]", glslang::EOpMatrixInverse, "inverse(mat3($A, $B, $C))[0]", 1, 3, 3, BT::Float, {}, 3, 3, 0}, -10, 10, none, 0},
        {{"inverse3[2]", glslang::EOpMatrixInverse, "inverse(mat3($A, $B, $C))[2]", 1, 3, 3, BT::Float, {}, 3, 3, 2}, -10, 10, none, 0},
        {{"transpose3[1]", glslang::EOpTranspose, "transpose(mat3($A, $B, $C))[1]", 1, 3, 3, BT::Float, {}, 3, 3, 1}, -10, 10, none, 0},
        {{"outerProduct[2]", glslang::EOpOuterProduct, "outerProduct($A, $B)[2]", 2, 3, 3, BT::Float, {}, 0, 3, 2}, -10, 10, none, 0},
        // Doubles (scalar; inputs are floats widened exactly), results as their two words.
        {{"sqrt(double)", glslang::EOpSqrt, "sqrt($A)", 1, 1, 1, BT::Double, {BT::Double}}, 0, 1000, edges, 0},
        {{"inversesqrt(double)", glslang::EOpInverseSqrt, "inversesqrt($A)", 1, 1, 1, BT::Double, {BT::Double}}, 0, 1000, edges, 0},
        {{"floor(double)", glslang::EOpFloor, "floor($A)", 1, 1, 1, BT::Double, {BT::Double}}, -100, 100, edges, 0},
        {{"fract(double)", glslang::EOpFract, "fract($A)", 1, 1, 1, BT::Double, {BT::Double}}, -100, 100, edges, 0},
        {{"mod(double)", glslang::EOpMod, "mod($A, $B)", 2, 1, 1, BT::Double, {BT::Double, BT::Double}}, -100, 100, edges, 0},
        {{"roundEven(double)", glslang::EOpRoundEven, "roundEven($A)", 1, 1, 1, BT::Double, {BT::Double}}, -10, 10, edges, 0},
        {{"min(double)", glslang::EOpMin, "min($A, $B)", 2, 1, 1, BT::Double, {BT::Double, BT::Double}}, -100, 100, edges, 0},
        {{"mix(double)", glslang::EOpMix, "mix($A, $B, $C)", 3, 1, 1, BT::Double, {BT::Double, BT::Double, BT::Double}}, 0, 1, none, 0},
        {{"fma(double)", glslang::EOpFma, "fma($A, $B, $C)", 3, 1, 1, BT::Double, {BT::Double, BT::Double, BT::Double}}, -100, 100, none, 0},
        {{"dot(dvec3)", glslang::EOpDot, "dot($A, $B)", 2, 3, 1, BT::Double, {BT::Double, BT::Double}}, -100, 100, none, 0},
        {{"length(dvec3)", glslang::EOpLength, "length($A)", 1, 3, 1, BT::Double, {BT::Double}}, -100, 100, none, 0},
        {{"ceil(double)", glslang::EOpCeil, "ceil($A)", 1, 1, 1, BT::Double, {BT::Double}}, -10, 10, edges, 0},
        {{"trunc(double)", glslang::EOpTrunc, "trunc($A)", 1, 1, 1, BT::Double, {BT::Double}}, -10, 10, edges, 0},
        {{"sign(double)", glslang::EOpSign, "sign($A)", 1, 1, 1, BT::Double, {BT::Double}}, -10, 10, edges, 0},
        // Out parameters (frexp, carries, extended products), through prelude helpers.
        {{"frexp", glslang::EOpFrexp, "frexpMantissa($A)", 2, 4, 0, BT::Float, {BT::Float, BT::Int}}, -1e6f, 1e6f, edges, 0},
        {{"frexp exponent", glslang::EOpFrexp, "frexpExponent($A)", 2, 4, 0, BT::Int, {BT::Float, BT::Int}, 0, 0, 0, 1}, -1e6f, 1e6f, edges, 0},
        {{"uaddCarry", glslang::EOpAddCarry, "uaddCarry($A, $B, $C)", 3, 4, 0, BT::Uint, {BT::Uint, BT::Uint, BT::Uint}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}, {INT32_MIN, INT32_MAX}}},
        {{"uaddCarry carry", glslang::EOpAddCarry, "carryOf($A, $B)", 3, 4, 0, BT::Uint, {BT::Uint, BT::Uint, BT::Uint}, 0, 0, 0, 2}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}, {INT32_MIN, INT32_MAX}}},
        {{"usubBorrow borrow", glslang::EOpSubBorrow, "borrowOf($A, $B)", 3, 4, 0, BT::Uint, {BT::Uint, BT::Uint, BT::Uint}, 0, 0, 0, 2}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}, {INT32_MIN, INT32_MAX}}},
        {{"umulExtended msb", glslang::EOpUMulExtended, "umulMsb($A, $B)", 4, 4, 0, BT::Uint, {BT::Uint, BT::Uint, BT::Uint, BT::Uint}, 0, 0, 0, 2}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}, {INT32_MIN, INT32_MAX}}},
        {{"umulExtended lsb", glslang::EOpUMulExtended, "umulLsb($A, $B)", 4, 4, 0, BT::Uint, {BT::Uint, BT::Uint, BT::Uint, BT::Uint}, 0, 0, 0, 3}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}, {INT32_MIN, INT32_MAX}}},
        {{"imulExtended msb", glslang::EOpIMulExtended, "imulMsb($A, $B)", 4, 4, 0, BT::Int, {BT::Int, BT::Int, BT::Int, BT::Int}, 0, 0, 0, 2}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}, {INT32_MIN, INT32_MAX}}},
        {{"imulExtended lsb", glslang::EOpIMulExtended, "imulLsb($A, $B)", 4, 4, 0, BT::Int, {BT::Int, BT::Int, BT::Int, BT::Int}, 0, 0, 0, 3}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}, {INT32_MIN, INT32_MAX}}},
        // §8.8 and §8.4 on integer inputs (results compared as bits).
        {{"findMSB(int)", glslang::EOpFindMSB, "findMSB($A)", 1, 4, 0, BT::Int, {BT::Int}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}}},
        {{"findMSB(uint)", glslang::EOpFindMSB, "findMSB($A)", 1, 4, 0, BT::Int, {BT::Uint}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}}},
        {{"findLSB", glslang::EOpFindLSB, "findLSB($A)", 1, 4, 0, BT::Int, {BT::Uint}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}}},
        {{"bitCount", glslang::EOpBitCount, "bitCount($A)", 1, 4, 0, BT::Int, {BT::Uint}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}}},
        {{"bitfieldReverse", glslang::EOpBitFieldReverse, "bitfieldReverse($A)", 1, 4, 0, BT::Uint, {BT::Uint}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}}},
        {{"bitfieldExtract(uint)", glslang::EOpBitfieldExtract, "bitfieldExtract($A, $B, $C)", 3, 1, 0, BT::Uint, {BT::Uint, BT::Int, BT::Int}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}, {0, 32}, {0, 32}}},
        {{"bitfieldExtract(int)", glslang::EOpBitfieldExtract, "bitfieldExtract($A, $B, $C)", 3, 1, 0, BT::Int, {BT::Int, BT::Int, BT::Int}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}, {0, 32}, {0, 32}}},
        {{"bitfieldInsert", glslang::EOpBitfieldInsert, "bitfieldInsert($A, $B, $C, $C)", 4, 1, 0, BT::Uint, {BT::Uint, BT::Uint, BT::Int}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}, {INT32_MIN, INT32_MAX}, {0, 16}}},
        {{"packUnorm2x16", glslang::EOpPackUnorm2x16, "packUnorm2x16($A)", 1, 2, 1, BT::Uint}, -0.5f, 1.5f, edges, 0},
        {{"packSnorm2x16", glslang::EOpPackSnorm2x16, "packSnorm2x16($A)", 1, 2, 1, BT::Uint}, -1.5f, 1.5f, edges, 0},
        {{"packUnorm4x8", glslang::EOpPackUnorm4x8, "packUnorm4x8($A)", 1, 4, 1, BT::Uint}, -0.5f, 1.5f, edges, 0},
        {{"packSnorm4x8", glslang::EOpPackSnorm4x8, "packSnorm4x8($A)", 1, 4, 1, BT::Uint}, -1.5f, 1.5f, edges, 0},
        {{"packHalf2x16", glslang::EOpPackHalf2x16, "packHalf2x16($A)", 1, 2, 1, BT::Uint}, -70000, 70000, edges, 0},
        {{"packHalf2x16 small", glslang::EOpPackHalf2x16, "packHalf2x16($A)", 1, 2, 1, BT::Uint}, -1e-4f, 1e-4f, none, 0},
        {{"unpackUnorm2x16", glslang::EOpUnpackUnorm2x16, "unpackUnorm2x16($A)", 1, 1, 2, BT::Float, {BT::Uint}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}}},
        {{"unpackSnorm2x16", glslang::EOpUnpackSnorm2x16, "unpackSnorm2x16($A)", 1, 1, 2, BT::Float, {BT::Uint}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}}},
        {{"unpackUnorm4x8", glslang::EOpUnpackUnorm4x8, "unpackUnorm4x8($A)", 1, 1, 4, BT::Float, {BT::Uint}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}}},
        {{"unpackSnorm4x8", glslang::EOpUnpackSnorm4x8, "unpackSnorm4x8($A)", 1, 1, 4, BT::Float, {BT::Uint}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}}},
        {{"unpackHalf2x16", glslang::EOpUnpackHalf2x16, "unpackHalf2x16($A)", 1, 1, 2, BT::Float, {BT::Uint}}, 0, 0, none, 0, nullptr, {{INT32_MIN, INT32_MAX}}},
        // §8.1 and §8.2: llvmpipe approximates these (its own polynomials, and
        // asin/acos/atan from Mesa's GLSL built-ins); the table calls glibc. The
        // bound is twice the largest distance measured over two input sets (random,
        // fixed seeds): docs/glsl-builtins.md lists the measured values.
        {{"sin", glslang::EOpSin, "sin($A)", 1}, -10, 10, none, 2},
        {{"cos", glslang::EOpCos, "cos($A)", 1}, -10, 10, none, 2},
        {{"tan", glslang::EOpTan, "tan($A)", 1}, -1.5f, 1.5f, none, 6},
        {{"asin", glslang::EOpAsin, "asin($A)", 1}, -1, 1, none, 32768},
        {{"acos", glslang::EOpAcos, "acos($A)", 1}, -1, 1, none, 7600},
        {{"atan", glslang::EOpAtan, "atan($A)", 1}, -10, 10, none, 700},
        {{"atan2", glslang::EOpAtan, "atan($A, $B)", 2}, -10, 10, none, 700},
        {{"sinh", glslang::EOpSinh, "sinh($A)", 1}, -5, 5, none, 8192},
        {{"cosh", glslang::EOpCosh, "cosh($A)", 1}, -5, 5, none, 10},
        {{"tanh", glslang::EOpTanh, "tanh($A)", 1}, -5, 5, none, 2048},
        {{"asinh", glslang::EOpAsinh, "asinh($A)", 1}, -5, 5, none, 4700},
        {{"acosh", glslang::EOpAcosh, "acosh($A)", 1}, 1, 10, none, 620},
        {{"atanh", glslang::EOpAtanh, "atanh($A)", 1}, -0.99f, 0.99f, none, 35000},
        {{"pow", glslang::EOpPow, "pow($A, $B)", 2}, 0, 4, none, 28},
        {{"exp", glslang::EOpExp, "exp($A)", 1}, -10, 10, none, 18},
        {{"log", glslang::EOpLog, "log($A)", 1}, 0, 100, none, 90},
        {{"exp2", glslang::EOpExp2, "exp2($A)", 1}, -10, 10, none, 6},
        {{"log2", glslang::EOpLog2, "log2($A)", 1}, 0, 100, none, 400},
    };
    return r;
}

TEST(ShaderBuiltinsLlvmpipe, EachFunctionAgainstLlvmpipe) {
    if (!context()) GTEST_SKIP() << "no OSMesa context";
    constexpr int kVertices = 8 * 256;
    std::printf("%-14s %10s %10s  worst case\n", "function", "max ulps", "differ");
    for (const FunctionRun& run : runs()) {
        // Each case's own seed (FNV-1a of its name): adding a case leaves the others' inputs alone.
        unsigned seed = 2166136261u;
        for (const char* p = run.c.name; *p; ++p) seed = (seed ^ uint8_t(*p)) * 16777619u;
        std::vector<float> inputs = makeInputs(kVertices, run.lo, run.hi, run.special, seed);
        if (!run.intRanges.empty()) makeIntegerInputs(inputs, kVertices, run.intRanges, seed);
        if (run.c.op == glslang::EOpLdexp)  // ldexp's exponent: small ints
            for (int v = 0; v < kVertices; ++v)
                for (int comp = 0; comp < 4; ++comp) {
                    // Results stay normal: llvmpipe flushes subnormal results to 0.
                    int32_t e = int32_t((v + comp) % 200) - 100;
                    std::memcpy(&inputs[size_t(v) * 12 + 4 + comp], &e, 4);
                }
        const bool bits = run.c.resultType != BT::Float;
        Measured m = measure(run.c, inputs, kVertices, bits);
        std::printf("%-14s %10lld %5d/%-5d %s\n", run.c.name, (long long)m.maxUlps, m.differing, m.values, m.worst.c_str());
        if (run.allowedUlps >= 0) {
            EXPECT_LE(m.maxUlps, run.allowedUlps) << run.c.name << ": " << m.worst;
        }
        if (run.llvmpipeRule) {
            Measured rule = measureRule(run.c, run.llvmpipeRule, inputs, kVertices);
            std::printf("%-14s %10lld %5d/%-5d llvmpipe's own rule %s\n", "  (rule)", (long long)rule.maxUlps,
                        rule.differing, rule.values, rule.worst.c_str());
            EXPECT_EQ(0, rule.differing) << run.c.name << " (llvmpipe's rule): " << rule.worst;
        }
    }
}

}  // namespace
}  // namespace pl::shader
