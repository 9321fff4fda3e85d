// Lowering, part 1: registers and storage, statements and structured control
// flow with lane masks, inlined calls. Operators are lowering_expressions.cpp.
#include <cstring>

#include <glslang/MachineIndependent/localintermediate.h>

#include "shader/lowering_internal.h"
#include "shader/shader_record.h"

namespace pl::shader {

using namespace glslang;
using namespace lowering;

int componentCount(const TType& t) {
    if (t.isArray()) {
        TType element(t, 0);
        return std::max(t.getOuterArraySize(), 1) * componentCount(element);
    }
    if (t.isStruct()) {
        int n = 0;
        for (const TTypeLoc& m : *t.getStruct()) n += componentCount(*m.type);
        return n;
    }
    if (t.isMatrix()) return t.getMatrixCols() * t.getMatrixRows();
    return t.getVectorSize();
}

BasicType basicTypeOf(const TType& t) {
    switch (t.getBasicType()) {
        case EbtFloat: return BasicType::Float;
        case EbtDouble: return BasicType::Double;
        case EbtInt: return BasicType::Int;
        case EbtUint: return BasicType::Uint;
        case EbtBool: return BasicType::Bool;
        case EbtSampler: return BasicType::Int;  // a sampler holds its texture unit (glUniform1i)
        default: return BasicType::Float;
    }
}

void componentTypes(const TType& t, std::vector<BasicType>& out) {
    if (t.isArray()) {
        TType element(t, 0);
        for (int i = 0; i < std::max(t.getOuterArraySize(), 1); ++i) componentTypes(element, out);
    } else if (t.isStruct()) {
        for (const TTypeLoc& m : *t.getStruct()) componentTypes(*m.type, out);
    } else {
        out.insert(out.end(), size_t(componentCount(t)), basicTypeOf(t));
    }
}

namespace lowering {

namespace {

bool supportedBasicType(const TType& t) {
    if (t.isStruct()) {
        for (const TTypeLoc& m : *t.getStruct())
            if (!supportedBasicType(*m.type)) return false;
        return true;
    }
    switch (t.getBasicType()) {
        case EbtFloat: case EbtDouble: case EbtInt: case EbtUint: case EbtBool: case EbtVoid: return true;
        case EbtSampler: {
            // sampler2D (float, not shadow, not an array): lit.frag's base colour texture.
            const TSampler& s = t.getSampler();
            return s.dim == Esd2D && !s.shadow && !s.arrayed && !s.ms && s.type == EbtFloat && !s.isImage();
        }
        default: return false;
    }
}

bool isExternallyVisible(const TType& t) {
    switch (t.getQualifier().storage) {
        case EvqTemporary: case EvqGlobal: case EvqConst: case EvqConstReadOnly: case EvqIn: case EvqOut:
        case EvqInOut:
            return t.getQualifier().builtIn != EbvNone;
        default: return true;
    }
}

}  // namespace

int Lowerer::permanent(int count) {
    int first = program_.registerCount;
    program_.registerCount += count;
    return first;
}

int Lowerer::temp(int count) {
    int first = tempTop_;
    tempTop_ += count;
    tempMax_ = std::max(tempMax_, tempTop_);
    return -(first + 1);
}

int Lowerer::constantBits(BasicType t, uint32_t bits, double d) {
    uint64_t key = 0;
    if (t == BasicType::Double) std::memcpy(&key, &d, sizeof key);
    else key = bits;
    auto it = constants_.find({int(t), key});
    if (it != constants_.end()) return it->second;
    Program::Constant c{permanent(), {}};
    for (int l = 0; l < kLanes; ++l) {
        if (t == BasicType::Double) c.value.d[l] = d;
        else c.value.u[l] = bits;
    }
    program_.constants.push_back(c);
    constants_[{int(t), key}] = c.reg;
    return c.reg;
}

int Lowerer::constant(BasicType t, double value) {
    uint32_t bits = 0;
    switch (t) {
        case BasicType::Float: { float f = float(value); std::memcpy(&bits, &f, 4); break; }
        case BasicType::Int: bits = uint32_t(int32_t(value)); break;
        case BasicType::Uint: bits = uint32_t(value); break;
        case BasicType::Bool: bits = value != 0.0; break;
        case BasicType::Double: break;
    }
    return constantBits(t, bits, value);
}

Value Lowerer::constantValue(const TConstUnionArray& values, const TType& type) {
    Value v;
    componentTypes(type, v.types);
    for (int i = 0; i < int(v.types.size()) && i < values.size(); ++i) {
        const TConstUnion& u = values[i];
        uint32_t bits = 0;
        double d = 0;
        switch (u.getType()) {  // the constant's own type; converted to the component's
            case EbtDouble: case EbtFloat: d = u.getDConst(); break;
            case EbtInt: d = u.getIConst(); break;
            case EbtUint: d = u.getUConst(); break;
            case EbtBool: d = u.getBConst() ? 1 : 0; break;
            default: break;
        }
        switch (v.types[size_t(i)]) {
            case BasicType::Float: { float f = float(d); std::memcpy(&bits, &f, 4); break; }
            case BasicType::Int: bits = u.getType() == EbtUint ? u.getUConst() : uint32_t(int32_t(d)); break;
            case BasicType::Uint: bits = u.getType() == EbtInt ? uint32_t(u.getIConst()) : uint32_t(d); break;
            case BasicType::Bool: bits = d != 0; break;
            case BasicType::Double: break;
        }
        v.regs.push_back(constantBits(v.types[size_t(i)], bits, d));
    }
    return v;
}

void Lowerer::emit(Base op, BasicType t, int d, int a, int b, int c, BasicType from) {
    Instr in;
    in.op = opcode(op, t);
    in.from = from;
    in.d = d;
    in.a = a;
    in.b = b;
    in.c = c;
    program_.code.push_back(in);
}

int Lowerer::symbolRegisters(const TIntermSymbol* s) {
    auto it = symbolRegs_.find(s->getId());
    if (it != symbolRegs_.end()) return it->second;
    const TType& type = s->getType();
    if (!supportedBasicType(type))
        throw Unsupported("'" + std::string(s->getName().c_str()) + "': type " +
                              std::string(type.getCompleteString().c_str()) + " is not supported by the interpreter",
                          s->getLoc());
    int n = componentCount(type);
    int first = permanent(n);
    symbolRegs_[s->getId()] = first;
    if (type.getQualifier().storage == EvqConst && !s->getConstArray().empty()) {
        Value c = constantValue(s->getConstArray(), type);
        for (int i = 0; i < n; ++i) {
            Program::Constant k{first + i, {}};
            for (const Program::Constant& existing : program_.constants)
                if (existing.reg == c.regs[size_t(i)]) k.value = existing.value;
            program_.constants.push_back(k);
        }
    }
    TStorageQualifier storage = type.getQualifier().storage;
    bool global = storage != EvqTemporary && storage != EvqIn && storage != EvqConstReadOnly &&
                  storage != EvqOut && storage != EvqInOut;
    if (global && written_.count(s->getId())) {
        if (writtenGlobalRegister_.size() < size_t(first + n)) writtenGlobalRegister_.resize(size_t(first + n), 0);
        for (int i = first; i < first + n; ++i) writtenGlobalRegister_[size_t(i)] = 1;
    }
    if (isExternallyVisible(type)) {
        GlobalSymbol g;
        g.name = s->getName().c_str();
        g.type = &s->getType();
        g.firstRegister = first;
        g.components = n;
        if (!s->getConstArray().empty()) g.initializer = &s->getConstArray();
        g.staticallyUsed = used_.count(s->getId()) > 0;
        g.written = written_.count(s->getId()) > 0;
        globals_.push_back(g);
    }
    return first;
}

LValue Lowerer::symbolLValue(const TIntermSymbol* s) {
    LValue lv;
    componentTypes(s->getType(), lv.types);
    if (auto alias = aliases_.find(s->getId()); alias != aliases_.end()) {
        for (int r : alias->second) lv.locs.push_back(Location{r});
        return lv;  // never assigned (that is why it is an alias): no root to record
    }
    int first = symbolRegisters(s);
    for (int i = 0; i < int(lv.types.size()); ++i) lv.locs.push_back(Location{first + i});
    lv.root = s;
    return lv;
}

Value Lowerer::fromLValueOfSymbol(const TIntermSymbol* s) {
    LValue lv = symbolLValue(s);
    Value v;
    v.types = lv.types;
    for (const Location& l : lv.locs) v.regs.push_back(l.reg);
    return v;
}

Value Lowerer::valueOfType(const TType& type, bool permanentRegs) {
    Value v;
    componentTypes(type, v.types);
    const int n = int(v.types.size());
    int first = permanentRegs ? permanent(n) : temp(n);
    for (int i = 0; i < n; ++i) v.regs.push_back(permanentRegs ? first + i : first - i);
    return v;
}

Value Lowerer::load(const LValue& lv) {
    Value v;
    v.types = lv.types;
    for (size_t i = 0; i < lv.locs.size(); ++i) {
        const Location& l = lv.locs[i];
        if (l.index == kNoIndex) {
            v.regs.push_back(l.reg);
        } else {
            int t = temp();
            emit(Base::Gather, lv.types[i], t, l.index, l.base + l.reg, l.span - l.reg);
            v.regs.push_back(t);
        }
    }
    return v;
}

bool mayWrite(const LValue& lv, int reg, size_t components) {
    for (size_t k = 0; k < components && k < lv.locs.size(); ++k) {
        const Location& l = lv.locs[k];
        if (l.index == kNoIndex ? l.reg == reg : reg >= l.base && reg < l.base + l.span) return true;
    }
    return false;
}

void Lowerer::store(const LValue& lv, const Value& v, const TSourceLoc& loc, bool masked) {
    if (v.size() != int(lv.locs.size()))
        throw Unsupported("assignment of " + std::to_string(v.size()) + " components to " +
                              std::to_string(lv.locs.size()),
                          loc);
    Value src = v;
    // `v = v.wzyx`: the value is read from registers the store writes. Written
    // component by component in place, v.z would read the v.y just written, so
    // a value that overlaps its destination is copied out first (GLSL 4.50 §5.8:
    // the right side is evaluated before the assignment).
    for (size_t i = 0; i < src.regs.size(); ++i) {
        if (mayWrite(lv, src.regs[i], i)) {  // a component stored before this one is read
            const int copy = temp();
            emit(Base::Mov, src.types[i], copy, src.regs[i]);
            src.regs[i] = copy;
        }
    }
    for (size_t i = 0; i < lv.locs.size(); ++i) {
        BasicType t = lv.types[i];
        int r = src.regs[i];
        if (src.types[i] != t) {
            int c = temp();
            emit(Base::ConvertFrom, t, c, r, 0, 0, src.types[i]);
            r = c;
        }
        const Location& l = lv.locs[i];
        if (l.index == kNoIndex) emit(masked ? Base::MovMasked : Base::Mov, t, l.reg, r);
        else emit(Base::Scatter, t, l.base + l.reg, l.index, r, l.span - l.reg);
    }
    if (lv.root) record(lv, loc);
}

void Lowerer::record(const LValue& lv, const TSourceLoc& loc) {
    if (!recordable_ || !lv.root) return;
    std::string name = lv.root->getName().c_str();
    int offset = 0;
    if (lv.memberType) {
        // A struct's member as "s.a"; an anonymous block's (gl_PerVertex) by its own name.
        name = name.find('@') != std::string::npos ? lv.memberName : name + "." + lv.memberName;
        offset = lv.memberOffset;
    }
    const TType& type = lv.memberType ? *lv.memberType : lv.root->getType();
    if (type.isStruct() || name.find('@') != std::string::npos) return;
    RecordPoint p;
    p.name = name;
    p.shape = ValueShape{basicTypeOf(type), uint8_t(type.isMatrix() ? type.getMatrixCols() : 1),
                         uint8_t(type.isMatrix() ? type.getMatrixRows() : type.getVectorSize())};
    p.firstRegister = symbolRegisters(lv.root) + offset;
    p.components = componentCount(type);
    addRecordPoint(std::move(p), loc);
}

void Lowerer::recordDiscard(const TSourceLoc& loc) {
    if (!recordable_) return;
    RecordPoint p;
    p.name = kDiscardRecordName;
    p.shape = ValueShape{BasicType::Bool, 1, 1};
    p.firstRegister = kDiscard;
    p.components = 1;
    addRecordPoint(std::move(p), loc);
}

void Lowerer::addRecordPoint(RecordPoint p, const TSourceLoc& loc) {
    p.line = loc.line;
    p.piece = loc.string;
    p.guard = recordGuard_;
    for (const FunctionContext& f : functions)
        for (const LoopContext& l : f.loops) {
            p.loopCounters.push_back(l.counter);
            p.loopLines.push_back(l.line);
            p.loopPieces.push_back(l.piece);
        }
    program_.records.push_back(std::move(p));
    emit(Base::Record, BasicType::Bool, 0, int(program_.records.size()) - 1);
}

Value Lowerer::toTemps(const Value& v) {
    Value out;
    out.types = v.types;
    int first = temp(v.size());
    for (int i = 0; i < v.size(); ++i) {
        emit(Base::Mov, v.types[size_t(i)], first - i, v.regs[size_t(i)]);
        out.regs.push_back(first - i);
    }
    return out;
}

Value Lowerer::convertTo(const Value& v, BasicType to) {
    Value out = v;
    for (int i = 0; i < v.size(); ++i) {
        if (v.types[size_t(i)] == to) continue;
        int t = temp();
        emit(Base::ConvertFrom, to, t, v.regs[size_t(i)], 0, 0, v.types[size_t(i)]);
        out.regs[size_t(i)] = t;
        out.types[size_t(i)] = to;
    }
    return out;
}

Value Lowerer::rvalue(TIntermTyped* node) {
    if (auto* s = node->getAsSymbolNode()) return fromLValueOfSymbol(s);
    if (auto* c = node->getAsConstantUnion()) return constantValue(c->getConstArray(), c->getType());
    if (auto* b = node->getAsBinaryNode()) return binary(b);
    if (auto* u = node->getAsUnaryNode()) return unary(u);
    if (auto* a = node->getAsAggregate()) return aggregate(a);
    if (auto* s = node->getAsSelectionNode()) {
        if (s->getBasicType() != EbtVoid) return ternary(s);
        selection(s);
        return {};
    }
    throw Unsupported("expression not supported by the interpreter", node->getLoc());
}

// --- statements -----------------------------------------------------------

void Lowerer::statement(TIntermNode* node) {
    if (!node) return;
    int mark = tempTop_;
    if (auto* agg = node->getAsAggregate(); agg && agg->getOp() == EOpSequence) {
        for (TIntermNode* child : agg->getSequence()) statement(child);
    } else if (auto* sel = node->getAsSelectionNode()) {
        if (sel->getBasicType() == EbtVoid) selection(sel);
        else ternary(sel);
    } else if (auto* l = node->getAsLoopNode()) {
        loop(l);
    } else if (auto* b = node->getAsBranchNode()) {
        branch(b);
    } else if (auto* sw = node->getAsSwitchNode()) {
        switchStatement(sw);
    } else if (auto* t = node->getAsTyped()) {
        rvalue(t);
    }
    tempTop_ = mark;
}

// lv with each dynamic index copied to a register of its own, so that the place
// stays where it was when taken, whatever later stores do to the index variable.
LValue Lowerer::withIndexHeld(LValue lv) {
    std::map<int, int> held;  // index register -> its copy
    for (Location& l : lv.locs) {
        if (l.index == kNoIndex) continue;
        auto [at, fresh] = held.try_emplace(l.index, 0);
        if (fresh) {
            at->second = temp();
            emit(Base::Mov, BasicType::Int, at->second, l.index);
        }
        l.index = at->second;
    }
    return lv;
}

// A user function call, inlined (§6.1.1): arguments are evaluated left to
// right, `in`/`inout` values copied in, the body runs, `out`/`inout`
// parameters are copied back in order.
Value Lowerer::call(TIntermAggregate* node) {
    std::string name = node->getName().c_str();
    auto it = functions_.find(name);
    if (it == functions_.end()) throw Unsupported("call of '" + name + "', which has no body", node->getLoc());
    if (functions.size() > 64) throw Unsupported("calls nested too deeply (recursion?)", node->getLoc());
    TIntermAggregate* def = it->second->getAsAggregate();
    TIntermSequence& params = def->getSequence()[0]->getAsAggregate()->getSequence();
    TIntermNode* body = def->getSequence().size() > 1 ? def->getSequence()[1] : nullptr;
    TIntermSequence& args = node->getSequence();
    std::vector<LValue> outs(args.size());
    std::vector<Value> ins(args.size());
    for (size_t i = 0; i < args.size(); ++i) {
        TStorageQualifier q = params[i]->getAsSymbolNode()->getQualifier().storage;
        if (q == EvqOut || q == EvqInOut) {
            // The argument's place is fixed before the call: `f(i, v[i])` copies
            // back into the v[i] of the old i, whatever the body does to i (§6.1.1).
            outs[i] = withIndexHeld(lvalue(args[i]->getAsTyped()));
        }
        if (q == EvqInOut) ins[i] = toTemps(load(outs[i]));
        else if (q != EvqOut) ins[i] = rvalue(args[i]->getAsTyped());
    }
    std::vector<long long> aliased;
    for (size_t i = 0; i < args.size(); ++i) {
        if (ins[i].regs.empty()) continue;
        const TIntermSymbol* param = params[i]->getAsSymbolNode();
        TStorageQualifier q = param->getQualifier().storage;
        // An `in` parameter the callee never assigns can read the argument's own
        // registers, unless the callee might assign those (a global it writes).
        bool safe = q != EvqInOut && !written_.count(param->getId()) && !aliases_.count(param->getId());
        for (size_t c = 0; c < ins[i].regs.size() && safe; ++c) {
            int r = ins[i].regs[c];
            safe = ins[i].types[c] == basicTypeOf(param->getType()) || param->getType().isStruct();
            if (r >= 0 && size_t(r) < writtenGlobalRegister_.size() && writtenGlobalRegister_[size_t(r)]) safe = false;
        }
        if (safe) {
            aliases_[param->getId()] = ins[i].regs;
            aliased.push_back(param->getId());
            continue;
        }
        ins[i] = toTemps(ins[i]);
        LValue p = symbolLValue(params[i]->getAsSymbolNode());
        p.root = nullptr;
        store(p, ins[i], node->getLoc(), false);
    }
    FunctionContext fc;
    if (const ReturnChain chain = pureFunctions_.count(name) ? returnChain(def, pureFunctions_) : ReturnChain{}; chain.ok) {
        // (lowering_internal.h ReturnChain) kExec stays as it is: no lane returns early.
        // The records after a head are guarded by the lanes that have not returned.
        fc.returned = neverSet_;
        functions.push_back(fc);
        const int outerGuard = recordGuard_;
        std::vector<Value> conditions, values;
        for (const ReturnChain::Head& h : chain.heads) {
            conditions.push_back(toTemps(rvalue(h.condition)));
            values.push_back(toTemps(rvalue(h.value)));
            if (recordable_) {
                const int m = maskOf(*this, conditions.back());
                const int g = temp();
                emit(Base::MaskAndNot, BasicType::Bool, g, recordGuard_, m);
                recordGuard_ = g;
            }
        }
        for (TIntermNode* n : chain.rest) statement(n);
        Value result = rvalue(chain.last);
        recordGuard_ = outerGuard;
        for (size_t j = chain.heads.size(); j-- > 0;) {
            Value r;
            for (int k = 0; k < result.size(); ++k) {
                const int d = temp();
                emit(Base::Select, values[j].types[size_t(k)], d, conditions[j].regs[0], values[j].regs[size_t(k)],
                     result.regs[size_t(k)]);
                r.regs.push_back(d);
                r.types.push_back(values[j].types[size_t(k)]);
            }
            result = r;
        }
        functions.pop_back();
        for (long long id : aliased) aliases_.erase(id);
        return result;
    }
    if (returnsOnlyAtEnd_.count(body)) {
        fc.returned = neverSet_;  // always empty: compact.cpp drops what reads it
    } else {
        fc.returned = temp();
        emit(Base::MaskAndNot, BasicType::Bool, fc.returned, kExec, kExec);
    }
    if (def->getType().getBasicType() != EbtVoid) fc.result = valueOfType(def->getType(), false);
    // A body that no lane leaves early and that cannot discard (nor any
    // function it calls) ends with kExec as it began (each if, loop and switch
    // in it restores its entry, and kExec never holds a discarded lane):
    // nothing to save and restore.
    const bool keepsExec = returnsOnlyAtEnd_.count(body) && !discardingFunctions_.count(name);
    int entry = keepsExec ? kExec : copyExec(*this);
    functions.push_back(fc);
    statement(body);
    Value result = functions.back().result;
    functions.pop_back();
    for (long long id : aliased) aliases_.erase(id);
    if (!keepsExec) emit(Base::MaskAndNot, BasicType::Bool, kExec, entry, kDiscard);
    for (size_t i = 0; i < args.size(); ++i)
        if (!outs[i].locs.empty()) {
            LValue p = symbolLValue(params[i]->getAsSymbolNode());
            store(outs[i], load(p), node->getLoc(), true);
        }
    return result;
}

namespace {
// Finds every symbol that is assigned somewhere: the left of an assignment,
// the operand of ++/--, an out/inout argument (of a user or built-in function).
class WrittenSymbols : public TIntermTraverser {
public:
    std::set<long long> ids;
    std::set<long long> used;  // every symbol named in code, outside the linker objects
    bool discards = false;  // the shader has a `discard` somewhere
    void visitSymbol(TIntermSymbol* s) override { used.insert(s->getId()); }
    bool visitBranch(TVisit, TIntermBranch* node) override {
        discards |= node->getFlowOp() == EOpKill || node->getFlowOp() == EOpTerminateInvocation;
        return true;
    }
    void mark(TIntermTyped* n) {
        while (n) {
            if (auto* s = n->getAsSymbolNode()) {
                ids.insert(s->getId());
                return;
            }
            auto* b = n->getAsBinaryNode();
            n = b ? b->getLeft() : nullptr;
        }
    }
    bool visitBinary(TVisit, TIntermBinary* node) override {
        if (node->modifiesState()) mark(node->getLeft());
        return true;
    }
    bool visitUnary(TVisit, TIntermUnary* node) override {
        switch (node->getOp()) {
            case EOpPostIncrement: case EOpPostDecrement: case EOpPreIncrement: case EOpPreDecrement:
                mark(node->getOperand());
                break;
            default: break;
        }
        return true;
    }
    bool visitAggregate(TVisit, TIntermAggregate* node) override {
        if (node->getOp() == EOpLinkerObjects) return false;  // declarations, not uses
        const TQualifierList& q = node->getQualifierList();
        TIntermSequence& args = node->getSequence();
        for (size_t i = 0; i < q.size() && i < args.size(); ++i)
            if (q[i] == EvqOut || q[i] == EvqInOut) mark(args[i]->getAsTyped());
        if (node->getOp() == EOpFunctionCall && q.empty())  // no list: every argument may be written
            for (TIntermNode* a : args) mark(a->getAsTyped());
        return true;
    }
};
}  // namespace

void Lowerer::run() {
    TIntermAggregate* root = stage_.getTreeRoot() ? stage_.getTreeRoot()->getAsAggregate() : nullptr;
    if (!root) throw Unsupported("the shader has no body", TSourceLoc{});
    WrittenSymbols written;
    root->traverse(&written);
    written_ = std::move(written.ids);
    used_ = std::move(written.used);
    discards_ = written.discards;
    std::vector<TIntermNode*> globalCode;
    for (TIntermNode* child : root->getSequence()) {
        TIntermAggregate* a = child->getAsAggregate();
        if (a && a->getOp() == EOpFunction) {
            functions_[a->getName().c_str()] = a;
            if (a->getSequence().size() > 1 && !unmaskedStores(a->getSequence()[1], unmasked_))
                returnsOnlyAtEnd_.insert(a->getSequence()[1]);
        }
        else if (a && a->getOp() == EOpLinkerObjects) {
            for (TIntermNode* o : a->getSequence())
                if (auto* s = o->getAsSymbolNode()) symbolRegisters(s);
        } else {
            globalCode.push_back(child);  // global initialisers, run before main (§4.3)
        }
    }
    functionFacts(functions_, discardingFunctions_, pureFunctions_);
    auto main = functions_.find("main(");
    if (main == functions_.end()) throw Unsupported("no main()", TSourceLoc{});
    neverSet_ = permanent();
    emit(Base::MaskAndNot, BasicType::Bool, neverSet_, kExec, kExec);
    FunctionContext mainContext;
    mainContext.returned = permanent();
    emit(Base::MaskAndNot, BasicType::Bool, mainContext.returned, kExec, kExec);
    functions.push_back(mainContext);
    for (TIntermNode* n : globalCode) statement(n);
    TIntermAggregate* def = main->second->getAsAggregate();
    if (def->getSequence().size() > 1) statement(def->getSequence()[1]);
    functions.pop_back();
}

LoweredStage Lowerer::take() {
    // Temporaries (negative while lowering) go after the permanent registers.
    const int base = program_.registerCount;
    auto R = [base](int r) { return r >= 0 ? r : base + (-r - 1); };
    for (Instr& in : program_.code) {
        Base b = baseOf(in);
        switch (b) {
            case Base::Jump: break;
            case Base::JumpIfNone: in.a = R(in.a); break;
            case Base::Builtin: case Base::Record: break;
            case Base::Gather: in.d = R(in.d); in.a = R(in.a); in.b = R(in.b); break;
            case Base::Scatter: in.d = R(in.d); in.a = R(in.a); in.b = R(in.b); break;
            case Base::Select: case Base::Clamp: case Base::Mix:
                in.d = R(in.d); in.a = R(in.a); in.b = R(in.b); in.c = R(in.c); break;
            default: in.d = R(in.d); in.a = R(in.a); in.b = R(in.b); break;
        }
    }
    for (BuiltinCall& c : program_.builtinCalls) {
        for (int& r : c.argFirstRegister) r = R(r);
        c.resultFirstRegister = R(c.resultFirstRegister);
    }
    for (RecordPoint& p : program_.records) {
        for (int& r : p.loopCounters) r = R(r);
        p.guard = R(p.guard);
    }
    program_.firstTemporary = base;
    program_.registerCount = base + tempMax_;
    LoweredStage out;
    out.program = std::move(program_);
    out.globals = std::move(globals_);
    return out;
}

}  // namespace lowering

Expected<LoweredStage> lowerStage(TIntermediate& stage, const std::vector<SourcePiece>& pieces, bool recordable) {
    Lowerer L(stage, recordable);
    try {
        L.run();
    } catch (const Unsupported& e) {
        std::string where = e.piece >= 0 && size_t(e.piece) < pieces.size() ? pieces[size_t(e.piece)].name
                                                                          : std::string("<shader>");
        return Error{where + ":" + std::to_string(e.line), e.what(),
                     "the model's interpreter cannot run this shader; the GL engine still can"};
    }
    return L.take();
}

}  // namespace pl::shader
