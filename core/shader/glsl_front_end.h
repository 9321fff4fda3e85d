// The front end: glslang (the Khronos reference compiler) parses, type-checks
// and links a vertex + fragment pair; the interpreter lowers the typed AST it
// leaves (docs/shader-interpreter.md says why the AST and not SPIR-V).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "util/error.h"

namespace glslang {
class TIntermediate;
class TProgram;
class TShader;
}  // namespace glslang

namespace pl::shader {

// One piece of a stage's source, as core/gl/gl_program's SourcePiece: pieces are
// joined with "#line 1 <piece index>" between them, so a message's string number
// names the piece and its line the line in that piece.
// A stage may also hold several compilation units (GL: several shader objects
// of one stage attached to a program, GLSL 4.50 §2.1.1 / GL 4.5 §7.3); a piece
// with `newUnit` starts the next unit. Each unit is parsed on its own and the
// units are linked (glslang merges them: one global of a name, calls across
// units), as piglit's several [vertex shader] sections of one test are.
struct SourcePiece {
    std::string name;  // shown in messages: "shaders/lit.frag"
    std::string text;
    bool newUnit = false;  // ignored on pieces[0]
};

// A linked pair. Owns glslang's objects (the AST lives in their pool).
class LinkedShaders {
public:
    ~LinkedShaders();
    glslang::TIntermediate* vertex() const;
    glslang::TIntermediate* fragment() const;
    const std::vector<SourcePiece>& vertexPieces() const { return vertexPieces_; }
    const std::vector<SourcePiece>& fragmentPieces() const { return fragmentPieces_; }

private:
    friend Expected<std::unique_ptr<LinkedShaders>> compileAndLink(std::vector<SourcePiece>,
                                                                   std::vector<SourcePiece>);
    LinkedShaders() = default;
    std::vector<std::unique_ptr<glslang::TShader>> units_;  // every stage's units
    std::unique_ptr<glslang::TProgram> program_;
    std::vector<SourcePiece> vertexPieces_, fragmentPieces_;
};

// The version comes from each stage's #version (1.10 when it has none, as GL
// says); below 1.40 or with "compatibility" the compatibility built-ins
// (gl_Vertex, gl_FragColor, gl_ModelViewProjectionMatrix …) exist. An error
// names the piece and line ("shaders/lit.frag:12: 'x' : undeclared identifier").
Expected<std::unique_ptr<LinkedShaders>> compileAndLink(std::vector<SourcePiece> vertex,
                                                        std::vector<SourcePiece> fragment);

// glslang's log with "ERROR: S:L: msg" rewritten to "<piece name>:L: msg";
// `firstWhere` gets the first error's "<piece>:L".
std::string mapGlslangLog(const std::string& log, const std::vector<SourcePiece>& pieces,
                          std::string* firstWhere);

}  // namespace pl::shader
