// What the interpreter records for one chosen lane (a picked fragment or
// vertex): every named variable's value after each assignment to it, with the
// source line and the iteration number of each enclosing loop. Plain types,
// no glslang, so the trace and the GUI can hold it.
#pragma once
#include <string>
#include <vector>

namespace pl::shader {

struct ShaderValueRecord {
    std::string name;                 // the GLSL name ("radiance", "s.a", "arr")
    std::string type;                 // "float", "vec3", "ivec2", "mat4", "bool", "float[3]" …
    int line = 0;                     // source line of the assignment (in its piece)
    int piece = 0;                    // the SourcePiece (index in the stage's list) holding that line
    std::vector<int> loopIterations;  // iteration (0-based) of each enclosing loop, outermost first
    std::vector<int> loopLines;       // the line of each of those loops' statements (for/while/do) …
    std::vector<int> loopPieces;      // … and its piece: which loop an iteration belongs to
    std::vector<double> values;       // every component, column-major; ints/bools exactly
};
// `discard` executed by the recorded lane is a record too: name kDiscardRecordName,
// type "bool", value 1, at the discard statement's line.
constexpr const char* kDiscardRecordName = "discard";

struct ShaderRecord {
    std::vector<ShaderValueRecord> values;  // in execution order
};

}  // namespace pl::shader
