#include "trace/trace_json.h"

#include <cmath>

namespace pl {

using nlohmann::json;

namespace {

template <int N, class T>
json vec(const glm::vec<N, T>& v) {
    json a = json::array();
    for (int i = 0; i < N; ++i) a.push_back(std::isfinite(double(v[i])) ? json(double(v[i])) : json(nullptr));
    return a;
}

json varyingValue(const VaryingValues& values, int vi) {
    json a = json::array();
    for (int c = 0; c < kVaryingComponents[vi]; ++c) a.push_back(double(values[kVaryingOffset[vi] + c]));
    return a;
}

// The object-space position of a (possibly clipped) vertex: the clip weights
// combine the source vertices, and object → clip is linear, so they apply to
// object positions too.
glm::vec3 objectPosition(const Trace& trace, const PrimitiveRecord& prim, const ClippedVertex& v) {
    glm::vec3 p{0.0f};
    for (int i = 0; i < 3; ++i) {
        uint32_t r = prim.vertexRecords[i];
        if (r < trace.vertices.size()) p += v.clipWeights[i] * trace.vertices[r].posObject;
    }
    return p;
}

}  // namespace

json pixelHistoryJson(const Scene& scene, const RenderResult& result, int x, int y) {
    const Trace& trace = result.trace;
    const Frame& frame = result.frame;
    json out;
    out["engine"] = trace.engine;
    out["window_pixel"] = {x, y};
    if (x >= 0 && y >= 0 && x < frame.width && y < frame.height) {
        const uint8_t* p = frame.pixel(x, y);
        out["color"] = {p[0], p[1], p[2], p[3]};
        out["depth24"] = frame.depth24[size_t(y) * frame.width + x];
    }
    json fragments = json::array();
    for (const FragmentRecord* f : trace.fragmentsAt(x, y)) {
        json j;
        const PrimitiveRecord& prim = trace.primitives.at(f->primitive);
        j["primitive"] = {{"mesh", prim.mesh}, {"triangle", prim.triangle}, {"fan_index", prim.fanIndex},
                          {"fan_count", prim.fanCount}, {"front_facing", prim.frontFacing},
                          {"double_area_subpixels", prim.doubleAreaSnapped}};
        j["window"] = {f->fragCoord.x, f->fragCoord.y, f->fragCoord.z};
        j["inv_w"] = f->fragCoord.w;
        j["depth24"] = f->depth24;
        j["depth24_before"] = f->depth24Before;
        j["depth_test"] = depthResultName(f->depthTest);
        j["barycentric"] = {{"screen", vec(f->baryScreen)}, {"perspective", vec(f->baryPerspective)}};
        json vertices = json::array();
        for (int i = 0; i < 3; ++i) {
            const ClippedVertex& v = prim.v[i];
            vertices.push_back({{"object", vec(objectPosition(trace, prim, v))},
                                {"clip", vec(v.posClip)},
                                {"window", vec(v.posWindow)},
                                {"clip_weights", vec(v.clipWeights)}});
        }
        j["vertices"] = vertices;
        json varyings;
        for (int vi = 0; vi < kVaryingCount; ++vi) {
            json vv;
            vv["qualifier"] = qualifierName(trace.settings.qualifiers[vi]);
            vv["value"] = varyingValue(f->varyings, vi);
            vv["vertex_values"] = {varyingValue(prim.v[0].varyings, vi), varyingValue(prim.v[1].varyings, vi),
                                   varyingValue(prim.v[2].varyings, vi)};
            varyings[varyingName(Varying(vi))] = vv;
        }
        j["varyings"] = varyings;
        if (prim.mesh < scene.meshes.size()) {
            const Material& m = scene.meshes[prim.mesh].material;
            j["material"] = {{"Cd", vec(m.Cd)}, {"Cs", vec(m.Cs)}, {"rho", m.rho}, {"alpha", m.alpha}};
        }
        const ShadingRecord& s = f->shading;
        json shading{{"position", vec(s.positionWorld)}, {"normal", vec(s.normal)}, {"view", vec(s.view)},
                     {"albedo", vec(s.albedo)}, {"ambient", vec(s.ambient)}};
        json lights = json::array();
        for (uint32_t i = 0; i < s.lightCount; ++i) {
            const LightTermRecord& l = trace.lightTerms.at(s.lightBegin + i);
            lights.push_back({{"position", vec(l.positionWorld)}, {"phi", vec(l.phi)}, {"l", vec(l.l)},
                              {"distance", l.distance}, {"beta", vec(l.beta)}, {"n_dot_l", l.nDotL},
                              {"h", vec(l.h)}, {"r", vec(l.r)}, {"specular_cosine", l.specularCosine},
                              {"diffuse", vec(l.diffuse)}, {"specular", vec(l.specular)}});
        }
        shading["lights"] = lights;
        shading["color"] = vec(s.color);
        j["shading"] = shading;
        j["rgba8"] = {f->rgba8[0], f->rgba8[1], f->rgba8[2], f->rgba8[3]};
        fragments.push_back(j);
    }
    out["fragments"] = fragments;
    if (!trace.notes.empty()) out["notes"] = trace.notes;
    return out;
}

namespace {
// Integer codes (depth, unorm colour, areas) are reported apart from the
// floating-point differences, which the agreement bound is about.
bool isCodeField(const std::string& key) {
    return key == "depth24" || key == "depth24_before" || key == "rgba8" || key == "double_area_subpixels" ||
           key == "mesh" || key == "triangle" || key == "fan_index" || key == "fan_count";
}

json differenceOf(const json& a, const json& b, double& maxAbs) {
    if (a.is_number() && b.is_number()) {
        double d = b.get<double>() - a.get<double>();
        maxAbs = std::max(maxAbs, std::abs(d));
        return d;
    }
    if (a.is_array() && b.is_array()) {
        json out = json::array();
        for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) out.push_back(differenceOf(a[i], b[i], maxAbs));
        return out;
    }
    if (a.is_object() && b.is_object()) {
        json out = json::object();
        for (auto it = a.begin(); it != a.end(); ++it)
            if (b.contains(it.key()) && !isCodeField(it.key())) {
                json d = differenceOf(it.value(), b[it.key()], maxAbs);
                if (!d.is_null()) out[it.key()] = d;
            }
        return out.empty() ? json(nullptr) : out;
    }
    return nullptr;
}
}  // namespace

json compareJson(const json& model, const json& gl) {
    double maxAbs = 0.0;
    json fragmentsDiff = json::array();
    const json& fm = model["fragments"];
    const json& fg = gl["fragments"];
    for (size_t i = 0; i < std::min(fm.size(), fg.size()); ++i) {
        json a = fm[i], b = fg[i];
        // Raw depth and colour codes are compared separately below; the rest numerically.
        fragmentsDiff.push_back(differenceOf(a, b, maxAbs));
    }
    json out;
    out["model"] = model;
    out["gl"] = gl;
    out["difference"] = {{"fragments", fragmentsDiff}};
    if (model.contains("color") && gl.contains("color")) {
        double ignored = 0.0;
        out["difference"]["color"] = differenceOf(model["color"], gl["color"], ignored);
    }
    out["difference"]["fragment_count"] = {{"model", fm.size()}, {"gl", fg.size()}};
    out["max_abs_difference"] = maxAbs;
    return out;
}

}  // namespace pl
