#include "shader/specialize.h"

#include <algorithm>
#include <cstring>
#include <map>
#include <string>

#include "shader/compact.h"
#include "shader/execute.h"

namespace pl::shader {

namespace {

bool sameBits(const ComponentLanes& a, const ComponentLanes& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool noLane(const ComponentLanes& mask) {
    for (int l = 0; l < kLanes; ++l)
        if (mask.i[l]) return false;
    return true;
}

// An operand field the emitted instruction may point elsewhere (at constants).
struct Operand {
    int32_t* field;
    int count;   // registers read: field + k·stride, k < count
    int stride;  // 0: one register for every component
};

// The walk's budget: unrolled instructions emitted and instructions visited.
constexpr size_t kMaxEmitted = 20000;
constexpr int64_t kMaxSteps = 200000;

class Specializer {
public:
    Specializer(const Program& p, const std::vector<ComponentLanes>& image, const std::vector<char>& known,
                const std::vector<char>& persistent)
        : p_(p), persistent_(persistent), image_(image), value_(image), known_(known), held_(known.size(), 1) {
        one_.builtinCalls = p.builtinCalls;
        one_.registerCount = p.registerCount;
        value_.resize(size_t(p.registerCount));
        persistent_.resize(size_t(p.registerCount), 0);
        persistent_[kDiscard] = 1;
        known_.resize(size_t(p.registerCount), 0);
        held_.resize(size_t(p.registerCount), 1);
        known_[kExec] = known_[kDiscard] = 1;  // execute() starts every batch with all lanes, none discarded
        value_[kExec].i = IntLanes{} - 1;
        value_[kDiscard].i = IntLanes{};
    }

    bool run(SpecializedProgram& result);

private:
    struct Merge {
        size_t branch;   // the original branch instruction
        size_t target;   // where the paths meet (original index)
        size_t emitted;  // the emitted branch, whose target is set at the meeting
        std::vector<int> written;
        std::vector<char> known, held;
        std::vector<ComponentLanes> value;
    };

    // A register of the appended constants holding `v` (one per distinct value).
    int constantFor(const ComponentLanes& v) {
        std::string key(reinterpret_cast<const char*>(&v), sizeof v);
        auto it = constantIndex_.find(key);
        if (it != constantIndex_.end()) return it->second;
        const int reg = p_.registerCount + int(constants_.size());
        constants_.push_back(v);
        constantIndex_.emplace(std::move(key), reg);
        return reg;
    }
    // n consecutive constant registers with the values of registers first…first+n−1.
    int constantBlockFor(int first, int n) {
        if (n == 1) return constantFor(value_[size_t(first)]);
        std::string key;
        for (int k = 0; k < n; ++k) key.append(reinterpret_cast<const char*>(&value_[size_t(first + k)]), sizeof(ComponentLanes));
        key += char(n);
        auto it = constantIndex_.find(key);
        if (it != constantIndex_.end()) return it->second;
        const int reg = p_.registerCount + int(constants_.size());
        for (int k = 0; k < n; ++k) constants_.push_back(value_[size_t(first + k)]);
        constantIndex_.emplace(std::move(key), reg);
        return reg;
    }
    // Writes register r's known value into r itself, so that what runs reads it there.
    void materialize(int r) {
        if (!known_[size_t(r)] || held_[size_t(r)]) return;
        Instr m{opcode(Base::Mov, BasicType::Double)};  // all 64 bytes
        m.d = r;
        m.a = constantFor(value_[size_t(r)]);
        out_.push_back(m);
        held_[size_t(r)] = 1;
    }

    // The operands an instruction reads through its fields, and the registers it reads besides.
    void operandsOf(Instr& in, std::vector<Operand>& fields, std::vector<int>& implicit) const {
        const Base b = baseOf(in);
        auto span = [&](int first, int count) {
            for (int r = first; r < first + count; ++r) implicit.push_back(r);
        };
        if (componentWise(b)) {
            const int n = in.n;
            fields.push_back({&in.a, n, n > 1 ? in.sa : 0});
            if (b == Base::MovMasked) {
                span(in.d, n);
                implicit.push_back(kExec);
                return;
            }
            if (!unary(b)) fields.push_back({&in.b, n, n > 1 ? in.sb : 0});
            if (threeOperands(b)) fields.push_back({&in.c, n, n > 1 ? in.sc : 0});
            return;
        }
        switch (b) {
            case Base::Dot: fields.push_back({&in.a, in.n, 1}); fields.push_back({&in.b, in.n, 1}); break;
            case Base::Ddx: case Base::Ddy: case Base::Fwidth: case Base::JumpIfNone: fields.push_back({&in.a, 1, 0}); break;
            case Base::IfBegin: fields.push_back({&in.b, 1, 0}); implicit.push_back(kExec); break;
            case Base::Gather: fields.push_back({&in.a, 1, 0}); span(in.b, in.c); break;
            case Base::Scatter:
                fields.push_back({&in.a, 1, 0});
                fields.push_back({&in.b, 1, 0});
                span(in.d, in.c);
                implicit.push_back(kExec);
                break;
            default:  // Builtin: its arguments and result registers as they are (execute.cpp)
                forEachRead(p_, in, [&](int r) { implicit.push_back(r); });
                implicit.push_back(kExec);
                break;
        }
    }
    bool allKnown(const std::vector<Operand>& fields, const std::vector<int>& implicit) const {
        for (const Operand& o : fields)
            for (int k = 0; k < (o.stride ? o.count : 1); ++k)
                if (!known_[size_t(*o.field + k * o.stride)]) return false;
        for (int r : implicit)
            if (!known_[size_t(r)]) return false;
        return true;
    }
    // Emits `in` to run per batch: each operand reads a register that holds its value.
    void emit(Instr in) {
        std::vector<Operand> fields;
        std::vector<int> implicit;
        operandsOf(in, fields, implicit);
        for (int r : implicit) materialize(r);
        for (const Operand& o : fields) {
            const int count = o.stride ? o.count : 1;
            bool held = true, known = true;
            for (int k = 0; k < count; ++k) {
                const size_t r = size_t(*o.field + k * o.stride);
                held &= bool(held_[r]) || !known_[r];
                known &= bool(known_[r]);
            }
            if (held) continue;
            if (known && (o.stride == 0 || o.stride == 1)) {
                *o.field = constantBlockFor(*o.field, count);
                continue;
            }
            for (int k = 0; k < count; ++k) materialize(*o.field + k * o.stride);
        }
        out_.push_back(in);
    }
    void forget(int r) {
        known_[size_t(r)] = 0;
        held_[size_t(r)] = 1;
    }
    // Evaluates `in` on the known values (every operand known).
    void evaluate(const Instr& in) {
        std::vector<std::pair<int, ComponentLanes>> before;
        forEachWrite(p_, in, [&](int r) { before.push_back({r, value_[size_t(r)]}); });
        one_.code = {in, Instr{opcode(Base::End, BasicType::Bool)}};
        executeWithMasks(one_, value_.data(), nullptr);
        for (const auto& [r, old] : before) {
            // A register that already held these very bits still does (kExec
            // narrowed by a loop test that every lane passes).
            const bool unchanged = known_[size_t(r)] && held_[size_t(r)] && sameBits(old, value_[size_t(r)]);
            known_[size_t(r)] = 1;
            held_[size_t(r)] = unchanged;
        }
    }
    std::vector<int> writtenBetween(size_t from, size_t to) const {
        std::vector<char> seen(size_t(p_.registerCount), 0);
        std::vector<int> written;
        for (size_t i = from; i < to; ++i)
            forEachWrite(p_, p_.code[i], [&](int r) {
                if (!seen[size_t(r)]) written.push_back(r), seen[size_t(r)] = 1;
            });
        return written;
    }
    // A branch the uniforms do not decide: both paths go on, meeting at `target`.
    void openMerge(size_t branch, size_t target) {
        Merge m;
        m.branch = branch;
        m.target = target;
        m.emitted = out_.size() - 1;
        m.written = writtenBetween(branch + 1, target);
        m.known = known_;
        m.held = held_;
        m.value = value_;
        merges_.push_back(std::move(m));
    }
    void closeMerge() {
        Merge m = std::move(merges_.back());
        merges_.pop_back();
        for (int r : m.written) {
            const size_t i = size_t(r);
            const bool same = known_[i] && m.known[i] && sameBits(value_[i], m.value[i]);
            materialize(r);  // this path's value into the register (the other path's was before the branch)
            if (!same) forget(r);
        }
        // A register known on both paths is held only if it is on both: one
        // written inside the branch (for an instruction there) is not on the other.
        for (size_t i = 0; i < held_.size(); ++i)
            if (known_[i] && m.known[i] && !m.held[i]) held_[i] = 0;
        out_[m.emitted].c = int32_t(out_.size());
    }
    // Before a branch kept: what its region may overwrite holds its known value.
    // Runs of consecutive registers are one move of n components each.
    void materializeWritten(size_t from, size_t to) {
        std::vector<int> regs;
        for (int r : writtenBetween(from, to))
            if (known_[size_t(r)] && !held_[size_t(r)]) regs.push_back(r);
        std::sort(regs.begin(), regs.end());
        for (size_t i = 0; i < regs.size();) {
            size_t j = i + 1;
            while (j < regs.size() && regs[j] == regs[j - 1] + 1 && j - i < 255) ++j;
            Instr m{opcode(Base::Mov, BasicType::Double)};
            m.n = uint8_t(j - i);
            m.d = regs[i];
            m.a = constantBlockFor(regs[i], int(j - i));
            out_.push_back(m);
            for (size_t k = i; k < j; ++k) held_[size_t(regs[k])] = 1;
            i = j;
        }
    }
    bool jumpTo(size_t& ip, size_t target) {
        if (!merges_.empty()) {
            if (target > ip && merges_.back().target < target) return false;  // out of a kept branch
            if (target <= ip && merges_.back().branch >= target) return false;  // a loop with a kept exit
        }
        ip = target;
        return true;
    }

    const Program& p_;
    std::vector<char> persistent_;
    const std::vector<ComponentLanes>& image_;
    std::vector<ComponentLanes> value_;
    std::vector<char> known_, held_;  // held: the register holds the known value when the batch gets there
    std::vector<ComponentLanes> constants_;
    std::map<std::string, int> constantIndex_;
    std::vector<Instr> out_;
    std::vector<Merge> merges_;
    Program one_;
};

bool Specializer::run(SpecializedProgram& result) {
    const std::vector<Instr>& code = p_.code;
    size_t ip = 0;
    int64_t steps = 0;
    while (true) {
        if (++steps > kMaxSteps || out_.size() > kMaxEmitted || ip >= code.size()) return false;
        while (!merges_.empty() && merges_.back().target == ip) closeMerge();
        if (!merges_.empty() && merges_.back().target < ip) return false;
        Instr in = code[ip];
        const Base b = baseOf(in);
        switch (b) {
            case Base::End: {
                if (!merges_.empty()) return false;
                for (int r = 0; r < p_.registerCount; ++r)  // globals, outputs, kDiscard
                    if (persistent_[size_t(r)]) materialize(r);
                out_.push_back(in);
                Program& sp = result.program;
                sp = p_;
                sp.code = std::move(out_);
                sp.registerCount = p_.registerCount + int(constants_.size());
                sp.code = cleanUpSpecialized(sp, std::move(sp.code));
                fuseSafeNormalize(sp);
                // The image as it was: a register read before any write in a run
                // (a global) starts as in the unspecialized run; what this walk
                // knows but did not write is read from the constants only.
                result.image = image_;
                result.image.resize(size_t(p_.registerCount));
                result.image.insert(result.image.end(), constants_.begin(), constants_.end());
                return true;
            }
            case Base::Record: case Base::LoopIteration: case Base::SafeNormalize: return false;
            case Base::Jump:
                if (!jumpTo(ip, size_t(in.c))) return false;
                continue;
            case Base::JumpIfNone:
                if (known_[size_t(in.a)]) {
                    if (noLane(value_[size_t(in.a)])) {
                        if (!jumpTo(ip, size_t(in.c))) return false;
                    } else {
                        ++ip;
                    }
                    continue;
                }
                if (size_t(in.c) <= ip) return false;
                materializeWritten(ip + 1, size_t(in.c));
                emit(in);
                openMerge(ip, size_t(in.c));
                ++ip;
                continue;
            case Base::IfBegin: {
                const bool execKnown = known_[kExec];
                const ComponentLanes saved = value_[kExec];
                if (execKnown && known_[size_t(in.b)]) {
                    value_[size_t(in.d)] = saved;
                    known_[size_t(in.d)] = 1, held_[size_t(in.d)] = 0;
                    value_[kExec].i = saved.i & value_[size_t(in.b)].i;
                    held_[kExec] = 0;
                    if (noLane(value_[kExec])) {
                        if (!jumpTo(ip, size_t(in.c))) return false;
                    } else {
                        ++ip;
                    }
                    continue;
                }
                if (size_t(in.c) <= ip) return false;
                materializeWritten(ip + 1, size_t(in.c));
                emit(in);
                forget(in.d);
                if (execKnown) value_[size_t(in.d)] = saved, known_[size_t(in.d)] = 1;  // written by the run: held
                forget(kExec);
                openMerge(ip, size_t(in.c));
                ++ip;
                continue;
            }
            default: break;
        }
        // Simplifications by a known operand.
        if (b == Base::MovMasked && known_[kExec] && !noLane(value_[kExec])) {
            bool full = true;
            for (int l = 0; l < kLanes; ++l) full &= value_[kExec].i[l] == -1;
            if (full) in.op = uint16_t(opcode(Base::Mov, BasicType(in.op % 5)));
        }
        if (b == Base::Select) {
            const int count = in.n > 1 && in.sa ? in.n : 1;
            bool decided = true, first = false;
            for (int k = 0; k < count && decided; ++k) {
                const size_t r = size_t(in.a + k * in.sa);
                if (!known_[r]) decided = false;
                else
                    for (int l = 0; l < kLanes && decided; ++l) {
                        const bool v = value_[r].u[l] != 0u;
                        if (k == 0 && l == 0) first = v;
                        else if (v != first) decided = false;
                    }
            }
            if (decided) {
                Instr m{opcode(Base::Mov, BasicType(in.op % 5))};
                m.n = in.n, m.d = in.d;
                m.a = first ? in.b : in.c;
                m.sa = first ? in.sb : in.sc;
                in = m;
            }
        }
        if (baseOf(in) == Base::Gather && known_[size_t(in.a)]) {
            const int32_t index = int32_t(uint32_t(value_[size_t(in.a)].i[0]) * uint32_t(in.sa));
            bool uniform = true;
            for (int l = 1; l < kLanes; ++l)
                uniform &= int32_t(uint32_t(value_[size_t(in.a)].i[l]) * uint32_t(in.sa)) == index;
            const int at = std::max(index, 0);
            if (uniform && at <= in.c - in.n) {  // the n components consecutive, none clamped
                Instr m{opcode(Base::Mov, BasicType(in.op % 5))};
                m.n = in.n, m.d = in.d, m.a = in.b + at, m.sa = 1;
                in = m;
            }
        }
        std::vector<Operand> fields;
        std::vector<int> implicit;
        Instr probe = in;
        operandsOf(probe, fields, implicit);
        const Base nb = baseOf(in);
        if (nb != Base::Builtin && nb != Base::Scatter && allKnown(fields, implicit)) {
            evaluate(in);
        } else {
            emit(in);
            forEachWrite(p_, in, [&](int r) { forget(r); });
        }
        ++ip;
    }
}

}  // namespace

bool specializeProgram(const Program& program, const std::vector<ComponentLanes>& image,
                       const std::vector<char>& known, const std::vector<char>& persistent, SpecializedProgram& out) {
    if (program.code.empty()) return false;
    Specializer s(program, image, known, persistent);
    return s.run(out);
}

}  // namespace pl::shader
