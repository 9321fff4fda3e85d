// A clean-up pass over a lowered Program: what the straightforward lowering
// emits but never needs at run time.
#pragma once
#include "shader/program.h"

namespace pl::shader {

// Removes, and retargets the jumps around:
//  - Record and LoopIteration (when `keepRecording` is false: the program that runs unrecorded);
//  - mask operations with a mask that is always empty (a function with no early
//    return, a loop with no continue, a shader with no discard): a & ~0 is a;
//  - moves of a register onto itself.
void compactProgram(Program& program, bool keepRecording);

}  // namespace pl::shader
