#include "shader/compact.h"

namespace pl::shader {

namespace {
bool writesRegister(Base b) {
    switch (b) {
        case Base::Jump: case Base::JumpIfNone: case Base::Builtin: case Base::Record: case Base::Scatter:
            return false;
        default: return true;
    }
}
// The instructions not dropped, every jump target moved to its new place (a
// jump to a dropped instruction goes to the next one kept). Shared by the
// passes that remove instructions: foldMoves, hoistInvariant, fuseIfHeads.
std::vector<Instr> withoutDropped(const std::vector<Instr>& code, const std::vector<char>& drop) {
    std::vector<int> newIndex(code.size() + 1);
    std::vector<Instr> out;
    for (size_t i = 0; i < code.size(); ++i) {
        newIndex[i] = int(out.size());
        if (!drop[i]) out.push_back(code[i]);
    }
    newIndex[code.size()] = int(out.size());
    for (Instr& in : out) {
        const Base b = baseOf(in);
        if (b == Base::Jump || b == Base::JumpIfNone || b == Base::IfBegin) in.c = newIndex[size_t(in.c)];
    }
    return out;
}
// Fuses runs of one component-wise operation on consecutive registers (a vec3
// add is three Adds with d, a, b each one register on) into one instruction of
// n components: one dispatch instead of n. Operands step by 1, or by 0 for a
// scalar used by every component. A jump target starts a new run.
std::vector<Instr> fuseRuns(const std::vector<Instr>& code) {
    std::vector<char> target(code.size() + 1, 0);
    for (const Instr& in : code)
        if (baseOf(in) == Base::Jump || baseOf(in) == Base::JumpIfNone || baseOf(in) == Base::IfBegin) target[size_t(in.c)] = 1;
    std::vector<Instr> out;
    std::vector<int> newIndex(code.size() + 1);
    for (size_t i = 0; i < code.size(); ++i) {
        const Instr& x = code[i];
        bool fusable = baseOf(x) < Base::JumpIfNone && x.n == 1;  // (run again after foldMoves)
        const Base xb = baseOf(x);
        bool select = xb == Base::Select || xb == Base::Clamp || xb == Base::Mix;  // three operands
        // Gathers of a vector's components with one index (a[i].xyz): register
        // k of the destination from element k of each of the array's elements,
        // the clamp's bound shrinking by one per component (c − k).
        if (!out.empty() && xb == Base::Gather && !target[i]) {
            Instr& f = out.back();
            const bool outside = x.a < f.d || x.a > f.d + f.n;  // the index is not one of the results
            const bool apart = f.d + f.n + 1 <= f.b || f.d >= f.b + f.c;  // nor are the results in the array
            if (f.op == x.op && f.n < 255 && x.a == f.a && x.sa == f.sa && x.d == f.d + f.n && x.b == f.b + f.n &&
                x.c == f.c - f.n && outside && apart) {
                ++f.n;
                newIndex[i] = int(out.size()) - 1;
                continue;
            }
        }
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
        if (baseOf(in) == Base::Jump || baseOf(in) == Base::JumpIfNone || baseOf(in) == Base::IfBegin) in.c = newIndex[size_t(in.c)];
    return out;
}

// The registers an instruction may read, and those it writes in every lane
// (a masked or partial write is no write here): what foldMoves needs to know
// whether a temporary is read again.
template <class Fn>
void eachRead(const Program& p, const Instr& in, Fn fn) {
    const Base b = baseOf(in);
    auto span = [&](int first, int count) {
        for (int r = first; r < first + count; ++r) fn(r);
    };
    if (componentWise(b)) {
        for (int k = 0; k < in.n; ++k) {
            fn(in.a + k * in.sa);
            fn(in.b + k * in.sb);
            if (threeOperands(b)) fn(in.c + k * in.sc);
            if (b == Base::MovMasked) fn(in.d + k);
        }
        return;
    }
    switch (b) {
        case Base::JumpIfNone: case Base::Ddx: case Base::Ddy: case Base::Fwidth: fn(in.a); break;
        case Base::IfBegin: fn(kExec); fn(in.b); break;  // (only specialize.cpp runs passes after fuseIfHeads)
        case Base::SafeNormalize: {
            const SafeNormalizeOperands& s = p.safeNormalizes[size_t(in.a)];
            span(s.x, in.n);
            fn(s.zero);
            for (int k = 0; k < in.n; ++k) fn(s.fallback + k * s.fallbackStride);
            break;
        }
        case Base::Gather: fn(in.a); span(in.b, in.c); break;  // (n components: within the same span)
        case Base::Scatter: fn(in.a); fn(in.b); span(in.d, in.c); break;
        case Base::Dot: span(in.a, in.n); span(in.b, in.n); break;
        case Base::LoopIteration: fn(in.d); break;
        case Base::Builtin: {
            const BuiltinCall& c = p.builtinCalls[size_t(in.a)];
            for (size_t k = 0; k < c.argFirstRegister.size(); ++k) span(c.argFirstRegister[k], c.argShapes[k].components());
            span(c.resultFirstRegister, c.resultShape.components());
            break;
        }
        case Base::Record: span(0, p.registerCount); break;
        default: break;
    }
}
// The first register and count written in every lane.
std::pair<int, int> fullWrite(const Instr& in) {
    const Base b = baseOf(in);
    if (componentWise(b) && b != Base::MovMasked) return {in.d, in.n};
    if (b == Base::Gather) return {in.d, in.n};
    if (b == Base::Dot || b == Base::Ddx || b == Base::Ddy || b == Base::Fwidth) return {in.d, 1};
    return {0, 0};
}

// Whether registers [first, first + count) may be read on some path from
// instruction `from` before all are written again (the end of the program
// reads no temporary).
bool readAfter(const Program& p, const std::vector<Instr>& code, size_t from, int first, int count) {
    std::vector<char> seen(code.size(), 0);
    std::vector<size_t> todo{from};
    while (!todo.empty()) {
        size_t i = todo.back();
        todo.pop_back();
        if (i >= code.size() || seen[i]) continue;
        seen[i] = 1;
        const Instr& in = code[i];
        bool read = false;
        eachRead(p, in, [&](int r) { read |= r >= first && r < first + count; });
        if (read) return true;
        auto [w, n] = fullWrite(in);
        if (w <= first && w + n >= first + count) continue;  // all rewritten: dead on this path
        const Base b = baseOf(in);
        if (b == Base::Jump || b == Base::JumpIfNone || b == Base::IfBegin) todo.push_back(size_t(in.c));
        if (b != Base::Jump) todo.push_back(i + 1);
    }
    return false;
}

// `t = a op b; v = t` with t a temporary read nowhere else becomes `v = a op b`:
// the lowering computes every expression into temporaries and then stores,
// and a store needs no mask where lowering_scope.cpp says so, which leaves
// these moves (one dispatch each). t may come from several instructions in a
// row (a vec3 built from a Select of two components and one of one).
std::vector<Instr> foldMoves(const Program& p, std::vector<Instr> code) {
    std::vector<char> target(code.size() + 1, 0), drop(code.size(), 0);
    for (const Instr& in : code)
        if (baseOf(in) == Base::Jump || baseOf(in) == Base::JumpIfNone || baseOf(in) == Base::IfBegin) target[size_t(in.c)] = 1;
    auto reads = [&](const Instr& in, int first, int count) {
        bool r = false;
        eachRead(p, in, [&](int x) { r |= x >= first && x < first + count; });
        return r;
    };
    for (size_t i = 1; i < code.size(); ++i) {
        const Instr& m = code[i];
        if (baseOf(m) != Base::Mov || target[i] || (m.n > 1 && m.sa != 1)) continue;
        if (m.op % 5 == int(BasicType::Double) || m.a < p.firstTemporary) continue;
        if (m.d < m.a + m.n && m.a < m.d + m.n) continue;  // v and t overlap
        // The producers: the instructions just before, writing t's registers
        // from the last one down.
        std::vector<size_t> producers;
        int covered = 0;
        for (size_t j = i; j-- > 0 && covered < m.n;) {
            const Instr& q = code[j];
            auto [w, n] = fullWrite(q);
            if (drop[j] || n == 0 || q.op % 5 == int(BasicType::Double) || w + n != m.a + m.n - covered ||
                w < m.a)
                break;
            producers.push_back(j);
            covered += n;
            if (covered < m.n && target[j]) break;  // entered from elsewhere: not all producers ran
        }
        if (covered != m.n) continue;
        bool clash = false;
        for (size_t j : producers) {
            const Instr& q = code[j];
            // Several producers: none may read t or v (one writes what another reads).
            if (producers.size() > 1) clash |= reads(q, m.a, m.n) || reads(q, m.d, m.n);
            // One component-wise producer writes component k after reading its
            // operands' component k: an operand may be v itself, component for component.
            else if (componentWise(baseOf(q))) {
                auto check = [&](int first, uint8_t stride) {
                    for (int k = 0; k < q.n; ++k) {
                        int r = first + k * stride;
                        if (r >= m.d && r < m.d + m.n && !(stride == 1 && first == m.d)) clash = true;
                    }
                };
                check(q.a, q.sa);
                check(q.b, q.sb);
                if (threeOperands(baseOf(q))) check(q.c, q.sc);
            }
        }
        for (int k = 0; k < m.n && !clash; ++k) clash = readAfter(p, code, i + 1, m.a + k, 1);  // each register
        if (clash) continue;
        for (size_t j : producers) code[j].d += m.d - m.a;
        drop[i] = 1;
    }
    return withoutDropped(code, drop);
}

// Every register an instruction may write (masked or partly too).
template <class Fn>
void eachWrite(const Program& p, const Instr& in, Fn fn) {
    const Base b = baseOf(in);
    auto span = [&](int first, int count) {
        for (int r = first; r < first + count; ++r) fn(r);
    };
    if (componentWise(b)) return span(in.d, in.n);
    switch (b) {
        case Base::Gather: span(in.d, in.n); break;
        case Base::Dot: case Base::Ddx: case Base::Ddy: case Base::Fwidth:
        case Base::LoopIteration: fn(in.d); break;
        case Base::Scatter: span(in.d, in.c); break;
        case Base::IfBegin: fn(in.d); fn(kExec); break;
        case Base::SafeNormalize: {
            const SafeNormalizeOperands& s = p.safeNormalizes[size_t(in.a)];
            fn(s.len2), fn(s.gt), fn(s.inv);
            span(s.scaled, in.n);
            span(s.result, in.n);
            break;
        }
        case Base::Builtin: {
            const BuiltinCall& c = p.builtinCalls[size_t(in.a)];
            for (size_t k = 0; k < c.argFirstRegister.size(); ++k) span(c.argFirstRegister[k], c.argShapes[k].components());
            span(c.resultFirstRegister, c.resultShape.components());
            break;
        }
        default: break;
    }
}

// Drops what nothing reads: an instruction whose only effect is to write
// temporaries that no path reads before they are written again (the mask a
// recorded `?:` side guards its records with, in the unrecorded program; a
// copy whose reader was folded away), and a write of kExec that the next
// instruction overwrites whole without reading it (clearing kExec after a
// `return` right before the enclosing if's end restores it).
std::vector<Instr> dropDead(const Program& p, const std::vector<Instr>& code) {
    std::vector<char> drop(code.size(), 0);
    for (size_t i = 0; i + 1 < code.size(); ++i) {
        const Instr& in = code[i];
        const Base b = baseOf(in);
        if (!componentWise(b) && b != Base::Dot && b != Base::Gather) continue;
        const int count = componentWise(b) || b == Base::Gather ? in.n : 1;
        if (in.d >= p.firstTemporary) {
            if (!readAfter(p, code, i + 1, in.d, count)) drop[i] = 1;
            continue;
        }
        const Instr& next = code[i + 1];
        const Base nb = baseOf(next);
        if (in.d != kExec || count != 1 || !componentWise(nb) || nb == Base::MovMasked ||
            next.d != kExec)
            continue;
        bool reads = false;
        eachRead(p, next, [&](int r) { reads |= r == kExec; });
        if (!reads) drop[i] = 1;
    }
    return withoutDropped(code, drop);
}

// `t = i * K; d = a[t]` (K a constant int of 1–255: an array of vec3 or mat4
// indexed by i) becomes one Gather that scales its index by K itself
// (Instr::sa), when t is read nowhere else: the same wrapping product, one
// dispatch less.
std::vector<Instr> scaleGatherIndices(const Program& p, std::vector<Instr> code) {
    std::vector<char> drop(code.size(), 0);
    auto constantInt = [&](int reg, int& value) {
        for (const Program::Constant& c : p.constants)
            if (c.reg == reg) {
                for (int l = 1; l < kLanes; ++l)
                    if (c.value.i[l] != c.value.i[0]) return false;
                value = c.value.i[0];
                return true;
            }
        return false;
    };
    for (size_t j = 1; j < code.size(); ++j) {
        Instr& g = code[j];
        const Instr& m = code[j - 1];
        int k = 0;
        if (baseOf(g) != Base::Gather || g.sa != 1 || m.op != opcode(Base::Mul, BasicType::Int) || m.n != 1 ||
            m.d != g.a || m.d < p.firstTemporary || m.a == m.d || !constantInt(m.b, k) || k < 1 || k > 255)
            continue;
        if (readAfter(p, code, j + 1, m.d, 1)) continue;
        g.a = m.a;
        g.sa = uint8_t(k);
        drop[j - 1] = 1;
    }
    return withoutDropped(code, drop);
}

}  // namespace

std::vector<Instr> hoistInvariant(Program& p, std::vector<char> invariant, std::vector<char> fixed) {
    std::vector<Instr>& code = p.code;
    std::vector<char> target(code.size() + 1, 0), drop(code.size(), 0);
    std::vector<int> writers(size_t(p.registerCount), 0);
    for (const Instr& in : code) eachWrite(p, in, [&](int r) { ++writers[size_t(r)]; });
    for (const Instr& in : code)
        if (baseOf(in) == Base::Jump || baseOf(in) == Base::JumpIfNone) target[size_t(in.c)] = 1;
    auto inRange = [](int x, int first, int count) { return x >= first && x < first + count; };
    std::vector<Instr> prologue;
    for (size_t i = 0; i < code.size(); ++i) {
        Instr& in = code[i];
        const Base b = baseOf(in);
        bool hoist = (componentWise(b) && b != Base::MovMasked) || b == Base::Dot;
        if (hoist) {
            // eachRead counts b of a one-operand instruction too (where it is 0, kExec).
            const int operands = b == Base::Dot ? 2 : unary(b) ? 1 : threeOperands(b) ? 3 : 2;
            const int span = in.n;
            for (int o = 0; o < operands; ++o) {
                const int at = o == 0 ? in.a : o == 1 ? in.b : in.c;
                const int stride = b == Base::Dot ? 1 : o == 0 ? in.sa : o == 1 ? in.sb : in.sc;
                for (int k = 0; k < span; ++k) hoist &= invariant[size_t(at + k * stride)] != 0;
            }
        }
        const int first = in.d, count = b == Base::Dot ? 1 : in.n;
        // A fixed register (an output) is computed in place when this is its only writer.
        bool inPlace = hoist && fixed[size_t(first)];
        for (int r = first; r < first + count && hoist; ++r)
            hoist = r >= kFirstFreeRegister && !invariant[size_t(r)] &&
                    (inPlace ? fixed[size_t(r)] && writers[size_t(r)] == 1 : !fixed[size_t(r)]);
        if (!hoist) continue;
        if (inPlace) {
            for (int r = first; r < first + count; ++r) invariant[size_t(r)] = 1;
            prologue.push_back(in);
            drop[i] = 1;
            continue;
        }
        // The value moves to fresh registers, so that the temporaries the
        // lowering reuses statement after statement stay free: every read of
        // [first, first + count) up to its next full write, in this straight
        // run of code, is renamed; past the run's end it must be dead.
        struct Use {
            size_t at;
            int operand;  // 0 a, 1 b, 2 c
        };
        std::vector<Use> uses;
        bool ok = true, closed = false;
        size_t j = i + 1;
        for (; j < code.size() && ok; ++j) {
            if (target[j]) break;
            const Instr& u = code[j];
            const Base ub = baseOf(u);
            bool reads = false;
            eachRead(p, u, [&](int r) { reads |= inRange(r, first, count); });
            if (reads) {
                // (MovMasked also reads its destination: that must lie outside.)
                const bool masked = ub == Base::MovMasked;
                if (!(componentWise(ub) || ub == Base::Dot || ub == Base::JumpIfNone)) ok = false;
                if (masked && !(u.d + u.n <= first || u.d >= first + count)) ok = false;
                const int span = ub == Base::JumpIfNone ? 1 : u.n;
                const int operands = ub == Base::JumpIfNone ? 1 : threeOperands(ub) ? 3 : 2;
                for (int o = 0; o < operands && ok; ++o) {
                    const int at = o == 0 ? u.a : o == 1 ? u.b : u.c;
                    const int stride = ub == Base::Dot ? 1 : o == 0 ? u.sa : o == 1 ? u.sb : u.sc;
                    const int last = at + (span - 1) * stride;
                    const bool inside = inRange(at, first, count) && inRange(last, first, count);
                    const bool outside = last < first || at >= first + count;
                    if (inside) uses.push_back({j, o});
                    else if (!outside) ok = false;
                }
            }
            bool writes = false;
            eachWrite(p, u, [&](int r) { writes |= inRange(r, first, count); });
            auto [w, n] = fullWrite(u);
            if (w <= first && w + n >= first + count) {
                closed = true;
                break;
            }
            if (writes) ok = false;
            if (ub == Base::Jump || ub == Base::JumpIfNone || ub == Base::End) {
                if (ub != Base::End && readAfter(p, code, size_t(u.c), first, count)) ok = false;
                if (ub != Base::Jump && ub != Base::End && readAfter(p, code, j + 1, first, count)) ok = false;
                closed = true;
                break;
            }
        }
        if (!closed && ok && readAfter(p, code, j, first, count)) ok = false;
        if (!ok) continue;
        const int fresh = p.registerCount;
        p.registerCount += count;
        invariant.resize(size_t(p.registerCount), 1);
        fixed.resize(size_t(p.registerCount), 0);
        for (const Use& u : uses) {
            Instr& x = code[u.at];
            int& at = u.operand == 0 ? x.a : u.operand == 1 ? x.b : x.c;
            at += fresh - first;
        }
        in.d = fresh;
        prologue.push_back(in);
        drop[i] = 1;
    }
    // A jump to a moved instruction goes to the next one kept.
    p.code = fuseRuns(withoutDropped(code, drop));
    prologue.push_back(Instr{opcode(Base::End, BasicType::Bool)});
    return prologue;
}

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
    if (!keepRecording)
        for (int pass = 0; pass < 4; ++pass) {  // a fold can make the move after it foldable
            const size_t before = p.code.size();
            p.code = fuseRuns(scaleGatherIndices(p, dropDead(p, foldMoves(p, p.code))));
            if (p.code.size() == before) break;
        }
    p.code.push_back(Instr{opcode(Base::End, BasicType::Bool)});  // execute() stops there
}

void fuseIfHeads(Program& p) {
    std::vector<Instr>& code = p.code;
    std::vector<char> target(code.size() + 1, 0), drop(code.size(), 0);
    for (const Instr& in : code)
        if (baseOf(in) == Base::Jump || baseOf(in) == Base::JumpIfNone) target[size_t(in.c)] = 1;
    for (size_t i = 0; i + 2 < code.size(); ++i) {
        const Instr &save = code[i], &narrow = code[i + 1], &test = code[i + 2];
        if (baseOf(save) != Base::Mov || save.n != 1 || save.a != kExec || save.d == kExec ||
            save.op % 5 == int(BasicType::Double))
            continue;
        if (narrow.op != opcode(Base::MaskAnd, BasicType::Bool) || narrow.n != 1 || narrow.d != kExec ||
            narrow.a != save.d || narrow.b == kExec || narrow.b == save.d)
            continue;
        if (baseOf(test) != Base::JumpIfNone || test.a != kExec || target[i + 1] || target[i + 2]) continue;
        Instr head{opcode(Base::IfBegin, BasicType::Bool)};
        head.d = save.d;
        head.b = narrow.b;
        head.c = test.c;
        code[i] = head;
        drop[i + 1] = drop[i + 2] = 1;
        i += 2;
    }
    code = withoutDropped(code, drop);
}

void forEachRead(const Program& p, const Instr& in, const std::function<void(int)>& fn) { eachRead(p, in, fn); }
void forEachWrite(const Program& p, const Instr& in, const std::function<void(int)>& fn) { eachWrite(p, in, fn); }
std::vector<Instr> cleanUpSpecialized(const Program& p, std::vector<Instr> code) {
    // dropDead drops what nothing reads in one pass; what only the dropped read goes in the next.
    for (size_t before = code.size() + 1; code.size() < before;) {
        before = code.size();
        code = dropDead(p, code);
    }
    return fuseRuns(dropDead(p, foldMoves(p, code)));
}

void fuseSafeNormalize(Program& p) {
    std::vector<Instr>& code = p.code;
    std::vector<char> target(code.size() + 1, 0), drop(code.size(), 0);
    for (const Instr& in : code)
        if (baseOf(in) == Base::Jump || baseOf(in) == Base::JumpIfNone || baseOf(in) == Base::IfBegin) target[size_t(in.c)] = 1;
    constexpr BasicType kF = BasicType::Float;
    for (size_t i = 0; i + 4 < code.size(); ++i) {
        const Instr &dot = code[i], &gt = code[i + 1], &inv = code[i + 2], &mul = code[i + 3], &sel = code[i + 4];
        const int n = dot.n;
        if (dot.op != opcode(Base::Dot, kF) || dot.a != dot.b || n > 4) continue;
        if (gt.op != opcode(Base::Gt, kF) || gt.n != 1 || gt.a != dot.d) continue;
        if (inv.op != opcode(Base::InverseSqrt, kF) || inv.n != 1 || inv.a != dot.d) continue;
        if (mul.op != opcode(Base::Mul, kF) || mul.n != n || mul.a != dot.a || mul.b != inv.d ||
            (n > 1 && (mul.sa != 1 || mul.sb != 0)))
            continue;
        if (baseOf(sel) != Base::Select || sel.op % 5 == int(BasicType::Double) || sel.n != n || sel.a != gt.d ||
            sel.b != mul.d || (n > 1 && (sel.sa != 0 || sel.sb != 1 || sel.sc > 1)))
            continue;
        if (target[i + 1] || target[i + 2] || target[i + 3] || target[i + 4]) continue;
        SafeNormalizeOperands s;
        s.x = dot.a, s.zero = gt.b, s.len2 = dot.d, s.gt = gt.d, s.inv = inv.d, s.scaled = mul.d, s.result = sel.d;
        s.fallback = sel.c, s.fallbackStride = n > 1 ? sel.sc : 0;
        Instr f{opcode(Base::SafeNormalize, kF)};
        f.n = uint8_t(n);
        f.a = int32_t(p.safeNormalizes.size());
        p.safeNormalizes.push_back(s);
        code[i] = f;
        drop[i + 1] = drop[i + 2] = drop[i + 3] = drop[i + 4] = 1;
        i += 4;
    }
    code = withoutDropped(code, drop);
}

}  // namespace pl::shader
