// evaluateBuiltin: hands the operator to each section of §8 in turn.
#include "shader/builtins/builtin_functions.h"

#include "shader/builtins/sections.h"

namespace pl::shader {

bool evaluateBuiltin(glslang::TOperator op, const BuiltinArgument* args, int argCount, BuiltinArgument result,
                     IntLanes /*active*/) {
    // No function here traps or loops on any input, so inactive lanes (which may
    // hold anything, NaN included) are computed with the rest and ignored.
    using namespace detail;
    return evaluateAngleTrig(op, args, argCount, result) || evaluateExponential(op, args, argCount, result) ||
           evaluateCommon(op, args, argCount, result) || evaluateCommonBits(op, args, argCount, result) ||
           evaluatePacking(op, args, argCount, result) || evaluateGeometric(op, args, argCount, result) ||
           evaluateMatrix(op, args, argCount, result) || evaluateRelational(op, args, argCount, result) ||
           evaluateInteger(op, args, argCount, result);
}

}  // namespace pl::shader
