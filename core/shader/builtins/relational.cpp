// GLSL 4.50 §8.7 Vector Relational Functions: lessThan, lessThanEqual,
// greaterThan, greaterThanEqual (float, double, int, uint), equal, notEqual
// (also bool), any, all, not (bool vectors). Component-wise; the result is a
// bool vector (0/1 lanes). Comparisons are IEEE's: any comparison with a NaN
// is false, except notEqual, which is true (Mesa: fneu, the unordered ≠).
#include "shader/builtins/builtin_lanes.h"
#include "shader/builtins/sections.h"

namespace pl::shader::detail {
namespace {

template <class T>
bool compare(TOperator op, const BuiltinArgument* args, const BuiltinArgument& result) {
    using L = Lanes<T>;
    switch (op) {
        case glslang::EOpLessThan: map2<uint32_t, T, T>(args, result, [](L a, L b) { return boolFromMask(a < b); }); return true;
        case glslang::EOpLessThanEqual: map2<uint32_t, T, T>(args, result, [](L a, L b) { return boolFromMask(a <= b); }); return true;
        case glslang::EOpGreaterThan: map2<uint32_t, T, T>(args, result, [](L a, L b) { return boolFromMask(a > b); }); return true;
        case glslang::EOpGreaterThanEqual: map2<uint32_t, T, T>(args, result, [](L a, L b) { return boolFromMask(a >= b); }); return true;
        case glslang::EOpVectorEqual: map2<uint32_t, T, T>(args, result, [](L a, L b) { return boolFromMask(a == b); }); return true;
        case glslang::EOpVectorNotEqual: map2<uint32_t, T, T>(args, result, [](L a, L b) { return boolFromMask(a != b); }); return true;
        default: return false;
    }
}

}  // namespace

bool evaluateRelational(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    if (argCount < 1) return false;
    const BasicType type = args[0].shape.type;
    const int n = args[0].shape.components();
    switch (op) {
        case glslang::EOpAny:
        case glslang::EOpAll: {
            if (type != BasicType::Bool) return false;
            UintLanes r = in<uint32_t>(args[0], 0);
            for (int k = 1; k < n; ++k) r = op == glslang::EOpAny ? (r | in<uint32_t>(args[0], k)) : (r & in<uint32_t>(args[0], k));
            out<uint32_t>(result, 0) = r;
            return true;
        }
        case glslang::EOpVectorLogicalNot:
        case glslang::EOpLogicalNot:
            if (type != BasicType::Bool) return false;
            map1<uint32_t, uint32_t>(args, result, [](UintLanes b) { return b ^ 1u; });
            return true;
        default: break;
    }
    if (argCount != 2) return false;
    if (type == BasicType::Bool)  // equal/notEqual on bool vectors: 0/1 compared as integers
        return (op == glslang::EOpVectorEqual || op == glslang::EOpVectorNotEqual) && compare<uint32_t>(op, args, result);
    bool done = false;
    withNumeric(type, [&](auto tag) { done = compare<decltype(tag)>(op, args, result); });
    return done;
}

}  // namespace pl::shader::detail
