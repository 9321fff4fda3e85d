// Running a lowered Program on eight lanes: one loop over its instructions.
#pragma once
#include "shader/program.h"
#include "shader/shader_record.h"

namespace pl::shader {

// Where Record instructions write, for lane `lane`; null when not recording
// (then each Record instruction costs one branch).
struct RecordSink {
    int lane = 0;
    ShaderRecord* record = nullptr;
};

// Runs `program` on `regs` (Program::registerCount of them; constants, uniforms
// and inputs already in place). Starts with every lane in kExec set.
void execute(const Program& program, ComponentLanes* regs, const RecordSink* sink);

// "float", "vec3", "dmat2x3", "bool" … for the recording and messages.
std::string shapeName(ValueShape shape);

}  // namespace pl::shader
