// Internal to core/shader/builtins: one evaluator per section of GLSL 4.50 §8.
// Each returns false for an operator it does not implement, so
// evaluateBuiltin (builtin_functions.cpp) asks them in turn.
#pragma once
#include "shader/builtins/builtin_functions.h"

namespace pl::shader::detail {

using glslang::TOperator;

// §8.1 angle and trigonometry: radians … atanh (angle_trig.cpp)
bool evaluateAngleTrig(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result);
// §8.2 exponential: pow, exp, log, exp2, log2, sqrt, inversesqrt (exponential.cpp)
bool evaluateExponential(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result);
// §8.3 common: abs … isinf (common.cpp)
bool evaluateCommon(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result);
// §8.3 common, bit-level: floatBitsToInt … uintBitsToFloat, fma, frexp, ldexp (common_bits.cpp)
bool evaluateCommonBits(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result);
// §8.4 packing: packUnorm2x16 … unpackDouble2x32; §8.13 noise (packing.cpp)
bool evaluatePacking(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result);
// §8.5 geometric: length … refract (geometric.cpp)
bool evaluateGeometric(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result);
// §8.6 matrix: matrixCompMult, outerProduct, transpose, determinant, inverse (matrix.cpp)
bool evaluateMatrix(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result);
// §8.7 vector relational: lessThan … not (relational.cpp)
bool evaluateRelational(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result);

// §8.8 integer: uaddCarry … findMSB (integer.cpp)
bool evaluateInteger(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result);

}  // namespace pl::shader::detail
