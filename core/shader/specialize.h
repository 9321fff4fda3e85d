// A program specialized for one draw's uniforms: what the uniforms decide is
// decided once, before the draw's batches run.
//
// The prologue (compact.h hoistInvariant) computes what depends on uniforms
// alone, but an instruction that also reads a loop counter stays in every
// batch: lit.frag's light loop runs `i < lightCount`, gathers
// lightPositionWorld[i], lightType[i] … and selects by lightType[i] ==
// LIGHT_DIRECTIONAL once per light per batch, though all of that is the same
// in every lane of every batch of the draw. Specializing walks the program
// once with the values known at draw time — constants, uniforms, the
// prologue's results, kExec = all lanes at the start — as an executor would:
//  - an instruction whose operands are all known is evaluated now (the same
//    handler, execute.cpp, on the same bits) and dropped;
//  - a jump whose mask is known is taken or not now: a loop whose trip count
//    is known is unrolled, a branch no lane takes disappears;
//  - a Select with a known condition, a MovMasked with kExec known full, a
//    Gather with a known index become moves;
//  - what runs per batch reads a known operand from a register of constants
//    appended to the register file (the image's tail).
// A branch the uniforms do not decide (per-lane conditions) is kept; at its
// target the two paths meet and a register stays known only if both paths
// leave the same bits in it, and every known value a later instruction or the
// other path may read is written into its register first. Anything this walk
// does not model exactly — a loop with a per-lane trip count, Record,
// LoopIteration, a program that grows past a budget — gives up (returns
// false) and the draw runs the program as it is. Same values, lane for lane:
// every evaluated instruction is the one the batch would have run on the
// same operands.
#pragma once
#include <vector>

#include "shader/program.h"

namespace pl::shader {

struct SpecializedProgram {
    Program program;                    // registerCount includes the constants appended
    std::vector<ComponentLanes> image;  // the register file to start each thread's from
};

// `image`: the register image after the prologue ran (Program::registerCount
// registers); `known[r]`: register r holds in `image` the value it has at the
// start of every batch of the draw (constants, uniforms, hoisted results).
// `persistent[r]`: register r outlives a run (a global: the interpreter reads
// the outputs there, a later batch may read what this one left), so a known
// value left in it is written at the end; kDiscard is always.
bool specializeProgram(const Program& program, const std::vector<ComponentLanes>& image,
                       const std::vector<char>& known, const std::vector<char>& persistent,
                       SpecializedProgram& out);

}  // namespace pl::shader
