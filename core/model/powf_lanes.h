// x^y in eight lanes, bit for bit what the C library's powf gives in each lane.
//
// The specular lobe's cos^k (shading.h) is the one library function of the
// fragment shader with no vector instruction: called lane by lane it was 15%
// of a full-screen frame (perf, lesson 09, one thread). glibc (since 2.28, and
// musl) computes powf with Arm's optimized-routines algorithm, in double:
//   x = 2^k · z, z in [0x1.66p-1, 0x1.66p0), c near z (a 16-entry table)
//   log2(x) = k + log2(c) + P(r),  r = z/c − 1 = z·(1/c) − 1,  P of degree 5
//   x^y = 2^(y·log2 x) = 2^(n/32) · 2^ρ,  2^(n/32) from a 32-entry table,
//   2^ρ ≈ 1 + C2·ρ + C1·ρ² + C0·ρ³,  |ρ| ≤ 1/64
// Each step below is that arithmetic, in the same order and with the same
// roundings (glibc's x86-64 build picks its FMA variant on an x86-64-v3 CPU,
// which fuses every a·b + c), so the result is the library's own, not one
// within an ulp of it. That is checked twice: tests/model_powf_lanes_test
// compares millions of inputs against std::pow, and the engine compares a set
// of inputs once, at first use, and calls std::pow lane by lane if any differs
// (another C library, a CPU without FMA): the frame never depends on this file.
// Lanes outside the fast path (x not a positive normal float, or a result
// that overflows) are passed to std::pow too.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>

#include "model/lanes.h"

namespace pl {

namespace powf_detail {

using U32Lanes = Lanes<uint32_t>;
// Four lanes of double: one AVX register.
using D4 [[gnu::vector_size(32)]] = double;
using U4 [[gnu::vector_size(32)]] = uint64_t;
using I4 [[gnu::vector_size(32)]] = int64_t;
inline D4 d4(double v) { return D4{v, v, v, v}; }
inline D4 fma4(D4 a, D4 b, D4 c) {
    for (int i = 0; i < 4; ++i) a[i] = std::fma(a[i], b[i], c[i]);
    return a;
}

// The tables and polynomial coefficients of optimized-routines' powf_log2_data.c
// and exp2f_data.c (Arm, MIT licence), which glibc and musl use unchanged.
struct Log2Entry {
    double invc, logc;  // 1/c and log2(c) for z's subinterval
};
inline constexpr Log2Entry kLog2Table[16] = {
    {0x1.661ec79f8f3bep+0, -0x1.efec65b963019p-2}, {0x1.571ed4aaf883dp+0, -0x1.b0b6832d4fca4p-2},
    {0x1.49539f0f010bp+0, -0x1.7418b0a1fb77bp-2},  {0x1.3c995b0b80385p+0, -0x1.39de91a6dcf7bp-2},
    {0x1.30d190c8864a5p+0, -0x1.01d9bf3f2b631p-2}, {0x1.25e227b0b8eap+0, -0x1.97c1d1b3b7afp-3},
    {0x1.1bb4a4a1a343fp+0, -0x1.2f9e393af3c9fp-3}, {0x1.12358f08ae5bap+0, -0x1.960cbbf788d5cp-4},
    {0x1.0953f419900a7p+0, -0x1.a6f9db6475fcep-5}, {0x1p+0, 0x0p+0},
    {0x1.e608cfd9a47acp-1, 0x1.338ca9f24f53dp-4},  {0x1.ca4b31f026aap-1, 0x1.476a9543891bap-3},
    {0x1.b2036576afce6p-1, 0x1.e840b4ac4e4d2p-3},  {0x1.9c2d163a1aa2dp-1, 0x1.40645f0c6651cp-2},
    {0x1.886e6037841edp-1, 0x1.88e9c2c1b9ff8p-2},  {0x1.767dcf5534862p-1, 0x1.ce0a44eb17bccp-2},
};
// P(r) ≈ log2(1 + r): A0·r⁵ + A1·r⁴ + A2·r³ + A3·r² + A4·r.
inline constexpr double kLog2Poly[5] = {0x1.27616c9496e0bp-2, -0x1.71969a075c67ap-2, 0x1.ec70a6ca7baddp-2,
                                        -0x1.7154748bef6c8p-1, 0x1.71547652ab82bp0};
// The bits of 2^(i/32), less i << 47 (added back with the integer part below).
inline constexpr uint64_t kExp2Table[32] = {
    0x3ff0000000000000, 0x3fefd9b0d3158574, 0x3fefb5586cf9890f, 0x3fef9301d0125b51, 0x3fef72b83c7d517b,
    0x3fef54873168b9aa, 0x3fef387a6e756238, 0x3fef1e9df51fdee1, 0x3fef06fe0a31b715, 0x3feef1a7373aa9cb,
    0x3feedea64c123422, 0x3feece086061892d, 0x3feebfdad5362a27, 0x3feeb42b569d4f82, 0x3feeab07dd485429,
    0x3feea47eb03a5585, 0x3feea09e667f3bcd, 0x3fee9f75e8ec5f74, 0x3feea11473eb0187, 0x3feea589994cce13,
    0x3feeace5422aa0db, 0x3feeb737b0cdc5e5, 0x3feec49182a3f090, 0x3feed503b23e255d, 0x3feee89f995ad3ad,
    0x3feeff76f2fb5e47, 0x3fef199bdd85529c, 0x3fef3720dcef9069, 0x3fef5818dcfba487, 0x3fef7c97337b9b5f,
    0x3fefa4afa2a490da, 0x3fefd0765b6e4540,
};
// 2^ρ ≈ C0·ρ³ + C1·ρ² + C2·ρ + 1.
inline constexpr double kExp2Poly[3] = {0x1.c6af84b912394p-5, 0x1.ebfce50fac4f3p-3, 0x1.62e42ff0c52d6p-1};
// Adding 1.5·2^47 rounds a double in (−2^46, 2^46) to a multiple of 1/32 and
// leaves that multiple (times 32) in the low bits of the sum.
inline constexpr double kShift = 0x1.8p+52 / 32;

template <class To, class From>
inline To bitsAs(From from) {
    static_assert(sizeof(To) == sizeof(From));
    To to;
    std::memcpy(&to, &from, sizeof to);
    return to;
}

}  // namespace powf_detail

// x^y in every lane where x is a positive normal float and x^y does not
// overflow; the other lanes are marked in `slow` (−1) and hold no meaningful value.
inline FloatLanes powfLanesFast(FloatLanes x, float y, IntLanes& slow) {
    using namespace powf_detail;
    const U32Lanes ix = bitsAs<U32Lanes>(x);
    // A positive normal float: ix − 2^23 < 0x7f800000 − 2^23 as unsigned.
    slow = IntLanes(ix - 0x00800000u >= 0x7f800000u - 0x00800000u);
    // x = 2^k · z with z's bits ix − top, z in [OFF, 2·OFF), OFF = 0x3f330000 (≈ 0.7).
    const U32Lanes tmp = ix - 0x3f330000u;
    const U32Lanes index = (tmp >> 19) & 15u;  // z's subinterval: the top 4 bits of its mantissa, offset
    const U32Lanes top = tmp & 0xff800000u;
    const FloatLanes zFloat = bitsAs<FloatLanes>(ix - top);
    const IntLanes k = IntLanes(top) >> 23;  // arithmetic shift: k is negative below 1
    FloatLanes result;
    // In double, four lanes at a time (one AVX register each).
#pragma GCC unroll 2
    for (int half = 0; half < kLanes; half += 4) {
        D4 z, invc, logc, kd;
        for (int i = 0; i < 4; ++i) {
            z[i] = double(zFloat[half + i]);
            invc[i] = kLog2Table[index[half + i]].invc;
            logc[i] = kLog2Table[index[half + i]].logc;
            kd[i] = double(k[half + i]);
        }
        // log2(x) = k + log2(c) + P(z·(1/c) − 1), P evaluated in glibc's order.
        const D4 r = fma4(z, invc, d4(-1.0));
        const D4 y0 = logc + kd;
        const D4 r2 = r * r;
        const D4 p5 = fma4(d4(kLog2Poly[0]), r, d4(kLog2Poly[1]));
        const D4 p3 = fma4(d4(kLog2Poly[2]), r, d4(kLog2Poly[3]));
        const D4 r4 = r2 * r2;
        D4 q = fma4(d4(kLog2Poly[4]), r, y0);
        q = fma4(p3, r2, q);
        const D4 log2x = fma4(p5, r4, q);
        const D4 ylogx = d4(double(y)) * log2x;

        // 2^(y·log2 x) = 2^(n/32) · 2^ρ, n/32 the multiple of 1/32 nearest y·log2 x.
        D4 nd = ylogx + d4(kShift);
        const U4 n = bitsAs<U4>(nd);
        nd = nd - d4(kShift);
        const D4 rho = ylogx - nd;
        U4 t;
        for (int i = 0; i < 4; ++i) t[i] = kExp2Table[n[i] % 32];
        t += n << (52 - 5);  // n's integer part (n >> 5) into the exponent; the table's bias cancels n's low bits
        const D4 c = fma4(d4(kExp2Poly[0]), rho, d4(kExp2Poly[1]));
        const D4 rho2 = rho * rho;
        D4 e = fma4(d4(kExp2Poly[2]), rho, d4(1.0));
        e = fma4(c, rho2, e);
        e = e * bitsAs<D4>(t);
        // glibc returns early for y·log2 x beyond its overflow bound (std::pow's
        // to give) and at or below −150 (+0); between −150 and −126 the
        // rounding to float gives a subnormal, as the library's does.
        const I4 overflow = ylogx > d4(0x1.fffffffd1d571p+6);
        e = (ylogx <= d4(-150.0)) ? d4(0.0) : e;
        for (int i = 0; i < 4; ++i) {
            result[half + i] = float(e[i]);
            slow[half + i] |= int32_t(overflow[i]);
        }
    }
    return result;
}

// Whether powfLanesFast gives std::pow's bits here: a set of inputs across
// the range, compared once (at first use) against the C library.
inline bool powfLanesMatchLibrary() {
    static const bool match = [] {
        const float exponents[] = {0.5f, 1.0f, 2.3f, 4.0f, 16.0f, 37.7f, 64.0f, 128.0f, 1000.0f};
        for (float y : exponents)
            for (uint32_t bits = 0x00800000u; bits < 0x3f900000u; bits += 8 * 0x2f0d3u) {
                FloatLanes x;
                for (int i = 0; i < kLanes; ++i) x[i] = powf_detail::bitsAs<float>(bits + uint32_t(i) * 0x2f0d3u);
                IntLanes slow;
                const FloatLanes fast = powfLanesFast(x, y, slow);
                for (int i = 0; i < kLanes; ++i)
                    if (!slow[i] && powf_detail::bitsAs<uint32_t>(fast[i]) != powf_detail::bitsAs<uint32_t>(std::pow(x[i], y)))
                        return false;
            }
        return true;
    }();
    return match;
}

}  // namespace pl
