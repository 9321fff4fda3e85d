// The lowering's shared state (lowering.cpp: storage, statements, control
// flow, calls; lowering_expressions.cpp: operators, constructors, indexing).
#pragma once
#include <climits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <deque>
#include <vector>

#include <glslang/Include/intermediate.h>

#include "shader/lowering.h"

namespace pl::shader::lowering {

// An unsupported construct: caught by lowerStage and reported with its line.
struct Unsupported : std::runtime_error {
    int piece, line;
    Unsupported(const std::string& what, const glslang::TSourceLoc& loc)
        : std::runtime_error(what), piece(loc.string), line(loc.line) {}
};

// A computed value: one register per component, each with its basic type.
struct Value {
    std::vector<int> regs;
    std::vector<BasicType> types;
    int size() const { return int(regs.size()); }
};

// Where one component of an l-value lives: a fixed register, or — under a
// dynamic index — register base + offset + index[lane] (index clamped to span).
constexpr int kNoIndex = INT32_MIN;  // registers are negative while temporary: −1 is one
struct Location {
    int reg = 0;       // fixed register, or the offset within the dynamic span
    int index = kNoIndex;  // register holding the per-lane index, or kNoIndex
    int base = 0;      // first register of the span indexed
    int span = 0;      // registers in it
};
struct LValue {
    std::vector<Location> locs;
    std::vector<BasicType> types;
    const glslang::TIntermSymbol* root = nullptr;  // the variable assigned (for the recording)
    // A member of root (a struct or block, gl_Position of gl_PerVertex): what is
    // recorded instead of the whole variable (recording only).
    const glslang::TType* memberType = nullptr;
    std::string memberName;
    int memberOffset = 0;  // its first component within root
};
// Whether storing lv's first `components` components may write register reg
// (a location under a dynamic index may write anywhere in its span).
bool mayWrite(const LValue& lv, int reg, size_t components);

// What a loop's body can do to the loop's lanes: break out of it, continue
// (not counting nested loops' own), or discard (itself or through a call).
struct LoopExits {
    bool breaks = false, continues = false, discards = false;
};
struct LoopContext {
    int active = 0;   // lanes still looping (break removes them)
    int cont = 0;     // lanes that continued this iteration
    int counter = 0;  // iteration counter (recording)
    int line = 0, piece = 0;  // where the loop statement is (recording: which loop an iteration is of)
    LoopExits exits;          // without break (continue), kExec never holds a lane not in active (in cont)
};
struct FunctionContext {
    int returned = 0;       // lanes that returned
    Value result;           // where `return x` writes
    std::vector<LoopContext> loops;
    std::vector<int> switchBreaks;  // a switch's "broken" mask register, innermost last
    std::vector<bool> breakTargetIsSwitch;  // innermost break target: switch (true) or loop
};

// lowering_scope.cpp: the assignments and returns in a function body that
// may store to all lanes (no execution mask), added to `out`; returns whether
// the body may return before its end (a return that is not its last statement).
bool unmaskedStores(TIntermNode* body, std::set<const TIntermNode*>& out);
// Whether an expression assigns, calls a user function that is not in
// `pureFunctions` or writes an out argument: if not, computing it in lanes
// outside kExec changes nothing.
bool hasEffects(TIntermNode* expression, const std::set<std::string>* pureFunctions = nullptr);
// Of the user functions (mangled name → EOpFunction): those that may discard
// (themselves or through a call), and the pure ones — no discard, no loop (a
// loop run for lanes whose values were never meant for it need not end), no
// write to anything but their locals and `in` parameters, calling only pure functions.
LoopExits loopExits(TIntermNode* body, const std::set<std::string>& discardingFunctions);
// A pure function (functionFacts) whose body is `if (c0) return e0; if (c1)
// return e1; … rest; return e;` with effect-free conditions and values and no
// other return: it is c0 ? e0 : c1 ? e1 : … (rest; e), computed in every lane
// and selected, instead of a `returned` mask and masked stores.
struct ReturnChain {
    bool ok = false;
    struct Head {
        glslang::TIntermTyped* condition;
        glslang::TIntermTyped* value;
    };
    std::vector<Head> heads;
    std::vector<TIntermNode*> rest;
    glslang::TIntermTyped* last = nullptr;
};
ReturnChain returnChain(glslang::TIntermAggregate* def, const std::set<std::string>& pureFunctions);
void functionFacts(const std::map<std::string, TIntermNode*>& functions, std::set<std::string>& discarding,
                   std::set<std::string>& pure);

class Lowerer {
public:
    Lowerer(glslang::TIntermediate& stage, bool recordable) : stage_(stage), recordable_(recordable) {}
    void run();
    LoweredStage take();

    // --- registers
    int permanent(int count = 1);   // registers kept for the whole program
    int temp(int count = 1);        // registers reused after the statement (negative until finish())
    int constant(BasicType t, double value);
    int constantBits(BasicType t, uint32_t bits, double d);
    Value constantValue(const glslang::TConstUnionArray& values, const glslang::TType& type);
    void emit(Base op, BasicType t, int d, int a = 0, int b = 0, int c = 0, BasicType from = BasicType::Float);
    int label() const { return int(program_.code.size()); }
    void patchTarget(int at, int target) { program_.code[size_t(at)].c = target; }

    // --- values
    int symbolRegisters(const glslang::TIntermSymbol* symbol);
    Value load(const LValue& lv);
    void store(const LValue& lv, const Value& v, const glslang::TSourceLoc& loc, bool masked = true);
    Value toTemps(const Value& v);           // contiguous copy
    Value convertTo(const Value& v, BasicType to);
    Value rvalue(glslang::TIntermTyped* node);
    LValue lvalue(glslang::TIntermTyped* node);
    LValue withIndexHeld(LValue lv);  // its dynamic indices copied: the place as it is now
    Value fromLValueOfSymbol(const glslang::TIntermSymbol* s);
    LValue symbolLValue(const glslang::TIntermSymbol* s);
    Value valueOfType(const glslang::TType& type, bool permanentRegs);

    // lowering_expressions.cpp
    Value binary(glslang::TIntermBinary* node);
    Value unary(glslang::TIntermUnary* node);
    Value aggregate(glslang::TIntermAggregate* node);
    Value arithmetic(glslang::TOperator op, const Value& a, const Value& b, const glslang::TType& resultType,
                     const glslang::TType& aType, const glslang::TType& bType, const glslang::TSourceLoc& loc);
    Value construct(glslang::TIntermAggregate* node, const std::vector<Value>& args);
    Value builtin(glslang::TOperator op, std::vector<glslang::TIntermTyped*> args, const glslang::TType& resultType,
                  const glslang::TSourceLoc& loc, const glslang::TQualifierList* qualifiers);
    // lowering_inline.cpp: the common float built-ins as instructions (none: a table call)
    std::optional<Value> inlineBuiltin(glslang::TOperator op, const std::vector<Value>& args,
                                       const glslang::TType& resultType);
    LValue indexed(glslang::TIntermBinary* node);
    Value ternary(glslang::TIntermSelection* node);
    Value logical(glslang::TOperator op, glslang::TIntermBinary* node);

    // lowering.cpp: statements
    void statement(TIntermNode* node);
    void selection(glslang::TIntermSelection* node);
    void loop(glslang::TIntermLoop* node);
    void branch(glslang::TIntermBranch* node);
    void switchStatement(glslang::TIntermSwitch* node);
    Value call(glslang::TIntermAggregate* node);
    void restoreExec(int entry);  // exec = entry minus lanes that left (return, discard, break, continue)
    void record(const LValue& lv, const glslang::TSourceLoc& loc);
    // A Record of the pseudo-variable "discard" (bool, 1) where a lane discards:
    // the line view marks the statement itself, not only the fragment's fate.
    void recordDiscard(const glslang::TSourceLoc& loc);
    void addRecordPoint(RecordPoint p, const glslang::TSourceLoc& loc);

    glslang::TIntermediate& stage_;
    bool recordable_;
    Program program_;
    std::vector<GlobalSymbol> globals_;
    std::map<long long, int> symbolRegs_;  // symbol id → first register
    // `in` parameters that the callee never writes are bound to the argument's
    // registers for the call (no copy-in); symbol id → one register per component.
    std::map<long long, std::vector<int>> aliases_;
    std::set<long long> written_;          // symbols assigned anywhere (an l-value somewhere)
    std::set<long long> used_;             // symbols named anywhere in code (static use)
    std::set<const TIntermNode*> unmasked_;  // stores that need no mask (lowering_scope.cpp)
    std::set<const TIntermNode*> returnsOnlyAtEnd_;  // function bodies no lane leaves early
    bool discards_ = false;  // a discard anywhere in the stage
    std::set<std::string> discardingFunctions_, pureFunctions_;  // functionFacts (lowering_scope.cpp)
    int recordGuard_ = kExec;  // RecordPoint::guard of the records emitted now
    int neverSet_ = 0;  // a mask register that is only ever cleared (their `returned`)
    std::vector<char> writtenGlobalRegister_;  // by register: belongs to a global that is assigned
    std::map<std::string, TIntermNode*> functions_;  // mangled name → EOpFunction aggregate
    std::map<std::pair<int, uint64_t>, int> constants_;  // (type, bits) → register
    // Call stack while inlining. A deque: a reference to the caller's context
    // (functions.back()) stays valid while an inlined call pushes its own.
    std::deque<FunctionContext> functions;
    std::vector<int> callStack_;            // names being inlined (recursion guard)
    int tempTop_ = 0, tempMax_ = 0;
};

// A bool value's lane mask, and a copy of the execution mask, in temporaries.
inline int maskOf(Lowerer& L, const Value& cond) {
    int m = L.temp();
    L.emit(Base::MaskFromBool, BasicType::Bool, m, cond.regs.at(0));
    return m;
}
inline int copyExec(Lowerer& L) {
    int e = L.temp();
    L.emit(Base::Mov, BasicType::Int, e, kExec);
    return e;
}

}  // namespace pl::shader::lowering
