// The pick recorded on the interpreter for the "Line by line" tab (issue 14,
// item 2): the pair being drawn — the user's (Session::shaderPair) or, with
// none, the course's lit pair as core/shader/lit_program assembles it (bit for
// bit the C++ twin) — run on every fragment at the picked pixel and on the
// three vertices of each one's triangle. Runs on the session's worker.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "gui/line_view.h"
#include "render_settings.h"
#include "scene/scene.h"
#include "shader_pair.h"

namespace pl::shader {
class GlslInterpreter;
}

namespace pl::gui {

// The compiled pair, kept between records while its source stays the same
// (glslang's compile is the slow part of a record).
struct LineShaderCache {
    LineShaderCache();
    ~LineShaderCache();
    std::string key;  // the sources it was compiled from
    std::unique_ptr<shader::GlslInterpreter> shaders;
    std::vector<LineSource> fragmentPieces, vertexPieces;
    std::string error;
};

// Only the pick's tile is drawn (drawSceneWithInterpreter's pickedTileOnly):
// the cost is the vertex stage, setup and one 64×64 tile, not a frame.
LineRecord recordLineAt(const Scene& scene, const RenderSettings& settings, int x, int y,
                        const std::optional<ShaderPairFiles>& pair, LineShaderCache& cache);

}  // namespace pl::gui
