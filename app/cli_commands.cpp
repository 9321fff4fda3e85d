#include "cli_commands.h"
#include "cli_scenes.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "compare/frame_compare.h"
#include "data_paths.h"
#include "gl/gl_engine.h"
#include "gui/gui_run.h"
#include "model/model_engine.h"
#include "model/scene_shaders.h"
#include "shader/lit_program.h"
#include "scene/builtin_scenes.h"
#include "trace/trace_json.h"
#include "util/png.h"
#include "util/write_file.h"

namespace pl::cli {

namespace {

constexpr const char* kDefaultScene = "sphere";

int fail(const Error& e) {
    std::cerr << "pipelens: " << e.message() << "\n";
    return 1;
}

// JSON as text. Names from a file need not be valid UTF-8; nlohmann's dump would
// throw on them, so invalid bytes become U+FFFD instead.
std::string jsonText(const nlohmann::json& j) {
    return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

// A file name for the tour made from a scene id, which may be a path
// ("../scenes/box.gltf"): its last part, with anything but letters, digits,
// '-', '_' and '.' replaced, so dir / name stays inside dir.
std::string fileStemFor(const std::string& sceneId) {
    std::string stem = std::filesystem::path(sceneId).filename().string();
    for (char& c : stem)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.')) c = '_';
    if (stem.empty() || stem.find_first_not_of('.') == std::string::npos) stem = "scene";
    return stem;
}

const char* kMethodHelp =
    "  --size WxH              frame size (default 640x480)\n"
    "  --interpolation Q       every varying's qualifier: smooth | noperspective | flat\n"
    "  --qualifier NAME=Q      one varying's qualifier (posWorld, normalWorld, color, uv, shadedColor)\n"
    "  --brdf B                lambert | phong | blinn-phong | blinn-phong-notes\n"
    "  --shading S             per-fragment | per-vertex (Gouraud)\n"
    "  --cull C                none | back | front\n"
    "  --provoking P           last (GL default) | first\n"
    "  --threads N             model-engine threads, 0 = all cores\n"
    "  --exposure E            fragColor.rgb = E · L_o, 1e-6..1e6 (1; a glTF file with candela lights: its own)\n"
    "  --method M              model only: perspective (default) | affine | span\n"
    "  --span N                model only: pixels between perspective divides with --method span (16)\n"
    "  --precision P           model only: double (default) | float arithmetic in raster/interpolation\n"
    "  --subpixel-bits B       model only: coverage grid 1/2^B px, 4..16 (8 = llvmpipe)\n"
    "  --srgb on|off           sRGB output encoding in the output stage (on for .gltf/.glb files)\n";

const char* kShaderHelp =
    "  --vertex FILE --fragment FILE  your own shader pair on both engines instead of lit.vert/lit.frag:\n"
    "                          each file as written (its own #version); attributes inPosObject, inNormalObject,\n"
    "                          inColor, inUv at locations 0-3 (or your layout(location)); the uniforms of\n"
    "                          docs/shader-uniforms.md. The model runs it on the GLSL interpreter; inspect\n"
    "                          lists every value it assigned at the pixel. A compile error names FILE:LINE.\n";

// What the loader decided on the user's behalf ("no lights: default rig added"),
// on stderr so that JSON on stdout stays clean.
void printSceneNotes(const Scene& scene) {
    for (const std::string& note : scene.notes) std::cerr << "note: " << scene.id << ": " << note << "\n";
}

Expected<ResolvedScene> sceneFrom(const Options& o) {
    if (o.positional.empty()) return Error{"SCENE", "no scene given", "give an id from 'pipelens list' or a .gltf/.glb path"};
    if (o.positional.size() > 1) return Error{o.positional[1], "unexpected argument", "give one scene"};
    auto resolved = resolveScene(o.positional[0], o);
    if (resolved) printSceneNotes(resolved->scene);
    return resolved;
}

// `pair` (may be null): a user's shader pair, run by the model on the
// interpreter (no trace; pairInspectJson records the picked pixel) and by GL
// as its own program.
Expected<RenderResult> renderWith(EngineChoice engine, const Scene& scene, const RenderSettings& settings,
                                  const TraceRequest& request, std::unique_ptr<GlEngine>& gl,
                                  const ShaderPairFiles* pair = nullptr) {
    // One size cap (kMaxFrameSide) and settings check for both engines: llvmpipe
    // would otherwise draw a 16384x16384 frame (52 s, 6.7 GB measured).
    if (Status s = validateSettings(settings); !s) return *s.error;
    if (engine == EngineChoice::Model && pair) {
        auto shaders = makeSceneInterpreter(*pair);
        if (!shaders) return shaders.error();
        auto frame = drawSceneWithInterpreter(scene, settings, **shaders);
        if (!frame) return frame.error();
        RenderResult r;
        r.frame = std::move(*frame);
        r.trace.engine = "model";
        r.trace.settings = settings;
        r.trace.request = request;
        r.trace.width = settings.width;
        r.trace.height = settings.height;
        return r;
    }
    if (engine == EngineChoice::Model) return renderModel(scene, settings, request);
    if (!gl) {
        auto made = GlEngine::createHeadless(shaderDir());
        if (!made) return made.error();
        gl = std::move(*made);
        if (Status s = gl->useShaderPair(pair); !s) return *s.error;
    }
    return gl->render(scene, settings, request);
}

// One recorded value as JSON: the variable, where it was assigned, its value.
nlohmann::json recordJson(const shader::ShaderRecord& record, const std::vector<std::string>& pieceNames) {
    nlohmann::json values = nlohmann::json::array();
    for (const shader::ShaderValueRecord& v : record.values) {
        const std::string file = v.piece >= 0 && size_t(v.piece) < pieceNames.size() ? pieceNames[size_t(v.piece)]
                                                                                      : "<piece " + std::to_string(v.piece) + ">";
        values.push_back({{"name", v.name}, {"type", v.type}, {"file", file}, {"line", v.line},
                          {"loop_iterations", v.loopIterations}, {"values", v.values}});
    }
    return values;
}

nlohmann::json recordedFragmentJson(const RecordedFragment& f, const std::vector<std::string>& pieceNames) {
    return {{"mesh", f.mesh},
            {"window", {f.x + 0.5, f.y + 0.5, f.fragCoordZ}},
            {"front_facing", f.frontFacing},
            {"failed_early_depth", f.failedEarlyDepth},
            {"discarded", f.discarded},
            {"color", {f.color.r, f.color.g, f.color.b, f.color.a}},
            {"shader", recordJson(f.record, pieceNames)}};
}

// The framebuffer at one pixel (GL window coordinates).
nlohmann::json pixelJson(const Frame& frame, int wx, int wy) {
    const uint8_t* p = frame.pixel(wx, wy);
    const size_t i = size_t(wy) * frame.width + wx;
    return {{"color", {p[0], p[1], p[2], p[3]}}, {"depth24", frame.depth24[i]}, {"covered", frame.coverage[i] != 0}};
}

// inspect with a user's pair: the model's fragments at the pixel with every
// value the interpreter recorded; GL's framebuffer there (GL records nothing
// of a user's pair: no probe is compiled into it).
nlohmann::json pairInspectJson(const Options& o, const ResolvedScene& r, int wx, int wy,
                               std::unique_ptr<GlEngine>& gl, Error* error) {
    const ShaderPairFiles& pair = *r.shaders;
    nlohmann::json out;
    const TraceRequest request = TraceRequest::pixel(wx, wy);
    nlohmann::json model, glJson;
    if (o.engine != EngineChoice::Gl) {
        if (Status s = validateSettings(o.settings); !s) {
            *error = *s.error;
            return nullptr;
        }
        auto shaders = makeSceneInterpreter(pair);
        if (!shaders) {
            *error = shaders.error();
            return nullptr;
        }
        std::vector<RecordedFragment> recorded;
        auto frame = drawSceneWithInterpreter(r.scene, o.settings, **shaders, wx, wy, &recorded);
        if (!frame) {
            *error = frame.error();
            return nullptr;
        }
        model = pixelJson(*frame, wx, wy);
        model["engine"] = "model";
        nlohmann::json fragments = nlohmann::json::array();
        for (const RecordedFragment& f : recorded) {
            nlohmann::json j = recordedFragmentJson(f, {pair.fragmentName});
            // The source triangle's three vertices, each through the vertex shader recorded.
            nlohmann::json vertices = nlohmann::json::array();
            for (uint32_t v : f.vertices) {
                auto record = recordVertex(r.scene, o.settings, f.mesh, v, **shaders);
                if (!record) {
                    *error = record.error();
                    return nullptr;
                }
                vertices.push_back({{"index", v}, {"shader", recordJson(*record, {pair.vertexName})}});
            }
            j["vertices"] = vertices;
            fragments.push_back(j);
        }
        model["fragments"] = fragments;
    }
    if (o.engine != EngineChoice::Model) {
        auto g = renderWith(EngineChoice::Gl, r.scene, o.settings, request, gl, &pair);
        if (!g) {
            *error = g.error();
            return nullptr;
        }
        glJson = pixelJson(g->frame, wx, wy);
        glJson["engine"] = "gl";
        glJson["notes"] = g->trace.notes;
    }
    if (o.engine == EngineChoice::Both) {
        int maxDelta = 0;
        for (int c = 0; c < 4; ++c)
            maxDelta = std::max(maxDelta, std::abs(model["color"][c].get<int>() - glJson["color"][c].get<int>()));
        out["model"] = model;
        out["gl"] = glJson;
        out["color_max_delta"] = maxDelta;
        // The pixel agrees when it is covered alike, at the same depth24, colour within 1/255.
        out["agree"] = model["covered"] == glJson["covered"] && model["depth24"] == glJson["depth24"] && maxDelta <= 1;
    } else {
        out = o.engine == EngineChoice::Gl ? glJson : model;
    }
    out["shaders"] = {{"vertex", pair.vertexName}, {"fragment", pair.fragmentName}};
    return out;
}

// inspect --shader-record: the lit shaders on the interpreter, recorded at the
// pixel, each fragment's values put under the model's fragment of the same
// draw-order position (both list every fragment that reached the pixel).
Status addLitRecords(const Options& o, const Scene& scene, int wx, int wy, nlohmann::json& modelHistory) {
    auto shaders = shader::makeLitInterpreter(shaderDir(), o.settings);
    if (!shaders) return shaders.error();
    auto fsPieces = shader::litPieces(shaderDir(), o.settings, false);
    if (!fsPieces) return fsPieces.error();
    std::vector<std::string> names;
    for (const shader::SourcePiece& p : *fsPieces) names.push_back(p.name);
    std::vector<RecordedFragment> recorded;
    auto frame = drawSceneWithInterpreter(scene, o.settings, **shaders, wx, wy, &recorded);
    if (!frame) return frame.error();
    nlohmann::json& fragments = modelHistory["fragments"];
    if (fragments.size() != recorded.size()) {
        modelHistory["shader_record_note"] = "the interpreter saw " + std::to_string(recorded.size()) +
                                             " fragment(s) at the pixel, the model engine " +
                                             std::to_string(fragments.size()) + "; records listed apart";
        nlohmann::json apart = nlohmann::json::array();
        for (const RecordedFragment& f : recorded) apart.push_back(recordedFragmentJson(f, names));
        modelHistory["shader_records"] = apart;
        return Status::success();
    }
    for (size_t i = 0; i < recorded.size(); ++i) fragments[i]["shader"] = recordJson(recorded[i].record, names);
    return Status::success();
}

// The options with a resolved scene's settings (and picked pixel, if none was given).
Options withScene(const Options& given, const ResolvedScene& r) {
    Options o = given;
    o.settings = r.settings;
    if (!o.pixel && r.pick) o.pixel = r.pick;
    return o;
}

// Image coordinates (x right, y down, as a viewer shows them) to GL window coordinates.
Expected<std::pair<int, int>> windowPixel(const Options& o) {
    if (!o.pixel) return Error{"--pixel", "no pixel given", "e.g. --pixel 320,240 (x from the left, y from the top)"};
    auto [x, y] = *o.pixel;
    if (x < 0 || y < 0 || x >= o.settings.width || y >= o.settings.height)
        return Error{"--pixel", std::to_string(x) + "," + std::to_string(y) + " is outside the " +
                                    std::to_string(o.settings.width) + "x" + std::to_string(o.settings.height) + " frame",
                     "x in 0.." + std::to_string(o.settings.width - 1) + ", y in 0.." + std::to_string(o.settings.height - 1)};
    return std::make_pair(x, o.settings.height - 1 - y);
}

// The command that draws this record again: the scene as given, and every
// setting the record depends on spelled out (a lesson's own settings included).
std::string reproducingCommand(const Options& o) {
    const RenderSettings& s = o.settings;
    std::string c = "pipelens inspect " + (o.positional.empty() ? std::string(kDefaultScene) : o.positional[0]);
    c += " --pixel " + std::to_string(o.pixel->first) + "," + std::to_string(o.pixel->second);
    c += " --engine both --json --size " + std::to_string(s.width) + "x" + std::to_string(s.height);
    c += std::string(" --brdf ") + brdfName(s.brdf) + " --shading " + shadingRateName(s.shadingRate);
    for (int vi = 0; vi < kVaryingCount; ++vi)
        c += std::string(" --qualifier ") + varyingName(Varying(vi)) + "=" + qualifierName(s.qualifiers[vi]);
    c += std::string(" --cull ") + cullModeName(s.cull) + " --provoking " +
         (s.provoking == ProvokingVertex::Last ? "last" : "first");
    c += std::string(" --method ") + interpolationMethodName(s.interpolation) + " --span " +
         std::to_string(s.spanLength) + " --precision " + precisionName(s.precision) + " --subpixel-bits " +
         std::to_string(s.subpixelBits);
    if (s.exposure != 1.0f) c += " --exposure " + std::to_string(s.exposure);
    return c;
}

nlohmann::json inspectJson(const Options& o, const Scene& scene, int wx, int wy, std::unique_ptr<GlEngine>& gl,
                           Error* error) {
    auto history = [&](EngineChoice e) -> nlohmann::json {
        auto r = renderWith(e, scene, o.settings, TraceRequest::pixel(wx, wy), gl);
        if (!r) {
            *error = r.error();
            return nullptr;
        }
        nlohmann::json j = pixelHistoryJson(scene, *r, wx, wy);
        if (e == EngineChoice::Model && o.shaderRecord) {
            if (Status s = addLitRecords(o, scene, wx, wy, j); !s) {
                *error = *s.error;
                return nullptr;
            }
        }
        return j;
    };
    nlohmann::json out;
    if (o.engine == EngineChoice::Both) {
        nlohmann::json model = history(EngineChoice::Model);
        if (model.is_null()) return nullptr;
        nlohmann::json glJson = history(EngineChoice::Gl);
        if (glJson.is_null()) return nullptr;
        out = compareJson(model, glJson);
    } else {
        out = history(o.engine);
        if (out.is_null()) return nullptr;
    }
    out["scene"] = scene.id;
    if (!scene.notes.empty()) out["scene_notes"] = scene.notes;
    out["pixel"] = {o.pixel->first, o.pixel->second};
    out["size"] = {o.settings.width, o.settings.height};
    out["format_version"] = kInspectFormatVersion;
    out["settings"] = settingsJson(o.settings);
    out["command"] = reproducingCommand(o);
    return out;
}

}  // namespace

int printHelp(const std::string& command) {
    if (command == "render") {
        std::cout << "pipelens render SCENE --out FILE.png [--engine model|gl] [options]\n"
                     "Draws SCENE (an id from 'pipelens list' or a .gltf/.glb path) and writes a PNG.\n" << kMethodHelp << kShaderHelp;
    } else if (command == "inspect") {
        std::cout << "pipelens inspect SCENE --pixel X,Y [--engine model|gl|both] [--json] [--out FILE] [options]\n"
                     "The whole history of one pixel: every fragment that reached it (depth-test losers\n"
                     "included), its vertices, barycentrics, varyings and shading terms.\n"
                     "X,Y count from the image's top-left; each fragment's \"window\" is its GL window\n"
                     "position (origin bottom-left, pixel centres at +0.5, z in [0,1]).\n"
                     "  --shader-record         also run lit.vert/lit.frag on the model's GLSL interpreter and put\n"
                     "                          each fragment's recorded values (variable, file, line, loop\n"
                     "                          iteration) under it, as \"shader\"\n" << kMethodHelp << kShaderHelp;
    } else if (command == "compare") {
        std::cout << "pipelens compare SCENE [--out DIFF.png] [options]\n"
                     "Model against GL over the whole frame: pixels covered by one and not the other,\n"
                     "colour max and mean |delta| in 1/255 steps, depth24 mismatches (count, max steps),\n"
                     "depth-test verdict flips (pixels where the engines kept different triangles), and a\n"
                     "difference image. --json prints the same as JSON.\n"
                     "Exit code 0 whatever the differences; 1 on bad input.\n" << kMethodHelp << kShaderHelp;
    } else if (command == "list") {
        std::cout << "pipelens list\nWhat pipelens can open, one per line, the id first.\n";
    } else if (command == "check") {
        std::cout << "pipelens check LESSON [--vertex FILE --fragment FILE]\nValidates a lesson (an id from 'pipelens list', or a lesson folder): its file,\n"
                     "its text's equations and quoted numbers, and every task's check (model engine).\n"
                     "A task that checks a shader compares your pair (--vertex/--fragment, default the lesson's\n"
                     "starter pair) with the lesson's reference on both engines: same coverage, colour within\n"
                     "the task's tolerance; else the first differing pixel (reading order) and what both\n"
                     "fragment shaders computed there.\n"
                     "Exit 0 with one line 'OK ...'; 1 with the file, field and reason, or a wrong answer.\n";
    } else if (command == "tour") {
        std::cout << "pipelens tour [SCENE] [--out FOLDER] [options]\n"
                     "What 'pipelens' does with no display: renders SCENE (default sphere) in both engines,\n"
                     "inspects one fragment and draws the front end headless. Every file goes into FOLDER\n"
                     "(default ./out), named after the scene.\n" << kMethodHelp;
    } else if (command == "bench") {
        std::cout << "pipelens bench [SCENE|all] [--csv FILE] [--chart FILE.svg|.png] [--budget E] [--runs N] [--sweeps]\n"
                     "pipelens bench [SCENE|all] --perf [--scaling] [--csv FILE] [--chart FILE] [--runs N]\n"
                     "The speed/accuracy study: every method timed against its peer in the same run and\n"
                     "measured against the exact reference. --chart FILE writes FILE (the first chart) and\n"
                     "FILE-<study>.svg/.png beside it; --perf times the model engine against GL.\n";
    } else {
        std::cout << "pipelens — the OpenGL pipeline, run in the open\n\n"
                     "  pipelens                 the main job: the window where there is a display; with none,\n"
                     "                           the headless tour\n"
                     "  pipelens gui [SCENE]     the front end (window; headless with --screenshot)\n"
                     "  pipelens tour [SCENE]    renders in both engines, inspects one fragment, says where the files went\n"
                     "  pipelens list            scenes (and lessons) by id\n"
                     "  pipelens render SCENE    draw to a PNG\n"
                     "  pipelens inspect SCENE   one pixel's whole history, as JSON\n"
                     "  pipelens compare SCENE   model against GL over the frame\n"
                     "  pipelens check LESSON    validate a lesson and run its task checks\n"
                     "  pipelens bench [SCENE]   the speed/accuracy study (--perf: model against GL frame times)\n"
                     "  pipelens shader-test FILE…  piglit .shader_test files on both engines, a verdict each\n"
                     "  pipelens help COMMAND    the same as 'pipelens COMMAND --help'\n"
                     "  pipelens --version       the version, and the GL renderer the GL engine draws with\n\n"
                     "'pipelens COMMAND --help' for each.\n";
    }
    return 0;
}

int runRender(const Options& o) {
    if (o.out.empty()) return fail(Error{"--out", "no output file given", "e.g. --out sphere.png"});
    if (o.engine == EngineChoice::Both) return fail(Error{"--engine", "render draws with one engine", "use model or gl"});
    auto resolved = sceneFrom(o);
    if (!resolved) return fail(resolved.error());
    std::unique_ptr<GlEngine> gl;
    const ShaderPairFiles* pair = resolved->shaders ? &*resolved->shaders : nullptr;
    auto r = renderWith(o.engine, resolved->scene, resolved->settings, TraceRequest::off(), gl, pair);
    if (!r) return fail(r.error());
    if (Status s = writePngBottomUp(o.out, r->frame.width, r->frame.height, r->frame.rgba8); !s) return fail(*s.error);
    std::cout << "wrote " << o.out << " (" << r->frame.width << "x" << r->frame.height << ", "
              << (o.engine == EngineChoice::Gl ? "gl" : "model") << " engine)\n";
    return 0;
}

int runInspect(const Options& given) {
    auto resolved = sceneFrom(given);
    if (!resolved) return fail(resolved.error());
    Options o = withScene(given, *resolved);
    const Scene* scene = &resolved->scene;
    if (Status s = validateSettings(o.settings); !s) return fail(*s.error);
    auto wp = windowPixel(o);
    if (!wp) return fail(wp.error());
    std::unique_ptr<GlEngine> gl;
    Error error;
    nlohmann::json j = resolved->shaders ? pairInspectJson(o, *resolved, wp->first, wp->second, gl, &error)
                                         : inspectJson(o, *scene, wp->first, wp->second, gl, &error);
    if (j.is_null()) return fail(error);
    if (resolved->shaders) {
        j["scene"] = scene->id;
        j["pixel"] = {o.pixel->first, o.pixel->second};
        j["size"] = {o.settings.width, o.settings.height};
        j["format_version"] = kInspectFormatVersion;
    }
    std::string text = jsonText(j);
    if (!o.out.empty()) {
        if (Status s = writeWholeFile(o.out, text); !s) return fail(*s.error);
        std::cout << "wrote " << o.out << "\n";
    } else {
        std::cout << text << std::flush;
        if (!std::cout) return fail(Error{"standard output", "could not write the JSON", "check where the output goes"});
    }
    return 0;
}

int runCompare(const Options& given) {
    auto resolved = sceneFrom(given);
    if (!resolved) return fail(resolved.error());
    Options o = withScene(given, *resolved);
    const Scene* scene = &resolved->scene;
    std::unique_ptr<GlEngine> gl;
    const ShaderPairFiles* pair = resolved->shaders ? &*resolved->shaders : nullptr;
    auto model = renderWith(EngineChoice::Model, *scene, o.settings, TraceRequest::off(), gl, pair);
    if (!model) return fail(model.error());
    auto glResult = renderWith(EngineChoice::Gl, *scene, o.settings, TraceRequest::off(), gl, pair);
    if (!glResult) return fail(glResult.error());
    FrameComparison c = compareFrames(model->frame, glResult->frame);
    if (pair) {
        // The interpreter's draw keeps no frame trace: depth-test flips stay unknown.
    } else if (c.depthMismatches == 0) {
        // Equal stored depths everywhere: each pixel kept a fragment at the same depth in
        // both engines. (Two triangles tied at that depth in one engine but not the other
        // would still hide a flip; the colour count above is where it would show.)
        c.flipsKnown = true;
    } else {
        // Which surface won where the depths differ needs every fragment of the model's frame.
        auto traced = renderWith(EngineChoice::Model, *scene, o.settings, TraceRequest::frame(), gl);
        if (!traced) return fail(traced.error());
        c = compareFrames(traced->frame, glResult->frame, &traced->trace);
    }
    if (o.json) {
        nlohmann::json j{{"scene", scene->id}, {"size", {c.width, c.height}}, {"covered_both", c.coveredBoth},
                         {"covered_only_model", c.coveredOnlyA}, {"covered_only_gl", c.coveredOnlyB},
                         {"max_delta", c.maxDelta}, {"mean_delta", c.meanDelta},
                         {"within_1", c.within(1)}, {"within_2", c.within(2)},
                         {"depth24_mismatches", c.depthMismatches}, {"depth24_max_steps", c.maxDepthSteps},
                         {"depth_flips", c.depthFlips}, {"identical", c.identical()},
                         {"settings", settingsJson(o.settings)}};
        std::cout << jsonText(j);
    } else {
        std::cout << scene->id << " at " << c.width << "x" << c.height << ", model against gl\n"
                  << describeComparison(c, "model", "gl");
    }
    if (!o.out.empty()) {
        if (Status s = writePngBottomUp(o.out, c.width, c.height, c.diffImage); !s) return fail(*s.error);
        std::cout << "wrote the difference image to " << o.out
                  << " (grey: equal, yellow: colour differs, cyan: depth24 differs, magenta: a different\n"
                     "  triangle won the depth test, red: only model covered, blue: only gl)\n";
    }
    return 0;
}

int runTour(const Options& given) {
    if (!given.vertexShader.empty() || !given.fragmentShader.empty())
        return fail(Error{"--vertex/--fragment", "the tour draws the lit shaders",
                          "use render, inspect or compare with your shader pair"});
    Options o = given;
    std::string sceneId = o.positional.empty() ? kDefaultScene : o.positional[0];
    auto resolved = resolveScene(sceneId, given);
    if (!resolved) return fail(resolved.error());
    o = withScene(given, *resolved);
    const Scene* scene = &resolved->scene;
    // Every file goes into the --out folder (default ./out), named after the
    // scene's last path part, never beside the scene file.
    std::filesystem::path dir = o.out.empty() ? std::filesystem::path("out") : std::filesystem::path(o.out);
    const std::string stem = fileStemFor(scene->id);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return fail(Error{dir.string(), "could not create the output folder: " + ec.message(), ""});

    std::unique_ptr<GlEngine> gl;
    // A lesson's picked pixel, or one on the lit side of the default sphere.
    if (!o.pixel) o.pixel = std::make_pair(o.settings.width / 2 + o.settings.width / 10, o.settings.height / 2 - o.settings.height / 10);
    const auto [px, py] = *o.pixel;
    o.engine = EngineChoice::Both;
    auto wp = windowPixel(o);
    if (!wp) return fail(wp.error());

    std::cout << "pipelens: no display here, so the headless tour of '" << scene->id << "' ("
              << o.settings.width << "x" << o.settings.height << ")\n";
    for (EngineChoice e : {EngineChoice::Model, EngineChoice::Gl}) {
        auto r = renderWith(e, *scene, o.settings, TraceRequest::off(), gl);
        if (!r) return fail(r.error());
        std::string file = (dir / (stem + (e == EngineChoice::Model ? "-model.png" : "-gl.png"))).string();
        if (Status s = writePngBottomUp(file, r->frame.width, r->frame.height, r->frame.rgba8); !s) return fail(*s.error);
        std::cout << "  rendered  " << file << "\n";
    }
    Error error;
    nlohmann::json j = inspectJson(o, *scene, wp->first, wp->second, gl, &error);
    if (j.is_null()) return fail(error);
    std::string inspectFile = (dir / (stem + "-pixel.json")).string();
    if (Status s = writeWholeFile(inspectFile, jsonText(j)); !s) return fail(*s.error);
    std::cout << "  inspected pixel " << px << "," << py << " (from the top-left) in both engines: " << inspectFile
              << "\n    " << j["model"]["fragments"].size() << " fragment(s) reached it; largest model-gl difference "
              << j["max_abs_difference"].get<double>() << "\n";
    // The front end itself, drawn headless through OSMesa with the same pick.
    const std::string uiFile = (dir / (stem + "-ui.png")).string();
    const std::string pickArg = std::to_string(px) + "," + std::to_string(py);
    if (pl::gui::runGui({sceneId, "--pick", pickArg, "--screenshot", uiFile}) == 0)
        std::cout << "  the front end, drawn headless (what the window shows on a display): " << uiFile << "\n";
    std::cout << "Open the PNGs in an image viewer; 'pipelens --help' lists the commands.\n";
    return 0;
}

}  // namespace pl::cli
