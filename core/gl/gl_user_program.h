// Internal to core/gl: a user's shader pair as a GL program (issue 11, item 5).
// Each stage is its file alone, its own #version first (nothing prepended), so
// the driver's line numbers are the file's; uniforms.h's kAttributeNames are
// bound to locations 0–3 before linking (glBindAttribLocation: a shader's own
// layout(location) takes precedence, GL 4.6 §11.1.1).
#pragma once
#include <glad/gl.h>

#include "shader_pair.h"
#include "util/error.h"

namespace pl::gl {

// Compiles and links; a compile error names the file and line (Mesa's log
// mapped as mapCompileLog does), a link error both files.
Expected<GLuint> buildUserProgram(const ShaderPairFiles& pair);

}  // namespace pl::gl
