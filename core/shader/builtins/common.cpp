// GLSL 4.50 §8.3 Common Functions: abs, sign, floor, trunc, round, roundEven,
// ceil, fract, mod, modf, min, max, clamp, mix, step, smoothstep, isnan, isinf.
//
// Each is written as Mesa defines it (src/compiler/glsl/builtin_functions.cpp
// and NIR's lowerings), so the same operations round the same way as in
// llvmpipe; docs/glsl-builtins.md lists the choices and the evidence.
#include <cmath>

#include "shader/builtins/builtin_lanes.h"
#include "shader/builtins/sections.h"

namespace pl::shader::detail {
namespace {

// floor (builtin_lanes.h), ceil, trunc: exact; roundEven: ties to even (the default rounding
// mode, as SSE4.1's roundps with mode 0). round is roundEven: the spec lets a
// tie go "in a direction chosen by the implementation"; Mesa compiles round()
// to round_even.
// A double that ceil, trunc or roundEven takes to zero comes out as +0 in
// llvmpipe, whatever its sign (measured: ceil(−0.5), trunc(−0.5),
// roundEven(−0.3) give +0, so do ceil(−0.0) and roundEven(−0.0), but
// trunc(−0.0) and floor(−0.0) stay −0); a float keeps the sign.
template <class T>
T positiveZero(T r) {
    if constexpr (std::is_same_v<T, double>) return r == 0 ? 0.0 : r;
    else return r;
}
template <class T>
Lanes<T> ceilLanes(const Lanes<T>& x) { return perLane<T>(x, [](T e) { return positiveZero(std::ceil(e)); }); }
template <class T>
Lanes<T> truncLanes(const Lanes<T>& x) {
    return perLane<T>(x, [](T e) { return e == 0 ? e : positiveZero(std::trunc(e)); });
}
template <class T>
Lanes<T> roundEvenLanes(const Lanes<T>& x) { return perLane<T>(x, [](T e) { return positiveZero(std::nearbyint(e)); }); }

// sign: 1.0, −1.0 or 0.0 (+0 for ±0); NaN gives 0.
template <class T>
Lanes<T> signLanes(const Lanes<T>& x) {
    const Lanes<T> zero = splatLanes<T>(0), one = splatLanes<T>(1);
    return x > zero ? one : (x < zero ? -one : zero);
}

// abs of an int: −x wrapping, so abs(INT_MIN) = INT_MIN as in two's-complement hardware.
IntLanes absInt(IntLanes x) { return IntLanes(x < 0 ? -UintLanes(x) : UintLanes(x)); }

template <class T>
bool floatingOnly(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    using L = Lanes<T>;
    const L zero = splatLanes<T>(0), one = splatLanes<T>(1);
    switch (op) {
        case glslang::EOpFloor: map1<T, T>(args, result, floorLanes<T>); return true;
        case glslang::EOpCeil: map1<T, T>(args, result, ceilLanes<T>); return true;
        case glslang::EOpTrunc: map1<T, T>(args, result, truncLanes<T>); return true;
        case glslang::EOpRound:
        case glslang::EOpRoundEven: map1<T, T>(args, result, roundEvenLanes<T>); return true;
        // fract(x) = x − floor(x).
        case glslang::EOpFract: map1<T, T>(args, result, [](L x) { return x - floorLanes<T>(x); }); return true;
        // mod(x, y) = x − y·floor(x/y) (§8.3; NIR's lowering of fmod, no FMA).
        case glslang::EOpMod:
            map2<T, T, T>(args, result, [](L x, L y) { return x - y * floorLanes<T>(x / y); });
            return true;
        // modf(x, out i): i = trunc(x), returns x − i (Mesa's _modf).
        case glslang::EOpModf:
            if (argCount != 2) return false;
            for (int k = 0; k < result.shape.components(); ++k) {
                L x = in<T>(args[0], k), whole = truncLanes<T>(x);
                out<T>(args[1], k) = whole;
                out<T>(result, k) = x - whole;
            }
            return true;
        // mix(x, y, a) = x·(1 − a) + y·a (§8.3's definition, as glm::mix and the
        // twin's albedoAt). With a bool selector: a ? y : x, per component.
        case glslang::EOpMix:
            if (argCount != 3) return false;
            if (args[2].shape.type == BasicType::Bool) {
                for (int k = 0; k < result.shape.components(); ++k)
                    out<T>(result, k) = maskFromBool<T>(in<uint32_t>(args[2], k)) ? in<T>(args[1], k) : in<T>(args[0], k);
                return true;
            }
            map3<T, T, T, T>(args, result, [one](L x, L y, L a) { return x * (one - a) + y * a; });
            return true;
        // step(edge, x) = x < edge ? 0 : 1 (Mesa: b2f(x >= edge), so NaN gives 0).
        case glslang::EOpStep:
            map2<T, T, T>(args, result, [zero, one](L edge, L x) { return x >= edge ? one : zero; });
            return true;
        // smoothstep: t = clamp((x − e0)/(e1 − e0), 0, 1); t·(t·(3 − 2t)) (Mesa's _smoothstep).
        case glslang::EOpSmoothStep:
            map3<T, T, T, T>(args, result, [zero, one](L e0, L e1, L x) {
                L t = minLanes<T>(maxLanes<T>((x - e0) / (e1 - e0), zero), one);
                return t * (t * (splatLanes<T>(3) - splatLanes<T>(2) * t));
            });
            return true;
        case glslang::EOpIsNan: map1<uint32_t, T>(args, result, [](L x) { return boolFromMask(x != x); }); return true;
        case glslang::EOpIsInf:
            map1<uint32_t, T>(args, result, [](L x) {
                const L inf = splatLanes<T>(INFINITY);
                return boolFromMask((x == inf) | (x == -inf));
            });
            return true;
        default: return false;
    }
}

// abs, sign, min, max, clamp: every numeric type.
template <class T>
bool numeric(TOperator op, const BuiltinArgument* args, const BuiltinArgument& result) {
    using L = Lanes<T>;
    switch (op) {
        case glslang::EOpAbs:
            if constexpr (std::is_same_v<T, int32_t>) map1<T, T>(args, result, absInt);
            else if constexpr (std::is_floating_point_v<T>)
                map1<T, T>(args, result, [](L x) { return perLane<T>(x, [](T e) { return std::fabs(e); }); });
            else return false;
            return true;
        case glslang::EOpSign:
            if constexpr (std::is_same_v<T, uint32_t>) return false;
            else map1<T, T>(args, result, signLanes<T>);
            return true;
        case glslang::EOpMin: map2<T, T, T>(args, result, minLanes<T>); return true;
        case glslang::EOpMax: map2<T, T, T>(args, result, maxLanes<T>); return true;
        // clamp(x, lo, hi) = min(max(x, lo), hi) (§8.3; with lo > hi, undefined
        // by the spec, this gives hi — Mesa builds clamp from the same max and min).
        case glslang::EOpClamp:
            map3<T, T, T, T>(args, result, [](L x, L lo, L hi) { return minLanes<T>(maxLanes<T>(x, lo), hi); });
            return true;
        default: return false;
    }
}

}  // namespace

bool evaluateCommon(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    if (argCount < 1) return false;
    const BasicType type = args[0].shape.type;
    bool done = false;
    // mix(bool, bool, bool) selects bools; mix(int/uint, …, bool) likewise (GLSL 4.50).
    if (op == glslang::EOpMix && argCount == 3 && args[2].shape.type == BasicType::Bool &&
        type != BasicType::Float && type != BasicType::Double) {
        for (int k = 0; k < result.shape.components(); ++k)
            out<uint32_t>(result, k) =
                maskFromBool<float>(in<uint32_t>(args[2], k)) ? in<uint32_t>(args[1], k) : in<uint32_t>(args[0], k);
        return true;
    }
    withNumeric(type, [&](auto tag) {
        using T = decltype(tag);
        done = numeric<T>(op, args, result);
        if constexpr (std::is_floating_point_v<T>)
            if (!done) done = floatingOnly<T>(op, args, argCount, result);
    });
    return done;
}

}  // namespace pl::shader::detail
