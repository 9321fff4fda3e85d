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
            in = Instr{opcode(Base::Mov, BasicType::Int), BasicType::Float, 0, in.d, in.a, 0, 0};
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
    p.code = std::move(out);
}

}  // namespace pl::shader
