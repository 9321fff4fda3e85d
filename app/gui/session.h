// The front end's state: what is drawn (scene + settings), what is selected
// (pick, step), and what the engines returned for them. The engines run on the
// session's worker thread (the GL engine in a context of its own there), only
// when an input changed; the UI thread never waits for them: until a new result
// arrives it shows the last one (busy() says a newer one is being made).
// Panels read the results as const values.
//
// What the model records follows what is on screen: the whole frame when the
// stepper is stepping, one pixel (the pick) otherwise, nothing without a pick.
// The qualifier what-ifs at the pick are pixel-only runs (renderModelPixel); the
// linear/perspective comparison is rendered only while its tab is open.
#pragma once
#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "compare/frame_compare.h"
#include "engine.h"
#include "gui/line_record.h"
#include "render_settings.h"
#include "scene/scene.h"
#include "shader_pair.h"
#include "study/study.h"
#include "trace/trace_steps.h"
#include "util/error.h"

namespace pl {
class GlEngine;
struct Lesson;
namespace shader {
class GlslInterpreter;
}
}

namespace pl::gui {

// A picked pixel in GL window coordinates (origin bottom-left).
struct Pick {
    int x = 0, y = 0;
    bool operator==(const Pick& o) const { return x == o.x && y == o.y; }
    bool operator!=(const Pick& o) const { return !(*this == o); }
};

enum class SceneView : int { SideBySide, Gl, Model, Difference };

// What the user has selected. Panels change it; Session::update reacts.
struct Selection {
    std::optional<Pick> pick;
    bool stepping = false;   // the stepper is walking a recorded frame
    // The model view shows the stepper's partial frame (the step has moved): a
    // new input then needs the whole-frame trace in the same job. Until then the
    // finished frame is shown, so an input's views come first from a pixel trace
    // and the frame trace follows in the next job (issue 13: lesson 05 opens stepping).
    bool partialShown = false;
    Step step;
    bool playing = false;
    float stepsPerSecond = 60.0f;
    int fragmentAtPick = 0;  // which of the fragments at the pick the close-ups follow
    SceneView view = SceneView::SideBySide;
};

// The picked pixel's fragments with every varying under one qualifier.
struct QualifierRun {
    Qualifier qualifier = Qualifier::Smooth;
    Trace trace;  // Pixel granularity at the pick
};

// Linear (noperspective) against perspective-correct (smooth) for the whole frame.
struct InterpolationComparison {
    Frame linear, perspective;
    std::vector<uint8_t> heatRgba8;  // row 0 at the bottom; colour scale heatColor()
    std::vector<uint8_t> stepsDiff;  // per pixel max channel |Δ| in 1/255 steps
    int maxSteps = 0;
    double meanSteps = 0.0;          // over pixels either covered
    uint64_t pixelsDiffering = 0;
};
// The heat map's colour for a difference of `steps` colour steps, saturating at `scaleMax`.
std::array<uint8_t, 4> heatColor(int steps, int scaleMax);

// The speed/accuracy study of the current scene (core/study), for the chart
// panel. It times whole frames, so it runs only when asked, at a small size.
struct StudyRun {
    std::string kind;                         // the reference used: "sphere" or "checker-plane"
    std::vector<study::StudyResult> results;  // the scene's main study (interpolation or shading)
    std::string error;                        // why there is no result, if none
    int width = 0, height = 0, runs = 0;
    double seconds = 0;                       // how long the study took
    int serial = 0;                           // 1 for the first study run, then 2, … (charts redraw on change)
};
constexpr int kStudyWidth = 320, kStudyHeight = 240, kStudyRuns = 3;

// A uniform the user's pair declares, as the model's interpreter reflects it
// (issue 14): what the Parameters panel offers a widget for.
struct ShaderUniformInfo {
    std::string name;          // GL's leaf name ("tint", "lightPhi[2]")
    bool integer = false;      // int/uint/bool (and sampler: its unit); else float
    int components = 1;        // per column
    int columns = 1;           // > 1: a matrix (listed, not edited)
    bool documented = false;   // set by the program from the scene (docs/shader-uniforms.md): read-only
};
// The user's pair in the engines: the last setShaderPair compiled (or not) on both.
struct ShaderPairStatus {
    uint64_t serial = 0;              // the setShaderPair call this answers (0: none yet)
    std::string modelError, glError;  // empty: compiled; else the engine's file:line messages
    bool active = false;              // a user pair is drawn: the last one that built on both engines
};
// One fragment shader run at the pick with the user's pair (model, interpreter):
// what the inspector shows plainly when there is no twin trace.
struct PickedShaderFragment {
    size_t mesh = 0;
    float fragCoordZ = 0;
    bool frontFacing = true, discarded = false, failedEarlyDepth = false;
    std::array<float, 4> color{};     // output 0 as written (before unorm8)
};

struct Timings {
    double modelMs = 0, glMs = 0, qualifierMs = 0, interpolationMs = 0, lineRecordMs = 0;
    double shaderCompileMs = 0;  // the user pair's last compile on both engines (worker)
    double latencyMs = 0;  // the last result: from the input change to the result in hand (UI thread)
};

// How the session gets its GL engine: `make` runs on the worker thread (the
// engine's context is current there and only there), `done` on the same thread
// after the engine is gone. An empty `make`: no GL engine, `why` says why.
struct GlWorkerContext {
    std::function<Expected<std::unique_ptr<GlEngine>>()> make;
    std::function<void()> done;
    std::string why;
};

class Session {
public:
    // Starts the worker thread and makes the GL engine there (waits for that).
    explicit Session(GlWorkerContext gl);
    ~Session();
    Session(const Session&) = delete;
    Session& operator=(const Session&) = delete;

    // Synchronous: update() waits for the renders it starts (headless runs,
    // screenshots, tests that read results right after a frame).
    void setSynchronous(bool on) { synchronous_ = on; }
    // A newer result is being made; the one shown is the last good one.
    bool busy() const { return jobRunning_; }
    // Wait for the render in flight, if any, and take its result.
    void finishPending();
    // The render in flight is done (update() will take it) / wait until it is.
    bool resultReady();
    void waitForResult();
    // Called on the worker thread when a render is done (the window wakes its
    // event loop with it: no redraws while waiting, one as soon as it is ready).
    void setOnResult(std::function<void()> callback) { onResult_ = std::move(callback); }
    // The model's whole-frame trace of the scene as it is now (with the pick's
    // records): the one it has when stepping, else rendered now (the UI waits).
    Expected<RenderResult> frameTrace(const std::optional<Pick>& pick);
    // The pick the shown results were made for.
    const std::optional<Pick>& renderedPick() const { return renderedPick_; }
    // The GL result is for that pick too (after a new pick the model's records
    // come first, the GL engine's probe follows in the next result).
    bool glMatchesPick() const { return glPick_ == renderedPick_; }

    // Inputs. Each marks what it invalidates.
    void setScene(Scene scene, RenderSettings settings, std::string label);
    // Load a .gltf/.glb (or builtin id); on failure the old scene stays and the
    // loader's message is returned.
    Status loadSceneFile(const std::string& path);
    Scene& editScene() { inputsChanged_ = true; return scene_; }
    RenderSettings& editSettings() { inputsChanged_ = true; return settings_; }
    void markInputsChanged() { inputsChanged_ = true; }
    void setLesson(std::shared_ptr<const Lesson> lesson);
    // The shader pair both engines draw (issue 14): nullopt = the course's
    // lit.vert + lit.frag, with the settings' qualifiers and shading rate. The
    // Shader tab sets it; the line-by-line view records the pick with it.
    void setShaderPair(std::optional<ShaderPairFiles> pair) {
        shaderPair_ = std::move(pair);
        ++shaderPairSerial_;
        inputsChanged_ = true;
    }
    const std::optional<ShaderPairFiles>& shaderPair() const { return shaderPair_; }
    // Bumped by every setShaderPair; shaderStatus().serial catches up when the
    // worker has compiled that pair on both engines (off the UI thread). A pair
    // that fails on either engine leaves the last good one drawn on both.
    uint64_t shaderPairSerial() const { return shaderPairSerial_; }
    const ShaderPairStatus& shaderStatus() const { return shaderStatus_; }
    bool drawsUserPair() const { return shaderStatus_.active; }
    // The drawn pair's uniforms (the interpreter's reflection), both stages, in order.
    const std::vector<ShaderUniformInfo>& shaderUniforms() const { return shaderUniforms_; }
    // The user's values for the pair's own uniforms, to both engines at every render.
    void setUserUniforms(std::vector<UserUniformValue> values) {
        userUniforms_ = std::move(values);
        inputsChanged_ = true;
    }
    const std::vector<UserUniformValue>& userUniforms() const { return userUniforms_; }
    // With a user pair drawn: the model's fragment shader runs at the pick, in draw order.
    const std::vector<PickedShaderFragment>& pickedShaderFragments() const { return pickedShaderFragments_; }
    // Whether the lesson text is on screen: its quoted values (<!-- value Q = … -->)
    // are then measured at the current pick (core's measureQuantity, on the worker).
    void setWantQuotedValues(bool want) { wantQuoted_ = want; }
    // The lesson text's quoted quantities in text order, and each one's value at
    // the current pick (empty: not measured, or it could not be).
    const std::vector<std::string>& quotedQuantities() const { return quotedQuantities_; }
    const std::vector<std::vector<double>>& quotedValues() const { return quotedValues_; }
    // A widget is held (a drag in progress): jobs go only for what the inputs or
    // the pick changed; what follows them (the stepper's frame trace, GL's probe
    // after a new pick, the what-ifs) waits until it is let go. Otherwise a UI
    // frame that starts before its widgets apply the next mouse move posts a
    // follow-up, and the drag's next value waits behind it (issue 13).
    void setInteracting(bool held) { interacting_ = held; }
    // While a UI frame is built and drawn, the follow-ups wait too: they are not
    // in that frame, and a GL probe rendered beside the frame's drawing took the
    // cores llvmpipe draws the UI with (a pick's frame drew in ~17 ms instead of ~11).
    // GuiApp holds them from its frame's start until framePresented().
    void setHoldFollowUps(bool hold) { holdFollowUps_ = hold; }
    // Whether the interpolation comparison is on screen (it costs two renders).
    void setWantInterpolation(bool want) { wantInterpolation_ = want; }
    // Whether the line-by-line view is on screen: the pick is then recorded on
    // the interpreter with the pair drawn (gui/line_record.h), on the worker.
    void setWantLineRecord(bool want) { wantLineRecord_ = want; }
    // The last such record (null: none for the current inputs and pick yet).
    const LineRecord* lineRecord() const { return haveLineRecord_ ? &lineRecord_ : nullptr; }

    // Run the study for the scene and settings as they are now (blocks for a few
    // seconds: 320x240, three timed runs per method, the GL engine as one more point).
    void runStudy();
    // The last study, if one ran; stale() says the scene or settings changed since.
    const StudyRun* study() const { return study_ ? &*study_ : nullptr; }
    bool studyStale() const { return studyInputs_ != studyGeneration_; }

    // Take a finished result, and start the renders the inputs and selection
    // now need if the worker is free. Returns true if a result was taken.
    bool update(Selection& selection);

    const Scene& scene() const { return scene_; }
    const RenderSettings& settings() const { return settings_; }
    const std::string& label() const { return label_; }
    const Lesson* lesson() const { return lesson_.get(); }
    const RenderResult& model() const { return model_; }
    const RenderResult* gl() const { return haveGlEngine_ ? &glResult_ : nullptr; }
    const std::string& glError() const { return glError_; }
    const std::string& error() const { return error_; }  // the last render error, if any
    const FrameComparison& difference() const { return difference_; }
    const std::array<QualifierRun, 3>& qualifierRuns() const { return qualifierRuns_; }
    bool haveQualifierRuns() const { return haveQualifierRuns_; }
    const InterpolationComparison* interpolation() const {
        return haveInterpolation_ ? &interpolation_ : nullptr;
    }
    bool modelHasFrameTrace() const { return model_.trace.request.granularity == Granularity::Frame; }
    const Timings& timings() const { return timings_; }
    // Bumped whenever a frame image changed (textures re-upload on change).
    uint64_t generation() const { return generation_; }
    const std::string& glRenderer() const { return glRenderer_; }

    // Stop the worker (its GL engine goes on its own thread, then `done` runs).
    void releaseGl();

private:
    // What one trip to the worker renders, and what it brings back.
    struct Job {
        std::shared_ptr<const Scene> scene;
        RenderSettings settings;
        std::optional<Pick> pick;
        bool stepping = false;
        bool model = false, gl = false, qualifierRuns = false, interpolation = false;
        bool lineRecord = false;
        std::optional<ShaderPairFiles> linePair;  // the pair the line record runs (nullopt: the lit pair)
        // Only the pick moved: the model's images stand, its pick's records come
        // from a pixel-only run (renderModelPixel) merged into the last trace.
        bool modelPixelOnly = false;
        std::vector<std::string> quoted;  // quantities to measure at the pick
        std::shared_ptr<const ShaderPairFiles> pair;  // null: the lit shaders
        uint64_t pairSerial = 0;
        std::vector<UserUniformValue> userUniforms;
    };
    struct Output {
        std::optional<RenderResult> model, gl;
        std::optional<FrameComparison> difference;
        std::optional<std::array<QualifierRun, 3>> qualifierRuns;
        std::optional<InterpolationComparison> interpolation;
        std::optional<LineRecord> lineRecord;
        std::optional<std::vector<std::vector<double>>> quoted;
        std::string error;
        Timings timings;
        std::optional<ShaderPairStatus> shaderStatus;  // set when the job compiled a pair
        std::vector<ShaderUniformInfo> shaderUniforms;
        std::vector<PickedShaderFragment> picked;
    };
    void workerMain(GlWorkerContext gl);
    // Idle time on the worker: build the GL program variants a click may ask for
    // next (each varying's other qualifiers, all-one-qualifier, Gouraud), so no
    // switch waits for a compile. Stops as soon as a task is posted.
    void warmVariants();
    std::shared_ptr<const Scene> warmScene_;  // worker: the last job's scene and settings
    RenderSettings warmSettings_;
    std::set<std::string> warmed_;            // worker: variants built
    LineShaderCache lineShaders_;             // worker: the pair the line record last compiled
    // Hand a task to the worker (it must be idle) / wait until it is idle.
    void post(std::function<void()> task);
    void waitIdle();
    bool waitIdleFor(std::chrono::milliseconds limit);  // true: idle within the limit
    bool workerIdle();
    void takeOutput();
    void runStudyOnWorker();
    Output render(const Job& job);
    void renderModelSide(const Job& job, Output& out, std::string& error);  // render's model thread
    // Worker, session_shaders.cpp: compile the job's pair on both engines (the
    // last good pair stays on failure), and draw the model's side with it.
    ShaderPairStatus usePair(const Job& job, std::vector<ShaderUniformInfo>& uniforms);
    Expected<RenderResult> renderModelWithPair(const Job& job, std::vector<PickedShaderFragment>& picked);
    std::unique_ptr<shader::GlslInterpreter> interpreter_;  // worker: the good pair on the model, or null
    std::shared_ptr<const ShaderPairFiles> goodPair_;       // worker: the pair GL draws, or null
    uint64_t triedPairSerial_ = 0;                           // worker

    std::thread worker_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::function<void()> task_;  // guarded by mutex_
    bool taskRunning_ = false, stop_ = false, workerReady_ = false;
    std::unique_ptr<GlEngine> glEngine_;  // lives on the worker thread
    bool haveGlEngine_ = false;
    std::string glError_, glRenderer_;
    std::atomic<bool> synchronous_{false};  // also read on the worker: no warm-ups then
    std::function<void()> onResult_;
    bool jobRunning_ = false;  // UI thread: a render job is posted and not yet taken
    Job job_;                  // the job in flight
    Output output_;            // written by the worker, read after it is idle
    std::chrono::steady_clock::time_point jobStart_;
    std::shared_ptr<const Scene> sceneSnapshot_;
    std::shared_ptr<const Lesson> lesson_;
    std::optional<ShaderPairFiles> shaderPair_;
    uint64_t shaderPairSerial_ = 0, requestedPairSerial_ = 0;
    bool modelOwed_ = false;  // a new pair's job drew GL only; the next draws both
    std::shared_ptr<const ShaderPairFiles> pairSnapshot_;
    ShaderPairStatus shaderStatus_;
    std::vector<ShaderUniformInfo> shaderUniforms_;
    std::vector<UserUniformValue> userUniforms_;
    std::vector<PickedShaderFragment> pickedShaderFragments_;
    Scene scene_;
    RenderSettings settings_;
    std::string label_;
    bool inputsChanged_ = true;
    bool wantInterpolation_ = false;
    bool interacting_ = false;
    bool holdFollowUps_ = false;

    // What the current results were computed for (or are being, once posted).
    std::optional<Pick> renderedPick_, requestedPick_, glPick_, requestedGlPick_;
    bool renderedStepping_ = false, requestedStepping_ = false;
    bool haveRender_ = false, requestedRender_ = false;
    bool requestedQualifierRuns_ = false, requestedInterpolation_ = false, requestedQuoted_ = false;
    bool wantQuoted_ = false;
    std::vector<std::string> quotedQuantities_;
    std::vector<std::vector<double>> quotedValues_;
    bool haveQualifierRuns_ = false, haveInterpolation_ = false;
    bool wantLineRecord_ = false, requestedLineRecord_ = false, haveLineRecord_ = false;
    LineRecord lineRecord_;

    RenderResult model_, glResult_;
    FrameComparison difference_;
    std::array<QualifierRun, 3> qualifierRuns_;
    InterpolationComparison interpolation_;
    std::string error_;
    Timings timings_;
    uint64_t generation_ = 0;
    std::optional<StudyRun> study_;
    int studySerial_ = 0;
    uint64_t studyInputs_ = 0, studyGeneration_ = 0;  // input changes seen / at the last study
};

}  // namespace pl::gui
