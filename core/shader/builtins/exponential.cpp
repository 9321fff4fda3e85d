// GLSL 4.50 §8.2 Exponential Functions: pow, exp, log, exp2, log2 (float),
// sqrt and inversesqrt (float and double).
//
// pow is the C library's powf lane by lane, exactly as the model's C++ twin of
// shading.glsl computes cos^k (core/model/shading.h, specularPower), so the
// interpreter running lit.frag gives the twin's bits; llvmpipe computes
// exp2(y·log2(x)) with its own approximations instead (docs/glsl-builtins.md:
// how far apart they are). sqrt is IEEE's correctly rounded square root (one
// instruction, in llvmpipe too); inversesqrt is 1/sqrt(x), two correctly
// rounded operations, as the twin's safeNormalize does.
#include <cmath>

#include "shader/builtins/builtin_lanes.h"
#include "shader/builtins/sections.h"

namespace pl::shader::detail {

bool evaluateExponential(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    if (argCount < 1) return false;
    const BasicType type = args[0].shape.type;
    if (op == glslang::EOpSqrt || op == glslang::EOpInverseSqrt) {
        return withFloating(type, [&](auto tag) {
            using T = decltype(tag);
            const bool inverse = op == glslang::EOpInverseSqrt;
            map1<T, T>(args, result, [inverse](Lanes<T> x) {
                Lanes<T> root = sqrtLanes<T>(x);
                return inverse ? splatLanes<T>(1) / root : root;
            });
        });
    }
    if (type != BasicType::Float) return false;
    using L = FloatLanes;
    auto unary = [&](float (*fn)(float)) { map1<float, float>(args, result, [fn](L x) { return perLane<float>(x, fn); }); };
    switch (op) {
        // pow(x, y): powf where x > 0, llvmpipe's results elsewhere (builtin_lanes.h).
        case glslang::EOpPow:
            if (argCount != 2) return false;
            map2<float, float, float>(args, result, powLanes);
            return true;
        case glslang::EOpExp: unary([](float x) { return std::exp(x); }); return true;
        // log(0) = −inf, log(x < 0) = NaN (undefined by the spec).
        case glslang::EOpLog: unary([](float x) { return std::log(x); }); return true;
        case glslang::EOpExp2: unary([](float x) { return std::exp2(x); }); return true;
        case glslang::EOpLog2: unary([](float x) { return std::log2(x); }); return true;
        default: return false;
    }
}

}  // namespace pl::shader::detail
