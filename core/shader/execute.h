// Running a lowered Program on eight lanes: one loop over its instructions.
#pragma once
#include <cstdint>
#include <vector>

#include "shader/program.h"
#include "shader/shader_record.h"

namespace pl::shader {

// Where Record instructions write, for lane `lane`; null when not recording
// (then each Record instruction costs one branch).
struct RecordSink {
    int lane = 0;
    ShaderRecord* record = nullptr;
};

// A run takes at most this many loop iterations (backward jumps) in all: a
// shader whose loop never ends for some lane (a GPU would hang or be reset)
// stops there, in bounded time, with its outputs as they are.
constexpr int64_t kMaxLoopIterations = int64_t(1) << 22;

// An instruction with the address of its handler in the loop (execute.cpp):
// each handler jumps straight to the next one's, with no table look-up on the
// way. A program that runs batch after batch is prepared once.
struct ExecInstr {
    const void* handler = nullptr;
    Instr in;
};
using PreparedCode = std::vector<ExecInstr>;
PreparedCode prepareCode(const Program& program);
void prepareCode(const Program& program, PreparedCode& code);  // into `code`, reusing its storage

// Runs `program` on `regs` (Program::registerCount of them; constants, uniforms
// and inputs already in place). Starts with every lane in kExec set. Returns
// false if the run was stopped at kMaxLoopIterations.
bool execute(const Program& program, ComponentLanes* regs, const RecordSink* sink);
// The same with `code` = prepareCode(program), made in advance.
bool execute(const Program& program, const PreparedCode& code, ComponentLanes* regs, const RecordSink* sink);
// The same with kExec and kDiscard as they are in `regs` (specialize.cpp
// evaluates one instruction at a time so).
bool executeWithMasks(const Program& program, ComponentLanes* regs, const RecordSink* sink);

// "float", "vec3", "dmat2x3", "bool" … for the recording and messages.
std::string shapeName(ValueShape shape);

}  // namespace pl::shader
