// GLSL 4.50 §8.8 Integer Functions: uaddCarry, usubBorrow, umulExtended,
// imulExtended, bitfieldExtract, bitfieldInsert, bitfieldReverse, bitCount,
// findLSB, findMSB. Component-wise on int and uint vectors; 32-bit lanes.
//
// Where §8.8 leaves the result undefined (offset or bits negative, or
// offset + bits > 32), bitfieldExtract and bitfieldInsert give what llvmpipe
// gives (measured: tests/shader_builtins_llvmpipe_test.cpp). No shift here is ever by
// 32 or more (C++ leaves that undefined), so a lane holding garbage cannot trap.
#include <cstdint>

#include "shader/builtins/builtin_lanes.h"
#include "shader/builtins/sections.h"

namespace pl::shader::detail {
namespace {


// bitfieldExtract as llvmpipe computes it (measured, including the undefined
// cases: offset or bits outside [0, 32], offset + bits > 32). bits = 0 gives 0;
// otherwise NIR's definitions with every shift count taken mod 32, as x86's
// shifts take them:
//   uint: (value >> offset) & mask, mask = bits < 32 ? 2^bits − 1 : ~0
//   int:  (value << (32 − bits − offset)) >> (32 − bits), the last shift arithmetic
uint32_t extract(uint32_t value, int32_t offset, int32_t bits, bool isSigned) {
    if (bits == 0) return 0;
    if (!isSigned) return (value >> (uint32_t(offset) & 31u)) & (bits < 32 ? (1u << (uint32_t(bits) & 31u)) - 1u : ~0u);
    // The counts in unsigned arithmetic: 32 − bits − offset overflows an int for extreme inputs.
    const uint32_t shifted = value << ((32u - uint32_t(bits) - uint32_t(offset)) & 31u);
    const uint32_t down = (32u - uint32_t(bits)) & 31u;
    // An arithmetic right shift, spelled out (C++17 leaves >> of a negative int implementation-defined).
    const uint32_t logical = shifted >> down;
    return (shifted & 0x80000000u) && down ? logical | ~(0xffffffffu >> down) : logical;
}

// bitfieldInsert as llvmpipe computes it (measured, the undefined cases too):
// bits = 0 keeps base, bits ≥ 32 as an unsigned number (so also bits < 0)
// gives insert; otherwise mask = (2^bits − 1) << offset, shifts mod 32.
uint32_t insert(uint32_t base, uint32_t value, int32_t offset, int32_t bits) {
    if (bits == 0) return base;
    if (uint32_t(bits) >= 32u) return value;
    const uint32_t shift = uint32_t(offset) & 31u;
    const uint32_t mask = ((1u << bits) - 1u) << shift;
    return (base & ~mask) | ((value << shift) & mask);
}

uint32_t reverse(uint32_t v) {
    uint32_t r = 0;
    for (int i = 0; i < 32; ++i) r |= ((v >> i) & 1u) << (31 - i);
    return r;
}

// findMSB of an int: the highest bit that differs from the sign bit (so −1 for
// 0 and for −1); of a uint: the highest set bit, −1 for 0. findLSB: the lowest
// set bit, −1 for 0.
int32_t msbUnsigned(uint32_t v) { return v == 0 ? -1 : 31 - __builtin_clz(v); }
int32_t msbSigned(int32_t v) { return msbUnsigned(uint32_t(v < 0 ? ~v : v)); }
int32_t lsb(uint32_t v) { return v == 0 ? -1 : __builtin_ctz(v); }

template <class Fn>
void eachLaneOfComponents(const BuiltinArgument& result, Fn fn) {
    for (int k = 0; k < result.shape.components(); ++k)
        for (int i = 0; i < kLanes; ++i) fn(k, i);
}

}  // namespace

bool evaluateInteger(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    if (argCount < 1) return false;
    const BasicType type = args[0].shape.type;
    if (type != BasicType::Int && type != BasicType::Uint) return false;
    const bool isSigned = type == BasicType::Int;
    auto u = [&](int arg, int k) -> const UintLanes& { return in<uint32_t>(args[arg], k); };
    auto s = [&](int arg, int k) -> const IntLanes& { return in<int32_t>(args[arg], k); };
    switch (op) {
        // uaddCarry(x, y, out carry): x + y mod 2^32; carry 1 where it wrapped.
        case glslang::EOpAddCarry:
            if (argCount != 3) return false;
            for (int k = 0; k < result.shape.components(); ++k) {
                UintLanes sum = u(0, k) + u(1, k);
                out<uint32_t>(args[2], k) = boolFromMask(sum < u(0, k));
                out<uint32_t>(result, k) = sum;
            }
            return true;
        // usubBorrow(x, y, out borrow): x − y mod 2^32; borrow 1 where y > x.
        case glslang::EOpSubBorrow:
            if (argCount != 3) return false;
            for (int k = 0; k < result.shape.components(); ++k) {
                out<uint32_t>(args[2], k) = boolFromMask(u(0, k) < u(1, k));
                out<uint32_t>(result, k) = u(0, k) - u(1, k);
            }
            return true;
        // u/imulExtended(x, y, out msb, out lsb): the 64-bit product's halves.
        case glslang::EOpUMulExtended:
        case glslang::EOpIMulExtended:
            if (argCount != 4) return false;
            eachLaneOfComponents(args[2], [&](int k, int i) {
                uint64_t p = isSigned ? uint64_t(int64_t(s(0, k)[i]) * int64_t(s(1, k)[i]))
                                      : uint64_t(u(0, k)[i]) * uint64_t(u(1, k)[i]);
                out<uint32_t>(args[2], k)[i] = uint32_t(p >> 32);
                out<uint32_t>(args[3], k)[i] = uint32_t(p);
            });
            return true;
        // bitfieldExtract(value, offset, bits): offset and bits are int scalars.
        case glslang::EOpBitfieldExtract:
            if (argCount != 3) return false;
            eachLaneOfComponents(result, [&](int k, int i) {
                out<uint32_t>(result, k)[i] = extract(u(0, k)[i], s(1, k)[i], s(2, k)[i], isSigned);
            });
            return true;
        case glslang::EOpBitfieldInsert:
            if (argCount != 4) return false;
            eachLaneOfComponents(result, [&](int k, int i) {
                out<uint32_t>(result, k)[i] = insert(u(0, k)[i], u(1, k)[i], s(2, k)[i], s(3, k)[i]);
            });
            return true;
        case glslang::EOpBitFieldReverse:
            eachLaneOfComponents(result, [&](int k, int i) { out<uint32_t>(result, k)[i] = reverse(u(0, k)[i]); });
            return true;
        // bitCount, findLSB, findMSB return int whatever the argument's type.
        case glslang::EOpBitCount:
            eachLaneOfComponents(result, [&](int k, int i) { out<int32_t>(result, k)[i] = __builtin_popcount(u(0, k)[i]); });
            return true;
        case glslang::EOpFindLSB:
            eachLaneOfComponents(result, [&](int k, int i) { out<int32_t>(result, k)[i] = lsb(u(0, k)[i]); });
            return true;
        case glslang::EOpFindMSB:
            eachLaneOfComponents(result, [&](int k, int i) {
                out<int32_t>(result, k)[i] = isSigned ? msbSigned(s(0, k)[i]) : msbUnsigned(u(0, k)[i]);
            });
            return true;
        default: return false;
    }
}

}  // namespace pl::shader::detail
