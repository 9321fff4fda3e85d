#include "gui/line_record.h"

#include "data_paths.h"
#include "model/scene_shaders.h"
#include "shader/lit_program.h"

namespace pl::gui {

LineShaderCache::LineShaderCache() = default;
LineShaderCache::~LineShaderCache() = default;

namespace {
std::vector<LineSource> sourcesOf(const std::vector<shader::SourcePiece>& pieces) {
    std::vector<LineSource> out;
    for (const shader::SourcePiece& p : pieces) out.push_back({p.name, p.text});
    return out;
}

// Compiles the pair unless the cache holds it already; false with cache.error if it does not compile.
bool prepare(const RenderSettings& settings, const std::optional<ShaderPairFiles>& pair, LineShaderCache& cache) {
    std::vector<LineSource> fragmentPieces, vertexPieces;
    if (pair) {
        vertexPieces = {{pair->vertexName, pair->vertexText}};
        fragmentPieces = {{pair->fragmentName, pair->fragmentText}};
    } else {
        auto fs = shader::litPieces(shaderDir(), settings, false);
        auto vs = shader::litPieces(shaderDir(), settings, true);
        if (!fs || !vs) {
            cache.key.clear();
            cache.shaders.reset();
            cache.error = (!fs ? fs.error() : vs.error()).message();
            return false;
        }
        fragmentPieces = sourcesOf(*fs);
        vertexPieces = sourcesOf(*vs);
    }
    std::string key = pair ? "pair\n" : "lit\n";
    for (const auto* list : {&vertexPieces, &fragmentPieces})
        for (const LineSource& s : *list) key += s.name + '\0' + s.text + '\0';
    if (key == cache.key) return cache.shaders != nullptr;
    cache.key = key;
    cache.shaders.reset();
    cache.error.clear();
    cache.fragmentPieces = std::move(fragmentPieces);
    cache.vertexPieces = std::move(vertexPieces);
    auto made = pair ? makeSceneInterpreter(*pair) : shader::makeLitInterpreter(shaderDir(), settings);
    if (!made) {
        cache.error = made.error().message();
        return false;
    }
    cache.shaders = std::move(*made);
    return true;
}
}  // namespace

LineRecord recordLineAt(const Scene& scene, const RenderSettings& settings, int x, int y,
                        const std::optional<ShaderPairFiles>& pair, LineShaderCache& cache) {
    LineRecord out;
    out.x = x;
    out.y = y;
    out.litPair = !pair.has_value();
    if (!prepare(settings, pair, cache)) {
        out.error = cache.error;
        return out;
    }
    out.fragmentPieces = cache.fragmentPieces;
    out.vertexPieces = cache.vertexPieces;
    auto frame = drawSceneWithInterpreter(scene, settings, *cache.shaders, x, y, &out.fragments, true);
    if (!frame) {
        out.error = frame.error().message();
        return out;
    }
    for (const RecordedFragment& f : out.fragments) {
        std::array<shader::ShaderRecord, 3> corners;
        for (int c = 0; c < 3; ++c) {
            auto r = recordVertex(scene, settings, f.mesh, f.vertices[size_t(c)], *cache.shaders);
            if (r) corners[size_t(c)] = std::move(*r);
            else out.error = r.error().message();
        }
        out.vertexRecords.push_back(std::move(corners));
    }
    return out;
}

}  // namespace pl::gui
