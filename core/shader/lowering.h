// Lowering: glslang's typed AST for one stage → a Program (program.h).
//
// Every value is flattened to its scalar components, one register each, in
// GLSL's order (a matrix column-major §5.4.2, struct members in order, array
// elements in order). Calls are inlined (GLSL forbids recursion, §6.1) with
// in/out/inout copied at entry and exit (§6.1.1). Divergent control flow is
// lowered to lane masks (program.h).
#pragma once
#include <string>
#include <vector>

#include <glslang/Include/Types.h>

#include "shader/glsl_front_end.h"
#include "shader/program.h"
#include "util/error.h"

namespace glslang {
class TIntermediate;
}

namespace pl::shader {

// A global the outside sees: uniforms, inputs, outputs, built-in variables.
// `type` points into glslang's pool, alive as long as the LinkedShaders.
struct GlobalSymbol {
    std::string name;
    const glslang::TType* type = nullptr;
    int firstRegister = 0;
    int components = 0;
    const glslang::TConstUnionArray* initializer = nullptr;  // `uniform float x = 1.0;`
    // Static use (GLSL 4.50 §4.3.4: named in code, reached or not) and assignment
    // anywhere, for the linker's gl_Color / gl_FrontColor rule (interpreter.cpp).
    bool staticallyUsed = false, written = false;
};

struct LoweredStage {
    Program program;
    std::vector<GlobalSymbol> globals;
};

// The number of registers (scalar components) of a type, and each one's basic type.
int componentCount(const glslang::TType& type);
void componentTypes(const glslang::TType& type, std::vector<BasicType>& out);
BasicType basicTypeOf(const glslang::TType& type);

// `recordable`: emit Record instructions after each assignment to a named variable.
Expected<LoweredStage> lowerStage(glslang::TIntermediate& stage, const std::vector<SourcePiece>& pieces,
                                  bool recordable);

}  // namespace pl::shader
