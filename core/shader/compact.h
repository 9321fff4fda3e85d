// A clean-up pass over a lowered Program: what the straightforward lowering
// emits but never needs at run time.
#pragma once
#include <functional>

#include "shader/program.h"

namespace pl::shader {

// Removes, and retargets the jumps around:
//  - Record and LoopIteration (when `keepRecording` is false: the program that runs unrecorded);
//  - mask operations with a mask that is always empty (a function with no early
//    return, a loop with no continue, a shader with no discard): a & ~0 is a;
//  - moves of a register onto itself.
void compactProgram(Program& program, bool keepRecording);

// Per-draw work out of the per-batch loop: moves every instruction whose
// operands are all `invariant` (uniforms, constants, and what earlier moved
// instructions computed) into a prologue, its result renamed to fresh
// registers (Program::registerCount grows) where every read can be; a `fixed`
// destination (a global the interpreter sets or reads per batch) only when the
// instruction is its one writer (an output written once, unmasked), in place;
// returned ending in End, that runs once on the register image whenever a
// uniform changes. Such a value is the same in every lane and every batch of a
// draw, wherever the instruction stood (inside a loop or a branch: temporaries
// are computed in all lanes anyway); the jumps around it are retargeted.
std::vector<Instr> hoistInvariant(Program& program, std::vector<char> invariant, std::vector<char> fixed);

// The head of an `if` as the lowering emits it — save kExec (Mov s, kExec),
// narrow it (MaskAnd kExec, s, cond), skip the side if no lane is left
// (JumpIfNone kExec) — as one IfBegin: one dispatch instead of three. The last
// pass (nothing after it knows IfBegin); neither of the two later instructions
// may be a jump target.
void fuseIfHeads(Program& program);

// For specialize.cpp: the registers an instruction may read / write (IfBegin
// included), and a specialized program's clean-up: dropDead until nothing more
// goes, foldMoves, fuseRuns (IfBegin's target counted as a jump's).
void forEachRead(const Program& p, const Instr& in, const std::function<void(int)>& fn);
void forEachWrite(const Program& p, const Instr& in, const std::function<void(int)>& fn);
std::vector<Instr> cleanUpSpecialized(const Program& p, std::vector<Instr> code);

// safeNormalize's five instructions (Dot, Gt, InverseSqrt, Mul, Select on
// one x, none of the last four a jump target) as one SafeNormalize: one
// dispatch instead of five, every register written as before. After
// fuseIfHeads; passes before it know no SafeNormalize.
void fuseSafeNormalize(Program& program);

}  // namespace pl::shader
