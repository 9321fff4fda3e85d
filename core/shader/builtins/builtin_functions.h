// The built-in functions of GLSL 4.50 (§8), eight lanes at a time, as the
// interpreter (core/shader) calls them.
//
// A value is a list of components, each one ComponentLanes: that component
// for all eight fragments (or vertices) of a batch, the SoA layout llvmpipe's
// gallivm uses. A vector has 1–4 components; a matrix matCxR has C·R,
// column-major (column c, row r at c·R + r), as GLSL stores it (§5.4.2).
//
// Where the spec leaves latitude (precision of exp/log/pow/sin…, what
// undefined inputs give: pow(x<0), log(0), atan(0,0), clamp with lo > hi,
// ldexp overflow, findMSB(0)…), the functions give what llvmpipe gives, found
// in Mesa's source and by experiment; docs/glsl-builtins.md records each one.
#pragma once
#include <cstdint>

#include <glslang/Include/intermediate.h>  // glslang::TOperator: EOpSin, EOpDot, …

#include "model/lanes.h"

namespace pl::shader {

using UintLanes = Lanes<uint32_t>;

enum class BasicType : uint8_t { Float, Double, Int, Uint, Bool };

// One component in every lane. Bool is stored in `u` as 0 or 1.
union ComponentLanes {
    FloatLanes f;
    DoubleLanes d;
    IntLanes i;
    UintLanes u;
};
static_assert(sizeof(ComponentLanes) == 8 * sizeof(double));

// The type of an operand: scalar = 1×1, vecN = 1 column of N rows, matCxR.
struct ValueShape {
    BasicType type = BasicType::Float;
    uint8_t columns = 1;
    uint8_t rows = 1;
    int components() const { return columns * rows; }
};

struct BuiltinArgument {
    ValueShape shape;
    ComponentLanes* components;  // shape.components() of them; out/inout arguments are written
};

// Evaluates built-in `op` (as glslang names it after overload resolution, e.g.
// EOpPow, EOpDot, EOpInverse, EOpFrexp) on `args`, writing `result` (shape
// given, components preallocated). Only lanes set in `active` need meaningful
// results; others may hold anything but must not trap. Returns false for an
// operator that is not a built-in function of this table (the caller reports
// it as unsupported, naming the source line).
bool evaluateBuiltin(glslang::TOperator op, const BuiltinArgument* args, int argCount, BuiltinArgument result,
                     IntLanes active);

}  // namespace pl::shader
