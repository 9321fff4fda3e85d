#include "trace/trace_json.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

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
        if (r < trace.vertexCount()) p += v.clipWeights[i] * trace.vertex(r).posObject;
    }
    return p;
}

}  // namespace

// The picked fragment's texture lookup (TextureRecord): "texture" (which one,
// its sampler, the quad, derivatives, the result), "lod" (ρ, λ, magnified),
// "mip_levels" (the level(s) read with their sizes and weights) and "texels".
namespace {
void addTextureStory(json& j, const Scene& scene, const TextureRecord& t) {
    const Texture* texture = t.texture < scene.textures.size() ? scene.textures[t.texture].get() : nullptr;
    json quad = json::array();
    for (int k = 0; k < 4; ++k)
        quad.push_back({{"x", t.quadOrigin.x + (k & 1)}, {"y", t.quadOrigin.y + (k >> 1)},
                        {"uv", vec(t.quadUv[size_t(k)])}, {"helper", t.helper[size_t(k)]}});
    json tex{{"index", t.texture}, {"uv", vec(t.uv)}, {"quad", quad},
             {"ddx", vec(t.dUvDx)}, {"ddy", vec(t.dUvDy)}, {"result", vec(t.result)}};
    if (texture) {
        tex["name"] = texture->name;
        tex["srgb"] = texture->srgb;
        tex["sampler"] = {{"wrap_s", textureWrapName(texture->sampler.wrapS)},
                          {"wrap_t", textureWrapName(texture->sampler.wrapT)},
                          {"mag_filter", textureFilterName(texture->sampler.magFilter)},
                          {"min_filter", textureFilterName(texture->sampler.minFilter)}};
    }
    j["texture"] = tex;
    j["lod"] = {{"rho_squared", t.rhoSquared}, {"rho", std::sqrt(t.rhoSquared)}, {"lambda", t.lambda},
                {"magnified", t.magnified}};
    json levels = json::array();
    auto level = [&](uint32_t l, float weight) {
        json e{{"level", l}, {"weight", weight}};
        if (texture && l < texture->levels.size())
            e["size"] = {texture->levels[l].width, texture->levels[l].height};
        levels.push_back(e);
    };
    if (t.levelWeight > 0.0f && t.level1 != t.level0) {
        level(t.level0, 1.0f - t.levelWeight);
        level(t.level1, t.levelWeight);
    } else {
        level(t.level0, 1.0f);
    }
    j["mip_levels"] = levels;
    json texels = json::array();
    for (const TexelRecord& r : t.texels)
        texels.push_back({{"level", r.level}, {"x", r.x}, {"y", r.y}, {"weight", r.weight}, {"value", vec(r.value)}});
    j["texels"] = texels;
}
}  // namespace

json pixelHistoryJson(const Scene& scene, const RenderResult& result, int x, int y) {
    const Trace& trace = result.trace;
    const Frame& frame = result.frame;
    json out;
    out["engine"] = trace.engine;
    out["window_pixel"] = {x, y};
    out["format_version"] = kInspectFormatVersion;
    out["settings"] = settingsJson(trace.settings);
    if (x >= 0 && y >= 0 && x < frame.width && y < frame.height) {
        const uint8_t* p = frame.pixel(x, y);
        out["covered"] = frame.coverage[size_t(y) * frame.width + x] != 0;
        out["color"] = {p[0], p[1], p[2], p[3]};
        out["depth24"] = frame.depth24[size_t(y) * frame.width + x];
    }
    json fragments = json::array();
    for (const FragmentRecord* f : trace.fragmentsAt(x, y)) {
        json j;
        const PrimitiveRecord prim = trace.primitive(f->primitive);
        j["primitive"] = {{"mesh", prim.mesh}, {"triangle", prim.triangle}, {"front_facing", prim.frontFacing}};
        // What clipping and setup made of the triangle; null where the engine cannot see it.
        const bool setup = trace.setupObserved;
        j["primitive"]["fan_index"] = setup ? json(prim.fanIndex) : json(nullptr);
        j["primitive"]["fan_count"] = setup ? json(prim.fanCount) : json(nullptr);
        j["primitive"]["double_area_subpixels"] = setup ? json(prim.doubleAreaSnapped) : json(nullptr);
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
                              {"diffuse", vec(l.diffuse)}, {"specular", vec(l.specular)},
                              {"type", l.type == 1 ? "spot" : l.type == 2 ? "directional" : "point"},
                              {"spot_factor", l.spotFactor}, {"range_window", l.rangeWindow}});
        }
        shading["lights"] = lights;
        shading["emissive"] = vec(s.emissive);
        shading["exposure"] = s.exposure;
        shading["color"] = vec(s.color);
        j["shading"] = shading;
        if (f->texture.sampled) addTextureStory(j, scene, f->texture);
        // Stage 7 in order: alpha (and the MASK test), blending, the encoding.
        const OutputRecord& o = f->output;
        static const char* const kAlphaModes[3] = {"opaque", "mask", "blend"};
        json output{{"alpha", o.alpha}, {"alpha_mode", kAlphaModes[o.alphaMode % 3]}, {"discarded", o.discarded},
                    {"blended", o.blended}, {"srgb", o.srgb}, {"src", vec(o.src)}};
        if (o.alphaMode == 1) output["alpha_cutoff"] = o.alphaCutoff;
        if (o.blended) {
            output["dst"] = {o.dst[0], o.dst[1], o.dst[2], o.dst[3]};
            output["dst_linear"] = vec(o.dstLinear);
            output["result"] = vec(o.result);
        }
        output["encoding"] = o.srgb ? "srgb" : "unorm8";
        j["output"] = output;
        j["rgba8"] = {f->rgba8[0], f->rgba8[1], f->rgba8[2], f->rgba8[3]};
        fragments.push_back(j);
    }
    out["fragments"] = fragments;
    if (!trace.notes.empty()) out["notes"] = trace.notes;
    return out;
}

json settingsJson(const RenderSettings& s) {
    json qualifiers = json::object();
    for (int vi = 0; vi < kVaryingCount; ++vi) qualifiers[varyingName(Varying(vi))] = qualifierName(s.qualifiers[vi]);
    return {{"size", {s.width, s.height}},
            {"brdf", brdfName(s.brdf)},
            {"shading", shadingRateName(s.shadingRate)},
            {"qualifiers", qualifiers},
            {"cull", cullModeName(s.cull)},
            {"provoking", s.provoking == ProvokingVertex::Last ? "last" : "first"},
            {"depth_test", s.depthTest},
            {"depth_range", {s.depthRangeNear, s.depthRangeFar}},
            {"method", interpolationMethodName(s.interpolation)},
            {"span", s.spanLength},
            {"precision", precisionName(s.precision)},
            {"subpixel_bits", s.subpixelBits},
            {"exposure", s.exposure},
            {"srgb_output", s.srgbOutput}};
}

namespace {

// What the field-by-field difference found, besides the difference itself.
struct DifferenceExtent {
    double maxAbsFloat = 0.0;        // over floating-point fields (the agreement bound is about these)
    std::map<std::string, int64_t> maxInteger;  // per integer field name: largest |gl − model|
};

// gl − model for one field. Integers (depth codes, unorm colour, ids, areas)
// stay integers; floats are floats. Arrays and objects go field by field over
// the keys of both; a field only one side has, or a non-number that differs
// (a verdict, a qualifier, a flag, null for a non-finite value), becomes
// {"model": a, "gl": b}; an equal non-number becomes null.
json differenceOf(const json& a, const json& b, const std::string& key, DifferenceExtent& extent) {
    if (a.is_number() && b.is_number()) {
        if (a.is_number_integer() && b.is_number_integer()) {
            const int64_t d = b.get<int64_t>() - a.get<int64_t>();
            int64_t& m = extent.maxInteger[key];
            m = std::max(m, d < 0 ? -d : d);
            return d;
        }
        const double d = b.get<double>() - a.get<double>();
        extent.maxAbsFloat = std::max(extent.maxAbsFloat, std::abs(d));
        return d;
    }
    if (a.is_array() && b.is_array() && a.size() == b.size()) {
        json out = json::array();
        for (size_t i = 0; i < a.size(); ++i) out.push_back(differenceOf(a[i], b[i], key, extent));
        return out;
    }
    if (a.is_object() && b.is_object()) {
        json out = json::object();
        for (auto it = a.begin(); it != a.end(); ++it)
            out[it.key()] = b.contains(it.key()) ? differenceOf(it.value(), b[it.key()], it.key(), extent)
                                                 : json{{"model", it.value()}, {"gl", nullptr}};
        for (auto it = b.begin(); it != b.end(); ++it)
            if (!a.contains(it.key())) out[it.key()] = json{{"model", nullptr}, {"gl", it.value()}};
        return out;
    }
    if (a == b) return nullptr;
    return json{{"model", a}, {"gl", b}};
}

std::pair<uint64_t, uint64_t> sourceTriangleOf(const json& fragment) {
    const json& p = fragment["primitive"];
    return {p["mesh"].get<uint64_t>(), p["triangle"].get<uint64_t>()};
}

std::string codes(const json& v) {
    std::string text;
    for (const json& c : v) text += (text.empty() ? "" : " ") + c.dump();
    return text;
}

// The fields whose disagreement makes the engines disagree about a fragment:
// the depth verdict, the stored depth code and the unorm colour.
void disagreementsOf(const json& a, const json& b, const std::string& what, json& reasons) {
    if (a["depth_test"] != b["depth_test"])
        reasons.push_back(what + ": depth test " + a["depth_test"].get<std::string>() + " (model) against " +
                          b["depth_test"].get<std::string>() + " (gl)");
    for (const char* key : {"depth24", "depth24_before"})
        if (a[key] != b[key])
            reasons.push_back(what + ": " + key + " " + a[key].dump() + " (model) against " + b[key].dump() + " (gl)");
    if (a["rgba8"] != b["rgba8"])
        reasons.push_back(what + ": rgba8 " + codes(a["rgba8"]) + " (model) against " + codes(b["rgba8"]) + " (gl)");
}

}  // namespace

json compareJson(const json& model, const json& gl) {
    DifferenceExtent extent;
    json reasons = json::array();
    const json& fm = model["fragments"];
    const json& fg = gl["fragments"];

    // Fragments are paired by source triangle, in draw order: GL sees the
    // source triangle only, and a fragment one engine has and the other lacks
    // must not shift every pairing after it.
    json pairs = json::array();
    std::vector<bool> glUsed(fg.size(), false);
    json onlyModel = json::array(), onlyGl = json::array();
    size_t searchFrom = 0;
    for (size_t i = 0; i < fm.size(); ++i) {
        size_t j = searchFrom;
        while (j < fg.size() && (glUsed[j] || sourceTriangleOf(fg[j]) != sourceTriangleOf(fm[i]))) ++j;
        if (j == fg.size()) {
            onlyModel.push_back(i);
            continue;
        }
        glUsed[j] = true;
        searchFrom = j + 1;
        json d = differenceOf(fm[i], fg[j], "", extent);
        d["model_index"] = i;
        d["gl_index"] = j;
        pairs.push_back(d);
        disagreementsOf(fm[i], fg[j], "fragment " + std::to_string(i), reasons);
    }
    for (size_t j = 0; j < fg.size(); ++j)
        if (!glUsed[j]) onlyGl.push_back(j);
    for (const json& i : onlyModel)
        reasons.push_back("fragment " + i.dump() + " of the model has no GL fragment from the same triangle");
    for (const json& j : onlyGl)
        reasons.push_back("GL fragment " + j.dump() + " has no model fragment from the same triangle");

    json difference;
    difference["fragments"] = pairs;
    difference["fragment_count"] = {{"model", fm.size()}, {"gl", fg.size()}};
    difference["unpaired_fragments"] = {{"model", onlyModel}, {"gl", onlyGl}};
    // The framebuffer at the pixel, after every fragment.
    for (const char* key : {"covered", "color", "depth24"}) {
        if (!model.contains(key) && !gl.contains(key)) continue;
        const json a = model.value(key, json()), b = gl.value(key, json());
        difference[key] = differenceOf(a, b, std::string("pixel_") + key, extent);
        if (a != b) reasons.push_back(std::string("framebuffer ") + key + ": " + a.dump() + " (model) against " +
                                      b.dump() + " (gl)");
    }

    json out;
    out["format_version"] = kInspectFormatVersion;
    out["model"] = model;
    out["gl"] = gl;
    out["difference"] = difference;
    out["max_abs_difference"] = extent.maxAbsFloat;
    out["max_integer_difference"] = extent.maxInteger;
    out["agree"] = reasons.empty();
    out["disagreements"] = reasons;
    return out;
}

}  // namespace pl
