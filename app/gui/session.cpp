#include "gui/session.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <tuple>

#include "gl/gl_engine.h"
#include "gui/latency_log.h"
#include "lesson/lesson.h"
#include "lesson/lesson_check.h"
#include "model/model_engine.h"
#include "shader/interpreter.h"
#include "scene/builtin_scenes.h"

namespace pl::gui {

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

std::array<uint8_t, 4> heatColor(int steps, int scaleMax) {
    if (steps <= 0) return {18, 18, 28, 255};
    // 1 step and up: blue → cyan → yellow → red, saturating at scaleMax.
    float t = scaleMax <= 1 ? 1.0f : std::min(1.0f, float(steps - 1) / float(scaleMax - 1));
    struct Stop { float t, r, g, b; };
    const Stop stops[] = {{0.0f, 40, 70, 230}, {0.33f, 40, 210, 230}, {0.66f, 250, 230, 40}, {1.0f, 240, 40, 30}};
    for (int i = 0; i < 3; ++i) {
        if (t <= stops[i + 1].t) {
            float u = (t - stops[i].t) / (stops[i + 1].t - stops[i].t);
            auto mix = [u](float a, float b) { return uint8_t(a + (b - a) * u + 0.5f); };
            return {mix(stops[i].r, stops[i + 1].r), mix(stops[i].g, stops[i + 1].g), mix(stops[i].b, stops[i + 1].b),
                    255};
        }
    }
    return {240, 40, 30, 255};
}

Session::Session(GlWorkerContext gl) {
    glError_ = gl.why;
    worker_ = std::thread([this, gl = std::move(gl)]() mutable { workerMain(std::move(gl)); });
    // The engine is made before the UI draws: its context and glad's table are set up once.
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [&] { return workerReady_; });
}

Session::~Session() { releaseGl(); }

void Session::releaseGl() {
    if (!worker_.joinable()) return;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    worker_.join();
    jobRunning_ = false;
}

void Session::workerMain(GlWorkerContext gl) {
    if (gl.make) {
        auto made = gl.make();
        if (made) {
            glEngine_ = std::move(*made);
            glRenderer_ = glEngine_->rendererName();
        } else {
            glError_ = made.error().message();
        }
    }
    haveGlEngine_ = glEngine_ != nullptr;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        workerReady_ = true;
    }
    wake_.notify_all();
    for (;;) {
        std::function<void()> task;
        {
            std::unique_lock<std::mutex> lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || task_; });
            if (!task_) break;  // stopping, nothing left to do
            task = std::move(task_);
            task_ = nullptr;
        }
        latencyMark("worker task start");
        task();
        latencyMark("worker task end");
        {
            std::lock_guard<std::mutex> lock(mutex_);
            taskRunning_ = false;
        }
        wake_.notify_all();
        if (onResult_) onResult_();
        warmVariants();
    }
    glEngine_.reset();  // its GL objects go on the thread whose context holds them
    if (gl.done) gl.done();
}

namespace {
// What names a GL program variant (gl_program.cpp's define set, less the probe).
std::string variantKey(const RenderSettings& s) {
    std::string key;
    for (int v = 0; v < kVaryingCount; ++v) key += qualifierName(s.qualifier(Varying(v)));
    return key + (s.shadingRate == ShadingRate::PerVertex ? "+gouraud" : "");
}
}  // namespace

void Session::warmVariants() {
    if (!glEngine_ || !warmScene_ || synchronous_ || goodPair_) return;  // (a user pair has no variants)
    const RenderSettings& base = warmSettings_;
    std::vector<RenderSettings> variants{base};
    for (int v = 0; v < kVaryingCount; ++v)
        for (Qualifier q : {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat}) {
            RenderSettings s = base;
            s.qualifiers[size_t(v)] = q;
            variants.push_back(s);
        }
    for (Qualifier q : {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat}) {
        RenderSettings s = base;
        s.setAllQualifiers(q);
        variants.push_back(s);
    }
    RenderSettings gouraud = base;
    gouraud.shadingRate = base.shadingRate == ShadingRate::PerVertex ? ShadingRate::PerFragment : ShadingRate::PerVertex;
    variants.push_back(gouraud);
    for (RenderSettings s : variants) {
        if (!warmed_.insert(variantKey(s)).second) continue;
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (task_ || stop_) {
                warmed_.erase(variantKey(s));  // not built after all
                return;
            }
        }
        latencyMark("warm variant %s", variantKey(s).c_str());
        // A 16x16 frame builds the program and llvmpipe's shader for this state
        // (with the probe and without: the front end draws both ways).
        s.width = s.height = 16;
        glEngine_->render(*warmScene_, s, TraceRequest::pixel(8, 8));
        glEngine_->render(*warmScene_, s, TraceRequest::off());
    }
}

void Session::post(std::function<void()> task) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        task_ = std::move(task);
        taskRunning_ = true;
    }
    wake_.notify_all();
}

bool Session::workerIdle() {
    std::lock_guard<std::mutex> lock(mutex_);
    return !taskRunning_;
}

bool Session::waitIdleFor(std::chrono::milliseconds limit) {
    std::unique_lock<std::mutex> lock(mutex_);
    return wake_.wait_for(lock, limit, [&] { return !taskRunning_; });
}

void Session::waitIdle() {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [&] { return !taskRunning_; });
}

void Session::setLesson(std::shared_ptr<const Lesson> lesson) {
    lesson_ = std::move(lesson);
    quotedQuantities_.clear();
    quotedValues_.clear();
    requestedQuoted_ = false;
    if (!lesson_) return;
    // <!-- value QUANTITY = NUMBER ± TOL --> (lessons/README.md), in text order.
    const std::string& text = lesson_->textMarkdown;
    for (size_t at = 0; (at = text.find("<!-- value ", at)) != std::string::npos; at += 11) {
        size_t begin = at + 11, end = text.find(' ', begin);
        if (end == std::string::npos) break;
        quotedQuantities_.push_back(text.substr(begin, end - begin));
    }
}

void Session::setScene(Scene scene, RenderSettings settings, std::string label) {
    scene_ = std::move(scene);
    settings_ = settings;
    label_ = std::move(label);
    inputsChanged_ = true;
}

Status Session::loadSceneFile(const std::string& path) {
    auto loaded = loadScene(path);
    if (!loaded) return loaded.error();
    std::string label = loaded->id;
    scene_ = std::move(*loaded);
    settings_ = defaultSettingsFor(path);  // a file's scene starts from the defaults, not the last lesson's
    settings_.exposure = scene_.exposure;  // its own exposure (a glTF file with candela lights)
    label_ = std::move(label);
    setLesson(nullptr);
    inputsChanged_ = true;
    return Status::success();
}

void Session::runStudy() {
    // On the worker, where the GL engine lives; the UI waits (the study is asked for).
    finishPending();
    post([this] { runStudyOnWorker(); });
    waitIdle();
}

void Session::runStudyOnWorker() {
    auto t0 = std::chrono::steady_clock::now();
    StudyRun run;
    run.serial = ++studySerial_;
    run.width = kStudyWidth;
    run.height = kStudyHeight;
    run.runs = kStudyRuns;
    studyGeneration_ = studyInputs_;
    auto kind = study::studyKindOf(scene_);
    if (!kind) {
        run.error = "the study has an exact reference only for the checker-plane and for a scene of one UV sphere "
                    "(the sphere, lesson 10); this scene has none";
        study_ = std::move(run);
        return;
    }
    run.kind = *kind;
    study::StudyOptions o;
    o.runs = kStudyRuns;
    o.width = kStudyWidth;
    o.height = kStudyHeight;
    o.threads = settings_.threads;
    o.scene = scene_;
    o.settings = settings_;
    o.mainStudyOnly = true;  // the chart shows the scene's main study; bench has the rest
    if (glEngine_)
        o.gl = [this](const Scene& sc, const RenderSettings& s, const TraceRequest& r) { return glEngine_->render(sc, s, r); };
    auto r = study::runStudies(*kind, o);
    if (r) run.results = std::move(*r);
    else run.error = r.error().message();
    run.seconds = msSince(t0) / 1000.0;
    study_ = std::move(run);
}

namespace {
// Linear (all noperspective) against perspective-correct (all smooth), pixel by pixel.
InterpolationComparison compareInterpolation(Frame linear, Frame perspective) {
    InterpolationComparison c;
    c.linear = std::move(linear);
    c.perspective = std::move(perspective);
    const size_t n = size_t(c.linear.width) * c.linear.height;
    c.stepsDiff.assign(n, 0);
    double sum = 0;
    uint64_t counted = 0;
    for (size_t p = 0; p < n; ++p) {
        int d = 0;
        for (int ch = 0; ch < 3; ++ch)
            d = std::max(d, std::abs(int(c.linear.rgba8[p * 4 + ch]) - int(c.perspective.rgba8[p * 4 + ch])));
        c.stepsDiff[p] = uint8_t(d);
        c.maxSteps = std::max(c.maxSteps, d);
        if (c.linear.coverage[p] || c.perspective.coverage[p]) {
            sum += d;
            ++counted;
        }
        if (d > 0) ++c.pixelsDiffering;
    }
    c.meanSteps = counted ? sum / double(counted) : 0.0;
    c.heatRgba8.assign(n * 4, 0);
    for (size_t p = 0; p < n; ++p) {
        auto col = heatColor(c.stepsDiff[p], std::max(1, c.maxSteps));
        for (int ch = 0; ch < 4; ++ch) c.heatRgba8[p * 4 + ch] = col[size_t(ch)];
    }
    return c;
}
}  // namespace

// On the worker: what the job asks for, nothing more. The model's side runs on
// a thread of its own while the GL engine draws here (its context is current on
// this thread only): the two engines are independent, and each leaves the
// other's idle moments (llvmpipe's setup and read-back, the model's serial
// stages) to the other, so both views are ready after the slower of the two.
Session::Output Session::render(const Job& job) {
    Output out;
    if (job.pairSerial != triedPairSerial_) {
        auto t0 = std::chrono::steady_clock::now();
        out.shaderStatus = usePair(job, out.shaderUniforms);
        out.timings.shaderCompileMs = msSince(t0);
    }
    std::string modelError, glError;
    std::thread modelSide([&] { renderModelSide(job, out, modelError); });
    if (job.gl && glEngine_) {
        warmScene_ = job.scene;
        warmSettings_ = job.settings;
        warmed_.insert(variantKey(job.settings));
        auto t0 = std::chrono::steady_clock::now();
        glEngine_->setUserUniforms(job.userUniforms);
        const TraceRequest request = job.pick ? TraceRequest::pixel(job.pick->x, job.pick->y) : TraceRequest::off();
        latencyMark("gl start");
        auto r = glEngine_->render(*job.scene, job.settings, request);
        out.timings.glMs = msSince(t0);
        latencyMark("gl end %.1f ms", out.timings.glMs);
        if (r) out.gl = std::move(*r);
        else glError = "GL engine: " + r.error().message();
    }
    modelSide.join();
    out.error = modelError.empty() || glError.empty() ? modelError + glError : modelError + "; " + glError;
    if (out.model && out.gl && out.gl->frame.width == out.model->frame.width &&
        out.gl->frame.height == out.model->frame.height)
        out.difference = compareFrames(out.model->frame, out.gl->frame);
    return out;
}

// On the model's thread of a job (render above): every model result the job
// asks for. It writes only the model's fields of `out` (not out.gl, out.error).
void Session::renderModelSide(const Job& job, Output& out, std::string& error) {
    const Scene& scene = *job.scene;
    if (job.model) {
        auto t0 = std::chrono::steady_clock::now();
        // Stepping: a summary of every fragment, and the picked pixel's full records.
        const TraceRequest request = !job.stepping ? (job.pick ? TraceRequest::pixel(job.pick->x, job.pick->y)
                                                               : TraceRequest::off())
                                     : job.pick    ? TraceRequest::frame(job.pick->x, job.pick->y)
                                                   : TraceRequest::frame();
        latencyMark("model start (%s)", job.modelPixelOnly ? "pixel only" : job.stepping ? "frame trace" : "pixel trace");
        auto r = interpreter_         ? renderModelWithPair(job, out.picked)
                 : job.modelPixelOnly ? renderModelPixel(scene, job.settings, job.pick->x, job.pick->y)
                                      : renderModel(job.scene, job.settings, request);
        out.timings.modelMs = msSince(t0);
        latencyMark("model end %.1f ms", out.timings.modelMs);
        if (r) out.model = std::move(*r);
        else error = "model engine: " + r.error().message();
    }
    // The picked pixel with every varying smooth, noperspective, then flat: pixel-only runs.
    if (job.qualifierRuns && job.pick) {
        auto t0 = std::chrono::steady_clock::now();
        const Qualifier qs[3] = {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat};
        std::array<QualifierRun, 3> runs;
        for (int i = 0; i < 3; ++i) {
            RenderSettings s = job.settings;
            s.setAllQualifiers(qs[i]);
            runs[size_t(i)].qualifier = qs[i];
            auto r = renderModelPixel(scene, s, job.pick->x, job.pick->y);
            if (r) runs[size_t(i)].trace = std::move(r->trace);
        }
        out.qualifierRuns = std::move(runs);
        out.timings.qualifierMs = msSince(t0);
    }
    if (!job.quoted.empty()) {
        // Image coordinates (top-left origin), as the lesson's own pick.
        std::optional<std::pair<int, int>> pick;
        if (job.pick) pick = std::pair{job.pick->x, job.settings.height - 1 - job.pick->y};
        std::vector<std::vector<double>> values;
        for (const std::string& q : job.quoted) {
            auto v = measureQuantity(q, scene, job.settings, pick, nullptr, nullptr);
            values.push_back(v ? *v : std::vector<double>{});
        }
        out.quoted = std::move(values);
    }
    if (job.lineRecord && job.pick) {
        auto t0 = std::chrono::steady_clock::now();
        out.lineRecord = recordLineAt(scene, job.settings, job.pick->x, job.pick->y, job.linePair, lineShaders_);
        out.timings.lineRecordMs = msSince(t0);
    }
    if (job.interpolation) {
        auto t0 = std::chrono::steady_clock::now();
        RenderSettings linear = job.settings, perspective = job.settings;
        linear.setAllQualifiers(Qualifier::NoPerspective);
        perspective.setAllQualifiers(Qualifier::Smooth);
        auto a = renderModel(scene, linear, TraceRequest::off());
        auto b = renderModel(scene, perspective, TraceRequest::off());
        if (a && b) out.interpolation = compareInterpolation(std::move(a->frame), std::move(b->frame));
        out.timings.interpolationMs = msSince(t0);
    }
}


namespace {
// The stepper's frame trace with a new pick's records from a pixel-only run
// (renderModelPixel: the same records as the frame trace's at that pixel). The
// frame's summaries, primitives, vertices and counts do not depend on the pick;
// its full fragment records and their light terms do. The pixel run lists only
// the primitives at the pixel, so each of its fragments is pointed at the same
// primitive (mesh, triangle, fan piece) in the frame's list. False if one is
// not there (the frame trace is then left as it was).
bool replacePickRecords(Trace& frame, Trace&& pixel, const Pick& pick) {
    using Key = std::tuple<uint32_t, uint32_t, uint8_t>;
    auto keyOf = [&](uint32_t primitive) {
        const PrimitiveOrigin o = pixel.primitiveOrigin(primitive);
        return Key{o.mesh, o.triangle, o.fanIndex};
    };
    std::map<Key, uint32_t> inFrame;
    for (const FragmentRecord& f : pixel.fragments) inFrame.emplace(keyOf(f.primitive), UINT32_MAX);
    for (auto& [key, index] : inFrame) {
        std::optional<uint32_t> p = frame.findPrimitive({std::get<0>(key), std::get<1>(key), std::get<2>(key)});
        if (!p) return false;
        index = *p;
    }
    for (FragmentRecord& f : pixel.fragments) f.primitive = inFrame.at(keyOf(f.primitive));
    frame.fragments = std::move(pixel.fragments);
    frame.lightTerms = std::move(pixel.lightTerms);
    frame.request = TraceRequest::frame(pick.x, pick.y);
    return true;
}
}  // namespace

// UI thread, worker idle: the job's results become the ones shown.
void Session::takeOutput() {
    latencyMark("result taken");
    jobRunning_ = false;
    Output& out = output_;
    if (out.model && job_.modelPixelOnly && modelHasFrameTrace()) {
        // Stepping: the frame trace stays, with the new pick's records in it.
        if (!replacePickRecords(model_.trace, std::move(out.model->trace), *job_.pick))
            requestedRender_ = false;  // (not expected) the next update renders the frame trace again
    } else if (out.model && job_.modelPixelOnly) {
        // The new pick's records with the frame, its vertex records and counts as
        // they were: the inputs did not change, so neither did they.
        RenderResult& r = *out.model;
        r.frame = std::move(model_.frame);
        r.trace.keptVertices() = std::move(model_.trace.keptVertices());
        r.trace.vertexSource = std::move(model_.trace.vertexSource);
        r.trace.counts = model_.trace.counts;
        model_ = std::move(r);
    } else if (out.model) {
        model_ = std::move(*out.model);
        renderedStepping_ = job_.stepping;
    }
    if (out.gl) {
        glResult_ = std::move(*out.gl);
        glPick_ = job_.pick;
    }
    if (out.difference) difference_ = std::move(*out.difference);
    if (job_.model || job_.gl) {
        renderedPick_ = job_.pick;
        haveRender_ = true;
    }
    if (out.qualifierRuns) {
        qualifierRuns_ = std::move(*out.qualifierRuns);
        haveQualifierRuns_ = true;
    }
    if (out.interpolation) {
        interpolation_ = std::move(*out.interpolation);
        haveInterpolation_ = true;
    }
    if (out.lineRecord) {
        lineRecord_ = std::move(*out.lineRecord);
        haveLineRecord_ = true;
    }
    if (out.quoted && out.quoted->size() == quotedQuantities_.size()) quotedValues_ = std::move(*out.quoted);
    if (out.shaderStatus) {
        shaderStatus_ = std::move(*out.shaderStatus);
        shaderUniforms_ = std::move(out.shaderUniforms);
        timings_.shaderCompileMs = out.timings.shaderCompileMs;
    }
    if (job_.model) pickedShaderFragments_ = std::move(out.picked);
    error_ = out.error;
    if (job_.model) timings_.modelMs = out.timings.modelMs;
    if (job_.gl) timings_.glMs = out.timings.glMs;
    if (job_.qualifierRuns) timings_.qualifierMs = out.timings.qualifierMs;
    if (job_.interpolation) timings_.interpolationMs = out.timings.interpolationMs;
    if (job_.lineRecord) timings_.lineRecordMs = out.timings.lineRecordMs;
    timings_.latencyMs = msSince(jobStart_);
    ++generation_;
    output_ = Output{};
}

Expected<RenderResult> Session::frameTrace(const std::optional<Pick>& pick) {
    finishPending();
    Expected<RenderResult> out = Error{"frame trace", "not rendered", ""};
    const TraceRequest request = pick ? TraceRequest::frame(pick->x, pick->y) : TraceRequest::frame();
    post([&] { out = renderModel(scene_, settings_, request); });
    waitIdle();
    return out;
}

bool Session::resultReady() { return jobRunning_ && workerIdle(); }

void Session::waitForResult() {
    if (jobRunning_) waitIdle();
}

void Session::finishPending() {
    if (!jobRunning_) return;
    waitIdle();
    takeOutput();
}

bool Session::update(Selection& sel) {
    bool took = false;
    if (jobRunning_ && workerIdle()) {
        takeOutput();
        took = true;
    }
    if (jobRunning_) return took;  // the worker is busy: the last good result stays up

    // What is on screen now against what the results (or the request in flight) are for.
    const bool pickChanged = sel.pick.has_value() != requestedPick_.has_value() || (sel.pick && *sel.pick != *requestedPick_);
    const bool steppingChanged = sel.stepping != requestedStepping_;
    const bool inputs = inputsChanged_;
    Job job;
    const bool glPickChanged = sel.pick.has_value() != requestedGlPick_.has_value() ||
                               (sel.pick && *sel.pick != *requestedGlPick_);
    const bool owed = modelOwed_;  // the last job drew a new pair on GL only: both now
    job.model = inputs || owed || !requestedRender_ || steppingChanged || pickChanged;
    job.gl = inputs || owed || !requestedRender_ || glPickChanged;
    // A new pick alone (window runs): the model's pixel first, on its own, so
    // the inspector fills at once; the GL probe and the what-ifs are the next
    // job. Stepping, the frame trace in hand stays (it does not depend on the
    // pick): only the pick's records are new.
    const bool frameTraceInHand = renderedStepping_ && modelHasFrameTrace();
    if (job.model && !inputs && requestedRender_ && !steppingChanged && (!sel.stepping || frameTraceInHand) &&
        sel.pick && !synchronous_ && !shaderPair_) {
        job.modelPixelOnly = true;
        job.gl = false;
    }
    if (inputs || pickChanged) requestedQualifierRuns_ = false;
    if (inputs) requestedInterpolation_ = false;
    if (inputs || pickChanged) requestedQuoted_ = false;
    if (inputs || pickChanged) requestedLineRecord_ = false;
    job.lineRecord = wantLineRecord_ && sel.pick && !requestedLineRecord_;
    if (wantQuoted_ && !requestedQuoted_ && !quotedQuantities_.empty()) job.quoted = quotedQuantities_;
    // The what-ifs and quoted values are the lit shaders' (renderModelPixel): none for a user's pair.
    const bool lit = !shaderPair_;
    if (!lit) job.quoted.clear();
    job.qualifierRuns = lit && sel.pick && !requestedQualifierRuns_;
    job.interpolation = lit && wantInterpolation_ && !requestedInterpolation_;
    if (job.modelPixelOnly) {  // these follow with the GL probe
        job.qualifierRuns = job.lineRecord = job.interpolation = false;
        job.quoted.clear();
    }
    const bool followUpOnly = !inputs && !pickChanged;
    if ((!job.model && !job.gl && !job.qualifierRuns && !job.interpolation && job.quoted.empty() && !job.lineRecord) ||
        (followUpOnly && (interacting_ || holdFollowUps_) && !synchronous_)) {
        if (sel.stepping && modelHasFrameTrace()) sel.step = clampStep(model_.trace, sel.step);
        return took;
    }
    if (inputs) {
        ++studyInputs_;
        // Results for the old inputs are not what-ifs of the new ones.
        haveQualifierRuns_ = false;
        haveInterpolation_ = false;
    } else if (pickChanged) {
        haveQualifierRuns_ = false;
    }
    if (inputs || pickChanged) haveLineRecord_ = false;  // a record is of its pick and inputs
    if (inputs || !sceneSnapshot_) sceneSnapshot_ = std::make_shared<const Scene>(scene_);
    job.scene = sceneSnapshot_;
    if (inputs) pairSnapshot_ = shaderPair_ ? std::make_shared<const ShaderPairFiles>(*shaderPair_) : nullptr;
    job.pair = pairSnapshot_;
    job.pairSerial = shaderPairSerial_;
    job.userUniforms = userUniforms_;
    job.settings = settings_;
    job.pick = sel.pick;
    job.stepping = sel.stepping;
    // Stepping with the finished frame on screen: the views first, the frame trace
    // (for the first step) in the next job — `requestedStepping_` stays false, so
    // the next update sees the stepping it owes.
    if (inputs && sel.stepping && !sel.partialShown && !synchronous_ && !shaderPair_) job.stepping = false;
    inputsChanged_ = false;
    requestedRender_ = true;
    // A new pair from the Shader tab (window runs): both compiles and GL's frame
    // in this job, the model's frame (the interpreter is the slower) with GL's
    // again in the next, so an edit reaches the GL view first and the model follows.
    modelOwed_ = false;
    if (inputs && shaderPairSerial_ != requestedPairSerial_ && shaderPair_ && haveGlEngine_ && !synchronous_) {
        job.model = false;
        job.gl = true;
        modelOwed_ = true;
    }
    requestedPairSerial_ = shaderPairSerial_;
    requestedPick_ = sel.pick;
    if (job.gl) requestedGlPick_ = sel.pick;
    requestedStepping_ = job.stepping;
    if (job.qualifierRuns) requestedQualifierRuns_ = true;
    if (job.interpolation) requestedInterpolation_ = true;
    if (!job.quoted.empty()) requestedQuoted_ = true;
    if (job.lineRecord) {
        requestedLineRecord_ = true;
        job.linePair = shaderPair_;
    }

    job_ = job;
    jobRunning_ = true;
    jobStart_ = std::chrono::steady_clock::now();
    latencyMark("job posted: model %d%s gl %d what-ifs %d stepping %d", int(job.model),
                job.modelPixelOnly ? " (pixel only)" : "", int(job.gl), int(job.qualifierRuns), int(job.stepping));
    post([this] { output_ = render(job_); });
    // A short wait (bounded, so input never waits long): a quick result — a new
    // pick's pixel-only records, the what-ifs — shows in this very frame.
    if (synchronous_ || waitIdleFor(std::chrono::milliseconds(4))) {
        finishPending();
        took = true;
    }
    if (took && sel.stepping && modelHasFrameTrace()) sel.step = clampStep(model_.trace, sel.step);
    return took;
}

}  // namespace pl::gui
