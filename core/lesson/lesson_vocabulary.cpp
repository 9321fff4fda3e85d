// The words a lesson file and a lesson text may use: the quantities a task's
// check measures, the tests it applies, and the equations the text may quote —
// each equation written once here, as the code (core/model/shading.cpp,
// shaders/shading.glsl, the model stages) evaluates it.
#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include "lesson/lesson_check.h"

namespace pl {

using nlohmann::json;

namespace {

struct FieldInfo {
    const char* name;
    int components;
};
const FieldInfo kLightFields[] = {{"beta", 3}, {"phi", 3}, {"l", 3}, {"h", 3}, {"r", 3}, {"diffuse", 3},
                                  {"specular", 3}, {"position", 3}, {"distance", 1}, {"nDotL", 1},
                                  {"specularCosine", 1}, {"spotFactor", 1}, {"rangeWindow", 1}};
const FieldInfo kFragmentFields[] = {{"color", 4}, {"albedo", 3}, {"normal", 3}, {"view", 3}, {"position", 3},
                                     {"ambient", 3}, {"rgba8", 4}, {"depth24", 1}, {"fragCoord", 4},
                                     {"baryScreen", 3}, {"baryPerspective", 3}, {"emissive", 3}, {"exposure", 1}};
// fragment.texture.<field>: the picked fragment's TextureRecord (trace.h), the
// story of texture(baseColorTexture, uv) — GL 4.6 §8.14.
const FieldInfo kTextureFields[] = {{"sampled", 1}, {"uv", 2}, {"dUvDx", 2}, {"dUvDy", 2}, {"rho", 1},
                                    {"rhoSquared", 1}, {"lambda", 1}, {"magnified", 1}, {"level", 1},
                                    {"level1", 1}, {"levelWeight", 1}, {"texels", 1}, {"helpers", 1},
                                    {"result", 4}};
const char* const kPixelFields[] = {"fragments", "covered"};
const char* const kFrameFields[] = {"covered", "trianglesSubmitted", "trianglesRasterized", "clippedAway",
                                    "zeroArea", "culled", "fragmentsShaded", "fragmentsPassedDepth", "meanLuminance", "overdraw"};
const char* const kDifferenceFields[] = {"max", "mean", "pixels"};
const char* const kVaryings[] = {"posWorld", "normalWorld", "color", "uv", "shadedColor"};
const int kVaryingSizes[] = {3, 3, 4, 2, 3};

const char* kQuantityHint =
    "fragment.<field>[.x|.y|.z|.w] (fields include texture.uv|dUvDx|dUvDy|rho|lambda|level|level1|levelWeight|"
    "magnified|texels|helpers|result|sampled), pixel.fragments|covered, frame.covered|trianglesRasterized|culled|zeroArea|"
    "clippedAway|fragmentsShaded|overdraw|meanLuminance, frame.min|max|mean|range:<fragment field>, "
    "difference.max|mean|pixels, light[i].covered, study.segments (lessons/README.md)";

// "light[3]." → 3 and the rest; −1 when the text does not start so.
int lightIndex(const std::string& s, std::string& rest) {
    if (s.rfind("light[", 0) != 0) return -1;
    size_t close = s.find(']');
    if (close == std::string::npos || close == 6 || close + 1 >= s.size() || s[close + 1] != '.') return -1;
    std::string digits = s.substr(6, close - 6);
    if (digits.size() != 1 || !std::isdigit(static_cast<unsigned char>(digits[0]))) return -1;
    rest = s.substr(close + 2);
    return digits[0] - '0';
}

int componentIndex(const std::string& c) {
    if (c == "x" || c == "r") return 0;
    if (c == "y" || c == "g") return 1;
    if (c == "z" || c == "b") return 2;
    if (c == "w" || c == "a") return 3;
    return -1;
}

// A fragment field ("light[0].beta.x", "varying.uv", "color.r") into spec.
bool parseFragmentField(const std::string& text, QuantitySpec& spec) {
    std::string s = text;
    // A trailing .x/.y/.z/.w (or .r/.g/.b/.a) picks one component.
    size_t dot = s.rfind('.');
    if (dot != std::string::npos && componentIndex(s.substr(dot + 1)) >= 0) {
        std::string head = s.substr(0, dot);
        QuantitySpec probe;
        if (parseFragmentField(head, probe) && probe.components > 1) {
            spec = probe;
            spec.component = componentIndex(s.substr(dot + 1));
            return spec.component < spec.components;
        }
    }
    std::string rest;
    int light = lightIndex(s, rest);
    if (light >= 0) {
        for (const FieldInfo& f : kLightFields)
            if (rest == f.name) {
                spec.light = light;
                spec.field = std::string("light.") + f.name;
                spec.components = f.components;
                return true;
            }
        return false;
    }
    if (s.rfind("texture.", 0) == 0) {
        for (const FieldInfo& f : kTextureFields)
            if (s.substr(8) == f.name) {
                spec.field = s;
                spec.components = f.components;
                return true;
            }
        return false;
    }
    if (s.rfind("varying.", 0) == 0) {
        for (int i = 0; i < 5; ++i)
            if (s.substr(8) == kVaryings[i]) {
                spec.field = s;
                spec.components = kVaryingSizes[i];
                return true;
            }
        return false;
    }
    for (const FieldInfo& f : kFragmentFields)
        if (s == f.name) {
            spec.field = f.name;
            spec.components = f.components;
            return true;
        }
    return false;
}

template <size_t N>
bool among(const std::string& s, const char* const (&names)[N]) {
    return std::find_if(std::begin(names), std::end(names), [&](const char* n) { return s == n; }) != std::end(names);
}

std::string trim(const std::string& s) {
    size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    size_t b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

}  // namespace

Expected<QuantitySpec> parseQuantity(const std::string& q) {
    QuantitySpec spec;
    auto bad = [&]() { return Error{q, "unknown quantity", kQuantityHint}; };
    std::string rest;
    if (q.rfind("fragment.", 0) == 0) {
        spec.scope = QuantitySpec::Scope::Fragment;
        if (!parseFragmentField(q.substr(9), spec)) return bad();
        return spec;
    }
    if (q.rfind("pixel.", 0) == 0) {
        spec.scope = QuantitySpec::Scope::Pixel;
        spec.field = q.substr(6);
        if (!among(spec.field, kPixelFields)) return bad();
        return spec;
    }
    if (q.rfind("difference.", 0) == 0) {
        spec.scope = QuantitySpec::Scope::Difference;
        spec.field = q.substr(11);
        if (!among(spec.field, kDifferenceFields)) return bad();
        return spec;
    }
    if (q.rfind("frame.", 0) == 0) {
        const std::string f = q.substr(6);
        // frame.<stat>:<fragment field> (min, max, mean, range of a fragment
        // quantity over the frame) would need every visible fragment's full
        // record; a frame trace keeps 20-byte summaries (colour, depth) and the
        // picked pixel's records only, so it is refused by name.
        if (f.find(':') != std::string::npos)
            return Error{q, "frame statistics of fragment fields are not available",
                         "measure at a pixel: fragment.<field> with \"pixel\": [x, y]; frame.meanLuminance for the "
                         "frame's colour"};
        spec.scope = QuantitySpec::Scope::Frame;
        spec.field = f;
        if (!among(f, kFrameFields)) return bad();
        return spec;
    }
    if (q == "study.segments") {
        spec.scope = QuantitySpec::Scope::Study;
        spec.field = "segments";
        return spec;
    }
    int light = lightIndex(q, rest);
    if (light >= 0 && rest == "covered") {
        spec.scope = QuantitySpec::Scope::LightCovered;
        spec.light = light;
        spec.field = "covered";
        return spec;
    }
    return bad();
}

Status validateCheck(const json& check, const std::string& where) {
    auto err = [&](const std::string& field, const std::string& what, const std::string& hint = "") {
        return Status(Error{where + (field.empty() ? "" : "." + field), what, hint});
    };
    if (!check.is_object()) return err("", "must be an object {quantity, test, …}", "see lessons/README.md");
    if (check.contains("reference")) {
        // The learner's shader against the lesson's reference pair (lessons/README.md, "Shader checks").
        for (auto it = check.begin(); it != check.end(); ++it)
            if (it.key() != "reference" && it.key() != "test" && it.key() != "tolerance")
                return err(it.key(), "a reference check takes no such field", "known fields: reference, test, tolerance");
        const json& r = check["reference"];
        if (!r.is_object()) return err("reference", "must be {\"vertex\": FILE, \"fragment\": FILE}");
        for (auto it = r.begin(); it != r.end(); ++it)
            if (it.key() != "vertex" && it.key() != "fragment") return err("reference." + it.key(), "unknown field", "vertex, fragment");
        for (const char* key : {"vertex", "fragment"}) {
            if (!r.contains(key) || !r[key].is_string()) return err(std::string("reference.") + key, "missing or not a string");
            const std::string name = r[key];
            if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
                return err(std::string("reference.") + key, "must be a file name in the lesson's folder");
        }
        if (!check.contains("test") || check["test"] != "match")
            return err("test", "a reference check's test is \"match\"");
        if (check.contains("tolerance") &&
            (!check["tolerance"].is_number_integer() || check["tolerance"].get<int>() < 0 || check["tolerance"].get<int>() > 255))
            return err("tolerance", "must be a whole number of 1/255 steps, 0…255");
        return {};
    }
    static const std::vector<std::string> keys = {"quantity", "test", "value", "tolerance", "against", "pixel", "budget"};
    for (auto it = check.begin(); it != check.end(); ++it)
        if (std::find(keys.begin(), keys.end(), it.key()) == keys.end())
            return err(it.key(), "unknown field", "known fields: quantity, test, value, tolerance, against, pixel, budget");
    if (!check.contains("quantity") || !check["quantity"].is_string())
        return err("quantity", "missing or not a string", std::string(kQuantityHint) + "; or a shader check: {\"reference\": {vertex, fragment}, \"test\": \"match\"}");
    auto spec = parseQuantity(check["quantity"].get<std::string>());
    if (!spec) return err("quantity", "'" + check["quantity"].get<std::string>() + "' is not a quantity", kQuantityHint);
    static const std::vector<std::string> tests = {"ratio", "equal", "greater", "less", "at-least", "at-most", "near"};
    if (!check.contains("test") || !check["test"].is_string() ||
        std::find(tests.begin(), tests.end(), check["test"].get<std::string>()) == tests.end())
        return err("test", "must be one of ratio, equal, greater, less, at-least, at-most, near");
    const std::string test = check["test"];
    bool needsValue = test == "ratio" || test == "at-least" || test == "at-most" || test == "near";
    if (needsValue && (!check.contains("value") || !check["value"].is_number()))
        return err("value", "a '" + test + "' test needs a number value");
    if (!needsValue && check.contains("value")) return err("value", "a '" + test + "' test compares with the lesson as loaded; it takes no value");
    if (check.contains("tolerance") && (!check["tolerance"].is_number() || check["tolerance"].get<double>() < 0.0))
        return err("tolerance", "must be a number ≥ 0");
    bool difference = spec->scope == QuantitySpec::Scope::Difference;
    if (difference && (!check.contains("against") || !check["against"].is_object() || check["against"].empty()))
        return err("against", "a difference.* quantity needs against: {path: value, …}, the second picture");
    if (!difference && check.contains("against")) return err("against", "only difference.* quantities use against");
    bool study = spec->scope == QuantitySpec::Scope::Study;
    if (study && (!check.contains("budget") || !check["budget"].is_number() || !(check["budget"].get<double>() > 0.0)))
        return err("budget", "a study.* quantity needs a budget: the largest colour error allowed, in 1/255 steps (> 0)");
    if (!study && check.contains("budget")) return err("budget", "only study.* quantities use a budget");
    if (check.contains("pixel")) {
        const json& p = check["pixel"];
        if (!p.is_array() || p.size() != 2 || !p[0].is_number_integer() || !p[1].is_number_integer() ||
            p[0].get<int>() < 0 || p[1].get<int>() < 0)
            return err("pixel", "must be [x, y], whole numbers ≥ 0 (image coordinates)");
    }
    return {};
}

const std::vector<EquationInfo>& equations() {
    static const std::vector<EquationInfo> list = {
        // Vertex stage (stage1_vertex.cpp, lit.vert).
        {"clip", "p_clip = clipFromView · viewFromWorld · worldFromObject · p_object", true, "stage1_vertex.cpp, lit.vert"},
        {"normal", "n_world = (worldFromObject₃ₓ₃)⁻ᵀ · n_object", true, "uniforms.cpp normalWorldFromObject, lit.vert"},
        {"projection-w", "w_clip = −z_view", true, "Camera::clipFromView (perspectiveRH_NO)"},
        // Clipping, the divide and the viewport (stage2_clip.cpp, stage3_viewport.cpp; GL 4.6 §13.7, §13.8).
        {"clip-volume", "−w_c ≤ x_c, y_c, z_c ≤ w_c", true, "stage2_clip.cpp"},
        {"ndc", "(x_d, y_d, z_d) = (x_c, y_c, z_c) / w_c", true, "stage3_viewport.cpp"},
        {"viewport", "x_w = (W/2) x_d + W/2,   y_w = (H/2) y_d + H/2,   z_w = ((f − n)/2) z_d + (n + f)/2", true,
         "stage3_viewport.cpp"},
        // Rasterization (stage4_raster.cpp; §14.6.1).
        {"snap", "X = round_half_even((x_w − 0.5) · 256)", true, "stage4_raster.cpp (8 subpixel bits)"},
        {"edge", "E_ab(p) = (b_x − a_x)(p_y − a_y) − (b_y − a_y)(p_x − a_x)", true, "stage4_raster.cpp"},
        {"area", "a = ½ Σ (x_i y_{i+1} − x_{i+1} y_i)", true, "stage4_raster.cpp (eq. 14.8)"},
        {"fill-rule", "covered ⇔ every E > 0, or E = 0 on a left or bottom edge", true, "stage4_raster.cpp"},
        // Interpolation (stage5_interpolate.cpp; eq. 14.9, 14.10, §13.6).
        {"smooth", "f = (a f_a/w_a + b f_b/w_b + c f_c/w_c) / (a/w_a + b/w_b + c/w_c)", true,
         "stage5_interpolate.cpp (eq. 14.9)"},
        {"noperspective", "f = a f_a + b f_b + c f_c", true, "stage5_interpolate.cpp (eq. 14.10)"},
        {"flat", "f = f_provoking   (the last vertex unless glProvokingVertex(GL_FIRST_VERTEX_CONVENTION))", true,
         "stage5_interpolate.cpp (§13.6)"},
        {"fragcoord", "gl_FragCoord = (x_w, y_w, z_w, 1/w_c)", true, "stage5_interpolate.cpp (§15.2.2)"},
        // The shading equation (shading.cpp, shading.glsl).
        {"shading", "L_o(X, v) = A + Σ_Y β(Y, X) · (l·n) · f(v, l)", true, "shading.cpp shadePoint"},
        {"beta", "β(Y, X) = φ / (4π |Y − X|²),   φ = lightColor · lightIntensity", true, "shading.cpp beta"},
        {"spot", "β = φ/(4π |Y − X|²) · clamp(cos θ · scale + offset, 0, 1)²,   cos θ = axis · (−l)", true,
         "shading.cpp spotFactor (KHR_lights_punctual)"},
        {"range", "β · clamp(1 − (|Y − X| / range)⁴, 0, 1)", true, "shading.cpp rangeWindow (KHR_lights_punctual)"},
        {"directional", "β = E,   l = −direction   (no falloff)", true, "shading.cpp shadePoint (KHR_lights_punctual)"},
        {"candela", "φ = 4π · I · colour,   so β = I/d²", true, "uniforms.cpp makeFrameUniforms"},
        {"exposure", "fragColor.rgb = exposure · (L_o + emissive)", true, "stage6_fragment.cpp fragmentMain, lit.frag"},
        {"lambert", "f_d = C_d · ρ/π", true, "shading.cpp lambertBrdf, albedoAt"},
        {"cut", "f = 0 where l·n ≤ 0 or v·n ≤ 0", true, "shading.cpp shadePoint"},
        {"phong", "f_s = C_s (r·v)^α,   r = reflect(−l, n) = 2(n·l) n − l", true, "shading.cpp specularCosine (Phong)"},
        {"blinn-phong", "f_s = C_s (n·h)^(4α),   h = normalize(l + v)", true, "shading.cpp specularCosine (BlinnPhong)"},
        {"blinn-phong-notes", "f_s = C_s (h·v)^(4α)", true, "shading.cpp specularCosine (BlinnPhongNotes)"},
        {"complete", "L_o = A + Σ_Y β (l·n) (C_d ρ/π + C_s cos^k)", true, "shading.cpp shadePoint"},
        {"complete-notes", "L_o = A + Σ_Y β (C_d (l·n) ρ/π + C_s (h·v)^(4α))", false,
         "the course notes' literal form: the code multiplies the specular lobe by l·n too"},
        {"gouraud", "L_o at each vertex (lit.vert), then f = smooth interpolation of L_o", true,
         "stage1_vertex.cpp + stage6_fragment.cpp (per-vertex), lit.vert GOURAUD"},
        // Texture sampling (core/texture/sampler.cpp, stage6_texture.cpp; GL 4.6 §8.14.1–8.14.3),
        // with llvmpipe's choices (docs/textures.md).
        {"texel-coords", "u = w_t · s,   v = h_t · t", true, "sampler.cpp textureLod (§8.14.1: s, t scaled by the level-0 size)"},
        {"quad-derivative", "∂u/∂x ≈ u(x₀+1, y₀) − u(x₀, y₀),   ∂u/∂y ≈ u(x₀, y₀+1) − u(x₀, y₀)", true,
         "stage6_texture.cpp (one 2×2 quad, x₀ and y₀ even: one λ for its four pixels, as llvmpipe)"},
        {"rho", "ρ = max(√((∂u/∂x)² + (∂v/∂x)²), √((∂u/∂y)² + (∂v/∂y)²))", true,
         "sampler.cpp textureLod (§8.14.1, the exact lengths; as ρ²)"},
        {"lambda", "λ = log2 ρ", true,
         "sampler.cpp textureLod (§8.14.1 λ_base, no bias; log2 as llvmpipe approximates it: lambda-llvmpipe)"},
        {"lambda-llvmpipe", "λ = ½ · fastlog2(ρ²),   fastlog2(x) = floor(log2 x) − 1 + x / 2^floor(log2 x)", true,
         "sampler.cpp fastLog2 (gallivm's lp_build_fast_log2: exact at powers of two, at most 0.086 below log2)"},
        {"magnify", "λ ≤ 0: the magnification filter;   λ > 0: the minification filter", true,
         "sampler.cpp textureLod (§8.14.2, c = 0)"},
        {"mip-nearest", "level = floor((e + 1)/2),   e = floor(log2 ρ²)", true,
         "sampler.cpp textureLod, *_MIPMAP_NEAREST (round(log2 ρ) as gallivm's lp_build_ilog2_sqrt; §8.14.3)"},
        {"mip-linear", "levels d = floor(λ) and d + 1, weighted 1 − f and f,   f = λ − floor(λ)", true,
         "sampler.cpp textureLod, *_MIPMAP_LINEAR (§8.14.3; clamped to the chain)"},
        // Output (stage7_output.cpp; §2.3.5.2).
        {"depth24", "d = round_half_even(z_w · (2²⁴ − 1))", true, "stage7_output.cpp"},
        {"unorm8", "c₈ = round_half_even(clamp(c, 0, 1) · 255)", true, "stage7_output.cpp"},
    };
    return list;
}

Expected<std::vector<TextTag>> textTags(const std::string& markdown, const std::string& file) {
    std::vector<TextTag> tags;
    std::istringstream in(markdown);
    std::string line;
    int number = 0;
    static const std::regex eqTag(R"(\[eq:([A-Za-z0-9-]*)\])");
    static const std::regex valueTag(R"(<!--\s*value\s+(\S+)\s*=\s*(-?[0-9.eE+-]+)\s*(±|\+-)\s*([0-9.eE+-]+)\s*-->)");
    while (std::getline(in, line)) {
        ++number;
        std::smatch m;
        if (std::regex_search(line, m, eqTag)) {
            TextTag t;
            t.line = number;
            t.kind = "eq";
            t.name = m[1].str();
            std::string before = m.prefix().str();
            // Inside an indented block or a list the equation follows the indentation.
            t.text = trim(before);
            if (!t.text.empty() && t.text.back() == '`') t.text = trim(t.text.substr(0, t.text.size() - 1));
            if (!t.text.empty() && t.text.front() == '`') t.text = trim(t.text.substr(1));
            tags.push_back(t);
        }
        if (line.find("<!--") != std::string::npos && line.find("value") != std::string::npos) {
            if (!std::regex_search(line, m, valueTag))
                return Error{file + ":" + std::to_string(number), "malformed value tag",
                             "write <!-- value QUANTITY = NUMBER ± TOLERANCE -->"};
            TextTag t;
            t.line = number;
            t.kind = "value";
            t.name = m[1].str();
            t.text = m[2].str();
            try {
                t.number = std::stod(m[2].str());
                t.tolerance = std::stod(m[4].str());
            } catch (...) {
                return Error{file + ":" + std::to_string(number), "value tag: not a number", m[0].str()};
            }
            if (auto spec = parseQuantity(t.name); !spec)
                return Error{file + ":" + std::to_string(number), "value tag: '" + t.name + "' is not a quantity", kQuantityHint};
            tags.push_back(t);
        }
    }
    return tags;
}

Status checkEquationTags(const std::string& markdown, const std::string& file) {
    auto tags = textTags(markdown, file);
    if (!tags) return tags.error();
    for (const TextTag& t : *tags) {
        if (t.kind != "eq") continue;
        const std::string where = file + ":" + std::to_string(t.line);
        auto it = std::find_if(equations().begin(), equations().end(),
                               [&](const EquationInfo& e) { return t.name == e.name; });
        if (it == equations().end()) {
            std::string names;
            for (const EquationInfo& e : equations()) names += (names.empty() ? "" : ", ") + std::string(e.name);
            return Error{where, "[eq:" + t.name + "] is not an equation the code knows", "known: " + names};
        }
        if (t.text != it->text)
            return Error{where, "[eq:" + t.name + "] reads '" + t.text + "'",
                         "the code evaluates '" + std::string(it->text) + "' (" + it->where + ")"};
    }
    return {};
}

}  // namespace pl
