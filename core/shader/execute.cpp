#include "shader/execute.h"

#include "shader/builtins/builtin_lanes.h"
#include "texture/sampler.h"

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

// Integer division and modulo as llvmpipe computes them, never trapping
// (gallivm lp_bld_nir.c do_int_divide / do_int_mod, and measured through
// transform feedback on Mesa 22.3): a zero divisor becomes all ones; signed
// x / 0 then gives 0, unsigned x / 0 gives 0xffffffff; INT_MIN / −1 divides by
// 1 (get_signed_divisor) and gives INT_MIN. `%` on int is Mesa's umod of the
// bits — −7 % 3 = 4294967289 % 3 = 0 — and x % 0 = 0xffffffff. GLSL leaves
// negative operands and zero divisors undefined.
// The handlers below that are long or call out are functions of their own
// (noinline): inlined, their registers crowd the loop's, and GCC then keeps
// ip in memory, a store and a load on every instruction's path.
#define PL_COLD __attribute__((noinline))
PL_COLD I divInt(I a, I b) {
    I zero = b == 0;
    I divisor = b | zero;
    I overflow = (a == INT32_MIN) & (divisor == -1);
    divisor = overflow ? I{} + 1 : divisor;
    return (a / divisor) & ~zero;
}
PL_COLD U divUint(U a, U b) {
    U zero = U(b == 0u);
    return (a / (b | zero)) | zero;
}
PL_COLD U modUint(U a, U b) {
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

PL_COLD void convert(ComponentLanes& d, BasicType to, const ComponentLanes& a, BasicType from) {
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

// Operand fields, for the threaded loop (where d, a, b, c name registers).
inline int dOf(const ExecInstr* p) { return p->in.d; }
inline int aOf(const ExecInstr* p) { return p->in.a; }
inline int bOf(const ExecInstr* p) { return p->in.b; }
inline int cOf(const ExecInstr* p) { return p->in.c; }

// Any lane set: the mask's 32 bytes or-ed as four words (one vector test, not eight branches).
bool anyOf(I mask) {
    uint64_t w[4];
    std::memcpy(w, &mask, sizeof w);
    return (w[0] | w[1] | w[2] | w[3]) != 0;
}

PL_COLD void record(const Program& program, const RecordPoint& point, const ComponentLanes* regs, const RecordSink& sink) {
    ShaderValueRecord r;
    r.name = point.name;
    r.type = shapeName(point.shape);
    if (point.components > point.shape.components())
        r.type += "[" + std::to_string(point.components / std::max(1, point.shape.components())) + "]";
    r.line = point.line;
    r.piece = point.piece;
    for (int counter : point.loopCounters) r.loopIterations.push_back(regs[counter].i[sink.lane]);
    r.loopLines = point.loopLines;
    r.loopPieces = point.loopPieces;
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

// texture(sampler2D, P) (GL 4.6 §8.14) on the core/texture sampler, as the
// model's twin samples (stage6_texture): the implicit derivatives come from
// each 2×2 quad's origin lane to its right (+1) and above it (+2). In the
// vertex stage the lanes are no quads; every lane then is its own quad of one
// point (ρ = 0), the base level, as GL says for a vertex shader (§11.1.3.5).
static void sampleTexture2D(const Program& program, const BuiltinArgument* args, BuiltinArgument result) {
    const ComponentLanes& unit = args[0].components[0];
    const ComponentLanes* uv = args[1].components;
    auto uvAt = [&](int lane) { return glm::vec2(uv[0].f[lane], uv[1].f[lane]); };
    for (int lane = 0; lane < kLanes; ++lane) {
        const int u = unit.i[lane];
        const Texture* texture = u >= 0 && u < int(program.textureUnits.size()) ? program.textureUnits[size_t(u)] : nullptr;
        glm::vec4 c(0.0f, 0.0f, 0.0f, 1.0f);
        if (texture) {
            const QuadUv quad = program.quadLanes ? quadUvOfLane(uvAt, lane) : QuadUv{uvAt(lane), uvAt(lane), uvAt(lane)};
            c = sampleTexture(*texture, uvAt(lane), quad);
        }
        for (int k = 0; k < 4 && k < result.shape.components(); ++k) result.components[k].f[lane] = c[k];
    }
}

namespace {

// The handlers of Gather, Scatter, Builtin and SafeNormalize (see PL_COLD).
PL_COLD void gather(const Instr& in, ComponentLanes* regs) {
    ComponentLanes* D = regs + in.d;
    const ComponentLanes* A = regs + in.a;
    // n components (compact.cpp fuseRuns): component j from b + j, clamped below c − j.
    const I index = I(U(A->i) * uint32_t(in.sa));  // sa: compact.cpp scaleGatherIndices
    const int n = in.n;
    // An index the same in every lane (a loop counter, a uniform) reads one register whole.
    if (!anyOf(index != index[0])) {
        const int at = std::max(index[0], 0);
        for (int j = 0; j < n; ++j) D[j] = regs[in.b + j + std::min(at, in.c - j - 1)];
        return;
    }
    for (int j = 0; j < n; ++j) {
        ComponentLanes r;
        for (int l = 0; l < kLanes; ++l) {
            int k = std::min(std::max(index[l], 0), in.c - j - 1);
            if (in.op == K(Base::Gather, kD)) r.d[l] = regs[in.b + j + k].d[l];
            else r.i[l] = regs[in.b + j + k].i[l];
        }
        D[j] = r;
    }
}

PL_COLD void scatter(const Instr& in, ComponentLanes* regs) {
    const ComponentLanes *A = regs + in.a, *B = regs + in.b;
    const I exec = regs[kExec].i;
    for (int l = 0; l < kLanes; ++l) {
        if (!exec[l]) continue;
        int k = std::min(std::max(A->i[l], 0), in.c - 1);
        if (in.op == K(Base::Scatter, kD)) regs[in.d + k].d[l] = B->d[l];
        else regs[in.d + k].i[l] = B->i[l];
    }
}

PL_COLD void builtin(const Program& program, const Instr& in, ComponentLanes* regs) {
    const BuiltinCall& call = program.builtinCalls[size_t(in.a)];
    BuiltinArgument args[8];
    const size_t count = std::min<size_t>(call.argTemplates.size(), 8);
    for (size_t k = 0; k < count; ++k) {
        args[k] = call.argTemplates[k];
        args[k].components = regs + call.argFirstRegister[k];
    }
    BuiltinArgument result = call.resultTemplate;
    result.components = regs + call.resultFirstRegister;
    if (call.op == glslang::EOpTexture && count == 2) sampleTexture2D(program, args, result);
    else evaluateBuiltin(call.op, args, int(count), result, regs[kExec].i);
}

PL_COLD void safeNormalize(const Program& program, const Instr& in, ComponentLanes* regs) {
    // the five handlers' own steps, in their order
    const SafeNormalizeOperands& s = program.safeNormalizes[size_t(in.a)];
    const int n = in.n;
    F sum = regs[s.x].f * regs[s.x].f;
    for (int k = 1; k < n; ++k) sum = sum + regs[s.x + k].f * regs[s.x + k].f;
    regs[s.len2].f = sum;
    regs[s.gt].u = boolOf(regs[s.len2].f > regs[s.zero].f);
    regs[s.inv].f = 1.0f / detail::sqrtLanes<float>(regs[s.len2].f);
    for (int k = 0; k < n; ++k) regs[s.scaled + k].f = regs[s.x + k].f * regs[s.inv].f;
    for (int k = 0; k < n; ++k)
        regs[s.result + k].i = (regs[s.gt].u != 0u) ? regs[s.scaled + k].i : regs[s.fallback + k * s.fallbackStride].i;
}

PL_COLD F pow(F x, F y) { return detail::powLanes(x, y); }

// The loop itself. With `table` set it only hands out its table of handlers
// (for prepareCode) and runs nothing.
bool run(const Program& program, const ExecInstr* code, size_t size, ComponentLanes* regs, const RecordSink* sink,
         const void* const** table) {
    int64_t backwardJumps = 0;
    // Direct threading (GCC's labels as values): each handler ends with its own
    // indirect jump to the next one, which the CPU predicts far better than the
    // one shared jump of a switch. d, a, b are the instruction's registers; a
    // fused instruction (compact.cpp) applies to in.n consecutive destinations,
    // each operand advancing by its stride (0: the same scalar).
    static_assert(uint16_t(Base::Count) * 5 == 245, "one table entry per opcode (twice: n = 1, n > 1)");
    // One row per Base, one column per BasicType (Float, Double, Int, Uint, Bool).
    // The first 245 entries run an instruction of one component (no loop), the
    // next 240 one of n > 1 (compact.cpp fuseRuns): a handler's loop over
    // components would otherwise branch by n, which varies from one
    // instruction of an opcode to the next and is mispredicted.
    static const void* const kTable[] = {
        &&op1_Mov_kF, &&op1_Mov_kD, &&op1_Mov_kI, &&op1_Mov_kU, &&op1_Mov_kB,
        &&op1_MovMasked_kF, &&op1_MovMasked_kD, &&op1_MovMasked_kI, &&op1_MovMasked_kU, &&op1_MovMasked_kB,
        &&op1_Add_kF, &&op1_Add_kD, &&op1_Add_kI, &&op1_Add_kU, &&op1_default,
        &&op1_Sub_kF, &&op1_Sub_kD, &&op1_Sub_kI, &&op1_Sub_kU, &&op1_default,
        &&op1_Mul_kF, &&op1_Mul_kD, &&op1_Mul_kI, &&op1_Mul_kU, &&op1_default,
        &&op1_Div_kF, &&op1_Div_kD, &&op1_Div_kI, &&op1_Div_kU, &&op1_default,
        &&op1_default, &&op1_default, &&op1_Mod_kI, &&op1_Mod_kU, &&op1_default,
        &&op1_Neg_kF, &&op1_Neg_kD, &&op1_Neg_kI, &&op1_Neg_kU, &&op1_default,
        &&op1_Lt_kF, &&op1_Lt_kD, &&op1_Lt_kI, &&op1_Lt_kU, &&op1_default,
        &&op1_Le_kF, &&op1_Le_kD, &&op1_Le_kI, &&op1_Le_kU, &&op1_default,
        &&op1_Gt_kF, &&op1_Gt_kD, &&op1_Gt_kI, &&op1_Gt_kU, &&op1_default,
        &&op1_Ge_kF, &&op1_Ge_kD, &&op1_Ge_kI, &&op1_Ge_kU, &&op1_default,
        &&op1_Eq_kF, &&op1_Eq_kD, &&op1_Eq_kI, &&op1_Eq_kU, &&op1_Eq_kB,
        &&op1_Ne_kF, &&op1_Ne_kD, &&op1_Ne_kI, &&op1_Ne_kU, &&op1_Ne_kB,
        &&op1_default, &&op1_default, &&op1_BitAnd_kI, &&op1_BitAnd_kU, &&op1_BitAnd_kB,
        &&op1_default, &&op1_default, &&op1_BitOr_kI, &&op1_BitOr_kU, &&op1_BitOr_kB,
        &&op1_default, &&op1_default, &&op1_BitXor_kI, &&op1_BitXor_kU, &&op1_BitXor_kB,
        &&op1_default, &&op1_default, &&op1_BitNot_kI, &&op1_BitNot_kU, &&op1_BitNot_kB,
        &&op1_default, &&op1_default, &&op1_Shl_kI, &&op1_Shl_kU, &&op1_default,
        &&op1_default, &&op1_default, &&op1_Shr_kI, &&op1_Shr_kU, &&op1_default,
        &&op1_ConvertFrom_kF, &&op1_ConvertFrom_kD, &&op1_ConvertFrom_kI, &&op1_ConvertFrom_kU, &&op1_ConvertFrom_kB,
        &&op1_Select_kF, &&op1_Select_kD, &&op1_Select_kI, &&op1_Select_kU, &&op1_Select_kB,
        &&op1_default, &&op1_default, &&op1_default, &&op1_default, &&op1_MaskFromBool_kB,
        &&op1_default, &&op1_default, &&op1_default, &&op1_default, &&op1_MaskAnd_kB,
        &&op1_default, &&op1_default, &&op1_default, &&op1_default, &&op1_MaskAndNot_kB,
        &&op1_default, &&op1_default, &&op1_default, &&op1_default, &&op1_MaskOr_kB,
        &&op1_Max_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_Min_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_Clamp_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_Mix_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_Abs_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_Sqrt_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_InverseSqrt_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_Floor_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_Pow_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_default, &&op1_default, &&op1_default, &&op1_default, &&op1_JumpIfNone_kB,
        &&op1_default, &&op1_default, &&op1_default, &&op1_default, &&op1_Jump_kB,
        &&op1_Gather_kF, &&op1_Gather_kD, &&op1_Gather_kI, &&op1_Gather_kU, &&op1_Gather_kB,
        &&op1_Scatter_kF, &&op1_Scatter_kD, &&op1_Scatter_kI, &&op1_Scatter_kU, &&op1_Scatter_kB,
        &&op1_Builtin_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_Ddx_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_Ddy_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_Fwidth_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_default, &&op1_default, &&op1_default, &&op1_default, &&op1_Record_kB,
        &&op1_default, &&op1_default, &&op1_LoopIteration_kI, &&op1_default, &&op1_default,
        &&op1_Dot_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_default, &&op1_default, &&op1_default, &&op1_default, &&op1_IfBegin_kB,
        &&op1_SafeNormalize_kF, &&op1_default, &&op1_default, &&op1_default, &&op1_default,
        &&op1_default, &&op1_default, &&op1_default, &&op1_default, &&op1_End_kB,
        &&op_Mov_kF, &&op_Mov_kD, &&op_Mov_kI, &&op_Mov_kU, &&op_Mov_kB,
        &&op_MovMasked_kF, &&op_MovMasked_kD, &&op_MovMasked_kI, &&op_MovMasked_kU, &&op_MovMasked_kB,
        &&op_Add_kF, &&op_Add_kD, &&op_Add_kI, &&op_Add_kU, &&op_default,
        &&op_Sub_kF, &&op_Sub_kD, &&op_Sub_kI, &&op_Sub_kU, &&op_default,
        &&op_Mul_kF, &&op_Mul_kD, &&op_Mul_kI, &&op_Mul_kU, &&op_default,
        &&op_Div_kF, &&op_Div_kD, &&op_Div_kI, &&op_Div_kU, &&op_default,
        &&op_default, &&op_default, &&op_Mod_kI, &&op_Mod_kU, &&op_default,
        &&op_Neg_kF, &&op_Neg_kD, &&op_Neg_kI, &&op_Neg_kU, &&op_default,
        &&op_Lt_kF, &&op_Lt_kD, &&op_Lt_kI, &&op_Lt_kU, &&op_default,
        &&op_Le_kF, &&op_Le_kD, &&op_Le_kI, &&op_Le_kU, &&op_default,
        &&op_Gt_kF, &&op_Gt_kD, &&op_Gt_kI, &&op_Gt_kU, &&op_default,
        &&op_Ge_kF, &&op_Ge_kD, &&op_Ge_kI, &&op_Ge_kU, &&op_default,
        &&op_Eq_kF, &&op_Eq_kD, &&op_Eq_kI, &&op_Eq_kU, &&op_Eq_kB,
        &&op_Ne_kF, &&op_Ne_kD, &&op_Ne_kI, &&op_Ne_kU, &&op_Ne_kB,
        &&op_default, &&op_default, &&op_BitAnd_kI, &&op_BitAnd_kU, &&op_BitAnd_kB,
        &&op_default, &&op_default, &&op_BitOr_kI, &&op_BitOr_kU, &&op_BitOr_kB,
        &&op_default, &&op_default, &&op_BitXor_kI, &&op_BitXor_kU, &&op_BitXor_kB,
        &&op_default, &&op_default, &&op_BitNot_kI, &&op_BitNot_kU, &&op_BitNot_kB,
        &&op_default, &&op_default, &&op_Shl_kI, &&op_Shl_kU, &&op_default,
        &&op_default, &&op_default, &&op_Shr_kI, &&op_Shr_kU, &&op_default,
        &&op_ConvertFrom_kF, &&op_ConvertFrom_kD, &&op_ConvertFrom_kI, &&op_ConvertFrom_kU, &&op_ConvertFrom_kB,
        &&op_Select_kF, &&op_Select_kD, &&op_Select_kI, &&op_Select_kU, &&op_Select_kB,
        &&op_default, &&op_default, &&op_default, &&op_default, &&op_MaskFromBool_kB,
        &&op_default, &&op_default, &&op_default, &&op_default, &&op_MaskAnd_kB,
        &&op_default, &&op_default, &&op_default, &&op_default, &&op_MaskAndNot_kB,
        &&op_default, &&op_default, &&op_default, &&op_default, &&op_MaskOr_kB,
        &&op_Max_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_Min_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_Clamp_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_Mix_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_Abs_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_Sqrt_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_InverseSqrt_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_Floor_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_Pow_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_default, &&op_default, &&op_default, &&op_default, &&op_JumpIfNone_kB,
        &&op_default, &&op_default, &&op_default, &&op_default, &&op_Jump_kB,
        &&op_Gather_kF, &&op_Gather_kD, &&op_Gather_kI, &&op_Gather_kU, &&op_Gather_kB,
        &&op_Scatter_kF, &&op_Scatter_kD, &&op_Scatter_kI, &&op_Scatter_kU, &&op_Scatter_kB,
        &&op_Builtin_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_Ddx_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_Ddy_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_Fwidth_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_default, &&op_default, &&op_default, &&op_default, &&op_Record_kB,
        &&op_default, &&op_default, &&op_LoopIteration_kI, &&op_default, &&op_default,
        &&op_Dot_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_default, &&op_default, &&op_default, &&op_default, &&op_IfBegin_kB,
        &&op_SafeNormalize_kF, &&op_default, &&op_default, &&op_default, &&op_default,
        &&op_default, &&op_default, &&op_default, &&op_default, &&op_End_kB,
    };
    if (table) {
        *table = kTable;
        return true;
    }
    // The last instruction is End (compactProgram), so the loop needs no test
    // of its own for the end of the code.
    if (size == 0 || code[size - 1].in.op != K(Base::End, kB)) return false;
    const ExecInstr* ip = code;
    ComponentLanes* D;
    const ComponentLanes *A, *B, *C;
#define in (ip->in)
#define DISPATCH() goto *ip->handler  // prepareCode chose it: kTable[op], or kTable[245 + op] when n > 1
#define NEXT() \
    do {       \
        ++ip;  \
        DISPATCH(); \
    } while (0)
#define OPERANDS()            \
    do {                      \
        D = regs + dOf(ip);   \
        A = regs + aOf(ip);   \
        B = regs + bOf(ip);   \
    } while (0)
#define ONE(...)                                                                         \
    do {                                                                                 \
        D = regs + dOf(ip);                                                              \
        A = regs + aOf(ip);                                                              \
        B = regs + bOf(ip);                                                              \
        C = regs + cOf(ip);                                                              \
        __VA_ARGS__;                                                                     \
    } while (0);                                                                         \
    NEXT()
// n = 3 (a vec3, the commonest run) has its steps written out: the loop's
// exit branch would otherwise be mispredicted whenever the n of one
// instruction differs from the last one's at the same handler.
#define EACH_STEP(k, ...)        \
    do {                         \
        D = d0 + (k);            \
        A = a0 + (k) * sa;       \
        B = b0 + (k) * sb;       \
        C = c0 + (k) * sc;       \
        __VA_ARGS__;             \
    } while (0)
#define EACH(...)                                                                        \
    do {                                                                                 \
        ComponentLanes* const d0 = regs + dOf(ip);                                       \
        const ComponentLanes *const a0 = regs + aOf(ip), *const b0 = regs + bOf(ip),     \
                             *const c0 = regs + cOf(ip);                                 \
        const int n = in.n, sa = in.sa, sb = in.sb, sc = in.sc;                         \
        if (n == 3) {                                                                    \
            EACH_STEP(0, __VA_ARGS__);                                                   \
            EACH_STEP(1, __VA_ARGS__);                                                   \
            EACH_STEP(2, __VA_ARGS__);                                                   \
        } else {                                                                         \
            for (int k = 0; k < n; ++k) EACH_STEP(k, __VA_ARGS__);                       \
        }                                                                                \
    } while (0);                                                                         \
    NEXT()
    DISPATCH();
            // Moves: 32-bit types copy their 32 bytes, double all 64.
            op1_Mov_kF: op1_Mov_kI: op1_Mov_kU: op1_Mov_kB: ONE(D->i = A->i;);
            op_Mov_kF: op_Mov_kI: op_Mov_kU: op_Mov_kB:
                EACH(D->i = A->i;);
            op1_Mov_kD: ONE(D->d = A->d;);
            op_Mov_kD: EACH(D->d = A->d;);
            op1_MovMasked_kF: op1_MovMasked_kI: op1_MovMasked_kU: op1_MovMasked_kB: ONE(D->i = regs[kExec].i ? A->i : D->i;);
            op_MovMasked_kF: op_MovMasked_kI: op_MovMasked_kU:
            op_MovMasked_kB:
                EACH(D->i = regs[kExec].i ? A->i : D->i;);
            op1_MovMasked_kD: ONE(D->d = wide(regs[kExec].i) ? A->d : D->d;);
            op_MovMasked_kD: EACH(D->d = wide(regs[kExec].i) ? A->d : D->d;);

            op1_Add_kF: ONE(D->f = A->f + B->f;);
            op_Add_kF: EACH(D->f = A->f + B->f;);
            op1_Add_kD: ONE(D->d = A->d + B->d;);
            op_Add_kD: EACH(D->d = A->d + B->d;);
            op1_Add_kI: ONE(D->u = A->u + B->u;);
            op_Add_kI: EACH(D->u = A->u + B->u;);  // wraps (§4.1.3: modulo 2^32)
            op1_Add_kU: ONE(D->u = A->u + B->u;);
            op_Add_kU: EACH(D->u = A->u + B->u;);
            op1_Sub_kF: ONE(D->f = A->f - B->f;);
            op_Sub_kF: EACH(D->f = A->f - B->f;);
            op1_Sub_kD: ONE(D->d = A->d - B->d;);
            op_Sub_kD: EACH(D->d = A->d - B->d;);
            op1_Sub_kI: op1_Sub_kU: ONE(D->u = A->u - B->u;);
            op_Sub_kI: op_Sub_kU: EACH(D->u = A->u - B->u;);
            op1_Mul_kF: ONE(D->f = A->f * B->f;);
            op_Mul_kF: EACH(D->f = A->f * B->f;);
            op1_Mul_kD: ONE(D->d = A->d * B->d;);
            op_Mul_kD: EACH(D->d = A->d * B->d;);
            op1_Mul_kI: op1_Mul_kU: ONE(D->u = A->u * B->u;);
            op_Mul_kI: op_Mul_kU: EACH(D->u = A->u * B->u;);
            op1_Div_kF: ONE(D->f = A->f / B->f;);
            op_Div_kF: EACH(D->f = A->f / B->f;);
            op1_Div_kD: ONE(D->d = A->d / B->d;);
            op_Div_kD: EACH(D->d = A->d / B->d;);
            op1_Div_kI: ONE(D->i = divInt(A->i, B->i););
            op_Div_kI: EACH(D->i = divInt(A->i, B->i););
            op1_Div_kU: ONE(D->u = divUint(A->u, B->u););
            op_Div_kU: EACH(D->u = divUint(A->u, B->u););
            op1_Mod_kI: ONE(D->u = modUint(A->u, B->u););
            op_Mod_kI: EACH(D->u = modUint(A->u, B->u););  // signed too: umod, as Mesa
            op1_Mod_kU: ONE(D->u = modUint(A->u, B->u););
            op_Mod_kU: EACH(D->u = modUint(A->u, B->u););
            op1_Neg_kF: ONE(D->f = -A->f;);
            op_Neg_kF: EACH(D->f = -A->f;);
            op1_Neg_kD: ONE(D->d = -A->d;);
            op_Neg_kD: EACH(D->d = -A->d;);
            op1_Neg_kI: op1_Neg_kU: ONE(D->u = 0u - A->u;);
            op_Neg_kI: op_Neg_kU: EACH(D->u = 0u - A->u;);

            op1_Lt_kF: ONE(D->u = boolOf(A->f < B->f););
            op_Lt_kF: EACH(D->u = boolOf(A->f < B->f););
            op1_Lt_kD: ONE(D->u = boolOf(A->d < B->d););
            op_Lt_kD: EACH(D->u = boolOf(A->d < B->d););
            op1_Lt_kI: ONE(D->u = boolOf(A->i < B->i););
            op_Lt_kI: EACH(D->u = boolOf(A->i < B->i););
            op1_Lt_kU: ONE(D->u = boolOf(I(A->u < B->u)););
            op_Lt_kU: EACH(D->u = boolOf(I(A->u < B->u)););
            op1_Le_kF: ONE(D->u = boolOf(A->f <= B->f););
            op_Le_kF: EACH(D->u = boolOf(A->f <= B->f););
            op1_Le_kD: ONE(D->u = boolOf(A->d <= B->d););
            op_Le_kD: EACH(D->u = boolOf(A->d <= B->d););
            op1_Le_kI: ONE(D->u = boolOf(A->i <= B->i););
            op_Le_kI: EACH(D->u = boolOf(A->i <= B->i););
            op1_Le_kU: ONE(D->u = boolOf(I(A->u <= B->u)););
            op_Le_kU: EACH(D->u = boolOf(I(A->u <= B->u)););
            op1_Gt_kF: ONE(D->u = boolOf(A->f > B->f););
            op_Gt_kF: EACH(D->u = boolOf(A->f > B->f););
            op1_Gt_kD: ONE(D->u = boolOf(A->d > B->d););
            op_Gt_kD: EACH(D->u = boolOf(A->d > B->d););
            op1_Gt_kI: ONE(D->u = boolOf(A->i > B->i););
            op_Gt_kI: EACH(D->u = boolOf(A->i > B->i););
            op1_Gt_kU: ONE(D->u = boolOf(I(A->u > B->u)););
            op_Gt_kU: EACH(D->u = boolOf(I(A->u > B->u)););
            op1_Ge_kF: ONE(D->u = boolOf(A->f >= B->f););
            op_Ge_kF: EACH(D->u = boolOf(A->f >= B->f););
            op1_Ge_kD: ONE(D->u = boolOf(A->d >= B->d););
            op_Ge_kD: EACH(D->u = boolOf(A->d >= B->d););
            op1_Ge_kI: ONE(D->u = boolOf(A->i >= B->i););
            op_Ge_kI: EACH(D->u = boolOf(A->i >= B->i););
            op1_Ge_kU: ONE(D->u = boolOf(I(A->u >= B->u)););
            op_Ge_kU: EACH(D->u = boolOf(I(A->u >= B->u)););
            op1_Eq_kF: ONE(D->u = boolOf(A->f == B->f););
            op_Eq_kF: EACH(D->u = boolOf(A->f == B->f););
            op1_Eq_kD: ONE(D->u = boolOf(A->d == B->d););
            op_Eq_kD: EACH(D->u = boolOf(A->d == B->d););
            op1_Eq_kI: op1_Eq_kU: op1_Eq_kB: ONE(D->u = boolOf(A->i == B->i););
            op_Eq_kI: op_Eq_kU: op_Eq_kB: EACH(D->u = boolOf(A->i == B->i););
            op1_Ne_kF: ONE(D->u = boolOf(A->f != B->f););
            op_Ne_kF: EACH(D->u = boolOf(A->f != B->f););
            op1_Ne_kD: ONE(D->u = boolOf(A->d != B->d););
            op_Ne_kD: EACH(D->u = boolOf(A->d != B->d););
            op1_Ne_kI: op1_Ne_kU: op1_Ne_kB: ONE(D->u = boolOf(A->i != B->i););
            op_Ne_kI: op_Ne_kU: op_Ne_kB: EACH(D->u = boolOf(A->i != B->i););

            op1_BitAnd_kI: op1_BitAnd_kU: op1_BitAnd_kB: ONE(D->u = A->u & B->u;);
            op_BitAnd_kI: op_BitAnd_kU: op_BitAnd_kB: EACH(D->u = A->u & B->u;);
            op1_BitOr_kI: op1_BitOr_kU: op1_BitOr_kB: ONE(D->u = A->u | B->u;);
            op_BitOr_kI: op_BitOr_kU: op_BitOr_kB: EACH(D->u = A->u | B->u;);
            op1_BitXor_kI: op1_BitXor_kU: op1_BitXor_kB: ONE(D->u = A->u ^ B->u;);
            op_BitXor_kI: op_BitXor_kU: op_BitXor_kB: EACH(D->u = A->u ^ B->u;);
            op1_BitNot_kI: op1_BitNot_kU: ONE(D->u = ~A->u;);
            op_BitNot_kI: op_BitNot_kU: EACH(D->u = ~A->u;);
            op1_BitNot_kB: ONE(D->u = A->u ^ 1u;);
            op_BitNot_kB: EACH(D->u = A->u ^ 1u;);
            // Shift counts are taken modulo 32, as gallivm masks them (GLSL: undefined past 31).
            op1_Shl_kI: op1_Shl_kU: ONE(D->u = A->u << (B->u & 31u););
            op_Shl_kI: op_Shl_kU: EACH(D->u = A->u << (B->u & 31u););
            op1_Shr_kI: ONE(D->i = A->i >> I(B->u & 31u););
            op_Shr_kI: EACH(D->i = A->i >> I(B->u & 31u););  // arithmetic for int (§5.9)
            op1_Shr_kU: ONE(D->u = A->u >> (B->u & 31u););
            op_Shr_kU: EACH(D->u = A->u >> (B->u & 31u););

            op1_ConvertFrom_kF: op1_ConvertFrom_kD: op1_ConvertFrom_kI: op1_ConvertFrom_kU: op1_ConvertFrom_kB: ONE(convert(*D, BasicType(in.op % 5), *A, in.from););
            op_ConvertFrom_kF: op_ConvertFrom_kD: op_ConvertFrom_kI:
            op_ConvertFrom_kU: op_ConvertFrom_kB:
                EACH(convert(*D, BasicType(in.op % 5), *A, in.from););

            op1_Select_kF: op1_Select_kI: op1_Select_kU: op1_Select_kB: ONE(D->i = (A->u != 0u) ? B->i : C->i;);
            op_Select_kF: op_Select_kI: op_Select_kU: op_Select_kB:
                EACH(D->i = (A->u != 0u) ? B->i : C->i;);
            op1_Select_kD: ONE(D->d = wide(I(A->u != 0u)) ? B->d : C->d;);
            op_Select_kD: EACH(D->d = wide(I(A->u != 0u)) ? B->d : C->d;);

            op1_MaskFromBool_kB: ONE(D->i = 0 - A->i;);
            op_MaskFromBool_kB: EACH(D->i = 0 - A->i;);
            op1_MaskAnd_kB: ONE(D->i = A->i & B->i;);
            op_MaskAnd_kB: EACH(D->i = A->i & B->i;);
            op1_MaskAndNot_kB: ONE(D->i = A->i & ~B->i;);
            op_MaskAndNot_kB: EACH(D->i = A->i & ~B->i;);
            op1_MaskOr_kB: ONE(D->i = A->i | B->i;);
            op_MaskOr_kB: EACH(D->i = A->i | B->i;);
            // The built-ins run inline (program.h), with the table's lane functions.
            op1_Max_kF: ONE(D->f = detail::maxLanes<float>(A->f, B->f););
            op_Max_kF: EACH(D->f = detail::maxLanes<float>(A->f, B->f););
            op1_Min_kF: ONE(D->f = detail::minLanes<float>(A->f, B->f););
            op_Min_kF: EACH(D->f = detail::minLanes<float>(A->f, B->f););
            op1_Clamp_kF: ONE(D->f = detail::minLanes<float>(detail::maxLanes<float>(A->f, B->f), C->f););
            op_Clamp_kF: EACH(D->f = detail::minLanes<float>(detail::maxLanes<float>(A->f, B->f), C->f););
            op1_Mix_kF: ONE(D->f = A->f * (1.0f - C->f) + B->f * C->f;);
            op_Mix_kF: EACH(D->f = A->f * (1.0f - C->f) + B->f * C->f;);  // x·(1 − a) + y·a, as the table
            op1_Abs_kF: ONE(D->u = A->u & 0x7fffffffu;);
            op_Abs_kF: EACH(D->u = A->u & 0x7fffffffu;);  // fabs: the sign bit cleared
            op1_Sqrt_kF: ONE(D->f = detail::sqrtLanes<float>(A->f););
            op_Sqrt_kF: EACH(D->f = detail::sqrtLanes<float>(A->f););
            op1_InverseSqrt_kF: ONE(D->f = 1.0f / detail::sqrtLanes<float>(A->f););
            op_InverseSqrt_kF: EACH(D->f = 1.0f / detail::sqrtLanes<float>(A->f););
            op1_Floor_kF: ONE(D->f = detail::floorLanes<float>(A->f););
            op_Floor_kF: EACH(D->f = detail::floorLanes<float>(A->f););
            op1_Pow_kF: ONE(D->f = pow(A->f, B->f););
            op_Pow_kF: EACH(D->f = pow(A->f, B->f););
            op1_Dot_kF: op_Dot_kF: { OPERANDS();
                F sum = A->f * B->f;
                for (int k = 1; k < in.n; ++k) sum = sum + A[k].f * B[k].f;
                D->f = sum;
                NEXT();
            }
            op1_JumpIfNone_kB: op_JumpIfNone_kB:
                if (!anyOf(regs[aOf(ip)].i)) {
                    ip = code + in.target();
                    DISPATCH();
                }
                NEXT();
            op1_IfBegin_kB: op_IfBegin_kB: {  // the three instructions of an if's head (compact.h fuseIfHeads)
                const I saved = regs[kExec].i;
                regs[dOf(ip)].i = saved;
                regs[kExec].i = saved & regs[bOf(ip)].i;
                if (!anyOf(regs[kExec].i)) {
                    ip = code + in.target();
                    DISPATCH();
                }
                NEXT();
            }
            op1_Jump_kB: op_Jump_kB:
                if (in.target() <= ip - code && ++backwardJumps > kMaxLoopIterations) return false;
                ip = code + in.target();
                DISPATCH();

            op1_Gather_kF: op1_Gather_kI: op1_Gather_kU: op1_Gather_kB: op1_Gather_kD: op_Gather_kF: op_Gather_kI: op_Gather_kU: op_Gather_kB:
            op_Gather_kD: gather(in, regs); NEXT();
            op1_Scatter_kF: op1_Scatter_kI: op1_Scatter_kU: op1_Scatter_kB: op1_Scatter_kD: op_Scatter_kF: op_Scatter_kI: op_Scatter_kU:
            op_Scatter_kB: op_Scatter_kD: scatter(in, regs); NEXT();
            op1_Builtin_kF: op_Builtin_kF: builtin(program, in, regs); NEXT();
            op1_Ddx_kF: op_Ddx_kF: OPERANDS(); D->f = ddx(A->f); NEXT();
            op1_Ddy_kF: op_Ddy_kF: OPERANDS(); D->f = ddy(A->f); NEXT();
            op1_Fwidth_kF: op_Fwidth_kF: { OPERANDS();
                F x = ddx(A->f), y = ddy(A->f);
                D->f = (x < 0 ? -x : x) + (y < 0 ? -y : y);
                NEXT();
            }
            op1_Record_kB: op_Record_kB:
                if (sink && regs[kExec].i[sink->lane] && regs[program.records[size_t(aOf(ip))].guard].i[sink->lane])
                    record(program, program.records[size_t(aOf(ip))], regs, *sink);
                NEXT();
            op1_LoopIteration_kI: op_LoopIteration_kI: OPERANDS(); D->i = D->i + (regs[kExec].i & 1); NEXT();
            op1_SafeNormalize_kF: op_SafeNormalize_kF: safeNormalize(program, in, regs); NEXT();
            op1_End_kB: op_End_kB: return true;
            op1_default: op_default: NEXT();  // the lowering emits no other combination
#undef EACH
#undef EACH_STEP
#undef ONE
#undef NEXT
#undef DISPATCH
#undef OPERANDS
#undef in
}

}  // namespace

void prepareCode(const Program& program, PreparedCode& code) {
    const void* const* table = nullptr;
    run(program, nullptr, 0, nullptr, nullptr, &table);
    code.resize(program.code.size());
    for (size_t i = 0; i < code.size(); ++i) {
        const Instr& in = program.code[i];
        code[i] = {table[in.op + (in.n > 1 ? 245 : 0)], in};
    }
}

PreparedCode prepareCode(const Program& program) {
    PreparedCode code;
    prepareCode(program, code);
    return code;
}

bool execute(const Program& program, const PreparedCode& code, ComponentLanes* regs, const RecordSink* sink) {
    regs[kExec].i = I{} - 1;
    regs[kDiscard].i = I{};
    return run(program, code.data(), code.size(), regs, sink, nullptr);
}

// A program not prepared in advance (the prologues, tests, specialize.cpp's
// one instruction at a time) is prepared per run into this thread's scratch.
bool executeWithMasks(const Program& program, ComponentLanes* regs, const RecordSink* sink) {
    thread_local PreparedCode scratch;
    prepareCode(program, scratch);
    return run(program, scratch.data(), scratch.size(), regs, sink, nullptr);
}

bool execute(const Program& program, ComponentLanes* regs, const RecordSink* sink) {
    regs[kExec].i = I{} - 1;
    regs[kDiscard].i = I{};
    return executeWithMasks(program, regs, sink);
}
#undef PL_COLD


}  // namespace pl::shader
