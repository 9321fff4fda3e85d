// GLSL 4.50 §8.5 Geometric Functions: length, distance, dot, cross, normalize,
// faceforward, reflect, refract, on float and double vectors.
//
// The order of operations is the model's (core/model/lanes.h, shading.h), which
// is also the order Mesa builds them in (builtin_functions.cpp, NIR's fdot
// lowered to multiplies summed left to right):
//   dot(x, y)     = ((x0·y0 + x1·y1) + x2·y2) + x3·y3, no FMA
//   length(x)     = sqrt(dot(x, x));  distance(p0, p1) = length(p0 − p1)
//   normalize(x)  = x · inversesqrt(dot(x, x)) = x · (1/sqrt(dot(x, x)));
//                   a scalar: sign(x) (Mesa's _normalize)
//   reflect(I, N) = I − (2·dot(N, I))·N  (×2 is exact, so = I − 2·(dot·N))
#include <cmath>

#include "shader/builtins/builtin_lanes.h"
#include "shader/builtins/sections.h"

namespace pl::shader::detail {
namespace {

template <class T>
Lanes<T> dotLanes(const BuiltinArgument& a, const BuiltinArgument& b) {
    const int n = a.shape.components();
    Lanes<T> sum = in<T>(a, 0) * in<T>(b, 0);
    for (int k = 1; k < n; ++k) sum = sum + in<T>(a, k) * in<T>(b, k);
    return sum;
}

// A scalar argument (refract's eta) as lanes of T, whichever float type it has.
template <class T>
Lanes<T> scalarAs(const BuiltinArgument& a) {
    if (a.shape.type == BasicType::Double) return __builtin_convertvector(a.components[0].d, Lanes<T>);
    return __builtin_convertvector(a.components[0].f, Lanes<T>);
}

template <class T>
bool geometric(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    using L = Lanes<T>;
    const int n = args[0].shape.components();
    const L zero = splatLanes<T>(0), one = splatLanes<T>(1);
    switch (op) {
        case glslang::EOpDot:
            if (argCount != 2) return false;
            out<T>(result, 0) = dotLanes<T>(args[0], args[1]);
            return true;
        case glslang::EOpLength: out<T>(result, 0) = sqrtLanes<T>(dotLanes<T>(args[0], args[0])); return true;
        case glslang::EOpDistance: {
            if (argCount != 2) return false;
            L sum = zero;
            for (int k = 0; k < n; ++k) {
                L d = in<T>(args[0], k) - in<T>(args[1], k);
                sum = k == 0 ? d * d : sum + d * d;
            }
            out<T>(result, 0) = sqrtLanes<T>(sum);
            return true;
        }
        // cross(x, y) = (x1·y2 − y1·x2, x2·y0 − y2·x0, x0·y1 − y0·x1).
        case glslang::EOpCross: {
            if (argCount != 2 || n != 3) return false;
            const L x0 = in<T>(args[0], 0), x1 = in<T>(args[0], 1), x2 = in<T>(args[0], 2);
            const L y0 = in<T>(args[1], 0), y1 = in<T>(args[1], 1), y2 = in<T>(args[1], 2);
            out<T>(result, 0) = x1 * y2 - y1 * x2;
            out<T>(result, 1) = x2 * y0 - y2 * x0;
            out<T>(result, 2) = x0 * y1 - y0 * x1;
            return true;
        }
        case glslang::EOpNormalize: {
            if (n == 1) {
                const L x = in<T>(args[0], 0);
                out<T>(result, 0) = x > zero ? one : (x < zero ? -one : zero);
                return true;
            }
            const L inverseLength = one / sqrtLanes<T>(dotLanes<T>(args[0], args[0]));
            for (int k = 0; k < n; ++k) out<T>(result, k) = in<T>(args[0], k) * inverseLength;
            return true;
        }
        // faceforward(N, I, Nref) = dot(Nref, I) < 0 ? N : −N.
        case glslang::EOpFaceForward: {
            if (argCount != 3) return false;
            const auto front = dotLanes<T>(args[2], args[1]) < zero;
            for (int k = 0; k < n; ++k) out<T>(result, k) = front ? in<T>(args[0], k) : -in<T>(args[0], k);
            return true;
        }
        case glslang::EOpReflect: {
            if (argCount != 2) return false;
            const L twiceDot = splatLanes<T>(2) * dotLanes<T>(args[1], args[0]);
            for (int k = 0; k < n; ++k) out<T>(result, k) = in<T>(args[0], k) - twiceDot * in<T>(args[1], k);
            return true;
        }
        // refract(I, N, η): k = 1 − η·(η·(1 − dot(N, I)²)); 0 where k < 0, else
        // η·I − (η·dot(N, I) + sqrt(k))·N (§8.5; Mesa's _refract in this order).
        case glslang::EOpRefract: {
            if (argCount != 3) return false;
            const L eta = scalarAs<T>(args[2]);
            const L d = dotLanes<T>(args[1], args[0]);
            const L k = one - eta * (eta * (one - d * d));
            const auto total = k < zero;
            const L along = eta * d + sqrtLanes<T>(k);
            for (int c = 0; c < n; ++c)
                out<T>(result, c) = total ? zero : eta * in<T>(args[0], c) - along * in<T>(args[1], c);
            return true;
        }
        default: return false;
    }
}

}  // namespace

bool evaluateGeometric(TOperator op, const BuiltinArgument* args, int argCount, const BuiltinArgument& result) {
    if (argCount < 1) return false;
    bool done = false;
    withFloating(args[0].shape.type, [&](auto tag) { done = geometric<decltype(tag)>(op, args, argCount, result); });
    return done;
}

}  // namespace pl::shader::detail
