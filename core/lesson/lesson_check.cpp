// A task's check, measured with the model engine: render the lesson as loaded
// (the baseline) and with the task's `set` applied, read the named quantity from
// the frame or the trace, and compare (lessons/README.md, "Checks").
#include <cmath>
#include <limits>
#include <sstream>

#include "compare/frame_compare.h"
#include "lesson/lesson_check.h"
#include "model/model_engine.h"
#include "study/study.h"

namespace pl {

using nlohmann::json;

namespace {

using Scope = QuantitySpec::Scope;

// The values of a fragment field (every component, or the one asked for).
std::vector<double> fragmentField(const QuantitySpec& q, const Trace& trace, const FragmentRecord& f) {
    std::vector<double> out;
    auto push = [&](const float* p, int n) {
        for (int i = 0; i < n; ++i) out.push_back(p[i]);
    };
    const ShadingRecord& s = f.shading;
    if (q.field.rfind("light.", 0) == 0) {
        if (q.light >= int(s.lightCount)) return {};
        const LightTermRecord& l = trace.lightTerms[s.lightBegin + uint32_t(q.light)];
        const std::string n = q.field.substr(6);
        if (n == "beta") push(&l.beta.x, 3);
        else if (n == "phi") push(&l.phi.x, 3);
        else if (n == "l") push(&l.l.x, 3);
        else if (n == "h") push(&l.h.x, 3);
        else if (n == "r") push(&l.r.x, 3);
        else if (n == "diffuse") push(&l.diffuse.x, 3);
        else if (n == "specular") push(&l.specular.x, 3);
        else if (n == "position") push(&l.positionWorld.x, 3);
        else if (n == "distance") out.push_back(l.distance);
        else if (n == "nDotL") out.push_back(l.nDotL);
        else if (n == "spotFactor") out.push_back(l.spotFactor);
        else if (n == "rangeWindow") out.push_back(l.rangeWindow);
        else out.push_back(l.specularCosine);
    } else if (q.field.rfind("varying.", 0) == 0) {
        const std::string n = q.field.substr(8);
        for (int v = 0; v < kVaryingCount; ++v)
            if (n == varyingName(Varying(v))) push(&f.varyings[size_t(kVaryingOffset[v])], kVaryingComponents[v]);
    } else if (q.field.rfind("texture.", 0) == 0) {
        // The texture's story at this fragment; nothing when it samples none.
        const TextureRecord& t = f.texture;
        const std::string n = q.field.substr(8);
        if (n == "sampled") return {t.sampled ? 1.0 : 0.0};
        if (!t.sampled) return {};
        int helpers = 0;
        for (bool h : t.helper) helpers += h ? 1 : 0;
        if (n == "uv") push(&t.uv.x, 2);
        else if (n == "dUvDx") push(&t.dUvDx.x, 2);
        else if (n == "dUvDy") push(&t.dUvDy.x, 2);
        else if (n == "rho") out.push_back(std::sqrt(double(t.rhoSquared)));
        else if (n == "rhoSquared") out.push_back(t.rhoSquared);
        else if (n == "lambda") out.push_back(t.lambda);
        else if (n == "magnified") out.push_back(t.magnified ? 1.0 : 0.0);
        else if (n == "level") out.push_back(t.level0);
        else if (n == "level1") out.push_back(t.level1);
        else if (n == "levelWeight") out.push_back(t.levelWeight);
        else if (n == "texels") out.push_back(double(t.texels.size()));
        else if (n == "helpers") out.push_back(helpers);
        else push(&t.result.x, 4);
    } else if (q.field == "color") push(&s.color.x, 4);
    else if (q.field == "albedo") push(&s.albedo.x, 3);
    else if (q.field == "normal") push(&s.normal.x, 3);
    else if (q.field == "view") push(&s.view.x, 3);
    else if (q.field == "position") push(&s.positionWorld.x, 3);
    else if (q.field == "ambient") push(&s.ambient.x, 3);
    else if (q.field == "rgba8") for (uint8_t c : f.rgba8) out.push_back(c);
    else if (q.field == "depth24") out.push_back(double(f.depth24));
    else if (q.field == "fragCoord") push(&f.fragCoord.x, 4);
    else if (q.field == "baryScreen") push(&f.baryScreen.x, 3);
    else if (q.field == "baryPerspective") push(&f.baryPerspective.x, 3);
    else if (q.field == "emissive") push(&s.emissive.x, 3);
    else if (q.field == "exposure") out.push_back(s.exposure);
    if (q.component >= 0 && size_t(q.component) < out.size()) return {out[size_t(q.component)]};
    return out;
}

// The fragment the learner sees at a pixel: the last one that passed the depth test.
const FragmentRecord* visibleFragment(const Trace& trace, int x, int y) {
    const FragmentRecord* seen = nullptr;
    for (const FragmentRecord* f : trace.fragmentsAt(x, y))
        if (reachedColorBuffer(f->depthTest)) seen = f;
    return seen;
}

std::string formatValues(const std::vector<double>& v) {
    std::ostringstream s;
    s.precision(5);
    if (v.size() == 1) { s << v[0]; return s.str(); }
    s << "(";
    for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
    s << ")";
    return s.str();
}

}  // namespace

Expected<std::vector<double>> measureQuantity(const std::string& quantity, const Scene& scene,
                                              const RenderSettings& settings, std::optional<std::pair<int, int>> pick,
                                              const Scene* againstScene, const RenderSettings* againstSettings,
                                              std::optional<double> budget) {
    auto spec = parseQuantity(quantity);
    if (!spec) return spec.error();
    const QuantitySpec& q = *spec;
    if (q.scope == Scope::Study) {
        // "Model no more than the scene needs": the shading study of this scene
        // (core/study) at the state's shading rate over a few tessellations, and
        // the one cheapestWithin picks — per-vertex time grows with the triangle
        // count, so for a budget the coarser meshes miss that is the coarsest
        // tessellation whose largest colour error is within the budget.
        if (!budget) return Error{quantity, "needs a budget", "add \"budget\": E (1/255 steps) to the check"};
        if (study::studyKindOf(scene) != std::optional<std::string>("sphere"))
            return Error{quantity, "needs a scene of one uv-sphere", "use {\"kind\": \"uv-sphere\"} as the lesson scene"};
        study::StudyOptions o;
        o.runs = kStudyCheckRuns;
        o.width = kStudyCheckWidth;
        o.height = kStudyCheckHeight;
        o.threads = settings.threads;
        o.scene = scene;
        o.settings = settings;
        o.sphereSegments.assign(std::begin(kStudyCheckSegments), std::end(kStudyCheckSegments));
        o.shadingRates = {settings.shadingRate};
        o.mainStudyOnly = true;
        auto results = study::runStudies("sphere", o);
        if (!results) return results.error();
        study::BudgetChoice c = study::cheapestWithin(*results, "sphere", *budget);
        // 0: no tessellation tried keeps the error within the budget.
        return std::vector<double>{c.choice ? double(c.choice->method.segments) : 0.0};
    }
    if (q.scope == Scope::Fragment || q.scope == Scope::Pixel) {
        if (!pick) return Error{quantity, "needs a picked pixel", "give the lesson a pick or the check a pixel"};
        if (pick->first >= settings.width || pick->second >= settings.height)
            return Error{quantity, "the pixel is outside the frame", ""};
        // Image coordinates (y down) to GL window coordinates (y up).
        const int x = pick->first, y = settings.height - 1 - pick->second;
        auto r = renderModel(scene, settings, TraceRequest::pixel(x, y));
        if (!r) return r.error();
        if (q.scope == Scope::Pixel) {
            if (q.field == "fragments") return std::vector<double>{double(r->trace.fragmentsAt(x, y).size())};
            return std::vector<double>{double(r->frame.coverage[size_t(y) * size_t(settings.width) + size_t(x)])};
        }
        const FragmentRecord* f = visibleFragment(r->trace, x, y);
        if (!f)
            return Error{quantity, "no fragment is visible at pixel " + std::to_string(pick->first) + "," +
                                       std::to_string(pick->second), "pick a pixel the scene covers"};
        std::vector<double> v = fragmentField(q, r->trace, *f);
        if (v.empty())
            return Error{quantity, q.light >= 0 ? "the fragment has no such light" : "the fragment samples no texture",
                         q.light >= 0 ? "" : "fragment.texture.* needs a textured mesh at the pixel"};
        return v;
    }
    if (q.scope == Scope::Frame) {
        auto r = renderModel(scene, settings, TraceRequest::off());
        if (!r) return r.error();
        const Trace::Counts& c = r->trace.counts;
        if (q.field == "covered" || q.field == "meanLuminance" || q.field == "overdraw") {
            uint64_t covered = 0;
            double luminance = 0.0;
            for (size_t i = 0; i < r->frame.coverage.size(); ++i) {
                if (!r->frame.coverage[i]) continue;
                ++covered;
                const uint8_t* p = &r->frame.rgba8[i * 4];
                // Rec. 709 luma of the unorm8 colour, in 0..1.
                luminance += (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
            }
            if (q.field == "covered") return std::vector<double>{double(covered)};
            // Fragments shaded beyond one per covered pixel (0 for a flat mesh drawn once).
            if (q.field == "overdraw") return std::vector<double>{double(c.fragmentsShaded) - double(covered)};
            return std::vector<double>{covered ? luminance / double(covered) : 0.0};
        }
        double v = q.field == "trianglesSubmitted"    ? double(c.trianglesSubmitted)
                   : q.field == "trianglesRasterized" ? double(c.trianglesRasterized)
                   : q.field == "clippedAway"         ? double(c.clippedAway)
                   : q.field == "zeroArea"            ? double(c.zeroArea)
                   : q.field == "culled"              ? double(c.culled)
                   : q.field == "fragmentsShaded"     ? double(c.fragmentsShaded)
                                                      : double(c.fragmentsPassedDepth);
        return std::vector<double>{v};
    }
    if (q.scope == Scope::LightCovered) {
        if (q.light >= int(scene.lights.size())) return Error{quantity, "the scene has no such light", ""};
        // Project the light's position as a vertex would be: clip, divide, viewport.
        float aspect = float(settings.width) / float(settings.height);
        glm::vec4 posClip = scene.camera.clipFromView(aspect) * scene.camera.viewFromWorld() *
                            glm::vec4(scene.lights[size_t(q.light)].positionWorld, 1.0f);
        if (!(posClip.w > 0.0f)) return Error{quantity, "the light is behind the eye", ""};
        glm::vec3 posNdc = glm::vec3(posClip) / posClip.w;
        int x = int(std::floor((0.5f * posNdc.x + 0.5f) * float(settings.width)));
        int y = int(std::floor((0.5f * posNdc.y + 0.5f) * float(settings.height)));
        if (x < 0 || y < 0 || x >= settings.width || y >= settings.height)
            return Error{quantity, "the light is outside the frame", ""};
        auto r = renderModel(scene, settings, TraceRequest::off());
        if (!r) return r.error();
        return std::vector<double>{double(r->frame.coverage[size_t(y) * size_t(settings.width) + size_t(x)])};
    }
    // Difference: the frame against the `against` state, in 1/255 steps.
    if (!againstScene || !againstSettings) return Error{quantity, "needs a second picture (against)", ""};
    auto a = renderModel(scene, settings, TraceRequest::off());
    if (!a) return a.error();
    auto b = renderModel(*againstScene, *againstSettings, TraceRequest::off());
    if (!b) return b.error();
    FrameComparison c = compareFrames(a->frame, b->frame);
    if (q.field == "max") return std::vector<double>{double(c.maxDelta)};
    if (q.field == "mean") return std::vector<double>{c.meanDelta};
    return std::vector<double>{double(c.coveredBoth - c.within(1) + c.coveredOnlyA + c.coveredOnlyB)};
}

Expected<std::vector<double>> fragmentQuantityAt(const std::string& quantity, const Trace& trace, int windowX, int windowY) {
    auto spec = parseQuantity(quantity);
    if (!spec) return spec.error();
    if (spec->scope != Scope::Fragment) return Error{quantity, "is not a quantity of a fragment", ""};
    const FragmentRecord* f = visibleFragment(trace, windowX, windowY);
    if (!f) return Error{quantity, "no fragment is visible at this pixel", "pick a pixel the scene covers"};
    std::vector<double> v = fragmentField(*spec, trace, *f);
    if (v.empty()) return Error{quantity, "the fragment has no such light", ""};
    return v;
}

Expected<CheckOutcome> runTaskCheck(const Lesson& lesson, size_t index) {
    if (index >= lesson.tasks.size()) return Error{"tasks[" + std::to_string(index) + "]", "no such task", ""};
    const LessonTask& task = lesson.tasks[index];
    const std::string where = lesson.lessonFile + ": tasks[" + std::to_string(index) + "].check";
    const json& check = task.check;
    if (task.reference)
        return Error{where, "is a shader check: it compares the learner's pair with the reference",
                     "run it with runShaderTaskCheck (pipelens check LESSON --vertex F --fragment F)"};
    const std::string quantity = check.at("quantity");
    const std::string test = check.at("test");
    std::optional<std::pair<int, int>> pick = lesson.pick;
    if (check.contains("pixel")) pick = std::make_pair(check["pixel"][0].get<int>(), check["pixel"][1].get<int>());

    Scene scene = lesson.scene;
    RenderSettings settings = lesson.settings;
    if (Status s = applyTaskSet(lesson, scene, settings, task.set); !s)
        return Error{lesson.lessonFile + ": tasks[" + std::to_string(index) + "].set", s.error->message(), ""};
    Scene againstScene = scene;
    RenderSettings againstSettings = settings;
    if (check.contains("against"))
        for (auto it = check["against"].begin(); it != check["against"].end(); ++it)
            if (Status s = applyParameter(againstScene, againstSettings, it.key(), it.value()); !s)
                return Error{where + ".against", s.error->message(), ""};

    std::optional<double> budget;
    if (check.contains("budget")) budget = check["budget"].get<double>();
    auto measure = [&](const Scene& s, const RenderSettings& r) {
        return measureQuantity(quantity, s, r, pick, &againstScene, &againstSettings, budget);
    };
    CheckOutcome out;
    auto value = measure(scene, settings);
    if (!value) return Error{where, value.error().message(), ""};
    out.value = *value;
    const bool againstBaseline = test == "ratio" || test == "equal" || test == "greater" || test == "less";
    if (againstBaseline) {
        // The baseline is the lesson as loaded; for a difference the second picture
        // is then the lesson with `against` applied.
        Scene baseAgainst = lesson.scene;
        RenderSettings baseAgainstSettings = lesson.settings;
        if (check.contains("against"))
            for (auto it = check["against"].begin(); it != check["against"].end(); ++it)
                (void)applyParameter(baseAgainst, baseAgainstSettings, it.key(), it.value());
        auto base = measureQuantity(quantity, lesson.scene, lesson.settings, pick, &baseAgainst, &baseAgainstSettings, budget);
        if (!base) return Error{where, "baseline: " + base.error().message(), ""};
        out.baseline = *base;
        if (out.baseline.size() != out.value.size()) return Error{where, "baseline and task measure different sizes", ""};
    }
    const double expect = check.value("value", 0.0);
    const double defaultTolerance = test == "ratio" ? 0.01 : test == "equal" || test == "near" ? 1e-6 : 0.0;
    const double tol = check.value("tolerance", defaultTolerance);
    out.passed = true;
    std::ostringstream detail;
    detail.precision(5);
    for (size_t k = 0; k < out.value.size(); ++k) {
        double v = out.value[k];
        double b = againstBaseline ? out.baseline[k] : 0.0;
        bool ok = true;
        if (test == "ratio") {
            // A component that is 0 in both has no ratio to speak of; 0 against non-zero fails.
            if (b == 0.0) ok = std::abs(v) <= 1e-12;
            else ok = std::abs(v / b - expect) <= tol;
        } else if (test == "equal") ok = std::abs(v - b) <= tol;
        else if (test == "greater") ok = v > b + tol;
        else if (test == "less") ok = v < b - tol;
        else if (test == "at-least") ok = v >= expect;
        else if (test == "at-most") ok = v <= expect;
        else ok = std::abs(v - expect) <= tol;
        out.passed = out.passed && ok;
    }
    detail << quantity << " = " << formatValues(out.value);
    if (againstBaseline) {
        detail << " against " << formatValues(out.baseline) << " as loaded";
        if (test == "ratio") {
            std::vector<double> ratios;
            for (size_t k = 0; k < out.value.size(); ++k) ratios.push_back(out.baseline[k] != 0.0 ? out.value[k] / out.baseline[k] : 0.0);
            detail << ", ratio " << formatValues(ratios) << " (wanted " << expect << " ± " << tol << ")";
        } else {
            detail << " (wanted " << test << (tol > 0 ? " by " + std::to_string(tol) : "") << ")";
        }
    } else {
        detail << " (wanted " << test << " " << expect << (test == "near" ? " ± " + std::to_string(tol) : "") << ")";
    }
    out.detail = detail.str();
    return out;
}

Status checkQuotedValues(const Lesson& lesson) {
    auto tags = textTags(lesson.textMarkdown, lesson.textFile);
    if (!tags) return tags.error();
    for (const TextTag& t : *tags) {
        if (t.kind != "value") continue;
        const std::string where = lesson.textFile + ":" + std::to_string(t.line);
        auto v = measureQuantity(t.name, lesson.scene, lesson.settings, lesson.pick, nullptr, nullptr);
        if (!v) return Error{where, v.error().message(), ""};
        if (v->size() != 1) return Error{where, t.name + " has " + std::to_string(v->size()) + " components", "quote one: add .x, .y or .z"};
        if (std::abs((*v)[0] - t.number) > t.tolerance) {
            std::ostringstream s;
            s.precision(6);
            s << "the text quotes " << t.name << " = " << t.text << " ± " << t.tolerance << ", the model engine gives " << (*v)[0];
            return Error{where, s.str(), "correct the number in the text"};
        }
    }
    return {};
}

}  // namespace pl
