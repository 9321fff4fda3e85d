#include "study/study.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "model/model_engine.h"
#include "model/stage1_vertex.h"
#include "model/stage7_output.h"
#include "scene/builtin_scenes.h"
#include "scene/procedural.h"
#include "study/readout.h"
#include "study/reference.h"

namespace pl::study {

namespace {

constexpr double kTexelsPerUv = 256.0;  // the 256-texel texture the uv error is counted in
const char* kPlane = "checker-plane";
const char* kSphere = "sphere";
// The checker-plane with the camera rolled 30° about its view axis. Unrolled,
// every row of the frame is a line of constant depth on the floor, 1/w is
// constant along it and span subdivision is exact (Doom's floors); rolled, depth
// changes along the rows and the spans show their error.
const char* kPlaneRolled = "checker-plane-rolled";
constexpr double kRollDegrees = 30.0;

bool isPlane(const std::string& id) { return id == kPlane || id == kPlaneRolled; }

void rollCamera(Camera& camera, double degrees) {
    glm::dvec3 f = glm::normalize(glm::dvec3(camera.targetWorld) - glm::dvec3(camera.eyeWorld));
    glm::dvec3 up(camera.upWorld);
    glm::dvec3 s = glm::normalize(glm::cross(f, up));
    glm::dvec3 u = glm::cross(s, f);
    double a = degrees * 3.14159265358979323846 / 180.0;
    camera.upWorld = glm::vec3(std::cos(a) * u + std::sin(a) * s);
}

Method modelMethod(const std::string& name, RenderSettings s, int segments = 0) {
    return Method{name, "model", s, segments};
}

RenderSettings baseSettings(const StudyOptions& o) {
    RenderSettings s = o.settings.value_or(RenderSettings{});
    s.width = o.width;
    s.height = o.height;
    s.threads = o.threads;
    return s;
}

struct ErrorStats {
    double max = 0, sum = 0;
    uint64_t n = 0, silhouette = 0;
    void add(double e) {
        // A NaN counts as an infinite error, never as none.
        if (!(e == e)) e = INFINITY;
        max = std::max(max, e);
        sum += e;
        ++n;
    }
    double mean() const { return n ? sum / double(n) : 0.0; }
};

// |uv − uv_exact| · 256 over pixels both cover; silhouette over all.
ErrorStats planeError(const VaryingImage& model, const ReferenceImage& ref) {
    ErrorStats e;
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            bool a = model.coveredAt(x, y), b = ref.coveredAt(x, y);
            if (a != b) ++e.silhouette;
            if (!a || !b) continue;
            glm::vec2 uv = getVarying<2>(model.at(x, y), Varying::Uv);
            e.add(glm::length(glm::dvec2(uv) - glm::dvec2(ref.at(x, y))) * kTexelsPerUv);
        }
    return e;
}

uint64_t silhouette(const Frame& frame, const ReferenceImage& ref) {
    uint64_t n = 0;
    for (size_t p = 0; p < ref.covered.size(); ++p) n += (frame.coverage[p] != 0) != (ref.covered[p] != 0);
    return n;
}

// The largest channel |rgba8 − 255·clamp(L)| in 1/255 steps.
ErrorStats sphereError(const Frame& frame, const ReferenceImage& ref) {
    ErrorStats e;
    e.silhouette = silhouette(frame, ref);
    for (int y = 0; y < ref.height; ++y)
        for (int x = 0; x < ref.width; ++x) {
            if (!frame.coverage[size_t(y) * ref.width + x] || !ref.coveredAt(x, y)) continue;
            // Colour only inside the silhouette: a pixel next to the reference's edge is the
            // silhouette metric's business (there the polygon and the sphere are different points).
            bool interior = x > 0 && y > 0 && x + 1 < ref.width && y + 1 < ref.height && ref.coveredAt(x - 1, y) &&
                            ref.coveredAt(x + 1, y) && ref.coveredAt(x, y - 1) && ref.coveredAt(x, y + 1);
            if (!interior) continue;
            const uint8_t* px = frame.pixel(x, y);
            double worst = 0;
            for (int c = 0; c < 3; ++c) {
                double exact = 255.0 * std::clamp(ref.at(x, y)[c], 0.0, 1.0);
                worst = std::max(worst, std::abs(double(px[c]) - exact));
            }
            e.add(worst);
        }
    return e;
}

// GL's uv at a grid of pixels, by the fragment probe (one draw per pixel).
Expected<ErrorStats> planeErrorGl(const Renderer& gl, const Scene& scene, const RenderSettings& s,
                                  const ReferenceImage& ref, int step) {
    auto full = gl(scene, s, TraceRequest::off());
    if (!full) return full.error();
    ErrorStats e;
    e.silhouette = silhouette(full->frame, ref);
    for (int y = step / 2; y < s.height; y += step)
        for (int x = step / 2; x < s.width; x += step) {
            if (!ref.coveredAt(x, y) || !full->frame.coverage[size_t(y) * s.width + x]) continue;
            auto probed = gl(scene, s, TraceRequest::pixel(x, y));
            if (!probed) return probed.error();
            const FragmentRecord* last = nullptr;
            for (const FragmentRecord& f : probed->trace.fragments)
                if (f.x == x && f.y == y && reachedColorBuffer(f.depthTest)) last = &f;
            if (!last) continue;
            glm::vec2 uv = getVarying<2>(last->varyings, Varying::Uv);
            e.add(glm::length(glm::dvec2(uv) - glm::dvec2(ref.at(x, y))) * kTexelsPerUv);
        }
    return e;
}

Expected<RenderResult> renderWith(const Method& m, const Scene& scene, const StudyOptions& o,
                                  const TraceRequest& request) {
    if (m.engine == "gl") return o.gl(scene, m.settings, request);
    return renderModel(scene, m.settings, request);
}

Expected<Scene> sceneFor(const std::string& id, int segments, const StudyOptions& o) {
    // A given scene stands in for the built-in one (the rolled plane is derived from it).
    auto scene = o.scene ? Expected<Scene>(*o.scene) : loadScene(id == kPlaneRolled ? std::string(kPlane) : id);
    if (!scene) return scene.error();
    if (id == kPlaneRolled) rollCamera(scene->camera, kRollDegrees);
    if (segments > 0) return withSphereSegments(*scene, segments);
    return std::move(*scene);
}

enum class Primary { Max, Silhouette };

// Time and measure every method of one study.
Expected<StudyResult> measure(const std::string& study, const std::string& sceneId, std::vector<Method> methods,
                              const std::string& peer, Primary primary, const StudyOptions& o) {
    StudyResult r;
    r.study = study;
    r.scene = sceneId;
    r.peer = peer;
    const bool plane = isPlane(sceneId);
    r.errorName = primary == Primary::Silhouette ? "silhouette difference (pixels)"
                  : plane                        ? "max uv error (texels of 256)"
                                                 : "max colour error inside the silhouette (1/255)";
    if (!o.gl) r.notes.push_back("no GL engine: the GL point is missing");
    for (const Method& m : methods) {
        if (m.engine == "gl" && !o.gl) continue;
        auto scene = sceneFor(sceneId, m.segments, o);
        if (!scene) return scene.error();
        StudyPoint p;
        p.method = m;
        Status failed = Status::success();
        p.time = timeRuns(o.runs, [&] {
            auto done = renderWith(m, *scene, o, TraceRequest::off());
            if (!done) failed = done.error();
        });
        if (!failed) return *failed.error;
        ErrorStats e;
        if (plane) {
            ReferenceImage ref = planeUvReference(*scene, m.settings.width, m.settings.height);
            if (m.engine == "gl") {
                auto g = planeErrorGl(o.gl, *scene, m.settings, ref, o.glProbeStep);
                if (!g) return g.error();
                e = *g;
            } else {
                e = planeError(readVaryings(*scene, m.settings), ref);
            }
        } else {
            ReferenceImage ref = sphereColourReference(*scene, m.settings.brdf, m.settings.width, m.settings.height);
            auto frame = renderWith(m, *scene, o, TraceRequest::off());
            if (!frame) return frame.error();
            e = sphereError(frame->frame, ref);
        }
        p.errorMax = e.max;
        p.errorMean = e.mean();
        p.pixelsMeasured = e.n;
        p.silhouette = e.silhouette;
        p.error = primary == Primary::Silhouette ? double(e.silhouette) : e.max;
        r.points.push_back(p);
    }
    double peerMs = 0;
    for (const StudyPoint& p : r.points)
        if (p.method.name == peer) peerMs = p.time.medianMs;
    for (StudyPoint& p : r.points) p.ratioToPeer = peerMs > 0 ? p.time.medianMs / peerMs : 0.0;
    markParetoFront(r.points);
    if (plane)
        for (const StudyPoint& p : r.points)
            if (p.method.engine == "gl" && primary == Primary::Max)
                r.notes.push_back("GL uv error from the fragment probe at every " + std::to_string(o.glProbeStep) +
                                  "th pixel in x and y (" + std::to_string(p.pixelsMeasured) +
                                  " pixels); model errors over every covered pixel");
    return r;
}

Method glMethod(const std::string& name, RenderSettings s, int segments = 0) { return Method{name, "gl", s, segments}; }

}  // namespace

std::vector<std::string> studyScenes() { return {kPlane, kSphere}; }
bool hasReference(const std::string& id) { return id == kPlane || id == kSphere; }
std::optional<std::string> studyKindOf(const Scene& scene) {
    if (scene.id == kPlane || scene.id == kSphere) return scene.id;
    // The sphere reference needs one mesh that is a UV sphere about its object
    // origin (sphereColourReference takes the centre and radius from it); the
    // lesson loader names such a mesh "uv-sphere".
    if (scene.meshes.size() == 1 && scene.meshes[0].name == "uv-sphere") return std::string(kSphere);
    // The plane reference needs one one-cell plane (planePatchFromMesh): a lesson's
    // procedural "plane" with cells = 1.
    if (scene.meshes.size() == 1 && scene.meshes[0].name == "plane" && scene.meshes[0].vertexCount() == 4)
        return std::string(kPlane);
    return std::nullopt;
}
std::string mainStudyOf(const std::string& id) { return isPlane(id) ? "interpolation" : "shading"; }

Timing timeRuns(int runs, const std::function<void()>& render) {
    using Clock = std::chrono::steady_clock;
    runs = std::max(1, runs);
    render();  // warm-up: caches, thread pool, first-touch of the frame
    std::vector<double> ms;
    for (int i = 0; i < runs; ++i) {
        auto t0 = Clock::now();
        render();
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::sort(ms.begin(), ms.end());
    double median = ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);
    return Timing{median, ms.front(), ms.back(), runs};
}

Scene withSphereSegments(const Scene& scene, int segments) {
    Scene out = scene;
    Mesh& old = out.meshes.at(0);
    float radius = glm::length(old.posObject.at(0));
    Mesh sphere = makeUvSphere(radius, segments);
    sphere.name = old.name;
    sphere.material = old.material;
    sphere.worldFromObject = old.worldFromObject;
    old = std::move(sphere);
    return out;
}

void markParetoFront(std::vector<StudyPoint>& points) {
    for (StudyPoint& p : points) {
        p.pareto = true;
        for (const StudyPoint& q : points) {
            bool noWorse = q.time.medianMs <= p.time.medianMs && q.error <= p.error;
            bool better = q.time.medianMs < p.time.medianMs || q.error < p.error;
            if (&q != &p && noWorse && better) p.pareto = false;
        }
    }
}

Expected<std::vector<StudyResult>> runStudies(const std::string& sceneId, const StudyOptions& o) {
    if (!hasReference(sceneId))
        return Error{sceneId, "the study has no exact reference for this scene", "use checker-plane, sphere or all"};
    if (o.scene && studyKindOf(*o.scene) != sceneId)
        return Error{o.scene->id, "the study cannot measure this scene as " + sceneId,
                     "the sphere reference needs one uv-sphere mesh; the plane reference the checker-plane"};
    std::vector<StudyResult> out;
    const RenderSettings base = baseSettings(o);
    auto add = [&](Expected<StudyResult> r) -> Status {
        if (!r) return r.error();
        out.push_back(std::move(*r));
        return Status::success();
    };
    auto with = [&](auto change) {
        RenderSettings s = base;
        change(s);
        return s;
    };
    auto precisionFloat = [](RenderSettings& s) { s.precision = Precision::Float; };
    auto bits = [&](int b) { return with([b](RenderSettings& s) { s.subpixelBits = b; }); };
    const Primary kMax = Primary::Max, kSil = Primary::Silhouette;

    if (sceneId == kPlane) {
        std::vector<Method> interp{modelMethod("perspective", base),
                                   modelMethod("affine", with([](RenderSettings& s) { s.interpolation = InterpolationMethod::Affine; }))};
        for (int n : {2, 4, 8, 16, 32})
            interp.push_back(modelMethod("span-" + std::to_string(n), with([n](RenderSettings& s) {
                                             s.interpolation = InterpolationMethod::SpanSubdivided;
                                             s.spanLength = n;
                                         })));
        interp.push_back(glMethod("gl", base));
        if (Status s = add(measure("interpolation", kPlane, interp, "perspective", kMax, o)); !s) return *s.error;
        if (Status s = add(measure("interpolation", kPlaneRolled, interp, "perspective", kMax, o)); !s) return *s.error;
        if (o.mainStudyOnly) return out;

        std::vector<Method> prec{modelMethod("double", base), modelMethod("float", with(precisionFloat)),
                                 modelMethod("span-16-float", with([](RenderSettings& s) {
                                                 s.precision = Precision::Float;
                                                 s.interpolation = InterpolationMethod::SpanSubdivided;
                                                 s.spanLength = 16;
                                             })),
                                 glMethod("gl", base)};
        if (Status s = add(measure("precision", kPlane, prec, "double", kMax, o)); !s) return *s.error;
    } else {
        std::vector<Method> shade;
        const std::vector<int> segments = o.sphereSegments.empty() ? std::vector<int>{8, 16, 32, 64, 128, 256} : o.sphereSegments;
        const std::vector<ShadingRate> rates = o.shadingRates.empty() ? std::vector<ShadingRate>{ShadingRate::PerFragment, ShadingRate::PerVertex} : o.shadingRates;
        auto rated = [&](ShadingRate r) { return with([r](RenderSettings& s) { s.shadingRate = r; }); };
        auto rateName = [](ShadingRate r) { return std::string(r == ShadingRate::PerVertex ? "per-vertex-" : "per-fragment-"); };
        for (int seg : segments)
            for (ShadingRate r : rates) shade.push_back(modelMethod(rateName(r) + std::to_string(seg), rated(r), seg));
        for (ShadingRate r : rates) shade.push_back(glMethod("gl-" + rateName(r) + "64", rated(r), 64));
        // The ratios are to per-fragment shading at 64 segments when it is measured,
        // else to the first method.
        std::string peer = shade.front().name;
        for (const Method& m : shade)
            if (m.name == "per-fragment-64") peer = m.name;
        if (Status s = add(measure("shading", kSphere, shade, peer, kMax, o)); !s) return *s.error;
        if (o.mainStudyOnly) return out;

        std::vector<Method> prec{modelMethod("double", base), modelMethod("float", with(precisionFloat)),
                                 glMethod("gl", base)};
        if (Status s = add(measure("precision", kSphere, prec, "double", kMax, o)); !s) return *s.error;
    }
    std::vector<Method> sub{modelMethod("subpixel-4", bits(4)), modelMethod("subpixel-8", bits(8)),
                            modelMethod("subpixel-16", bits(16)), glMethod("gl", base)};
    if (Status s = add(measure("subpixel", sceneId, sub, "subpixel-8", kSil, o)); !s) return *s.error;
    return out;
}

BudgetChoice cheapestWithin(const std::vector<StudyResult>& results, const std::string& sceneId, double budget) {
    BudgetChoice c;
    c.scene = sceneId;
    c.study = mainStudyOf(sceneId);
    c.budget = budget;
    for (const StudyResult& r : results) {
        if (r.scene != sceneId || r.study != c.study) continue;
        c.errorName = r.errorName;
        for (const StudyPoint& p : r.points) {
            if (p.method.engine != "model" || !(p.error <= budget)) continue;
            bool cheaper = !c.choice || p.time.medianMs < c.choice->time.medianMs ||
                           (p.time.medianMs == c.choice->time.medianMs && p.method.segments < c.choice->method.segments);
            if (cheaper) c.choice = p;
        }
    }
    return c;
}

Expected<std::vector<SweepResult>> runSweeps(const std::string& sceneId, const StudyOptions& o) {
    if (!hasReference(sceneId))
        return Error{sceneId, "the study has no exact reference for this scene", "use checker-plane, sphere or all"};
    std::vector<SweepResult> out;
    const RenderSettings base = baseSettings(o);
    auto planeMax = [&](const Scene& scene, const RenderSettings& s) {
        return planeError(readVaryings(scene, s), planeUvReference(scene, s.width, s.height)).max;
    };
    if (sceneId == kPlane) {
        auto scene = loadScene(kPlane);
        if (!scene) return scene.error();
        // Affine at grazing angles: the eye 4.9 from the target, at an elevation θ above the plane.
        SweepResult grazing = sweepOf("grazing", kPlaneRolled, "camera elevation (degrees)", "max uv error (texels of 256)", false);
        grazing.notes.push_back("camera rolled 30 degrees, so that depth varies along the rows");
        struct M { const char* name; InterpolationMethod m; int n; };
        for (M m : {M{"perspective", InterpolationMethod::PerspectiveCorrect, 1}, M{"span-4", InterpolationMethod::SpanSubdivided, 4},
                    M{"span-16", InterpolationMethod::SpanSubdivided, 16}, M{"affine", InterpolationMethod::Affine, 1}}) {
            SweepResult::Series series{m.name, {}};
            for (double deg : {80.0, 60.0, 45.0, 30.0, 20.0, 12.0, 8.0, 5.0}) {
                Scene s = *scene;
                double th = deg * 3.14159265358979 / 180.0;
                s.camera.eyeWorld = s.camera.targetWorld + glm::vec3(0.0f, float(4.9 * std::sin(th)), float(4.9 * std::cos(th)));
                s.camera.upWorld = glm::vec3(0.0f, 1.0f, 0.0f);
                rollCamera(s.camera, kRollDegrees);
                RenderSettings rs = base;
                rs.interpolation = m.m;
                rs.spanLength = m.n;
                series.points.push_back({deg, planeMax(s, rs)});
            }
            grazing.series.push_back(series);
        }
        out.push_back(grazing);

        // Far from the origin: plane, eye, target and light moved by (D, 0, D).
        SweepResult far = sweepOf("far-from-origin", kPlane, "offset D (world units)", "max uv error (texels of 256)", true);
        for (Precision prec : {Precision::Double, Precision::Float}) {
            SweepResult::Series series{std::string("perspective-") + precisionName(prec), {}};
            SweepResult::Series sil{std::string("silhouette px, ") + precisionName(prec), {}};
            for (double d : {1.0, 1e3, 1e4, 1e5, 1e6, 1e7}) {
                Scene s = *scene;
                translateScene(s, glm::vec3(float(d), 0.0f, float(d)));
                RenderSettings rs = base;
                rs.precision = prec;
                ErrorStats e = planeError(readVaryings(s, rs), planeUvReference(s, rs.width, rs.height));
                series.points.push_back({d, e.max});
                sil.points.push_back({d, double(e.silhouette)});
            }
            far.series.push_back(series);
            far.series.push_back(sil);
        }
        far.notes.push_back("the scene's numbers are floats: at D = 1e7 a float has a step of 1 unit, a quarter of the plane");
        out.push_back(far);
    } else {
        // Gouraud against per-fragment as the tessellation grows: the highlight
        // inside a triangle is what per-vertex shading misses.
        SweepResult tess = sweepOf("tessellation", kSphere, "segments", "max colour error (1/255)", true);
        for (ShadingRate rate : {ShadingRate::PerFragment, ShadingRate::PerVertex}) {
            SweepResult::Series series{shadingRateName(rate), {}};
            SweepResult::Series mean{std::string("mean, ") + shadingRateName(rate), {}};
            for (int seg : {8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256}) {
                auto scene = sceneFor(kSphere, seg, o);
                if (!scene) return scene.error();
                RenderSettings rs = base;
                rs.shadingRate = rate;
                auto frame = renderModel(*scene, rs, TraceRequest::off());
                if (!frame) return frame.error();
                ErrorStats e = sphereError(frame->frame, sphereColourReference(*scene, rs.brdf, rs.width, rs.height));
                series.points.push_back({double(seg), e.max});
                mean.points.push_back({double(seg), e.mean()});
            }
            tess.series.push_back(series);
            tess.series.push_back(mean);
        }
        out.push_back(tess);
    }
    return out;
}

}  // namespace pl::study
