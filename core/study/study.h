// The speed/accuracy study (issue 5): every method is a RenderSettings (or a
// tessellation), timed as a whole frame and measured against an exact
// reference (study/reference.h). One StudyResult per study and scene; each is
// charted error (log) against time with its Pareto front (study/chart.h).
//
//   interpolation  checker-plane  perspective (peer), affine, span-N (N = 2…32), GL
//   precision      checker-plane  double (peer) / float in stages 4–5, GL
//   subpixel       checker-plane  4, 8 (peer), 16 bits, GL       (error: silhouette pixels)
//   shading        sphere         per-fragment / per-vertex × 8…256 segments (peer: per-fragment, 64), GL
//   precision      sphere         double (peer) / float, GL
//   subpixel       sphere         4, 8 (peer), 16 bits, GL
// Errors: plane — |uv − uv_exact| in texels of a 256-texel texture over uv 0..1
// (1 texel = 1/256 uv = 1/32 of a checker square); sphere — the largest channel
// |rgba8 − 255·clamp(L_exact)| in 1/255 steps (the unorm rounding alone gives
// up to 0.5) over pixels whose four neighbours the reference also covers;
// silhouette — pixels covered by exactly one of frame and reference. The plane is
// also studied with the camera rolled 30° ("checker-plane-rolled"): unrolled,
// each row is a line of constant depth on the floor and spans are exact.
#pragma once
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine.h"
#include "render_settings.h"
#include "scene/scene.h"
#include "util/error.h"

namespace pl::study {

// The GL engine as the study sees it (the app passes GlEngine::render), so this
// library needs no GL.
using Renderer = std::function<Expected<RenderResult>(const Scene&, const RenderSettings&, const TraceRequest&)>;

struct Method {
    std::string name;    // "span-16", "per-vertex-32", "gl"
    std::string engine;  // "model" or "gl"
    RenderSettings settings;
    int segments = 0;    // UV-sphere tessellation; 0 = the scene's own
};

struct Timing {
    double medianMs = 0, minMs = 0, maxMs = 0;
    int runs = 0;
};

struct StudyPoint {
    Method method;
    Timing time;
    double errorMax = 0, errorMean = 0;  // in the study's unit, over pixels covered by both
    uint64_t pixelsMeasured = 0;
    uint64_t silhouette = 0;              // coverage differences against the reference
    double error = 0;                     // what the chart and the budget use (max or silhouette)
    double ratioToPeer = 1;               // median time / the peer's median time
    bool pareto = false;
};

struct StudyResult {
    std::string study;      // "interpolation", …
    std::string scene;      // "checker-plane" or "sphere"
    std::string errorName;  // e.g. "max uv error (texels)"
    std::string peer;       // the method the ratios are to
    std::vector<StudyPoint> points;
    std::vector<std::string> notes;
};

// Error against a driving parameter (where a method degrades rather than fails).
// Made with sweepOf(name, scene, parameter, error, logParameter).
struct SweepResult {
    std::string name, scene, parameterName, errorName;
    bool logParameter = true;
    struct Series {
        std::string method;
        std::vector<std::pair<double, double>> points;  // (parameter, error)
    };
    std::vector<Series> series;
    std::vector<std::string> notes;
    bool logError = true;  // false: a linear error axis (a fraction 0…1)
    // Vertical lines at a parameter value, e.g. a predicted onset: (label, x).
    std::vector<std::pair<std::string, double>> markers;
};
inline SweepResult sweepOf(std::string name, std::string scene, std::string parameterName, std::string errorName,
                           bool logParameter) {
    SweepResult s;
    s.name = std::move(name);
    s.scene = std::move(scene);
    s.parameterName = std::move(parameterName);
    s.errorName = std::move(errorName);
    s.logParameter = logParameter;
    return s;
}

struct StudyOptions {
    int runs = 5;             // timed runs after one warm-up
    int width = 640, height = 480;
    int threads = 0;          // model threads (RenderSettings::threads)
    Renderer gl;              // empty: no GL point
    int glProbeStep = 24;     // GL plane uv: probe every N-th pixel in x and y

    // Study a given scene instead of the built-in one of that id: a lesson's
    // uv-sphere, or the front end's current scene. `settings` is then the
    // methods' starting point (its BRDF, qualifiers …; width, height and threads
    // come from above). See studyKindOf for which scenes qualify.
    std::optional<Scene> scene;
    std::optional<RenderSettings> settings;
    // The shading study's tessellations (empty: 8, 16, 32, 64, 128, 256) and
    // shading rates (empty: per-fragment and per-vertex). Fewer keep it fast.
    std::vector<int> sphereSegments;
    std::vector<ShadingRate> shadingRates;
    bool mainStudyOnly = false;  // only mainStudyOf(id): skip precision and subpixel
};

// The scenes the study has an exact reference for.
std::vector<std::string> studyScenes();
bool hasReference(const std::string& sceneId);
// Which reference a scene can be measured with: "checker-plane" or "sphere" for
// those built-in scenes, "sphere" for any scene of one procedural uv-sphere (a
// lesson's {"kind": "uv-sphere"}); empty when the study has no exact reference.
std::optional<std::string> studyKindOf(const Scene& scene);

// Every study of one scene, timed and measured.
Expected<std::vector<StudyResult>> runStudies(const std::string& sceneId, const StudyOptions& options);

// The sweeps of one scene: for checker-plane, error against the viewing angle
// and against distance from the origin; for the sphere, error against tessellation.
Expected<std::vector<SweepResult>> runSweeps(const std::string& sceneId, const StudyOptions& options);

// Mark the points no other point beats in both time and error.
void markParetoFront(std::vector<StudyPoint>& points);

// "Model no more than the scene needs": the cheapest model method (median time;
// on a tie the coarser tessellation) of the scene's main study whose error is
// within `budget` (texels for the plane, 1/255 steps for the sphere).
struct BudgetChoice {
    std::string scene, study, errorName;
    double budget = 0;
    std::optional<StudyPoint> choice;  // empty: no method meets the budget
};
BudgetChoice cheapestWithin(const std::vector<StudyResult>& results, const std::string& sceneId, double budget);

// The study a scene's budget is chosen from: interpolation (plane), shading (sphere).
std::string mainStudyOf(const std::string& sceneId);

// A scene with its UV sphere re-tessellated (same radius, transform, material).
Scene withSphereSegments(const Scene& scene, int segments);

// Time `render` (median of `runs` after one warm-up).
Timing timeRuns(int runs, const std::function<void()>& render);

}  // namespace pl::study
