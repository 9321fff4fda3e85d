// The lowered program: a flat list of component-wise instructions over a
// register file of ComponentLanes (one scalar component for eight lanes; a
// vec4 is 4 registers, a mat4 16). Executing a shader is one loop over this
// list (execute.cpp), not a walk of glslang's tree per fragment.
//
// Control flow is structured with lane masks, as a SIMD GPU runs it: register
// kExec holds the lanes that execute the current instruction (−1/0 per lane);
// stores to variables are masked by it; branches jump over code only when no
// lane is active (so a branch that is uniform skips, a divergent one runs
// both sides under complementary masks). Bool values are 0/1 in `u`.
#pragma once
#include <cstdint>
#include <string>
#include <array>
#include <vector>

#include <glslang/Include/intermediate.h>

#include "shader/builtins/builtin_functions.h"

namespace pl {
struct Texture;
}

namespace pl::shader {

constexpr int kExec = 0;     // the execution mask
constexpr int kDiscard = 1;  // lanes that executed `discard`
constexpr int kFirstFreeRegister = 2;

// An operation before its type: the opcode is base · 5 + BasicType.
enum class Base : uint16_t {
    Mov, MovMasked,                        // d = a; d = exec ? a : d
    Add, Sub, Mul, Div, Mod, Neg,          // arithmetic of type t (Mod: int/uint only)
    Lt, Le, Gt, Ge, Eq, Ne,                // comparison of type t, bool result
    BitAnd, BitOr, BitXor, BitNot, Shl, Shr,  // int/uint (bool: logical and/or/xor/not on 0/1)
    ConvertFrom,                           // d (type t) = a converted from type `from`
    Select,                                // d = a (bool) ? b : c
    MaskFromBool,                          // d.i = a.u ? −1 : 0
    MaskAnd, MaskAndNot, MaskOr,           // d.i = a.i & b.i, a.i & ~b.i, a.i | b.i
    // Built-in functions of float operands run inline (lowering_inline.cpp)
    // instead of through Program::builtinCalls, with the table's own lane
    // functions (builtins/builtin_lanes.h), so the bits are the table's:
    Max, Min, Clamp, Mix,                  // max(a, b), min(a, b), clamp(a, b, c), mix(a, b, c)
    Abs, Sqrt, InverseSqrt, Floor, Pow,    // abs(a), sqrt(a), 1/sqrt(a), floor(a), pow(a, b)
    JumpIfNone,                            // if no lane of a.i is set, go to `target`
    Jump,                                  // go to `target`
    Gather,                                // d+j = regs[b + j + clamp(a.i · sa, 0, c − j − 1)] lane by lane, j < n
    Scatter,                               // regs[d + clamp(a.i, 0, c − 1)] = b where exec
    Builtin,                               // Program::builtinCalls[a]
    Ddx, Ddy, Fwidth,                      // float: differences across the 2×2 quad; |ddx| + |ddy|
    Record,                                // Program::records[a]: the chosen lane's value
    LoopIteration,                         // a.i: the loop's iteration counter for the recording
    Dot,                                   // d = dot(a…a+n−1, b…b+n−1), summed left to right (one register)
    IfBegin,                               // d.i = kExec; kExec &= b.i; if no lane is left, go to `target` (an if's head)
    SafeNormalize,                         // Program::safeNormalizes[a], n components (compact.h fuseSafeNormalize)
    End,                                   // the run is over (compact.cpp ends every program with it)
    Count
};
constexpr uint16_t opcode(Base b, BasicType t) { return uint16_t(uint16_t(b) * 5 + uint16_t(t)); }

struct Instr {
    uint16_t op = 0;
    BasicType from = BasicType::Float;  // ConvertFrom: the source type
    uint8_t n = 1;                      // components: d … d+n−1 (compact.cpp fuses runs)
    int32_t d = 0, a = 0, b = 0, c = 0;
    uint8_t sa = 1, sb = 1, sc = 1;     // operand strides when n > 1: 1, or 0 for a scalar
    int32_t target() const { return c; }  // Jump, JumpIfNone
};

// What the passes over code (compact.cpp, specialize.cpp) ask of an instruction.
constexpr Base baseOf(const Instr& in) { return Base(in.op / 5); }
// One operation per component, d+k from a+k·sa, b+k·sb (c+k·sc): every Base before JumpIfNone.
constexpr bool componentWise(Base b) { return b < Base::JumpIfNone; }
constexpr bool threeOperands(Base b) { return b == Base::Select || b == Base::Clamp || b == Base::Mix; }
constexpr bool unary(Base b) {
    switch (b) {
        case Base::Mov: case Base::Neg: case Base::BitNot: case Base::ConvertFrom: case Base::MaskFromBool:
        case Base::Abs: case Base::Sqrt: case Base::InverseSqrt: case Base::Floor:
            return true;
        default: return false;
    }
}

struct BuiltinCall {
    glslang::TOperator op = glslang::EOpNull;
    std::vector<ValueShape> argShapes;
    std::vector<int> argFirstRegister;  // each argument's components are contiguous
    ValueShape resultShape;
    int resultFirstRegister = 0;
    int line = 0;
    // The same shapes as whole BuiltinArguments (components null): the loop
    // copies them whole and sets the pointer, so that no 3-byte ValueShape is
    // assembled on the stack per call (a store-forwarding stall measured at
    // 12% of lit.frag's time).
    std::vector<BuiltinArgument> argTemplates;
    BuiltinArgument resultTemplate{};
};

// What Record writes: one named variable's component registers after an assignment.
struct RecordPoint {
    std::string name;
    ValueShape shape;      // per element
    int firstRegister = 0;
    int components = 0;    // all of the variable (an array: every element)
    int line = 0;
    int piece = 0;         // which SourcePiece the line is in
    int loopDepth = 0;     // how many loop counters precede (their registers below)
    // A mask register the lane must be in besides kExec: the side of a `?:`
    // that is computed in every lane (its calls pure) records only where chosen.
    int guard = kExec;
    std::vector<int> loopCounters;  // registers of the enclosing loops' counters, outermost first
    std::vector<int> loopLines, loopPieces;  // where each of those loops' statements is
};

// shading.glsl's safeNormalize(x, fallback) as the lowering leaves it, five
// instructions run as one (compact.h fuseSafeNormalize), each step the same
// operation on the same registers in the same order:
//   len2 = dot(x, x); gt = len2 > zero; inv = 1 / sqrt(len2);
//   scaled = x · inv; result = gt ? scaled : fallback
struct SafeNormalizeOperands {
    int32_t x = 0, zero = 0, len2 = 0, gt = 0, inv = 0, scaled = 0, result = 0, fallback = 0;
    uint8_t fallbackStride = 1;
};

struct Program {
    std::vector<Instr> code;
    // The textures bound to units 0..15 for texture(sampler2D, P) (null: none
    // bound, which samples as (0, 0, 0, 1), GL's incomplete texture).
    std::array<const Texture*, 16> textureUnits{};
    bool quadLanes = false;  // the fragment stage: lanes are two 2×2 quads (shader_executor.h)
    int registerCount = kFirstFreeRegister;
    int firstTemporary = kFirstFreeRegister;  // registers from here on hold statement temporaries
    struct Constant {
        int reg;
        ComponentLanes value;
    };
    std::vector<Constant> constants;  // registers that hold a literal in every lane
    std::vector<BuiltinCall> builtinCalls;
    std::vector<SafeNormalizeOperands> safeNormalizes;
    std::vector<RecordPoint> records;
    bool usesDiscard = false;
};

}  // namespace pl::shader
