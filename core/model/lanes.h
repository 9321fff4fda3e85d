// Eight fragments at once. A GPU runs the fragment shader on groups of
// fragments in lock step, one SIMD lane each (llvmpipe: 8 lanes of AVX); the
// model's stages 5–6 do the same, so they run at a comparable speed.
//
// The shader code is written once, as a template on its number type F:
//   float       one fragment (the picked pixel's trace, Gouraud's vertices, tests);
//   FloatLanes  eight fragments, one per lane (the frame).
// Every operation is elementwise and IEEE-rounded the same way in each lane, so
// lane i gives bit for bit what the scalar code gives for fragment i (a NaN
// may come out as another NaN: which one an operation on two NaNs returns
// depends on operand order, and GL gives NaN payloads no meaning).
// A branch of the GLSL on a per-fragment value becomes select(mask, a, b) on a
// lane mask, as the GPU does it; a branch on a uniform stays an `if`.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

namespace pl {

constexpr int kLanes = 8;

template <class T>
using Lanes [[gnu::vector_size(sizeof(T) * kLanes)]] = T;  // GCC/Clang vector extension
using FloatLanes = Lanes<float>;
using DoubleLanes = Lanes<double>;

// Integer lanes: pixel coordinates, framebuffer codes, and what a comparison of
// FloatLanes gives (−1 in a lane where it holds, 0 elsewhere).
using IntLanes = Lanes<int32_t>;
using FloatMask = IntLanes;
using DoubleMask = Lanes<int64_t>;  // what a comparison of DoubleLanes gives

template <class F>
constexpr bool isLanes = std::is_same_v<F, FloatLanes> || std::is_same_v<F, DoubleLanes>;
template <class M>
constexpr bool isMask = std::is_same_v<M, FloatMask> || std::is_same_v<M, DoubleMask>;

// The element type: float for float and for FloatLanes.
template <class F>
struct ElementOf {
    using type = std::remove_cv_t<std::remove_reference_t<decltype(std::declval<F&>()[0])>>;
};
template <>
struct ElementOf<float> {
    using type = float;
};
template <>
struct ElementOf<double> {
    using type = double;
};

// The same value in every lane (a scalar stays itself). Code on DoubleLanes
// splats its scalar operands explicitly: for 64-byte vectors GCC 12 builds
// `lanes * scalar` through stores to the stack and a reload (seen in the
// profile of the barycentrics). F{} + x would turn −0 into +0.
template <class F>
inline F splat(typename ElementOf<F>::type x) {
    if constexpr (isLanes<F>) {
        F lanes;
        for (int i = 0; i < kLanes; ++i) lanes[i] = x;  // one broadcast instruction
        return lanes;
    } else {
        return x;
    }
}

// A comparison gives bool for scalars and a lane mask (−1 true, 0 false) for lanes.
template <class F>
using MaskOf = decltype(std::declval<F>() < std::declval<F>());
// True in every lane (true for a scalar).
template <class F>
inline MaskOf<F> allLanes() {
    return splat<F>(0) == splat<F>(0);
}
inline float select(bool mask, float a, float b) { return mask ? a : b; }
inline double select(bool mask, double a, double b) { return mask ? a : b; }
template <class M, class F, class = std::enable_if_t<isLanes<F> || isMask<F>>>
inline F select(M mask, F a, F b) {
    return mask ? a : b;
}
inline bool anyLane(bool mask) { return mask; }
template <class M, class = std::enable_if_t<isMask<M>>>
inline bool anyLane(M mask) {
    for (int i = 0; i < kLanes; ++i)
        if (mask[i]) return true;
    return false;
}

// How many lanes of a mask hold (−1): 0..8.
inline int countLanes(IntLanes mask) {
    int n = 0;
    for (int i = 0; i < kLanes; ++i) n -= mask[i];
    return n;
}

// Eight bytes, one a lane (a pixel's coverage byte, say).
using ByteLanes [[gnu::vector_size(kLanes)]] = uint8_t;
// The low byte of each lane of eight ints (each 0..255): lane i's in byte i.
// By one byte shuffle of each 16-byte half (vpshufb), as a compiler does not
// on its own: __builtin_convertvector to bytes took ~40 instructions (GCC 12).
inline ByteLanes lowBytes(IntLanes v) {
    using Bytes16 [[gnu::vector_size(16)]] = uint8_t;
    Bytes16 low, high;
    std::memcpy(&low, &v, 16);
    std::memcpy(&high, reinterpret_cast<const char*>(&v) + 16, 16);
    // Bytes 0, 4, 8, 12 of each half, that is byte 0 of each of its four lanes.
    // (__builtin_shufflevector: GCC 12 and clang both have it; GCC's __builtin_shuffle
    // is unknown to clang, which builds the fuzz targets.)
    const Bytes16 packed = __builtin_shufflevector(low, high, 0, 4, 8, 12, 16, 20, 24, 28, 0, 0, 0, 0, 0, 0, 0, 0);
    ByteLanes out;
    std::memcpy(&out, &packed, sizeof out);
    return out;
}

// std::max and std::min exactly ((a < b) ? b : a and (b < a) ? b : a), NaN cases included.
template <class F>
inline F maxOf(F a, F b) {
    return select(a < b, b, a);
}
template <class F>
inline F minOf(F a, F b) {
    return select(b < a, b, a);
}
// std::clamp(x, lo, hi).
template <class F>
inline F clampOf(F x, F lo, F hi) {
    return select(x < lo, lo, select(hi < x, hi, x));
}

// Elementwise library functions: one lane at a time, which the compiler turns
// into one vector instruction where the target has it (sqrt, floor, abs).
template <class F, class Fn>
inline F eachLane(F x, Fn fn) {
    if constexpr (isLanes<F>) {
        for (int i = 0; i < kLanes; ++i) x[i] = fn(x[i]);
        return x;
    } else {
        return fn(x);
    }
}
template <class F>
inline F sqrtOf(F x) {
    return eachLane(x, [](auto e) { return std::sqrt(e); });
}
template <class F>
inline F floorOf(F x) {
    return eachLane(x, [](auto e) { return std::floor(e); });
}
template <class F>
inline F absOf(F x) {
    return eachLane(x, [](auto e) { return std::abs(e); });
}

// a·b + c rounded once (a fused multiply-add), lane by lane: one vfmadd
// instruction on a CPU with FMA (x86-64-v3), a library call per lane otherwise.
template <class F>
inline F fmaOf(F a, F b, F c) {
    if constexpr (isLanes<F>) {
        for (int i = 0; i < kLanes; ++i) a[i] = std::fma(a[i], b[i], c[i]);
        return a;
    } else {
        return std::fma(a, b, c);
    }
}

// Lanes of doubles to lanes of floats (round to nearest, as float(x) does).
inline float toFloat(double x) { return float(x); }
inline float toFloat(float x) { return x; }
inline FloatLanes toFloat(DoubleLanes x) { return __builtin_convertvector(x, FloatLanes); }
inline FloatLanes toFloat(FloatLanes x) { return x; }

// The float type that goes with a number type: float for double, FloatLanes for DoubleLanes.
template <class T>
using FloatOf = decltype(toFloat(std::declval<T>()));

// A 3-vector of any number type, with the GLSL operations the shader needs.
// For F = float this is glm::vec3's arithmetic, in the same order.
template <class F>
struct Vec3 {
    F x, y, z;
};
template <class F>
inline Vec3<F> operator+(Vec3<F> a, Vec3<F> b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class F>
inline Vec3<F> operator-(Vec3<F> a, Vec3<F> b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class F>
inline Vec3<F> operator-(Vec3<F> a) { return {-a.x, -a.y, -a.z}; }
template <class F>
inline Vec3<F> operator*(Vec3<F> a, Vec3<F> b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
template <class F>
inline Vec3<F> operator*(Vec3<F> a, F s) { return {a.x * s, a.y * s, a.z * s}; }
template <class F>
inline Vec3<F> operator*(F s, Vec3<F> a) { return {s * a.x, s * a.y, s * a.z}; }
template <class F>
inline Vec3<F> operator/(Vec3<F> a, F s) { return {a.x / s, a.y / s, a.z / s}; }
// Lanes times a uniform scalar.
template <class F, class = std::enable_if_t<isLanes<F>>>
inline Vec3<F> operator*(Vec3<F> a, typename ElementOf<F>::type s) { return a * splat<F>(s); }
// glm::dot's order: (x·x' + y·y') + z·z'.
template <class F>
inline F dot(Vec3<F> a, Vec3<F> b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class M, class F>
inline Vec3<F> select(M mask, Vec3<F> a, Vec3<F> b) {
    return {select(mask, a.x, b.x), select(mask, a.y, b.y), select(mask, a.z, b.z)};
}
// A uniform vector (one value for every fragment) in every lane.
template <class F, class V>
inline Vec3<F> splat3(const V& v) {
    return {splat<F>(v.x), splat<F>(v.y), splat<F>(v.z)};
}

}  // namespace pl
