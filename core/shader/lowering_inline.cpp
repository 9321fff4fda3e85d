// Lowering, part 4: the float built-ins that lit.frag-like shaders call in
// every fragment (dot, normalize, reflect, max, clamp, pow …) as instructions
// of the program instead of calls into the table (builtins/). A table call
// costs a dispatch on the operator, the arguments' shapes and a loop over
// components; an instruction is one handler on eight lanes, and a vec3 max or
// clamp fuses into one (compact.cpp). The arithmetic is the table's, in the
// table's order (builtins/geometric.cpp, common.cpp, exponential.cpp), with
// the same lane functions (builtin_lanes.h), so the bits do not change:
//   dot(x, y)     = ((x0·y0 + x1·y1) + x2·y2) + x3·y3
//   length(x)     = sqrt(dot(x, x))
//   normalize(x)  = x · (1/sqrt(dot(x, x)))      (vectors; a scalar stays a table call)
//   reflect(I, N) = I − (2·dot(N, I))·N
//   fract(x)      = x − floor(x)
// Double and integer operands, and every other built-in, stay table calls.
#include <glslang/MachineIndependent/localintermediate.h>

#include "shader/lowering_internal.h"

namespace pl::shader::lowering {

using namespace glslang;

std::optional<Value> Lowerer::inlineBuiltin(TOperator op, const std::vector<Value>& args, const TType& resultType) {
    if (resultType.getBasicType() != EbtFloat || resultType.isArray() || resultType.isMatrix() || args.empty())
        return std::nullopt;
    for (const Value& a : args)
        for (BasicType t : a.types)
            if (t != BasicType::Float) return std::nullopt;
    constexpr BasicType F = BasicType::Float;
    // Component k of an argument; a scalar argument stands for every k (§8: genType broadcast).
    auto at = [](const Value& v, int k) { return v.regs[size_t(v.size() == 1 ? 0 : k)]; };
    auto each = [&](Base base, int operands) {
        Value r = valueOfType(resultType, false);
        for (int k = 0; k < r.size(); ++k)
            emit(base, F, r.regs[size_t(k)], at(args[0], k), operands > 1 ? at(args[1], k) : 0,
                 operands > 2 ? at(args[2], k) : 0);
        return r;
    };
    // dot over a's and b's consecutive registers (Lowerer::builtin laid them out so).
    auto dot = [&](const Value& a, const Value& b, int d) {
        emit(Base::Dot, F, d, a.regs[0], b.regs[0]);
        program_.code.back().n = uint8_t(a.size());
        return d;
    };
    const size_t n = args.size();
    switch (op) {
        case EOpMax: if (n == 2) return each(Base::Max, 2); break;
        case EOpMin: if (n == 2) return each(Base::Min, 2); break;
        case EOpClamp: if (n == 3) return each(Base::Clamp, 3); break;
        case EOpMix: if (n == 3) return each(Base::Mix, 3); break;
        case EOpAbs: return each(Base::Abs, 1);
        case EOpSqrt: return each(Base::Sqrt, 1);
        case EOpInverseSqrt: return each(Base::InverseSqrt, 1);
        case EOpFloor: return each(Base::Floor, 1);
        case EOpPow: if (n == 2) return each(Base::Pow, 2); break;
        case EOpFract: {
            Value r = each(Base::Floor, 1);
            for (int k = 0; k < r.size(); ++k) emit(Base::Sub, F, r.regs[size_t(k)], at(args[0], k), r.regs[size_t(k)]);
            return r;
        }
        case EOpDot:
            if (n == 2 && args[0].size() == args[1].size()) {
                Value r = valueOfType(resultType, false);
                dot(args[0], args[1], r.regs[0]);
                return r;
            }
            break;
        case EOpLength: {
            Value r = valueOfType(resultType, false);
            emit(Base::Sqrt, F, r.regs[0], dot(args[0], args[0], r.regs[0]));
            return r;
        }
        case EOpNormalize: {
            if (args[0].size() < 2) break;
            int root = temp(), inverse = temp();
            emit(Base::Sqrt, F, root, dot(args[0], args[0], root));
            emit(Base::Div, F, inverse, constant(F, 1.0), root);
            Value r = valueOfType(resultType, false);
            for (int k = 0; k < r.size(); ++k) emit(Base::Mul, F, r.regs[size_t(k)], at(args[0], k), inverse);
            return r;
        }
        case EOpReflect: {
            if (n != 2 || args[0].size() != args[1].size()) break;
            int twice = temp();
            emit(Base::Mul, F, twice, constant(F, 2.0), dot(args[1], args[0], twice));
            Value scaled = valueOfType(resultType, false), r = valueOfType(resultType, false);
            for (int k = 0; k < r.size(); ++k) emit(Base::Mul, F, scaled.regs[size_t(k)], twice, at(args[1], k));
            for (int k = 0; k < r.size(); ++k)
                emit(Base::Sub, F, r.regs[size_t(k)], at(args[0], k), scaled.regs[size_t(k)]);
            return r;
        }
        default: break;
    }
    return std::nullopt;
}

}  // namespace pl::shader::lowering
