// GLSL 4.50 §8.3 Common Functions, the bit-level ones: floatBitsToInt,
// floatBitsToUint, intBitsToFloat, uintBitsToFloat, fma, frexp, ldexp (float
// and double where the spec has them).
#include <cmath>
#include <cstring>

#include "shader/builtins/builtin_lanes.h"
#include "shader/builtins/sections.h"

namespace pl::shader::detail {
namespace {

// The same 32 bits seen as another type (§8.3: "the encoding is preserved";
// a NaN's payload too, since nothing but a copy touches it).
void copyBits(const BuiltinArgument* args, const BuiltinArgument& result) {
    for (int k = 0; k < result.shape.components(); ++k) std::memcpy(&result.components[k], &componentOf(args[0], k), 32);
}

// frexp(x, out e): x = m·2^e with 0.5 ≤ |m| < 1; frexp(±0) = ±0 with e = 0.
// ±inf and NaN (undefined by the spec) as llvmpipe takes them apart, by the
// bits (measured for float): e = 255 − 126 = 129, m = x's sign and mantissa
// with the exponent of 0.5 (inf → ±0.5, the quiet NaN 0x7fc00000 → 0.75).
// A double's ±inf and NaN come back as themselves with e = 0 (not measured).
template <class T>
void frexpLanes(const BuiltinArgument* args, const BuiltinArgument& result) {
    for (int k = 0; k < result.shape.components(); ++k) {
        const Lanes<T>& x = in<T>(args[0], k);
        for (int i = 0; i < kLanes; ++i) {
            int e = 0;
            T m = x[i];
            if (std::isfinite(x[i])) {
                m = std::frexp(x[i], &e);
            } else if constexpr (std::is_same_v<T, float>) {
                uint32_t bits;
                std::memcpy(&bits, &x[i], 4);
                bits = (bits & 0x807fffffu) | 0x3f000000u;
                std::memcpy(&m, &bits, 4);
                e = 129;
            }
            out<T>(result, k)[i] = m;
            out<int32_t>(args[1], k)[i] = e;
        }
    }
}

// ldexp(x, e) = x·2^e, rounded once (std::ldexp: exact unless the result is
// subnormal or overflows, then IEEE's rounding and ±inf).
template <class T>
void ldexpLanes(const BuiltinArgument* args, const BuiltinArgument& result) {
    for (int k = 0; k < result.shape.components(); ++k) {
        const Lanes<T>& x = in<T>(args[0], k);
        const IntLanes& e = in<int32_t>(args[1], k);
        for (int i = 0; i < kLanes; ++i) out<T>(result, k)[i] = std::ldexp(x[i], e[i]);
    }
}

}  // namespace

bool evaluateCommonBits(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    if (argCount < 1) return false;
    const BasicType type = args[0].shape.type;
    switch (op) {
        case glslang::EOpFloatBitsToInt:
        case glslang::EOpFloatBitsToUint:
            if (type != BasicType::Float) return false;
            copyBits(args, result);
            return true;
        case glslang::EOpIntBitsToFloat:
        case glslang::EOpUintBitsToFloat:
            if (type != BasicType::Int && type != BasicType::Uint) return false;
            copyBits(args, result);
            return true;
        // fma(a, b, c) = a·b + c with the product rounded, then the sum: llvmpipe
        // does not fuse it (measured, tests/shader_builtins_llvmpipe_test.cpp:
        // 2044 of 2044 random inputs match a·b + c, 628 match one rounding).
        // §8.3 allows this: fma is one operation only for precise outputs.
        case glslang::EOpFma:
            if (argCount != 3) return false;
            return withFloating(type, [&](auto tag) {
                using T = decltype(tag);
                map3<T, T, T, T>(args, result, [](Lanes<T> a, Lanes<T> b, Lanes<T> c) { return a * b + c; });
            });
        case glslang::EOpFrexp:
            if (argCount != 2) return false;
            return withFloating(type, [&](auto tag) { frexpLanes<decltype(tag)>(args, result); });
        case glslang::EOpLdexp:
            if (argCount != 2) return false;
            return withFloating(type, [&](auto tag) { ldexpLanes<decltype(tag)>(args, result); });
        default: return false;
    }
}

}  // namespace pl::shader::detail
