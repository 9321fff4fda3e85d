#include "shader/compact.h"

namespace pl::shader {

namespace {
Base baseOf(const Instr& in) { return Base(in.op / 5); }
bool writesRegister(Base b) {
    switch (b) {
        case Base::Jump: case Base::JumpIfNone: case Base::Builtin: case Base::Record: case Base::Scatter:
            return false;
        default: return true;
    }
}
// Fuses runs of one component-wise operation on consecutive registers (a vec3
// add is three Adds with d, a, b each one register on) into one instruction of
// n components: one dispatch instead of n. Operands step by 1, or by 0 for a
// scalar used by every component. A jump target starts a new run.
std::vector<Instr> fuseRuns(const std::vector<Instr>& code) {
    std::vector<char> target(code.size() + 1, 0);
    for (const Instr& in : code)
        if (baseOf(in) == Base::Jump || baseOf(in) == Base::JumpIfNone) target[size_t(in.c)] = 1;
    std::vector<Instr> out;
    std::vector<int> newIndex(code.size() + 1);
    for (size_t i = 0; i < code.size(); ++i) {
        const Instr& x = code[i];
        bool fusable = baseOf(x) < Base::JumpIfNone;
        bool select = baseOf(x) == Base::Select;
        if (!out.empty() && fusable && !target[i]) {
            Instr& f = out.back();
            auto step = [&](int first, int next, uint8_t& stride) {
                if (f.n == 1) {
                    int s = next - first;
                    if (s != 0 && s != 1) return false;
                    stride = uint8_t(s);
                    return true;
                }
                return next == first + f.n * stride;
            };
            Instr g = f;
            if (f.op == x.op && f.from == x.from && f.n < 255 && x.d == f.d + f.n && step(f.a, x.a, g.sa) &&
                step(f.b, x.b, g.sb) && (select ? step(f.c, x.c, g.sc) : x.c == f.c)) {
                g.n = uint8_t(f.n + 1);
                if (!select) g.sc = 0;
                f = g;
                newIndex[i] = int(out.size()) - 1;
                continue;
            }
        }
        newIndex[i] = int(out.size());
        Instr y = x;
        if (!select) y.sc = 0;
        out.push_back(y);
    }
    newIndex[code.size()] = int(out.size());
    for (Instr& in : out)
        if (baseOf(in) == Base::Jump || baseOf(in) == Base::JumpIfNone) in.c = newIndex[size_t(in.c)];
    return out;
}

}  // namespace

void compactProgram(Program& p, bool keepRecording) {
    // Registers written only by "x & ~x" (how the lowering clears a mask) are always empty.
    std::vector<char> zero(size_t(p.registerCount), 1);
    for (const BuiltinCall& c : p.builtinCalls)
        for (int r = c.resultFirstRegister; r < c.resultFirstRegister + c.resultShape.components(); ++r)
            zero[size_t(r)] = 0;
    for (const Instr& in : p.code) {
        Base b = baseOf(in);
        if (b == Base::Scatter || b == Base::Builtin) {
            // Scatter writes somewhere in a span; builtins write their result (done above)
            // and out arguments: treat every register they might touch as non-zero.
            if (b == Base::Scatter)
                for (int r = in.d; r < in.d + in.c; ++r) zero[size_t(r)] = 0;
            else
                for (size_t k = 0; k < p.builtinCalls[size_t(in.a)].argFirstRegister.size(); ++k) {
                    const BuiltinCall& c = p.builtinCalls[size_t(in.a)];
                    for (int r = c.argFirstRegister[k]; r < c.argFirstRegister[k] + c.argShapes[k].components(); ++r)
                        zero[size_t(r)] = 0;
                }
            continue;
        }
        if (!writesRegister(b)) continue;
        bool clears = b == Base::MaskAndNot && in.a == in.b;
        if (!clears) zero[size_t(in.d)] = 0;
    }
    zero[kExec] = 0;  // set to all lanes by execute()
    for (const Program::Constant& c : p.constants) zero[size_t(c.reg)] = 0;

    std::vector<char> keep(p.code.size(), 1);
    for (size_t i = 0; i < p.code.size(); ++i) {
        Instr& in = p.code[i];
        Base b = baseOf(in);
        if (!keepRecording && (b == Base::Record || b == Base::LoopIteration)) keep[i] = 0;
        if ((b == Base::MaskAndNot || b == Base::MaskOr) && in.a != in.b && zero[size_t(in.b)])
            in = Instr{opcode(Base::Mov, BasicType::Int), BasicType::Float, 1, in.d, in.a, 0, 0};
        b = baseOf(in);
        if (b == Base::Mov && in.d == in.a) keep[i] = 0;
        // A cleared mask that is always empty anyway (its only writes are clears).
        if (b == Base::MaskAndNot && in.a == in.b && zero[size_t(in.d)] && in.d != kExec) keep[i] = 0;
    }
    // New positions; a jump to a removed instruction goes to the next kept one.
    std::vector<int> newIndex(p.code.size() + 1);
    int n = 0;
    for (size_t i = 0; i < p.code.size(); ++i) {
        newIndex[i] = n;
        n += keep[i];
    }
    newIndex[p.code.size()] = n;
    std::vector<Instr> out;
    out.reserve(size_t(n));
    for (size_t i = 0; i < p.code.size(); ++i) {
        if (!keep[i]) continue;
        Instr in = p.code[i];
        Base b = baseOf(in);
        if (b == Base::Jump || b == Base::JumpIfNone) in.c = newIndex[size_t(in.c)];
        out.push_back(in);
    }
    p.code = fuseRuns(out);
}

}  // namespace pl::shader
