// GLSL 4.50 §8.4 Floating-Point Pack and Unpack Functions: pack/unpack
// Unorm2x16, Snorm2x16, Unorm4x8, Snorm4x8, Half2x16, Double2x32; and §8.13's
// noise1…noise4, which Mesa defines as 0 (its GLSL compiler replaces each
// noise call by a zero constant; llvmpipe has no noise).
//
// The conversions are §8.4's equations, in NIR's lowering's operations
// (nir_opt_algebraic.py, lower_pack_* / lower_unpack_*):
//   packUnorm:   round_even(clamp(c, 0, 1) · (2^n − 1))         (n = 16 or 8)
//   packSnorm:   round_even(clamp(c, −1, 1) · (2^(n−1) − 1)), two's complement
//   unpackUnorm: f / (2^n − 1)                                   (a true division)
//   unpackSnorm: clamp(f / (2^(n−1) − 1), −1, 1)
// The first component goes in the least significant bits.
#include <cmath>
#include <cstring>

#include "shader/builtins/builtin_lanes.h"
#include "shader/builtins/sections.h"

namespace pl::shader::detail {
namespace {

// clamp with a NaN giving the lower bound (NIR's fsat and fmax(−1, NaN) give 0 and −1).
float clampToRange(float c, float lo, float hi) {
    if (!(c >= lo)) return lo;
    return c > hi ? hi : c;
}

uint32_t packUnorm(float c, float scale) { return uint32_t(std::nearbyint(clampToRange(c, 0.0f, 1.0f) * scale)); }
uint32_t packSnorm(float c, float scale, uint32_t mask) {
    return uint32_t(int32_t(std::nearbyint(clampToRange(c, -1.0f, 1.0f) * scale))) & mask;
}
float unpackSnorm(int32_t field, float scale) { return clampToRange(float(field) / scale, -1.0f, 1.0f); }

// IEEE binary16 from binary32, round to nearest even (F16C's vcvtps2ph, mode 0);
// overflow gives ±inf; a NaN becomes 0x7fff, all mantissa bits set, as llvmpipe's.
uint32_t halfFromFloat(float f) {
    uint32_t x;
    std::memcpy(&x, &f, 4);
    const uint32_t sign = (x >> 16) & 0x8000u;
    const uint32_t absBits = x & 0x7fffffffu;
    if (absBits > 0x7f800000u) return sign | 0x7fffu;  // NaN: llvmpipe gives 0x7fff (measured)
    if (absBits >= 0x477ff000u) return sign | 0x7c00u;  // ≥ 65520 rounds to inf (and inf itself)
    if (absBits < 0x38800000u) {                         // below 2^−14: a subnormal half (or 0)
        // The value in units of 2^−24, rounded to nearest even.
        float scaled = std::fabs(f) * 16777216.0f;  // exact: a power-of-two scale of a small float
        return sign | uint32_t(std::nearbyint(scaled));
    }
    // Normal: rebias the exponent, round the mantissa's low 13 bits to even.
    uint32_t half = ((absBits - 0x38000000u) >> 13);
    const uint32_t rest = absBits & 0x1fffu;
    if (rest > 0x1000u || (rest == 0x1000u && (half & 1u))) ++half;  // a carry into the exponent is right
    return sign | half;
}

float floatFromHalf(uint32_t h) {
    const uint32_t sign = (h & 0x8000u) << 16, exponent = (h >> 10) & 0x1fu, mantissa = h & 0x3ffu;
    uint32_t bits;
    if (exponent == 0) {  // zero or subnormal: mantissa · 2^−24, exact in float
        float v = float(mantissa) * (1.0f / 16777216.0f);
        std::memcpy(&bits, &v, 4);
        bits |= sign;
    } else if (exponent == 31) {
        bits = sign | 0x7f800000u | (mantissa << 13);
    } else {
        bits = sign | ((exponent + 112u) << 23) | (mantissa << 13);
    }
    float f;
    std::memcpy(&f, &bits, 4);
    return f;
}

}  // namespace

bool evaluatePacking(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    if (op == glslang::EOpNoise) {
        for (int k = 0; k < result.shape.components(); ++k) out<float>(result, k) = splatLanes(0.0f);
        return true;
    }
    if (argCount != 1) return false;
    const BuiltinArgument& a = args[0];
    auto f = [&](int k, int i) { return in<float>(a, k)[i]; };
    auto u = [&](int i) { return in<uint32_t>(a, 0)[i]; };
    auto packed = [&](int i) -> uint32_t& { return out<uint32_t>(result, 0)[i]; };
    auto component = [&](int k, int i) -> float& { return out<float>(result, k)[i]; };
    for (int i = 0; i < kLanes; ++i) {
        switch (op) {
            case glslang::EOpPackUnorm2x16: packed(i) = packUnorm(f(0, i), 65535.0f) | packUnorm(f(1, i), 65535.0f) << 16; break;
            case glslang::EOpPackSnorm2x16:
                packed(i) = packSnorm(f(0, i), 32767.0f, 0xffffu) | packSnorm(f(1, i), 32767.0f, 0xffffu) << 16;
                break;
            case glslang::EOpPackUnorm4x8:
                packed(i) = 0;
                for (int k = 0; k < 4; ++k) packed(i) |= packUnorm(f(k, i), 255.0f) << (8 * k);
                break;
            case glslang::EOpPackSnorm4x8:
                packed(i) = 0;
                for (int k = 0; k < 4; ++k) packed(i) |= packSnorm(f(k, i), 127.0f, 0xffu) << (8 * k);
                break;
            case glslang::EOpPackHalf2x16: packed(i) = halfFromFloat(f(0, i)) | halfFromFloat(f(1, i)) << 16; break;
            case glslang::EOpUnpackUnorm2x16:
                for (int k = 0; k < 2; ++k) component(k, i) = float((u(i) >> (16 * k)) & 0xffffu) / 65535.0f;
                break;
            case glslang::EOpUnpackSnorm2x16:
                for (int k = 0; k < 2; ++k) component(k, i) = unpackSnorm(int16_t(u(i) >> (16 * k)), 32767.0f);
                break;
            case glslang::EOpUnpackUnorm4x8:
                for (int k = 0; k < 4; ++k) component(k, i) = float((u(i) >> (8 * k)) & 0xffu) / 255.0f;
                break;
            case glslang::EOpUnpackSnorm4x8:
                for (int k = 0; k < 4; ++k) component(k, i) = unpackSnorm(int8_t(u(i) >> (8 * k)), 127.0f);
                break;
            case glslang::EOpUnpackHalf2x16:
                for (int k = 0; k < 2; ++k) component(k, i) = floatFromHalf((u(i) >> (16 * k)) & 0xffffu);
                break;
            // packDouble2x32(uvec2): x the low 32 bits, y the high; unpack the reverse.
            case glslang::EOpPackDouble2x32: {
                uint64_t bits = uint64_t(in<uint32_t>(a, 0)[i]) | uint64_t(in<uint32_t>(a, 1)[i]) << 32;
                std::memcpy(&out<double>(result, 0)[i], &bits, 8);
                break;
            }
            case glslang::EOpUnpackDouble2x32: {
                uint64_t bits;
                std::memcpy(&bits, &in<double>(a, 0)[i], 8);
                out<uint32_t>(result, 0)[i] = uint32_t(bits);
                out<uint32_t>(result, 1)[i] = uint32_t(bits >> 32);
                break;
            }
            default: return false;
        }
    }
    return true;
}

}  // namespace pl::shader::detail
