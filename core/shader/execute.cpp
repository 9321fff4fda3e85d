#include "shader/execute.h"

#include <cmath>
#include <cstring>

namespace pl::shader {

namespace {

using F = FloatLanes;
using D = DoubleLanes;
using I = IntLanes;
using U = UintLanes;
using DM = DoubleMask;

constexpr uint16_t K(Base b, BasicType t) { return opcode(b, t); }
constexpr BasicType kF = BasicType::Float, kD = BasicType::Double, kI = BasicType::Int, kU = BasicType::Uint,
                    kB = BasicType::Bool;

// A comparison's −1/0 mask as a bool's 1/0.
inline U boolOf(I mask) { return U(mask) & 1u; }
inline U boolOf(DM mask) { return U(__builtin_convertvector(mask, I)) & 1u; }
inline DM wide(I mask) { return __builtin_convertvector(mask, DM); }

// Integer division and modulo as llvmpipe's gallivm (lp_bld_nir.c,
// do_int_divide / do_int_mod) computes them, which never traps: a zero
// divisor becomes −1 (all ones); signed x / 0 then gives 0, unsigned x / 0
// gives 0xffffffff, x % 0 gives 0xffffffff; INT_MIN / −1 divides by 1
// (get_signed_divisor) and gives INT_MIN. GLSL leaves all of these undefined.
inline I divInt(I a, I b) {
    I zero = b == 0;
    I divisor = b | zero;
    I overflow = (a == INT32_MIN) & (divisor == -1);
    divisor = overflow ? I{} + 1 : divisor;
    return (a / divisor) & ~zero;
}
inline U divUint(U a, U b) {
    U zero = U(b == 0u);
    return (a / (b | zero)) | zero;
}
inline I modInt(I a, I b) {
    I zero = b == 0;
    I divisor = b | zero;
    I overflow = (a == INT32_MIN) & (divisor == -1);
    divisor = overflow ? I{} + 1 : divisor;
    return (a % divisor) | zero;
}
inline U modUint(U a, U b) {
    U zero = U(b == 0u);
    return (a % (b | zero)) | zero;
}

// Float → int as x86's cvttps2dq (what LLVM's fptosi lowers to on llvmpipe's
// targets): truncation, and 0x80000000 for NaN and values out of range.
inline int32_t floatToInt(double x) {
    if (!(x > -2147483649.0 && x < 2147483648.0)) return INT32_MIN;
    return int32_t(x);
}
// Float → uint: truncation of in-range values; negative → 0 … out of range:
// what a 64-bit truncation keeps of its low 32 bits (LLVM's fptoui expansion).
inline uint32_t floatToUint(double x) {
    if (!(x > -1.0)) return x != x ? 0u : uint32_t(int64_t(std::max(x, -9.2e18)));
    if (x >= 4294967296.0) return x < 9.2e18 ? uint32_t(int64_t(x)) : 0u;
    return uint32_t(x);
}

template <class Fn>
inline void eachLaneOf(ComponentLanes& d, const ComponentLanes& a, Fn fn) {
    for (int l = 0; l < kLanes; ++l) fn(d, a, l);
}

void convert(ComponentLanes& d, BasicType to, const ComponentLanes& a, BasicType from) {
    ComponentLanes r;
    for (int l = 0; l < kLanes; ++l) {
        double x = 0;  // every 32-bit int and every float is exact in a double
        switch (from) {
            case kF: x = a.f[l]; break;
            case kD: x = a.d[l]; break;
            case kI: x = a.i[l]; break;
            case kU: x = a.u[l]; break;
            case kB: x = a.u[l] ? 1.0 : 0.0; break;
        }
        switch (to) {
            // §5.4.1: a double → float conversion rounds (to nearest) as C++ does.
            case kF: r.f[l] = from == kD ? float(a.d[l]) : float(x); break;
            case kD: r.d[l] = x; break;
            case kI:
                if (from == kU) r.i[l] = int32_t(a.u[l]);  // bits kept (§5.4.1)
                else if (from == kF || from == kD) r.i[l] = floatToInt(x);
                else r.i[l] = int32_t(x);
                break;
            case kU:
                if (from == kI) r.u[l] = uint32_t(a.i[l]);
                else if (from == kF || from == kD) r.u[l] = floatToUint(x);
                else r.u[l] = uint32_t(x);
                break;
            case kB: r.u[l] = (from == kF || from == kD) ? (x != 0.0) : (from == kB ? a.u[l] : a.u[l] != 0); break;
        }
    }
    d = r;
}

// The 2×2 quads: lanes 0–3 and 4–7 as (x, y), (x+1, y), (x, y+1), (x+1, y+1).
// llvmpipe's lp_build_ddx/ddy take the difference in each row / column of
// the quad (fine derivatives; its coarse ones are the same).
inline F ddx(F v) {
    F r;
    for (int q = 0; q < kLanes; q += 4) {
        float top = v[q + 1] - v[q], bottom = v[q + 3] - v[q + 2];
        r[q] = r[q + 1] = top;
        r[q + 2] = r[q + 3] = bottom;
    }
    return r;
}
inline F ddy(F v) {
    F r;
    for (int q = 0; q < kLanes; q += 4) {
        float left = v[q + 2] - v[q], right = v[q + 3] - v[q + 1];
        r[q] = r[q + 2] = left;
        r[q + 1] = r[q + 3] = right;
    }
    return r;
}

bool anyOf(I mask) {
    for (int l = 0; l < kLanes; ++l)
        if (mask[l]) return true;
    return false;
}

void record(const Program& program, const RecordPoint& point, const ComponentLanes* regs, const RecordSink& sink) {
    ShaderValueRecord r;
    r.name = point.name;
    r.type = shapeName(point.shape);
    if (point.components > point.shape.components())
        r.type += "[" + std::to_string(point.components / std::max(1, point.shape.components())) + "]";
    r.line = point.line;
    r.piece = point.piece;
    for (int counter : point.loopCounters) r.loopIterations.push_back(regs[counter].i[sink.lane]);
    for (int c = 0; c < point.components; ++c) {
        const ComponentLanes& v = regs[point.firstRegister + c];
        switch (point.shape.type) {
            case kF: r.values.push_back(v.f[sink.lane]); break;
            case kD: r.values.push_back(v.d[sink.lane]); break;
            case kI: r.values.push_back(v.i[sink.lane]); break;
            case kU: r.values.push_back(v.u[sink.lane]); break;
            case kB: r.values.push_back(v.u[sink.lane] ? 1.0 : 0.0); break;
        }
    }
    (void)program;
    sink.record->values.push_back(std::move(r));
}

}  // namespace

std::string shapeName(ValueShape s) {
    const char* scalar[] = {"float", "double", "int", "uint", "bool"};
    const char* prefix[] = {"", "d", "i", "u", "b"};
    int t = int(s.type);
    if (s.columns == 1 && s.rows == 1) return scalar[t];
    if (s.columns == 1) return std::string(prefix[t]) + "vec" + std::to_string(s.rows);
    std::string m = std::string(prefix[t]) + "mat" + std::to_string(s.columns);
    if (s.rows != s.columns) m += "x" + std::to_string(s.rows);
    return m;
}

void execute(const Program& program, ComponentLanes* regs, const RecordSink* sink) {
    regs[kExec].i = I{} - 1;
    regs[kDiscard].i = I{};
    const Instr* code = program.code.data();
    const int n = int(program.code.size());
    for (int pc = 0; pc < n; ++pc) {
        const Instr& in = code[pc];
        ComponentLanes& d = regs[in.d];
        const ComponentLanes& a = regs[in.a];
        const ComponentLanes& b = regs[in.b];
        switch (in.op) {
            // Moves: 32-bit types copy their 32 bytes, double all 64.
            case K(Base::Mov, kF): case K(Base::Mov, kI): case K(Base::Mov, kU): case K(Base::Mov, kB):
                d.i = a.i; break;
            case K(Base::Mov, kD): d.d = a.d; break;
            case K(Base::MovMasked, kF): case K(Base::MovMasked, kI): case K(Base::MovMasked, kU):
            case K(Base::MovMasked, kB):
                d.i = regs[kExec].i ? a.i : d.i; break;
            case K(Base::MovMasked, kD): d.d = wide(regs[kExec].i) ? a.d : d.d; break;

            case K(Base::Add, kF): d.f = a.f + b.f; break;
            case K(Base::Add, kD): d.d = a.d + b.d; break;
            case K(Base::Add, kI): d.u = a.u + b.u; break;  // wraps (§4.1.3: modulo 2^32)
            case K(Base::Add, kU): d.u = a.u + b.u; break;
            case K(Base::Sub, kF): d.f = a.f - b.f; break;
            case K(Base::Sub, kD): d.d = a.d - b.d; break;
            case K(Base::Sub, kI): case K(Base::Sub, kU): d.u = a.u - b.u; break;
            case K(Base::Mul, kF): d.f = a.f * b.f; break;
            case K(Base::Mul, kD): d.d = a.d * b.d; break;
            case K(Base::Mul, kI): case K(Base::Mul, kU): d.u = a.u * b.u; break;
            case K(Base::Div, kF): d.f = a.f / b.f; break;
            case K(Base::Div, kD): d.d = a.d / b.d; break;
            case K(Base::Div, kI): d.i = divInt(a.i, b.i); break;
            case K(Base::Div, kU): d.u = divUint(a.u, b.u); break;
            case K(Base::Mod, kI): d.i = modInt(a.i, b.i); break;
            case K(Base::Mod, kU): d.u = modUint(a.u, b.u); break;
            case K(Base::Neg, kF): d.f = -a.f; break;
            case K(Base::Neg, kD): d.d = -a.d; break;
            case K(Base::Neg, kI): case K(Base::Neg, kU): d.u = 0u - a.u; break;

            case K(Base::Lt, kF): d.u = boolOf(a.f < b.f); break;
            case K(Base::Lt, kD): d.u = boolOf(a.d < b.d); break;
            case K(Base::Lt, kI): d.u = boolOf(a.i < b.i); break;
            case K(Base::Lt, kU): d.u = boolOf(I(a.u < b.u)); break;
            case K(Base::Le, kF): d.u = boolOf(a.f <= b.f); break;
            case K(Base::Le, kD): d.u = boolOf(a.d <= b.d); break;
            case K(Base::Le, kI): d.u = boolOf(a.i <= b.i); break;
            case K(Base::Le, kU): d.u = boolOf(I(a.u <= b.u)); break;
            case K(Base::Gt, kF): d.u = boolOf(a.f > b.f); break;
            case K(Base::Gt, kD): d.u = boolOf(a.d > b.d); break;
            case K(Base::Gt, kI): d.u = boolOf(a.i > b.i); break;
            case K(Base::Gt, kU): d.u = boolOf(I(a.u > b.u)); break;
            case K(Base::Ge, kF): d.u = boolOf(a.f >= b.f); break;
            case K(Base::Ge, kD): d.u = boolOf(a.d >= b.d); break;
            case K(Base::Ge, kI): d.u = boolOf(a.i >= b.i); break;
            case K(Base::Ge, kU): d.u = boolOf(I(a.u >= b.u)); break;
            case K(Base::Eq, kF): d.u = boolOf(a.f == b.f); break;
            case K(Base::Eq, kD): d.u = boolOf(a.d == b.d); break;
            case K(Base::Eq, kI): case K(Base::Eq, kU): case K(Base::Eq, kB): d.u = boolOf(a.i == b.i); break;
            case K(Base::Ne, kF): d.u = boolOf(a.f != b.f); break;
            case K(Base::Ne, kD): d.u = boolOf(a.d != b.d); break;
            case K(Base::Ne, kI): case K(Base::Ne, kU): case K(Base::Ne, kB): d.u = boolOf(a.i != b.i); break;

            case K(Base::BitAnd, kI): case K(Base::BitAnd, kU): case K(Base::BitAnd, kB): d.u = a.u & b.u; break;
            case K(Base::BitOr, kI): case K(Base::BitOr, kU): case K(Base::BitOr, kB): d.u = a.u | b.u; break;
            case K(Base::BitXor, kI): case K(Base::BitXor, kU): case K(Base::BitXor, kB): d.u = a.u ^ b.u; break;
            case K(Base::BitNot, kI): case K(Base::BitNot, kU): d.u = ~a.u; break;
            case K(Base::BitNot, kB): d.u = a.u ^ 1u; break;
            // Shift counts are taken modulo 32, as gallivm masks them (GLSL: undefined past 31).
            case K(Base::Shl, kI): case K(Base::Shl, kU): d.u = a.u << (b.u & 31u); break;
            case K(Base::Shr, kI): d.i = a.i >> I(b.u & 31u); break;  // arithmetic for int (§5.9)
            case K(Base::Shr, kU): d.u = a.u >> (b.u & 31u); break;

            case K(Base::ConvertFrom, kF): case K(Base::ConvertFrom, kD): case K(Base::ConvertFrom, kI):
            case K(Base::ConvertFrom, kU): case K(Base::ConvertFrom, kB):
                convert(d, BasicType(in.op % 5), a, in.from); break;

            case K(Base::Select, kF): case K(Base::Select, kI): case K(Base::Select, kU): case K(Base::Select, kB):
                d.i = (a.u != 0u) ? b.i : regs[in.c].i; break;
            case K(Base::Select, kD): d.d = wide(I(a.u != 0u)) ? b.d : regs[in.c].d; break;

            case K(Base::MaskFromBool, kB): d.i = 0 - a.i; break;
            case K(Base::MaskAnd, kB): d.i = a.i & b.i; break;
            case K(Base::MaskAndNot, kB): d.i = a.i & ~b.i; break;
            case K(Base::MaskOr, kB): d.i = a.i | b.i; break;
            case K(Base::JumpIfNone, kB):
                if (!anyOf(a.i)) pc = in.target() - 1;
                break;
            case K(Base::Jump, kB): pc = in.target() - 1; break;

            case K(Base::Gather, kF): case K(Base::Gather, kI): case K(Base::Gather, kU): case K(Base::Gather, kB):
            case K(Base::Gather, kD): {
                ComponentLanes r;
                for (int l = 0; l < kLanes; ++l) {
                    int k = std::min(std::max(a.i[l], 0), in.c - 1);
                    if (in.op == K(Base::Gather, kD)) r.d[l] = regs[in.b + k].d[l];
                    else r.i[l] = regs[in.b + k].i[l];
                }
                d = r;
                break;
            }
            case K(Base::Scatter, kF): case K(Base::Scatter, kI): case K(Base::Scatter, kU):
            case K(Base::Scatter, kB): case K(Base::Scatter, kD): {
                const I exec = regs[kExec].i;
                for (int l = 0; l < kLanes; ++l) {
                    if (!exec[l]) continue;
                    int k = std::min(std::max(a.i[l], 0), in.c - 1);
                    if (in.op == K(Base::Scatter, kD)) regs[in.d + k].d[l] = b.d[l];
                    else regs[in.d + k].i[l] = b.i[l];
                }
                break;
            }
            case K(Base::Builtin, kF): {
                const BuiltinCall& call = program.builtinCalls[size_t(in.a)];
                BuiltinArgument args[8];
                for (size_t k = 0; k < call.argShapes.size() && k < 8; ++k)
                    args[k] = BuiltinArgument{call.argShapes[k], regs + call.argFirstRegister[k]};
                evaluateBuiltin(call.op, args, int(call.argShapes.size()),
                                BuiltinArgument{call.resultShape, regs + call.resultFirstRegister}, regs[kExec].i);
                break;
            }
            case K(Base::Ddx, kF): d.f = ddx(a.f); break;
            case K(Base::Ddy, kF): d.f = ddy(a.f); break;
            case K(Base::Fwidth, kF): {
                F x = ddx(a.f), y = ddy(a.f);
                d.f = (x < 0 ? -x : x) + (y < 0 ? -y : y);
                break;
            }
            case K(Base::Record, kB):
                if (sink && regs[kExec].i[sink->lane])
                    record(program, program.records[size_t(in.a)], regs, *sink);
                break;
            case K(Base::LoopIteration, kI): d.i = d.i + (regs[kExec].i & 1); break;
            default: break;  // the lowering emits no other combination
        }
    }
}

}  // namespace pl::shader
