#include "gui/inspector_view.h"

#include <cmath>
#include <cstdio>

#include "model/shading.h"  // specularExponent: the power the lobe is raised to

namespace pl::gui {

namespace {

template <int N, class T>
std::vector<double> vals(const glm::vec<N, T>& v) {
    std::vector<double> out;
    for (int i = 0; i < N; ++i) out.push_back(double(v[i]));
    return out;
}

std::vector<double> varyingVals(const VaryingValues& values, int vi) {
    std::vector<double> out;
    for (int c = 0; c < kVaryingComponents[vi]; ++c) out.push_back(double(values[kVaryingOffset[vi] + c]));
    return out;
}

std::string fmt(double v, int precision = 4) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", precision, v);
    // A value that rounds to zero shows as 0, not "−0.0000" (the sign of a tiny
    // negative is not what the reader should look at).
    std::string text = buf;
    if (text[0] == '-' && text.find_first_not_of("0.", 1) == std::string::npos) text.erase(0, 1);
    return text;
}

// An exponent as written ("128", "15.6"), not padded to four decimals.
std::string shortNumber(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

const char* specularForm(Brdf b) {
    switch (b) {
        case Brdf::Lambert: return "0 (Lambert has no specular lobe)";
        case Brdf::Phong: return "(r·v)^α";
        case Brdf::BlinnPhong: return "(n·h)^(4α)";
        case Brdf::BlinnPhongNotes: return "(h·v)^(4α)  (the notes' form; usual is (n·h))";
    }
    return "?";
}

}  // namespace

std::string formatNumber(double v, int precision) { return fmt(v, precision); }

std::string formatValues(const std::vector<double>& v, int precision) {
    // Codes (depth24, unorm8 colours) are integers: shown without decimals.
    bool codes = !v.empty();
    bool large = false;
    for (double x : v) {
        codes = codes && x == std::floor(x) && std::fabs(x) < 1e10;
        large = large || std::fabs(x) >= 2.0;
    }
    if (codes && large) precision = 0;
    if (v.size() == 1) return fmt(v[0], precision);
    std::string s = "(";
    for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt(v[i], precision);
    return s + ")";
}

InspectorView buildInspectorView(const InspectorInputs& in) {
    InspectorView view;
    view.windowX = in.windowX;
    view.windowY = in.windowY;
    if (!in.model) return view;
    const Trace& trace = in.model->trace;
    const Frame& frame = in.model->frame;
    if (in.windowX < 0 || in.windowY < 0 || in.windowX >= frame.width || in.windowY >= frame.height) return view;
    view.havePixel = true;
    const uint8_t* p = frame.pixel(in.windowX, in.windowY);
    view.modelColor = {p[0], p[1], p[2], p[3]};
    std::vector<const FragmentRecord*> glFragments;
    if (in.gl && in.gl->frame.width == frame.width && in.gl->frame.height == frame.height) {
        view.haveGl = true;
        const uint8_t* g = in.gl->frame.pixel(in.windowX, in.windowY);
        view.glColor = {g[0], g[1], g[2], g[3]};
        glFragments = in.gl->trace.fragmentsAt(in.windowX, in.windowY);
        // The GL engine's notes already say "GL: "; others get it.
        for (const std::string& n : in.gl->trace.notes) view.notes.push_back(n.rfind("GL: ", 0) == 0 ? n : "GL: " + n);
    }
    std::vector<const FragmentRecord*> alternatives[3];
    for (int q = 0; q < 3; ++q)
        if (in.underQualifier[q]) alternatives[q] = in.underQualifier[q]->fragmentsAt(in.windowX, in.windowY);

    std::vector<const FragmentRecord*> fragments = trace.fragmentsAt(in.windowX, in.windowY);
    for (size_t k = 0; k < fragments.size(); ++k) {
        const FragmentRecord& f = *fragments[k];
        const PrimitiveRecord prim = trace.primitive(f.primitive);
        InspectorFragment out;
        out.order = int(k);
        out.traceIndex = uint32_t(&f - trace.fragments.data());
        out.primitive = f.primitive;
        out.mesh = prim.mesh;
        out.triangle = prim.triangle;
        out.depthTest = depthResultName(f.depthTest);
        auto row = [&](std::string section, std::string label, std::string role, std::string key,
                       std::vector<double> values, std::string text = "") {
            out.rows.push_back({std::move(section), std::move(label), std::move(role), std::move(key),
                                std::move(values), std::move(text), false});
        };

        // Where the fragment is and how it fared in the depth test.
        row("fragment", "gl_FragCoord.xyz", "built-in", "window", {f.fragCoord.x, f.fragCoord.y, f.fragCoord.z},
            "pixel centre (x + 0.5, y + 0.5), z_w = depth");
        row("fragment", "gl_FragCoord.w = 1/w_c", "built-in", "inv_w", {f.fragCoord.w});
        row("fragment", "depth24", "result", "depth24", {double(f.depth24)}, "round(z_w · (2²⁴ − 1))");
        row("fragment", "depth before", "result", "depth24_before", {double(f.depth24Before)});
        row("fragment", "depth test (GL_LESS)", "test", "", {},
            std::string(depthResultName(f.depthTest)) + ": " + std::to_string(f.depth24) +
                (f.depthTest == DepthResult::Passed ? " < " : f.depthTest == DepthResult::Failed ? " ≥ " : " ? ") +
                std::to_string(f.depth24Before) +
                (f.depthTest == DepthResult::Discarded ? " (alpha < alphaCutoff: discarded, never depth-tested)" : ""));

        // Barycentrics: window-space a,b,c, and the weights eq. 14.9 gives.
        row("barycentrics", "screen (a, b, c)", "built-in", "barycentric.screen", vals(f.baryScreen),
            "linear in window space (eq. 14.10)");
        row("barycentrics", "perspective", "built-in", "barycentric.perspective", vals(f.baryPerspective),
            "(a/w_a, b/w_b, c/w_c) / Σ (eq. 14.9)");

        // Each varying under each qualifier; the frame's own qualifier marked.
        const Qualifier qs[3] = {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat};
        for (int vi = 0; vi < kVaryingCount; ++vi) {
            const std::string name = varyingName(Varying(vi));
            std::string atVertices = "vertices: " + formatValues(varyingVals(prim.v[0].varyings, vi), 3) + ", " +
                                     formatValues(varyingVals(prim.v[1].varyings, vi), 3) + ", " +
                                     formatValues(varyingVals(prim.v[2].varyings, vi), 3);
            for (int q = 0; q < 3; ++q) {
                const bool drawn = trace.settings.qualifiers[size_t(vi)] == qs[q];
                InspectorRow r{"varyings", name + " (" + qualifierName(qs[q]) + ")", "varying", "", {}, "", drawn};
                if (drawn) {
                    r.key = "varyings." + name + ".value";
                    r.values = varyingVals(f.varyings, vi);
                    r.text = "drawn with this qualifier; " + atVertices;
                } else if (k < alternatives[q].size()) {
                    r.key = std::string("under.") + qualifierName(qs[q]) + ".varyings." + name + ".value";
                    r.values = varyingVals(alternatives[q][k]->varyings, vi);
                    r.text = "if it were declared " + std::string(qualifierName(qs[q]));
                } else {
                    r.text = "(not recorded)";
                }
                out.rows.push_back(std::move(r));
            }
        }

        // The material and the frame's uniforms.
        if (in.scene && prim.mesh < in.scene->meshes.size()) {
            const Material& m = in.scene->meshes[prim.mesh].material;
            row("uniforms", "C_d", "uniform", "material.Cd", vals(m.Cd), "diffuse colour");
            row("uniforms", "C_s", "uniform", "material.Cs", vals(m.Cs), "specular colour");
            row("uniforms", "ρ", "uniform", "material.rho", {m.rho}, "albedo of the Lambert lobe ρ/π");
            row("uniforms", "α", "uniform", "material.alpha", {m.alpha}, "shininess");
        }
        const ShadingRecord& s = f.shading;
        row("uniforms", "A", "uniform", "shading.ambient", vals(s.ambient), "ambient term");

        // The shading equation at X, term by term.
        row("shading", "X", "varying", "shading.position", vals(s.positionWorld), "posWorld, interpolated");
        row("shading", "n", "shader", "shading.normal", vals(s.normal), "normalize(normalWorld)");
        row("shading", "v", "shader", "shading.view", vals(s.view), "normalize(eye − X)");
        if (const TextureRecord& t = f.texture; t.sampled) {
            // texture(baseColorTexture, uv), as the model sampled it (docs/textures.md).
            std::string helpers;
            for (int q = 0; q < 4; ++q)
                helpers += std::string(q ? ", " : "") + (t.helper[size_t(q)] ? "helper" : "covered");
            row("texture", "quad (x0, y0)", "shader", "texture.quad", {double(t.quadOrigin.x), double(t.quadOrigin.y)},
                "derivatives from this 2×2 quad; its pixels: " + helpers);
            row("texture", "uv", "varying", "texture.uv", {t.uv.x, t.uv.y});
            row("texture", "ddx(uv)", "shader", "texture.ddx", {t.dUvDx.x, t.dUvDx.y}, "uv(x0+1, y0) − uv(x0, y0)");
            row("texture", "ddy(uv)", "shader", "texture.ddy", {t.dUvDy.x, t.dUvDy.y}, "uv(x0, y0+1) − uv(x0, y0)");
            row("texture", "ρ²", "shader", "lod.rho_squared", {t.rhoSquared},
                "max(|ddx·size|², |ddy·size|²), in texels of level 0");
            row("texture", "λ", "shader", "lod.lambda", {t.lambda},
                t.magnified ? "½·log2 ρ² ≤ 0: magnified" : "½·log2 ρ² (llvmpipe's piecewise-linear log2): minified");
            row("texture", "mip levels", "shader", "mip_levels", {double(t.level0), double(t.level1), t.levelWeight},
                "level0, level1, weight of level1");
            for (size_t i = 0; i < t.texels.size(); ++i) {
                const TexelRecord& r = t.texels[i];
                row("texture", "texel " + std::to_string(i), "shader", "texels[" + std::to_string(i) + "]",
                    {r.value.r, r.value.g, r.value.b, r.value.a},
                    "level " + std::to_string(r.level) + " (" + std::to_string(r.x) + ", " + std::to_string(r.y) +
                        "), weight " + formatValues({r.weight}, 4));
            }
            row("texture", "texture(…)", "shader", "texture.result", vals(t.result), "Σ weight · texel (linear rgba)");
        }
        row("shading", "C_d at X", "shader", "shading.albedo", vals(s.albedo),
            f.texture.sampled ? "C_d · texture rgb" : "C_d, after the checker if any");
        const Brdf brdf = trace.settings.brdf;
        for (uint32_t i = 0; i < s.lightCount && s.lightBegin + i < trace.lightTerms.size(); ++i) {
            const LightTermRecord& l = trace.lightTerms[s.lightBegin + i];
            const std::string key = "shading.lights[" + std::to_string(i) + "].";
            // The scene's light, for its unit, cone and range (the record has what the shader computed).
            const Light* light = in.scene && i < in.scene->lights.size() ? &in.scene->lights[i] : nullptr;
            const bool directional = l.type == int(Light::Type::Directional);
            const std::string sec = "light " + std::to_string(i) + " (" + lightTypeName(Light::Type(l.type)) + ")";
            if (!directional) row(sec, "Y", "uniform", key + "position", vals(l.positionWorld), "light position");
            if (directional) {
                row(sec, "E", "uniform", key + "phi", vals(l.phi),
                    "E = colour · intensity" + (light ? " = colour · " + fmt(light->intensity, 4) + " lux" : std::string()) +
                        ": the irradiance of a directional light");
            } else if (light && light->unit == Light::Unit::Candela) {
                row(sec, "φ", "uniform", key + "phi", vals(l.phi),
                    "φ = 4π · I · colour, I = " + fmt(light->intensity, 4) + " cd (KHR_lights_punctual), so β = I/d²");
            } else {
                row(sec, "φ", "uniform", key + "phi", vals(l.phi), "φ = colour · intensity");
            }
            if (!directional) row(sec, "|Y − X|", "shader", key + "distance", {l.distance});
            if (l.type == int(Light::Type::Spot)) {
                std::string cone = "clamp(cos θ · scale + offset, 0, 1)², cos θ = axis · (−l)";
                if (light)
                    cone += " = " + fmt(glm::dot(light->directionWorld, -l.l), 4) + "; full inside " +
                            fmt(light->innerConeAngle * 180.0f / 3.14159265f, 3) + "°, 0 beyond " +
                            fmt(light->outerConeAngle * 180.0f / 3.14159265f, 3) + "°";
                row(sec, "spot factor", "shader", key + "spot_factor", {l.spotFactor}, cone);
            }
            if (light && light->range > 0.0f && !directional)
                row(sec, "range window", "shader", key + "range_window", {l.rangeWindow},
                    "clamp(1 − (d/range)⁴, 0, 1) = clamp(1 − (" + fmt(l.distance, 4) + " / " + fmt(light->range, 4) +
                        ")⁴, 0, 1)");
            if (directional) {
                row(sec, "β", "shader", key + "beta", vals(l.beta), "β = E: no distance falloff from infinitely far");
                row(sec, "l", "shader", key + "l", vals(l.l), "−direction: towards the light");
            } else {
                std::string factors = l.type == int(Light::Type::Spot) ? " · " + fmt(l.spotFactor, 4) : std::string();
                if (l.rangeWindow != 1.0f) factors += " · " + fmt(l.rangeWindow, 4);
                row(sec, "β", "shader", key + "beta", vals(l.beta),
                    std::string("β = φ / (4π |Y − X|²)") + (factors.empty() ? "" : " · spot · window") + " = " +
                        formatValues(vals(l.phi), 3) + " / (4π · " + fmt(l.distance, 4) + "²)" + factors);
                row(sec, "l", "shader", key + "l", vals(l.l), "normalize(Y − X)");
            }
            row(sec, "h", "shader", key + "h", vals(l.h), "normalize(l + v)");
            // The BRDF is zero where the light is behind the surface (n·l ≤ 0) or the
            // eye is (n·v ≤ 0; the record does not keep n·v, but then both terms are 0
            // while n·l > 0): the lines below use the value the shader used, 0.
            const bool lightBehind = !(l.nDotL > 0.0f);
            const bool unlit = lightBehind || (l.diffuse == glm::vec3(0.0f) && l.specular == glm::vec3(0.0f) &&
                                               l.beta != glm::vec3(0.0f) && s.albedo != glm::vec3(0.0f));
            row(sec, "n·l", "shader", key + "n_dot_l", {l.nDotL},
                lightBehind ? "≤ 0: the light is behind the surface, so the BRDF is 0 and both terms below are 0"
                : unlit     ? "> 0, but the eye is behind the surface (n·v ≤ 0): both terms below are 0"
                            : "> 0: the light reaches the front of the surface");
            row(sec, "specular cosine", "shader", key + "specular_cosine", {l.specularCosine},
                std::string("lobe ") + specularForm(brdf));
            if (unlit) {
                row(sec, "diffuse", "shader", key + "diffuse", vals(l.diffuse), "0: not lit (see n·l)");
                row(sec, "specular", "shader", key + "specular", vals(l.specular), "0: not lit (see n·l)");
            } else {
                row(sec, "diffuse", "shader", key + "diffuse", vals(l.diffuse),
                    "β · C_d ρ/π · (n·l) = " + formatValues(vals(l.beta), 4) + " · " + formatValues(vals(s.albedo), 3) +
                        " · " + fmt(double(in.scene && prim.mesh < in.scene->meshes.size()
                                               ? in.scene->meshes[prim.mesh].material.rho : 0.0f), 3) +
                        "/π · " + fmt(l.nDotL, 4));
                // Every factor with its number (issue 13: the line had only the cosine): β, C_s,
                // the clamped cosine raised to k (α, or 4α for Blinn-Phong: core's specularExponent), n·l.
                const Material* mat = in.scene && prim.mesh < in.scene->meshes.size() ? &in.scene->meshes[prim.mesh].material
                                                                                      : nullptr;
                std::string numbers = brdf == Brdf::Lambert
                                          ? "0"
                                          : fmt(l.specularCosine, 4) + "^" +
                                                (mat ? shortNumber(shading::specularExponent(brdf, mat->alpha)) : std::string("k"));
                row(sec, "specular", "shader", key + "specular", vals(l.specular),
                    "β · C_s · " + std::string(specularForm(brdf)) + " · (n·l) = " + formatValues(vals(l.beta), 4) + " · " +
                        (mat ? formatValues(vals(mat->Cs), 3) : std::string("C_s")) + " · " + numbers + " · " +
                        fmt(l.nDotL, 4));
            }
        }
        // L_o with every term's numbers, in the order the shader adds them.
        std::string sum = "L_o = A + Σ_lights (diffuse + specular) = " + formatValues(vals(s.ambient), 4);
        for (uint32_t i = 0; i < s.lightCount && s.lightBegin + i < trace.lightTerms.size(); ++i) {
            const LightTermRecord& l = trace.lightTerms[s.lightBegin + i];
            sum += " + " + formatValues(vals(l.diffuse), 4) + " + " + formatValues(vals(l.specular), 4);
        }
        const bool emits = s.emissive != glm::vec3(0.0f);
        if (emits) {
            sum += " + emissive " + formatValues(vals(s.emissive), 4);
            row("result", "emissive", "uniform", "shading.emissive", vals(s.emissive),
                "the material's emission (emissiveFactor · emissive_strength), added to L_o");
        }
        row("result", "exposure", "uniform", "shading.exposure", {s.exposure},
            "settings.exposure: the colour's last step, fragColor.rgb = exposure · L_o");
        sum = "exposure · (" + sum + ") = " + fmt(s.exposure, 4) + " · L_o, before unorm8";
        row("result", "L_o", "result", "shading.color", vals(s.color), sum);
        // Stage 7: alpha, blending, then the encoding as the colour's last step.
        const OutputRecord& o = f.output;
        static const char* const kAlphaModes[3] = {"OPAQUE (written as 1)", "MASK", "BLEND"};
        row("output", "alpha", "shader", "output.alpha", {o.alpha},
            std::string("baseColorFactor.a · vertex a · texture a; ") + kAlphaModes[o.alphaMode % 3] +
                (o.alphaMode == 1 ? (o.discarded ? ": < alphaCutoff " : ": ≥ alphaCutoff ") + fmt(o.alphaCutoff, 3) +
                                        (o.discarded ? ", discarded" : ", kept")
                                  : ""));
        if (o.blended) {
            row("output", "dst (stored)", "result", "output.dst", {double(o.dst[0]), double(o.dst[1]), double(o.dst[2]), double(o.dst[3])},
                o.srgb ? "sRGB-decoded before blending (§17.3.6.1)" : "the colour buffer before this fragment");
            row("output", "blended", "result", "output.result", {o.result.r, o.result.g, o.result.b, o.result.a},
                "src · α + dst · (1 − α)" + std::string(o.srgb ? " in float, linear" : " in unorm8, as llvmpipe"));
        }
        row("result", "colour (unorm8)", "result", "rgba8",
            {double(f.rgba8[0]), double(f.rgba8[1]), double(f.rgba8[2]), double(f.rgba8[3])},
            o.srgb ? "rgb sRGB-encoded (GL_FRAMEBUFFER_SRGB, llvmpipe's curve), alpha round(clamp(a) · 255)"
                   : "round(clamp(L_o) · 255)");
        if (k < glFragments.size()) {
            const FragmentRecord& g = *glFragments[k];
            row("result", "GL: L_o", "gl", "gl.shading.color", vals(g.shading.color), "the real GLSL, same pixel");
            row("result", "GL − model: L_o", "gl", "",
                vals(g.shading.color - s.color), "difference");
            row("result", "GL: colour (unorm8)", "gl", "gl.rgba8",
                {double(g.rgba8[0]), double(g.rgba8[1]), double(g.rgba8[2]), double(g.rgba8[3])});
        } else if (view.haveGl) {
            row("result", "GL", "gl", "", {});
            out.rows.back().text = "GL recorded no fragment " + std::to_string(k) + " at this pixel";
        }
        view.fragments.push_back(std::move(out));
    }
    for (const std::string& n : trace.notes) view.notes.push_back("model: " + n);
    return view;
}

nlohmann::json inspectorViewJson(const InspectorView& view, int imageX, int imageY) {
    nlohmann::json j;
    j["pixel"] = {imageX, imageY};
    j["window_pixel"] = {view.windowX, view.windowY};
    j["model_color"] = view.modelColor;
    if (view.haveGl) j["gl_color"] = view.glColor;
    nlohmann::json fragments = nlohmann::json::array();
    for (const InspectorFragment& f : view.fragments) {
        nlohmann::json fj{{"order", f.order}, {"trace_index", f.traceIndex}, {"primitive", f.primitive},
                          {"mesh", f.mesh}, {"triangle", f.triangle}, {"depth_test", f.depthTest}};
        nlohmann::json rows = nlohmann::json::array();
        for (const InspectorRow& r : f.rows) {
            nlohmann::json rj{{"section", r.section}, {"label", r.label}, {"role", r.role}, {"values", r.values}};
            if (!r.key.empty()) rj["key"] = r.key;
            if (!r.text.empty()) rj["text"] = r.text;
            if (r.marked) rj["marked"] = true;
            rows.push_back(rj);
        }
        fj["rows"] = rows;
        fragments.push_back(fj);
    }
    j["fragments"] = fragments;
    j["notes"] = view.notes;
    return j;
}

}  // namespace pl::gui
