// Internal to core/shader/builtins: reading and writing the components of a
// BuiltinArgument as typed lanes, and applying a function component by
// component with GLSL's broadcast of scalar arguments.
//
// GLSL 4.50 §8: "When the built-in functions are specified below, where the
// input arguments (and corresponding output) can be float, vec2, vec3, or
// vec4, genFType is used as the argument" — a genType function acts on each
// component independently. Where a parameter is `float` in a genType function
// (mix(vec3, vec3, float), clamp(vec, float, float), min(vec, float), step(float,
// vec)…), the interpreter hands a 1-component argument, used for every
// component here.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>

#include "model/powf_lanes.h"
#include "shader/builtins/builtin_functions.h"

namespace pl::shader::detail {

using Int64Mask = Lanes<int64_t>;

// The lanes of one component as type T (float, double, int32_t, uint32_t).
template <class T>
inline Lanes<T>& lanesOf(ComponentLanes& c) {
    if constexpr (std::is_same_v<T, float>) return c.f;
    else if constexpr (std::is_same_v<T, double>) return c.d;
    else if constexpr (std::is_same_v<T, int32_t>) return c.i;
    else return c.u;
}
template <class T>
inline const Lanes<T>& lanesOf(const ComponentLanes& c) {
    return lanesOf<T>(const_cast<ComponentLanes&>(c));
}

// Component k of an argument; a 1-component argument stands for every k.
inline const ComponentLanes& componentOf(const BuiltinArgument& a, int k) {
    return a.components[a.shape.components() == 1 ? 0 : k];
}
template <class T>
inline const Lanes<T>& in(const BuiltinArgument& a, int k) {
    return lanesOf<T>(componentOf(a, k));
}
template <class T>
inline Lanes<T>& out(const BuiltinArgument& a, int k) {
    return lanesOf<T>(a.components[k]);
}

// A comparison of lanes gives −1/0 lanes of its own width; a GLSL bool is
// stored as 0/1 in 32-bit lanes.
inline UintLanes boolFromMask(IntLanes mask) { return UintLanes(mask) & 1u; }
inline UintLanes boolFromMask(Int64Mask mask) { return __builtin_convertvector(mask, UintLanes) & 1u; }
template <class T>
inline auto maskFromBool(UintLanes b) {
    if constexpr (sizeof(T) == 8) return __builtin_convertvector(b, Int64Mask) != 0;
    else return IntLanes(b) != 0;
}

// fn applied to each lane's scalars: the library functions that have no
// vector instruction (sin, exp, pow…). R is the result's element type.
template <class R, class V, class Fn>
inline Lanes<R> perLane(const V& a, Fn fn) {
    Lanes<R> r;
    for (int i = 0; i < kLanes; ++i) r[i] = fn(a[i]);
    return r;
}
template <class R, class V, class W, class Fn>
inline Lanes<R> perLane(const V& a, const W& b, Fn fn) {
    Lanes<R> r;
    for (int i = 0; i < kLanes; ++i) r[i] = fn(a[i], b[i]);
    return r;
}

// result[k] = fn(args[0][k], …) for every component k of the result.
template <class R, class A, class Fn>
inline void map1(const BuiltinArgument* args, const BuiltinArgument& result, Fn fn) {
    for (int k = 0; k < result.shape.components(); ++k) out<R>(result, k) = fn(in<A>(args[0], k));
}
template <class R, class A, class B, class Fn>
inline void map2(const BuiltinArgument* args, const BuiltinArgument& result, Fn fn) {
    for (int k = 0; k < result.shape.components(); ++k) out<R>(result, k) = fn(in<A>(args[0], k), in<B>(args[1], k));
}
template <class R, class A, class B, class C, class Fn>
inline void map3(const BuiltinArgument* args, const BuiltinArgument& result, Fn fn) {
    for (int k = 0; k < result.shape.components(); ++k)
        out<R>(result, k) = fn(in<A>(args[0], k), in<B>(args[1], k), in<C>(args[2], k));
}

// Calls fn(T{}) with T the element type of a float or double argument; false
// for other types.
template <class Fn>
inline bool withFloating(BasicType type, Fn fn) {
    if (type == BasicType::Float) return fn(float{}), true;
    if (type == BasicType::Double) return fn(double{}), true;
    return false;
}
// The same for float, double, int and uint.
template <class Fn>
inline bool withNumeric(BasicType type, Fn fn) {
    switch (type) {
        case BasicType::Float: return fn(float{}), true;
        case BasicType::Double: return fn(double{}), true;
        case BasicType::Int: return fn(int32_t{}), true;
        case BasicType::Uint: return fn(uint32_t{}), true;
        case BasicType::Bool: break;
    }
    return false;
}

template <class T>
inline Lanes<T> splatLanes(T x) {
    Lanes<T> r;
    for (int i = 0; i < kLanes; ++i) r[i] = x;
    return r;
}

// A NaN in a lane, for the comparison masks of NaN-aware functions.
template <class V>
inline auto isNanMask(const V& x) {
    return x != x;
}

// The functions the interpreter's loop (execute.cpp) also runs inline, as
// instructions of their own, so that both give the same bits.
//
// max(a, b) = a < b ? b : a, and min(a, b) = b < a ? b : a — the order of
// core/model/lanes.h's maxOf/minOf (std::max/std::min), so the interpreter
// gives the C++ twin's bits on lit.frag. A NaN operand gives the other
// operand (llvmpipe's GALLIVM_NAN_RETURN_OTHER for fmin/fmax).
template <class T>
inline Lanes<T> maxLanes(Lanes<T> a, Lanes<T> b) {
    if constexpr (std::is_floating_point_v<T>) return isNanMask(a) ? b : (a < b ? b : a);
    else return a < b ? b : a;
}
template <class T>
inline Lanes<T> minLanes(Lanes<T> a, Lanes<T> b) {
    if constexpr (std::is_floating_point_v<T>) return isNanMask(a) ? b : (b < a ? b : a);
    else return b < a ? b : a;
}

template <class T>
inline Lanes<T> floorLanes(const Lanes<T>& x) { return perLane<T>(x, [](T e) { return std::floor(e); }); }

// sqrt: IEEE's correctly rounded square root (one instruction, in llvmpipe too).
template <class T>
inline Lanes<T> sqrtLanes(const Lanes<T>& x) { return perLane<T>(x, [](T e) { return std::sqrt(e); }); }

// pow(x, y): powf where x > 0 (the twin's cos^k). Where the spec leaves it
// undefined, llvmpipe's results (measured): x < 0 → NaN (even for a whole y:
// pow(−1, −1) is NaN), x = ±0 → 0 (pow(0, 0) too), x NaN → 0.
// An exponent the same in every lane (a uniform: lit.frag's shininess) takes
// the C library's powf algorithm on eight lanes (model/powf_lanes.h, as the
// twin's specularPower: the library's bits, checked against it at first use);
// lanes it does not cover, and per-lane exponents, call std::pow.
inline FloatLanes powLanes(const FloatLanes& x, const FloatLanes& y) {
    auto one = [](float a, float b) {
        if (a > 0.0f) return std::pow(a, b);
        return a < 0.0f ? NAN : 0.0f;
    };
    const float y0 = y[0];
    bool sameExponent = std::isfinite(y0) && y0 != 0.0f;  // (y = 0: the library's own special case)
    for (int i = 1; i < kLanes; ++i) sameExponent &= y[i] == y0;  // (−0 and +0 give the same powers)
    if (sameExponent && powfLanesMatchLibrary()) {
        IntLanes slow;
        const FloatLanes fast = powfLanesFast(x, y0, slow);
        FloatLanes r = x > 0.0f ? fast : (x < 0.0f ? FloatLanes{} + NAN : FloatLanes{});
        for (int i = 0; i < kLanes; ++i)
            if (slow[i] && x[i] > 0.0f) r[i] = std::pow(x[i], y[i]);
        return r;
    }
    return perLane<float>(x, y, one);
}

}  // namespace pl::shader::detail
