#include "study/sweeps.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "scene/procedural.h"
#include "study/reference.h"

namespace pl::study {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kSmall = 64;  // the z-fighting and Gouraud frames: 64×64

Camera eyeAtOriginLookingDownZ(double zNear, double zFar) {
    Camera c;
    c.eyeWorld = {0, 0, 0};
    c.targetWorld = {0, 0, -1};
    c.upWorld = {0, 1, 0};
    c.fovYRadians = float(kPi / 2);  // tan 45° = 1: window x = 32 + 32·x/w at 64×64
    c.zNear = float(zNear);
    c.zFar = float(zFar);
    return c;
}

Mesh flatMesh(const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& idx, const Material& material) {
    Mesh m = makeTriangles(pos, idx);
    m.material = material;
    return m;
}

RenderSettings small(int threads = 1) {
    RenderSettings s;
    s.width = s.height = kSmall;
    s.threads = threads;
    return s;
}

std::string num(const char* format, double v) {
    char b[64];
    std::snprintf(b, sizeof b, format, v);
    return b;
}

}  // namespace

double windowDepth(double lambda, double n, double f) {
    return (f + n) / (2 * (f - n)) - f * n / ((f - n) * lambda) + 0.5;
}

double zFightingOnset(double d, double g, double f, int bits) {
    // Solve 2^bits · f n g = (f − n) d (d + g) for n.
    double steps = std::ldexp(1.0, bits);
    return f * d * (d + g) / (steps * f * g + d * (d + g));
}

Scene zFightingScene(double d, double g, double zNear, double zFar) {
    Scene s;
    s.id = "z-fighting";
    s.camera = eyeAtOriginLookingDownZ(zNear, zFar);
    // One light at the eye: both squares face it, each shows its own albedo (the
    // ambient A is added uncoloured, so it cannot tell them apart).
    s.ambient = glm::vec3(0.0f);
    Light l;
    l.positionWorld = {0, 0, 0};
    l.intensity = 200.0f;
    s.lights.push_back(l);
    // Tilted: z = −depth − 0.3 y. Squares facing the eye would have one depth over
    // the whole frame, and the back one would win on every pixel or on none; tilted,
    // the ray through y_ndc = t meets them at λ = depth/(1 − 0.3 t), their depth
    // steps apart scale by (1 − 0.3 t) ∈ [0.7, 1.3], and the onset spreads over
    // n*/1.3 … n*/0.7 around the prediction for the frame's centre.
    auto square = [](float depth, glm::vec3 cd) {
        Material m;
        m.Cd = cd;
        m.Cs = glm::vec3(0.0f);
        const float s = 0.3f;
        // 30 × 30: covers the 90° frame (half-width λ ≤ 7.2 at the far edge).
        Mesh q = flatMesh({{-15, -15, -depth + 15 * s}, {15, -15, -depth + 15 * s}, {15, 15, -depth - 15 * s},
                           {-15, 15, -depth - 15 * s}},
                          {0, 1, 2, 0, 2, 3}, m);
        q.normalObject.assign(4, glm::normalize(glm::vec3(0, s, 1)));
        return q;
    };
    s.meshes.push_back(square(float(d + g), {1, 0, 0}));  // back, drawn first
    s.meshes.push_back(square(float(d), {0, 1, 0}));      // front, drawn second
    return s;
}

Expected<double> backSurfaceFraction(double d, double g, double zNear, double zFar) {
    RenderSettings rs = small();
    rs.depthTest = true;
    auto r = renderModel(zFightingScene(d, g, zNear, zFar), rs, TraceRequest::off());
    if (!r) return r.error();
    int back = 0;
    for (int p = 0; p < kSmall * kSmall; ++p) back += r->frame.rgba8[p * 4 + 0] > r->frame.rgba8[p * 4 + 1];
    return back / double(kSmall * kSmall);
}

Expected<SweepResult> zFightingSweep() {
    const double d = 5, g = 0.01, f = 100;
    SweepResult s = sweepOf("z-fighting", "two-squares", "near plane n (world units)",
                            "fraction of pixels where the back square wins", true);
    s.logError = false;
    SweepResult::Series series{"24-bit depth, d = 5, gap 0.01, far 100", {}};
    for (double n : {1e-1, 3e-2, 1e-2, 3e-3, 1e-3, 5e-4, 3e-4, 2e-4, 1.5e-4, 1e-4, 7e-5, 5e-5, 3e-5, 1e-5, 3e-6, 1e-6}) {
        auto fraction = backSurfaceFraction(d, g, n, f);
        if (!fraction) return fraction.error();
        series.points.push_back({n, *fraction});
    }
    s.series.push_back(series);
    double nStar = zFightingOnset(d, g, f);
    s.markers.push_back({"predicted onset n* = " + num("%.3g", nStar), nStar});
    s.notes.push_back("n* = f d (d+g) / (2^24 f g + d (d+g)) ~ d^2/(2^24 g): the two depths one step apart");
    s.notes.push_back("tilted squares: the gap in steps varies 0.7...1.3x over the frame");
    s.notes.push_back("below n*, float rounding of z near 1 (step 2^-24) decides which pixels tie");
    return s;
}

Expected<SweepResult> shininessSweep(const StudyOptions& o) {
    auto base = loadScene("sphere");
    if (!base) return base.error();
    RenderSettings rs;
    rs.width = 160;  // small: the highlight still spans pixels up to α ~ 10^3
    rs.height = 120;
    rs.threads = o.threads;
    SweepResult s = sweepOf("shininess", "sphere", "shininess alpha", "max colour error over the highlight (1/255)", true);
    SweepResult::Series error{"per-fragment, Blinn-Phong (4 alpha)", {}};
    int nonFinite = 0;
    std::string sizes = "highlight pixels:";
    for (double alpha : {0.0, 1.0, 4.0, 16.0, 64.0, 256.0, 1000.0, 3000.0, 10000.0}) {
        Scene scene = *base;
        scene.meshes[0].material.alpha = float(alpha);
        Scene diffuseOnly = scene;
        diffuseOnly.meshes[0].material.Cs = glm::vec3(0.0f);
        ReferenceImage ref = sphereColourReference(scene, rs.brdf, rs.width, rs.height);
        ReferenceImage noSpec = sphereColourReference(diffuseOnly, rs.brdf, rs.width, rs.height);
        // The highlight: pixels where the exact specular term adds at least one
        // colour step. The brightest of them is the one whose trace is checked.
        int bestX = -1, bestY = -1;
        double bestSpec = 0;
        std::vector<int> highlight;
        for (int y = 1; y + 1 < rs.height; ++y)
            for (int x = 1; x + 1 < rs.width; ++x) {
                // Inside the silhouette only (as the shading study): at the rim the
                // polygon and the sphere are different points, the silhouette's business.
                if (!ref.coveredAt(x, y) || !ref.coveredAt(x - 1, y) || !ref.coveredAt(x + 1, y) ||
                    !ref.coveredAt(x, y - 1) || !ref.coveredAt(x, y + 1))
                    continue;
                double spec = 255.0 * (ref.at(x, y).x - noSpec.at(x, y).x);
                if (spec >= 1.0) highlight.push_back(y * rs.width + x);
                if (spec > bestSpec) bestSpec = spec, bestX = x, bestY = y;
            }
        TraceRequest request = bestX >= 0 ? TraceRequest::pixel(bestX, bestY) : TraceRequest::off();
        auto r = renderModel(scene, rs, request);
        if (!r) return r.error();
        for (const FragmentRecord& f : r->trace.fragments) {
            for (int c = 0; c < 4; ++c) nonFinite += !std::isfinite(f.shading.color[c]);
            for (float v : f.varyings) nonFinite += !std::isfinite(v);
        }
        double worst = 0;
        for (int p : highlight) {
            if (!r->frame.coverage[size_t(p)]) continue;
            const uint8_t* px = &r->frame.rgba8[size_t(p) * 4];
            for (int c = 0; c < 3; ++c)
                worst = std::max(worst, std::abs(double(px[c]) - 255.0 * std::clamp(ref.value[size_t(p)][c], 0.0, 1.0)));
        }
        error.points.push_back({alpha, worst});
        sizes += " " + num("%g", alpha) + ":" + std::to_string(highlight.size());
    }
    s.series.push_back(error);
    s.notes.push_back(sizes);
    s.notes.push_back("NaN/Inf values in the highlight pixel's trace: " + std::to_string(nonFinite));
    return s;
}

Scene gouraudScene(double hx, double hy) {
    Scene s;
    s.id = "gouraud-highlight";
    s.camera = eyeAtOriginLookingDownZ(0.1, 10);
    s.ambient = glm::vec3(0.0f);
    Material m;
    m.Cd = glm::vec3(0.2f);
    m.Cs = glm::vec3(0.5f);
    m.alpha = 100.0f;  // Blinn-Phong (n·h)^400: a highlight a few pixels wide
    auto world = [](double windowCoord) { return float((windowCoord - 32.0) / 32.0); };
    s.meshes.push_back(flatMesh({{world(8.5), world(8.5), -1}, {world(56.5), world(8.5), -1}, {world(8.5), world(56.5), -1}},
                                {0, 1, 2}, m));
    Light l;
    l.positionWorld = glm::vec3(float(2 * hx), float(2 * hy), 0.0f);
    l.intensity = float(4 * kPi);
    s.lights.push_back(l);
    return s;
}

Expected<GouraudProbe> gouraudAtDiagonalStep(int k) {
    GouraudProbe p;
    p.pixelX = p.pixelY = 8 + k;
    double h = (8.5 + k - 32.0) / 32.0;  // the pixel centre, in world x = y
    Scene scene = gouraudScene(h, h);
    for (ShadingRate rate : {ShadingRate::PerFragment, ShadingRate::PerVertex}) {
        RenderSettings rs = small();
        rs.shadingRate = rate;
        auto r = renderModel(scene, rs, TraceRequest::off());
        if (!r) return r.error();
        const uint8_t* px = r->frame.pixel(p.pixelX, p.pixelY);
        for (int c = 0; c < 3; ++c) (rate == ShadingRate::PerFragment ? p.perFragment : p.perVertex)[c] = px[c];
    }
    for (int c = 0; c < 3; ++c) p.error = std::max(p.error, double(std::abs(p.perVertex[c] - p.perFragment[c])));
    return p;
}

Expected<SweepResult> gouraudHighlightSweep() {
    SweepResult s = sweepOf("gouraud-highlight", "one-triangle", "highlight's distance from vertex A (pixels)",
                  "colour error at the highlight, per-vertex vs per-fragment (1/255)", false);
    SweepResult::Series series{"per-vertex (Gouraud)", {}};
    for (int k = 0; k <= 16; ++k) {
        auto p = gouraudAtDiagonalStep(k);
        if (!p) return p.error();
        series.points.push_back({k * std::sqrt(2.0), p->error});
    }
    s.series.push_back(series);
    s.notes.push_back("light moved so that the highlight walks from vertex A to the centroid (22.6 px)");
    s.notes.push_back("0 on the vertex: Gouraud evaluates the equation exactly there");
    return s;
}

Expected<std::vector<SweepResult>> runDegradationSweeps(const StudyOptions& o) {
    std::vector<SweepResult> out;
    auto z = zFightingSweep();
    if (!z) return z.error();
    out.push_back(std::move(*z));
    auto a = shininessSweep(o);
    if (!a) return a.error();
    out.push_back(std::move(*a));
    auto g = gouraudHighlightSweep();
    if (!g) return g.error();
    out.push_back(std::move(*g));
    return out;
}

}  // namespace pl::study
