// Every §8 function the table implements, as glslang hands it over: a GLSL
// 4.50 shader calls each one (with the argument types GLSL allows: vectors,
// broadcast scalars, out parameters, matrices, doubles, ints, bools); glslang
// parses it, and each call's operator and operand shapes, as read from the
// typed AST, must be accepted by evaluateBuiltin. This is what the interpreter
// will ask of the table (which TOperator a call becomes is glslang's choice:
// matrixCompMult is EOpMul, lessThan EOpLessThan, not EOpVectorLogicalNot …).
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>

#include <set>
#include <string>

#include "shader_builtins_values.h"

namespace pl::shader {
namespace {
using namespace testing_support;

const char* kShader = R"(#version 450 core
in vec4 v4; in vec3 v3; in vec2 v2; in float f; in float g;
flat in ivec3 i3; flat in uvec3 u3; flat in int i; flat in uint u; flat in dvec3 d3; flat in double d;
flat in ivec2 i2; flat in uvec2 u2;
uniform mat2 m2; uniform mat3 m3; uniform mat4 m4; uniform mat2x3 m23; uniform dmat3 dm3;
uniform bvec3 b3; uniform bool b;
out vec4 color;
void main() {
    vec3 wv; float wf; ivec3 wi; uvec3 wu; uint wu1; uint wu2; dvec3 wd;
    // §8.1
    vec3 r_radians = radians(v3); vec3 r_degrees = degrees(v3); vec3 r_sin = sin(v3); vec3 r_cos = cos(v3);
    vec3 r_tan = tan(v3); vec3 r_asin = asin(v3); vec3 r_acos = acos(v3); vec3 r_atan2 = atan(v3, v3.zxy);
    vec3 r_atan = atan(v3); vec3 r_sinh = sinh(v3); vec3 r_cosh = cosh(v3); vec3 r_tanh = tanh(v3);
    vec3 r_asinh = asinh(v3); vec3 r_acosh = acosh(v3); vec3 r_atanh = atanh(v3);
    // §8.2
    vec3 r_pow = pow(v3, v3.yzx); vec3 r_exp = exp(v3); vec3 r_log = log(v3); vec3 r_exp2 = exp2(v3);
    vec3 r_log2 = log2(v3); vec3 r_sqrt = sqrt(v3); vec3 r_isqrt = inversesqrt(v3); dvec3 r_dsqrt = sqrt(d3);
    dvec3 r_disqrt = inversesqrt(d3);
    // §8.3
    vec3 r_abs = abs(v3); ivec3 r_iabs = abs(i3); vec3 r_sign = sign(v3); ivec3 r_isign = sign(i3);
    vec3 r_floor = floor(v3); vec3 r_trunc = trunc(v3); vec3 r_round = round(v3); vec3 r_roundEven = roundEven(v3);
    vec3 r_ceil = ceil(v3); vec3 r_fract = fract(v3); vec3 r_mod = mod(v3, v3.zyx); vec3 r_mods = mod(v3, f);
    vec3 r_modf = modf(v3, wv); vec3 r_min = min(v3, v3.yzx); vec3 r_mins = min(v3, f); ivec3 r_imin = min(i3, i);
    uvec3 r_umax = max(u3, u3.zxy); vec3 r_max = max(v3, f); vec3 r_clamp = clamp(v3, f, g);
    vec3 r_clampv = clamp(v3, v3.yzx, v3.zxy); ivec3 r_iclamp = clamp(i3, i, i); uvec3 r_uclamp = clamp(u3, u, u);
    vec3 r_mix = mix(v3, v3.zxy, f); vec3 r_mixv = mix(v3, v3.zxy, v3.yzx); vec3 r_mixb = mix(v3, v3.zxy, b3);
    ivec3 r_mixi = mix(i3, i3.yzx, b3); bvec3 r_mixbb = mix(b3, b3.yzx, b3.zxy);
    vec3 r_step = step(f, v3); vec3 r_stepv = step(v3, v3.zyx); vec3 r_smooth = smoothstep(f, g, v3);
    vec3 r_smoothv = smoothstep(v3, v3.yzx, v3.zxy); bvec3 r_isnan = isnan(v3); bvec3 r_isinf = isinf(v3);
    ivec3 r_fbi = floatBitsToInt(v3); uvec3 r_fbu = floatBitsToUint(v3); vec3 r_ibf = intBitsToFloat(i3);
    vec3 r_ubf = uintBitsToFloat(u3); vec3 r_fma = fma(v3, v3.yzx, v3.zxy); dvec3 r_dfma = fma(d3, d3, d3);
    vec3 r_frexp = frexp(v3, wi); vec3 r_ldexp = ldexp(v3, i3); dvec3 r_dfloor = floor(d3); dvec3 r_dmix = mix(d3, d3, d);
    dvec3 r_dclamp = clamp(d3, d, d);
    // §8.4
    uint r_pu16 = packUnorm2x16(v2); uint r_ps16 = packSnorm2x16(v2); uint r_pu8 = packUnorm4x8(v4);
    uint r_ps8 = packSnorm4x8(v4); uint r_ph = packHalf2x16(v2); vec2 r_uu16 = unpackUnorm2x16(u);
    vec2 r_us16 = unpackSnorm2x16(u); vec4 r_uu8 = unpackUnorm4x8(u); vec4 r_us8 = unpackSnorm4x8(u);
    vec2 r_uh = unpackHalf2x16(u); double r_pd = packDouble2x32(u2); uvec2 r_ud = unpackDouble2x32(d);
    // §8.5
    float r_length = length(v3); float r_distance = distance(v3, v3.yzx); float r_dot = dot(v3, v3.zxy);
    float r_dot4 = dot(v4, v4); float r_dot1 = dot(f, g); vec3 r_cross = cross(v3, v3.yzx); vec3 r_normalize = normalize(v3);
    vec3 r_ff = faceforward(v3, v3.yzx, v3.zxy); vec3 r_reflect = reflect(v3, v3.yzx);
    vec3 r_refract = refract(v3, v3.yzx, f); double r_ddot = dot(d3, d3); dvec3 r_dnorm = normalize(d3);
    dvec3 r_dcross = cross(d3, d3.yzx); double r_dlen = length(d3);
    // §8.6
    mat3 r_mcm = matrixCompMult(m3, m3); mat2x3 r_outer = outerProduct(v3, v2); mat3x2 r_transpose = transpose(m23);
    float r_det2 = determinant(m2); float r_det3 = determinant(m3); float r_det4 = determinant(m4);
    mat2 r_inv2 = inverse(m2); mat3 r_inv3 = inverse(m3); mat4 r_inv4 = inverse(m4); dmat3 r_dinv = inverse(dm3);
    double r_ddet = determinant(dm3);
    // §8.7
    bvec3 r_lt = lessThan(v3, v3.yzx); bvec3 r_le = lessThanEqual(i3, i3.yzx); bvec3 r_gt = greaterThan(u3, u3.yzx);
    bvec3 r_ge = greaterThanEqual(d3, d3.yzx); bvec3 r_eq = equal(v3, v3.yzx); bvec3 r_ne = notEqual(b3, b3.yzx);
    bool r_any = any(b3); bool r_all = all(b3); bvec3 r_not = not(b3);
    // §8.8
    uvec3 r_carry = uaddCarry(u3, u3.yzx, wu); uvec3 r_borrow = usubBorrow(u3, u3.yzx, wu);
    umulExtended(u3, u3.yzx, wu, wu); imulExtended(i3, i3.yzx, wi, wi);
    ivec3 r_bfe = bitfieldExtract(i3, i, i); uvec3 r_ubfe = bitfieldExtract(u3, i, i);
    uvec3 r_bfi = bitfieldInsert(u3, u3.yzx, i, i); ivec3 r_rev = bitfieldReverse(i3); ivec3 r_count = bitCount(u3);
    ivec3 r_lsb = findLSB(i3); ivec3 r_msb = findMSB(i3); ivec3 r_umsb = findMSB(u3);
    // §8.13
    vec2 r_noise = noise2(v3);
    color = vec4(r_sin + r_cos, 1.0);
}
)";

ValueShape shapeOfType(const glslang::TType& t) {
    BasicType b = BasicType::Float;
    switch (t.getBasicType()) {
        case glslang::EbtDouble: b = BasicType::Double; break;
        case glslang::EbtInt: b = BasicType::Int; break;
        case glslang::EbtUint: b = BasicType::Uint; break;
        case glslang::EbtBool: b = BasicType::Bool; break;
        default: break;
    }
    if (t.isMatrix()) return shapeOf(b, t.getMatrixRows(), t.getMatrixCols());
    return shapeOf(b, t.isVector() ? t.getVectorSize() : 1);
}

// Each call: its operator, operand types and result type, from the AST.
struct Call {
    glslang::TOperator op;
    std::vector<ValueShape> operands;
    ValueShape result;
    std::string where;
};

class CallCollector : public glslang::TIntermTraverser {
public:
    std::vector<Call> calls;
    std::set<std::string> seen;
    // `r_x = call(...)` and the bare calls with only out arguments (u/imulExtended).
    bool visitBinary(glslang::TVisit, glslang::TIntermBinary* node) override {
        if (node->getOp() == glslang::EOpAssign) {
            if (auto* symbol = node->getLeft()->getAsSymbolNode(); symbol && symbol->getName().compare(0, 2, "r_") == 0) {
                collect(node->getRight(), symbol->getName().c_str());
                return false;
            }
        }
        return true;
    }
    bool visitAggregate(glslang::TVisit, glslang::TIntermAggregate* node) override {
        if (node->getOp() == glslang::EOpUMulExtended || node->getOp() == glslang::EOpIMulExtended) collect(node, "mulExtended");
        return true;
    }

private:
    void collect(glslang::TIntermTyped* call, const char* name) {
        Call c{glslang::EOpNull, {}, shapeOfType(call->getType()), name};
        if (auto* a = call->getAsAggregate()) {
            c.op = a->getOp();
            for (TIntermNode* n : a->getSequence()) c.operands.push_back(shapeOfType(n->getAsTyped()->getType()));
        } else if (auto* u = call->getAsUnaryNode()) {
            c.op = u->getOp();
            c.operands.push_back(shapeOfType(u->getOperand()->getType()));
        } else if (auto* b = call->getAsBinaryNode()) {
            c.op = b->getOp();
            c.operands.push_back(shapeOfType(b->getLeft()->getType()));
            c.operands.push_back(shapeOfType(b->getRight()->getType()));
        }
        calls.push_back(c);
    }
};

TEST(ShaderBuiltinsGlslang, EveryCallIsAccepted) {
    glslang::InitializeProcess();
    {
        glslang::TShader shader(EShLangFragment);
        shader.setStrings(&kShader, 1);
        // No SPIR-V client set: plain GLSL rules (a GL client would demand explicit uniform locations).
        ASSERT_TRUE(shader.parse(GetDefaultResources(), 450, false, EShMsgDefault)) << shader.getInfoLog();
        CallCollector collector;
        shader.getIntermediate()->getTreeRoot()->traverse(&collector);
        // Every `r_…` of the source is one call, and the two bare mulExtended calls.
        const std::string source = kShader;
        size_t expected = 2;
        for (size_t p = 0; (p = source.find(" r_", p)) != std::string::npos; ++p) {
            size_t end = source.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_", p + 1);
            if (source.compare(end, 3, " = ") == 0) ++expected;  // a declaration, not a use
        }
        EXPECT_EQ(expected, collector.calls.size());
        for (const Call& c : collector.calls) {
            std::vector<Value> operands;
            for (ValueShape s : c.operands) {
                Value v(s);
                for (auto& comp : v.components)  // 0.5 in float and double lanes, 1 in integer ones: no trap either way
                    for (int lane = 0; lane < kLanes; ++lane) comp.u[lane] = 1;
                operands.push_back(std::move(v));
            }
            std::vector<BuiltinArgument> args;
            for (Value& v : operands) args.push_back(v.arg());
            Value result(c.result);
            EXPECT_TRUE(evaluateBuiltin(c.op, args.data(), int(args.size()), result.arg(), allActive()))
                << c.where << ": operator " << int(c.op) << " with " << args.size() << " operands refused";
        }
    }
    glslang::FinalizeProcess();
}

}  // namespace
}  // namespace pl::shader
