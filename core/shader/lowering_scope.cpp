// Lowering, part 5: which stores need no execution mask.
//
// A store to a variable is masked by kExec (program.h) so that lanes that do
// not execute it keep their value. A lane can only ever see that value again
// if it reads the variable later, so a store may write all eight lanes when
// every lane it would wrongly overwrite is one that never reads the variable
// again. That holds for a local variable at the level of the innermost block
// S that holds all its uses, once S has given it a whole value:
//   - Within one run of S, kExec only loses lanes: `return`, `discard`,
//     `break` and `continue` remove lanes, and the end of an `if` or a loop
//     inside S restores kExec to its entry minus those (lowering_control.cpp).
//     A lane that left never comes back during this run of S; the variable's
//     uses are all in S, so it never reads the value again.
//   - A lane outside kExec when S starts reads nothing in S.
//   - The first use in S is `x = e;` as a statement of S (or of a plain
//     block or declaration in S), e not
//     reading x: every run of S (each loop iteration, each inlined call)
//     gives x a new whole value before reading it; what a lane left in x in an
//     earlier run is never read.
// A switch body is excluded: its case labels add lanes back (fall-through).
// The same holds for a function's only `return e;` as its last statement:
// the result is a temporary that the caller reads in its active lanes only.
// (GLSL 4.60 §4.2.2: a variable's scope is its block; glslang's AST keeps no
// declaration node without an initializer, hence the block of all uses.)
#include <map>

#include <glslang/MachineIndependent/localintermediate.h>

#include "shader/lowering_internal.h"

namespace pl::shader::lowering {

using namespace glslang;

namespace {

// Every use of each local variable with the nodes above it (outermost first),
// in the order of the tree, which is the order of execution of statements.
class LocalUses : public TIntermTraverser {
public:
    std::map<long long, std::vector<std::vector<TIntermNode*>>> paths;
    int returns = 0;
    void visitSymbol(TIntermSymbol* s) override {
        if (s->getQualifier().storage != EvqTemporary) return;
        paths[s->getId()].emplace_back(path.begin(), path.end());
    }
    bool visitBranch(TVisit, TIntermBranch* b) override {
        returns += b->getFlowOp() == EOpReturn;
        return true;
    }
};

bool isSequence(const TIntermNode* n) {
    const TIntermAggregate* a = const_cast<TIntermNode*>(n)->getAsAggregate();
    return a && a->getOp() == EOpSequence;
}

// `x = e` or `x op= e` with x the whole variable `id`.
bool assignsWhole(TIntermNode* n, long long id, bool compoundToo) {
    TIntermBinary* b = n->getAsBinaryNode();
    if (!b || !(b->getOp() == EOpAssign || (compoundToo && b->modifiesState()))) return false;
    TIntermSymbol* s = b->getLeft()->getAsSymbolNode();
    return s && s->getId() == id;
}

// Whether the use's parent (path.back()) is a statement of the block at
// path[block] or of blocks nested in it without control flow: a declaration
// `vec3 a = e;` is a sequence of its own in glslang's AST, and a `{ … }` runs
// with the kExec of its enclosing block.
bool statementOf(const std::vector<TIntermNode*>& path, size_t block) {
    if (path.size() < block + 2) return false;
    for (size_t k = block + 1; k + 1 < path.size(); ++k)
        if (!isSequence(path[k])) return false;
    return true;
}

}  // namespace

bool unmaskedStores(TIntermNode* body, std::set<const TIntermNode*>& out) {
    if (!body) return false;
    LocalUses uses;
    body->traverse(&uses);
    for (const auto& [id, paths] : uses.paths) {
        const std::vector<TIntermNode*>& first = paths.front();
        size_t common = first.size();
        for (const auto& p : paths) {
            size_t k = 0;
            while (k < common && k < p.size() && p[k] == first[k]) ++k;
            common = k;
        }
        // S: the innermost block above every use; the first use must be a statement of S.
        size_t s = common;
        while (s > 0 && !isSequence(first[s - 1])) --s;
        if (s == 0) continue;
        const size_t block = s - 1;
        if (block > 0 && first[block - 1]->getAsSwitchNode()) continue;
        if (!statementOf(first, block) || !assignsWhole(first.back(), id, false)) continue;
        TIntermNode* init = first.back();
        bool readsItself = false;
        for (size_t k = 1; k < paths.size(); ++k)
            for (TIntermNode* n : paths[k]) readsItself |= n == init;
        if (readsItself) continue;
        out.insert(init);
        for (const auto& p : paths)  // later whole assignments that are statements of S
            if (statementOf(p, block) && assignsWhole(p.back(), id, true)) out.insert(p.back());
    }
    // A function's only return, its last statement.
    if (uses.returns == 0) return false;
    TIntermAggregate* seq = body->getAsAggregate();
    if (uses.returns == 1 && seq && seq->getOp() == EOpSequence && !seq->getSequence().empty())
        if (TIntermBranch* b = seq->getSequence().back()->getAsBranchNode(); b && b->getFlowOp() == EOpReturn) {
            out.insert(b);
            return false;
        }
    return true;
}

namespace {
// Anything in an expression that a lane outside kExec must not do: assign,
// ++/--, call a user function that is not pure (it may write globals or
// discard, or loop), pass an out/inout argument to a built-in.
class Effects : public TIntermTraverser {
public:
    explicit Effects(const std::set<std::string>* pure) : pure_(pure) {}
    const std::set<std::string>* pure_;
    bool found = false;
    bool visitBinary(TVisit, TIntermBinary* node) override {
        found |= node->modifiesState();
        return !found;
    }
    bool visitUnary(TVisit, TIntermUnary* node) override {
        found |= node->modifiesState();
        return !found;
    }
    bool visitAggregate(TVisit, TIntermAggregate* node) override {
        found |= node->getOp() == EOpFunctionCall && !(pure_ && pure_->count(node->getName().c_str()));
        for (TStorageQualifier q : node->getQualifierList()) found |= q == EvqOut || q == EvqInOut;
        return !found;
    }
    bool visitSelection(TVisit, TIntermSelection*) override { return true; }
    bool visitBranch(TVisit, TIntermBranch*) override { return !(found = true); }
    bool visitLoop(TVisit, TIntermLoop*) override { return !(found = true); }
    bool visitSwitch(TVisit, TIntermSwitch*) override { return !(found = true); }
};
}  // namespace

bool hasEffects(TIntermNode* expression, const std::set<std::string>* pureFunctions) {
    Effects e(pureFunctions);
    expression->traverse(&e);
    return e.found;
}

namespace {
// What one function body does by itself: the functions it calls, whether it
// discards, loops, or writes anything but its own locals and `in` parameters.
class BodyFacts : public TIntermTraverser {
public:
    std::set<std::string> callees;
    bool discards = false, loops = false, writesOutside = false;
    void mark(TIntermTyped* n) {
        while (n) {
            if (auto* s = n->getAsSymbolNode()) {
                const TStorageQualifier q = s->getQualifier().storage;
                writesOutside |= !(q == EvqTemporary || q == EvqIn || q == EvqConstReadOnly);
                return;
            }
            auto* b = n->getAsBinaryNode();
            n = b ? b->getLeft() : nullptr;
        }
        writesOutside = true;  // an l-value of a form not followed here
    }
    bool visitBranch(TVisit, TIntermBranch* b) override {
        discards |= b->getFlowOp() == EOpKill || b->getFlowOp() == EOpTerminateInvocation ||
                    b->getFlowOp() == EOpDemote;
        return true;
    }
    bool visitLoop(TVisit, TIntermLoop*) override { return loops = true; }
    bool visitBinary(TVisit, TIntermBinary* node) override {
        if (node->modifiesState()) mark(node->getLeft());
        return true;
    }
    bool visitUnary(TVisit, TIntermUnary* node) override {
        if (node->modifiesState()) mark(node->getOperand());
        return true;
    }
    bool visitAggregate(TVisit, TIntermAggregate* node) override {
        if (node->getOp() == EOpFunctionCall) callees.insert(node->getName().c_str());
        const TQualifierList& q = node->getQualifierList();
        TIntermSequence& args = node->getSequence();
        for (size_t i = 0; i < q.size() && i < args.size(); ++i)
            if (q[i] == EvqOut || q[i] == EvqInOut) mark(args[i]->getAsTyped());
        return true;
    }
};
}  // namespace

namespace {
class LoopBranches : public TIntermTraverser {
public:
    bool breaks = false, continues = false;
    bool visitLoop(TVisit, TIntermLoop*) override { return false; }  // its own break/continue
    bool visitBranch(TVisit, TIntermBranch* b) override {
        breaks |= b->getFlowOp() == EOpBreak;  // (one of a switch in the body too: counted, harmlessly)
        continues |= b->getFlowOp() == EOpContinue;
        return true;
    }
};
class Discards : public TIntermTraverser {
public:
    explicit Discards(const std::set<std::string>& discarding) : discarding_(discarding) {}
    const std::set<std::string>& discarding_;
    bool found = false;
    bool visitBranch(TVisit, TIntermBranch* b) override {
        found |= b->getFlowOp() == EOpKill || b->getFlowOp() == EOpTerminateInvocation || b->getFlowOp() == EOpDemote;
        return true;
    }
    bool visitAggregate(TVisit, TIntermAggregate* node) override {
        found |= node->getOp() == EOpFunctionCall && discarding_.count(node->getName().c_str());
        return true;
    }
};
}  // namespace

namespace {
// `return e;` alone, or as the only statement of a block.
TIntermBranch* returnOf(TIntermNode* n) {
    if (!n) return nullptr;
    if (TIntermAggregate* a = n->getAsAggregate(); a && a->getOp() == EOpSequence && a->getSequence().size() == 1)
        n = a->getSequence()[0];
    TIntermBranch* b = n->getAsBranchNode();
    return b && b->getFlowOp() == EOpReturn && b->getExpression() ? b : nullptr;
}
bool sameShape(const TType& a, const TType& b) {
    return a.getBasicType() == b.getBasicType() && !a.isStruct() && !b.isStruct() && !a.isArray() && !b.isArray() &&
           a.computeNumComponents() == b.computeNumComponents();
}
}  // namespace

ReturnChain returnChain(TIntermAggregate* def, const std::set<std::string>& pureFunctions) {
    ReturnChain r;
    TIntermAggregate* seq = def->getSequence().size() > 1 && def->getSequence()[1] ? def->getSequence()[1]->getAsAggregate() : nullptr;
    if (!seq || seq->getOp() != EOpSequence || seq->getSequence().size() < 2) return r;
    const TIntermSequence& s = seq->getSequence();
    size_t k = 0;
    for (; k + 1 < s.size(); ++k) {
        TIntermSelection* sel = s[k]->getAsSelectionNode();
        TIntermBranch* ret = sel && !sel->getFalseBlock() ? returnOf(sel->getTrueBlock()) : nullptr;
        if (!ret || hasEffects(sel->getCondition(), &pureFunctions) ||
            hasEffects(ret->getExpression(), &pureFunctions) || !sameShape(ret->getExpression()->getType(), def->getType()))
            break;
        r.heads.push_back({sel->getCondition(), ret->getExpression()});
    }
    TIntermBranch* last = s.back()->getAsBranchNode();
    if (r.heads.empty() || !last || last->getFlowOp() != EOpReturn || !last->getExpression() ||
        !sameShape(last->getExpression()->getType(), def->getType()))
        return r;
    LocalUses uses;  // no other return in what follows the heads
    for (size_t j = k; j + 1 < s.size(); ++j) {
        s[j]->traverse(&uses);
        r.rest.push_back(s[j]);
    }
    if (uses.returns != 0) return r;
    r.last = last->getExpression();
    r.ok = true;
    return r;
}

LoopExits loopExits(TIntermNode* body, const std::set<std::string>& discardingFunctions) {
    LoopExits e;
    if (!body) return e;
    LoopBranches b;
    body->traverse(&b);
    Discards d(discardingFunctions);
    body->traverse(&d);
    e.breaks = b.breaks;
    e.continues = b.continues;
    e.discards = d.found;
    return e;
}

void functionFacts(const std::map<std::string, TIntermNode*>& functions, std::set<std::string>& discarding,
                   std::set<std::string>& pure) {
    std::map<std::string, BodyFacts> facts;
    for (const auto& [name, node] : functions) {
        TIntermAggregate* def = node->getAsAggregate();
        BodyFacts& f = facts[name];
        if (def->getSequence().size() > 1 && def->getSequence()[1]) def->getSequence()[1]->traverse(&f);
        if (TIntermAggregate* params = def->getSequence()[0]->getAsAggregate())
            for (TIntermNode* p : params->getSequence()) {
                const TStorageQualifier q = p->getAsSymbolNode() ? p->getAsSymbolNode()->getQualifier().storage : EvqOut;
                f.writesOutside |= q == EvqOut || q == EvqInOut;
            }
        if (f.discards) discarding.insert(name);
        if (!f.discards && !f.loops && !f.writesOutside) pure.insert(name);
    }
    // Through the calls (GLSL has no recursion, so this settles within as many
    // rounds as the call graph is deep); a call of a function without a body is not pure.
    for (bool changed = true; changed;) {
        changed = false;
        for (const auto& [name, f] : facts)
            for (const std::string& callee : f.callees) {
                if (discarding.count(callee) && discarding.insert(name).second) changed = true;
                if (pure.count(name) && !pure.count(callee)) {
                    pure.erase(name);
                    changed = true;
                }
            }
    }
}

}  // namespace pl::shader::lowering
