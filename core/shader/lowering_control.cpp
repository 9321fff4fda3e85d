// Lowering, part 3: structured control flow with lane masks (§6.2–6.4):
// if/else, loops, switch, break/continue/return/discard (program.h says how
// the masks work).
#include <glslang/MachineIndependent/localintermediate.h>

#include "shader/lowering_internal.h"

namespace pl::shader::lowering {

using namespace glslang;

void Lowerer::restoreExec(int entry) {
    const FunctionContext& f = functions.back();
    emit(Base::MaskAndNot, BasicType::Bool, kExec, entry, kDiscard);
    emit(Base::MaskAndNot, BasicType::Bool, kExec, kExec, f.returned);
    for (int broken : f.switchBreaks) emit(Base::MaskAndNot, BasicType::Bool, kExec, kExec, broken);
    // Only a break takes lanes out of `active` while kExec holds them, only a
    // continue puts lanes into `cont`: without them both are no-ops.
    if (!f.loops.empty()) {
        if (f.loops.back().exits.breaks) emit(Base::MaskAnd, BasicType::Bool, kExec, kExec, f.loops.back().active);
        if (f.loops.back().exits.continues) emit(Base::MaskAndNot, BasicType::Bool, kExec, kExec, f.loops.back().cont);
    }
}


// if/else (§6.2): both sides run under complementary masks; a side no lane
// takes is jumped over (so a uniform branch runs one side only).
void Lowerer::selection(TIntermSelection* node) {
    Value cond = rvalue(node->getCondition());
    int m = maskOf(*this, cond);
    int entry = copyExec(*this);
    emit(Base::MaskAnd, BasicType::Bool, kExec, entry, m);
    int skipThen = label();
    emit(Base::JumpIfNone, BasicType::Bool, 0, kExec);
    statement(node->getTrueBlock());
    if (node->getFalseBlock()) {
        patchTarget(skipThen, label());
        restoreExec(entry);
        emit(Base::MaskAndNot, BasicType::Bool, kExec, kExec, m);
        int skipElse = label();
        emit(Base::JumpIfNone, BasicType::Bool, 0, kExec);
        statement(node->getFalseBlock());
        patchTarget(skipElse, label());
    } else {
        patchTarget(skipThen, label());
    }
    restoreExec(entry);
}

// for / while / do-while (§6.3): lanes leave the loop one by one (its test,
// break, return, discard); the loop ends when none is left.
void Lowerer::loop(TIntermLoop* node) {
    FunctionContext& f = functions.back();
    int entry = copyExec(*this);
    LoopContext lc;
    lc.exits = loopExits(node->getBody(), discardingFunctions_);
    lc.active = copyExec(*this);
    lc.cont = lc.exits.continues ? temp() : neverSet_;  // neverSet_: compact.cpp drops what reads it
    emit(Base::MaskAndNot, BasicType::Bool, lc.cont, kExec, kExec);
    lc.counter = temp();
    emit(Base::Mov, BasicType::Int, lc.counter, constant(BasicType::Int, 0));
    lc.line = node->getLoc().line;
    lc.piece = node->getLoc().string;
    f.loops.push_back(lc);
    auto savedSwitches = f.switchBreaks;
    f.switchBreaks.clear();  // a break inside the loop leaves the loop, not an outer switch
    auto test = [&] {
        int mark = tempTop_;
        Value c = rvalue(node->getTest());
        emit(Base::MaskAnd, BasicType::Bool, lc.active, lc.active, maskOf(*this, c));
        emit(Base::Mov, BasicType::Int, kExec, lc.active);
        tempTop_ = mark;
    };
    int top = label();
    if (node->testFirst() && node->getTest()) test();
    int exitAtTop = label();
    emit(Base::JumpIfNone, BasicType::Bool, 0, lc.active);
    statement(node->getBody());
    // The continue point: lanes that continued rejoin; returned or discarded ones leave.
    emit(Base::MaskAndNot, BasicType::Bool, lc.active, lc.active, f.returned);
    if (lc.exits.discards) emit(Base::MaskAndNot, BasicType::Bool, lc.active, lc.active, kDiscard);
    emit(Base::Mov, BasicType::Int, kExec, lc.active);
    emit(Base::MaskAndNot, BasicType::Bool, lc.cont, kExec, kExec);
    emit(Base::LoopIteration, BasicType::Int, lc.counter);
    if (node->getTerminal()) statement(node->getTerminal());
    if (!node->testFirst() && node->getTest()) test();
    emit(Base::Jump, BasicType::Bool, 0, 0, 0, top);
    patchTarget(exitAtTop, label());
    functions.back().loops.pop_back();
    functions.back().switchBreaks = savedSwitches;
    restoreExec(entry);
}

void Lowerer::branch(TIntermBranch* node) {
    FunctionContext& f = functions.back();
    switch (node->getFlowOp()) {
        case EOpKill:
        case EOpTerminateInvocation:
            program_.usesDiscard = true;
            emit(Base::MaskOr, BasicType::Bool, kDiscard, kDiscard, kExec);
            recordDiscard(node->getLoc());
            break;
        case EOpReturn:
            if (node->getExpression()) {
                Value v = rvalue(node->getExpression());
                LValue result;
                result.types = f.result.types;
                for (int r : f.result.regs) result.locs.push_back(Location{r});
                store(result, v, node->getLoc(), unmasked_.count(node) == 0);
            }
            // A function's only return, its last statement (lowering_scope.cpp):
            // no lane has returned before it, and none runs after it.
            if (unmasked_.count(node)) return;
            emit(Base::MaskOr, BasicType::Bool, f.returned, f.returned, kExec);
            break;
        case EOpBreak:
            if (!f.switchBreaks.empty()) emit(Base::MaskOr, BasicType::Bool, f.switchBreaks.back(), f.switchBreaks.back(), kExec);
            else if (!f.loops.empty()) emit(Base::MaskAndNot, BasicType::Bool, f.loops.back().active, f.loops.back().active, kExec);
            break;
        case EOpContinue:
            if (!f.loops.empty()) emit(Base::MaskOr, BasicType::Bool, f.loops.back().cont, f.loops.back().cont, kExec);
            break;
        case EOpDemote:
            throw Unsupported("demote is not supported by the interpreter", node->getLoc());
        default:
            throw Unsupported("statement not supported by the interpreter", node->getLoc());
    }
    emit(Base::MaskAndNot, BasicType::Bool, kExec, kExec, kExec);  // the rest of the block runs for no lane
}

// switch (§6.2): a lane runs from its matching label (or default) until a
// break; falling through is running on.
void Lowerer::switchStatement(TIntermSwitch* node) {
    FunctionContext& f = functions.back();
    Value sel = rvalue(node->getCondition()->getAsTyped());
    BasicType t = sel.types.at(0);
    int entry = copyExec(*this);
    int broken = temp();
    emit(Base::MaskAndNot, BasicType::Bool, broken, kExec, kExec);
    int matched = temp();
    emit(Base::MaskAndNot, BasicType::Bool, matched, kExec, kExec);
    TIntermSequence& body = node->getBody()->getSequence();
    // Lanes that match no case label take default.
    int anyCase = temp();
    emit(Base::MaskAndNot, BasicType::Bool, anyCase, kExec, kExec);
    auto caseMask = [&](TIntermBranch* label) {
        Value v = rvalue(label->getExpression());
        v = convertTo(v, t);
        int eq = temp();
        emit(Base::Eq, t, eq, sel.regs[0], v.regs[0]);
        return maskOf(*this, Value{{eq}, {BasicType::Bool}});
    };
    for (TIntermNode* child : body)
        if (auto* b = child->getAsBranchNode(); b && b->getFlowOp() == EOpCase)
            emit(Base::MaskOr, BasicType::Bool, anyCase, anyCase, caseMask(b));
    f.switchBreaks.push_back(broken);
    for (TIntermNode* child : body) {
        auto* b = child->getAsBranchNode();
        if (b && (b->getFlowOp() == EOpCase || b->getFlowOp() == EOpDefault)) {
            int m;
            if (b->getFlowOp() == EOpCase) {
                m = caseMask(b);
            } else {
                m = temp();
                emit(Base::MaskAndNot, BasicType::Bool, m, entry, anyCase);
            }
            emit(Base::MaskAnd, BasicType::Bool, m, m, entry);
            emit(Base::MaskOr, BasicType::Bool, matched, matched, m);
            restoreExec(matched);
            continue;
        }
        statement(child);
    }
    functions.back().switchBreaks.pop_back();
    restoreExec(entry);
}

}  // namespace pl::shader::lowering
