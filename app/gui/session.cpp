#include "gui/session.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "gl/gl_engine.h"
#include "model/model_engine.h"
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

Session::Session(std::unique_ptr<GlEngine> gl, std::string glError) : gl_(std::move(gl)), glError_(std::move(glError)) {}

Session::~Session() = default;

void Session::releaseGl() { gl_.reset(); }

std::string Session::glRenderer() const { return gl_ ? gl_->rendererName() : std::string(); }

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
    label_ = std::move(label);
    lesson_.reset();
    inputsChanged_ = true;
    return Status::success();
}

void Session::runStudy() {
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
    if (gl_) o.gl = [this](const Scene& sc, const RenderSettings& s, const TraceRequest& r) { return gl_->render(sc, s, r); };
    auto r = study::runStudies(*kind, o);
    if (r) run.results = std::move(*r);
    else run.error = r.error().message();
    run.seconds = msSince(t0) / 1000.0;
    study_ = std::move(run);
}

bool Session::update(Selection& sel) {
    const bool pickChanged = sel.pick.has_value() != renderedPick_.has_value() || (sel.pick && *sel.pick != *renderedPick_);
    const bool steppingChanged = sel.stepping != renderedStepping_;
    const bool modelNeeded = inputsChanged_ || !haveRender_ || steppingChanged || pickChanged;
    const bool glNeeded = inputsChanged_ || !haveRender_ || pickChanged;
    const bool inputs = inputsChanged_;
    if (inputs) ++studyInputs_;
    if (!modelNeeded && !glNeeded && haveQualifierRuns_ == sel.pick.has_value() &&
        (!wantInterpolation_ || haveInterpolation_))
        return false;

    auto pixelRequest = [&] {
        return sel.pick ? TraceRequest::pixel(sel.pick->x, sel.pick->y) : TraceRequest::off();
    };
    error_.clear();
    if (modelNeeded) {
        auto t0 = std::chrono::steady_clock::now();
        // Stepping: a summary of every fragment, and the picked pixel's full records.
        TraceRequest request = !sel.stepping ? pixelRequest()
                               : sel.pick    ? TraceRequest::frame(sel.pick->x, sel.pick->y)
                                             : TraceRequest::frame();
        auto r = renderModel(scene_, settings_, request);
        timings_.modelMs = msSince(t0);
        if (r) model_ = std::move(*r);
        else error_ = "model engine: " + r.error().message();
    }
    if (glNeeded && gl_) {
        auto t0 = std::chrono::steady_clock::now();
        auto r = gl_->render(scene_, settings_, pixelRequest());
        timings_.glMs = msSince(t0);
        if (r) glResult_ = std::move(*r);
        else error_ += (error_.empty() ? "" : "; ") + std::string("GL engine: ") + r.error().message();
    }
    if (modelNeeded || glNeeded) {
        if (gl_ && glResult_.frame.width == model_.frame.width && glResult_.frame.height == model_.frame.height)
            difference_ = compareFrames(model_.frame, glResult_.frame);
        ++generation_;
    }
    if (inputs || pickChanged) haveQualifierRuns_ = false;
    if (inputs) haveInterpolation_ = false;

    // The picked pixel with every varying smooth, noperspective, then flat.
    if (sel.pick && !haveQualifierRuns_) {
        auto t0 = std::chrono::steady_clock::now();
        const Qualifier qs[3] = {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat};
        for (int i = 0; i < 3; ++i) {
            RenderSettings s = settings_;
            s.setAllQualifiers(qs[i]);
            qualifierRuns_[i].qualifier = qs[i];
            auto r = renderModel(scene_, s, pixelRequest());
            qualifierRuns_[i].trace = r ? std::move(r->trace) : Trace{};
        }
        haveQualifierRuns_ = true;
        timings_.qualifierMs = msSince(t0);
    }

    if (wantInterpolation_ && !haveInterpolation_) {
        auto t0 = std::chrono::steady_clock::now();
        RenderSettings linear = settings_, perspective = settings_;
        linear.setAllQualifiers(Qualifier::NoPerspective);
        perspective.setAllQualifiers(Qualifier::Smooth);
        auto a = renderModel(scene_, linear, TraceRequest::off());
        auto b = renderModel(scene_, perspective, TraceRequest::off());
        if (a && b) {
            InterpolationComparison& c = interpolation_;
            c.linear = std::move(a->frame);
            c.perspective = std::move(b->frame);
            const size_t n = size_t(c.linear.width) * c.linear.height;
            c.stepsDiff.assign(n, 0);
            c.maxSteps = 0;
            c.pixelsDiffering = 0;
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
            haveInterpolation_ = true;
            ++generation_;
        }
        timings_.interpolationMs = msSince(t0);
    }

    if (sel.stepping) sel.step = clampStep(model_.trace, sel.step);
    renderedPick_ = sel.pick;
    renderedStepping_ = sel.stepping;
    inputsChanged_ = false;
    haveRender_ = true;
    return true;
}

}  // namespace pl::gui
