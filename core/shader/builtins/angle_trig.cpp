// GLSL 4.50 §8.1 Angle and Trigonometry Functions: radians, degrees, sin, cos,
// tan, asin, acos, atan (one and two arguments), sinh, cosh, tanh, asinh,
// acosh, atanh. Float only (the spec has no double forms).
//
// radians and degrees are one multiplication by a float constant, as Mesa
// builds them (x·(π/180), x·(180/π)). The rest call the C library per lane
// (glibc, correctly rounded or within 1 ulp), which llvmpipe does not: its
// sin/cos, atan, exp2 and log2 are polynomial approximations, so these differ
// from llvmpipe by the ulps docs/glsl-builtins.md reports.
#include <cmath>

#include "shader/builtins/builtin_lanes.h"
#include "shader/builtins/sections.h"

namespace pl::shader::detail {

bool evaluateAngleTrig(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    if (argCount < 1 || args[0].shape.type != BasicType::Float) return false;
    using L = FloatLanes;
    auto unary = [&](float (*fn)(float)) { map1<float, float>(args, result, [fn](L x) { return perLane<float>(x, fn); }); };
    switch (op) {
        case glslang::EOpRadians:
            map1<float, float>(args, result, [](L x) { return x * splatLanes(float(M_PI / 180.0)); });
            return true;
        case glslang::EOpDegrees:
            map1<float, float>(args, result, [](L x) { return x * splatLanes(float(180.0 / M_PI)); });
            return true;
        case glslang::EOpSin: unary([](float x) { return std::sin(x); }); return true;
        case glslang::EOpCos: unary([](float x) { return std::cos(x); }); return true;
        case glslang::EOpTan: unary([](float x) { return std::tan(x); }); return true;
        // asin, acos: NaN outside [−1, 1] (the spec: undefined for |x| > 1).
        case glslang::EOpAsin: unary([](float x) { return std::asin(x); }); return true;
        case glslang::EOpAcos: unary([](float x) { return std::acos(x); }); return true;
        // atan(y, x) is atan2; atan(0, 0) = 0 (undefined by the spec).
        case glslang::EOpAtan:
            if (argCount == 2)
                map2<float, float, float>(args, result, [](L y, L x) {
                    return perLane<float>(y, x, [](float a, float b) { return std::atan2(a, b); });
                });
            else unary([](float x) { return std::atan(x); });
            return true;
        case glslang::EOpSinh: unary([](float x) { return std::sinh(x); }); return true;
        case glslang::EOpCosh: unary([](float x) { return std::cosh(x); }); return true;
        case glslang::EOpTanh: unary([](float x) { return std::tanh(x); }); return true;
        case glslang::EOpAsinh: unary([](float x) { return std::asinh(x); }); return true;
        // acosh: NaN for x < 1; atanh: ±inf at ±1, NaN beyond (undefined by the spec).
        case glslang::EOpAcosh: unary([](float x) { return std::acosh(x); }); return true;
        case glslang::EOpAtanh: unary([](float x) { return std::atanh(x); }); return true;
        default: return false;
    }
}

}  // namespace pl::shader::detail
