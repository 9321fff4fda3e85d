#include "cli_options.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "model/model_engine.h"  // kMaxFrameSide
#include "model/stage4_raster.h"  // kMinSubpixelBits, kMaxSubpixelBits

namespace pl::cli {

Expected<std::pair<int, int>> parsePair(const std::string& text, char separator, const std::string& option) {
    size_t cut = text.find(separator);
    auto bad = [&]() {
        return Error{option, "'" + text + "' is not of the form A" + std::string(1, separator) + "B",
                     std::string("give two whole numbers, e.g. ") + (separator == 'x' ? "640x480" : "320,240")};
    };
    if (cut == std::string::npos || cut == 0 || cut + 1 >= text.size()) return bad();
    char* end = nullptr;
    std::string a = text.substr(0, cut), b = text.substr(cut + 1);
    long x = std::strtol(a.c_str(), &end, 10);
    if (*end != '\0') return bad();
    long y = std::strtol(b.c_str(), &end, 10);
    if (*end != '\0') return bad();
    if (x < -1000000 || x > 1000000 || y < -1000000 || y > 1000000) return bad();
    return std::make_pair(int(x), int(y));
}

Expected<int> parseWholeNumber(const std::string& text, const std::string& option, long long min, long long max) {
    const std::string range = std::to_string(min) + ".." + std::to_string(max);
    char* end = nullptr;
    errno = 0;
    long long n = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || end == text.c_str() || *end != '\0')
        return Error{option, "'" + text + "' is not a whole number", "use " + range};
    // strtoll saturates (ERANGE) past ±9.2e18; anything past the range is refused
    // here, before it is narrowed to int.
    if (errno == ERANGE || n < min || n > max) return Error{option, "'" + text + "' is out of range", "use " + range};
    return int(n);
}

Expected<double> parseFiniteNumber(const std::string& text, const std::string& option, double min, double max) {
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    std::string range = std::to_string(min) + " to " + std::to_string(max);
    if (text.empty() || end == text.c_str() || *end != '\0' || !std::isfinite(v))
        return Error{option, "'" + text + "' is not a finite number", "use " + range};
    if (v < min || v > max) return Error{option, "'" + text + "' is out of range", "use " + range};
    return v;
}

bool isMethodFlag(const std::string& a) {
    return a == "--size" || a == "--interpolation" || a == "--qualifier" || a == "--brdf" || a == "--shading" ||
           a == "--cull" || a == "--provoking" || a == "--threads" || a == "--method" || a == "--span" ||
           a == "--precision" || a == "--subpixel-bits" || a == "--exposure" ||
           a == "--srgb";
}

Status applyMethodFlags(RenderSettings& settings, const std::vector<std::pair<std::string, std::string>>& flags) {
    for (const auto& [a, s] : flags) {
        if (a == "--size") {
            auto p = parsePair(s, 'x', "--size");
            if (!p) return p.error();
            settings.width = p->first;
            settings.height = p->second;
        } else if (a == "--interpolation") {
            auto q = parseQualifier(s);
            if (!q) return Error{"--interpolation", "unknown qualifier '" + s + "'", "use smooth, noperspective or flat"};
            settings.setAllQualifiers(*q);
        } else if (a == "--qualifier") {
            // NAME=QUALIFIER for one varying.
            size_t eq = s.find('=');
            std::string name = s.substr(0, eq), qual = eq == std::string::npos ? "" : s.substr(eq + 1);
            auto q = parseQualifier(qual);
            int found = -1;
            for (int vi = 0; vi < kVaryingCount; ++vi)
                if (name == varyingName(Varying(vi))) found = vi;
            if (found < 0 || !q)
                return Error{"--qualifier", "'" + s + "' is not VARYING=QUALIFIER",
                             "varyings: posWorld, normalWorld, color, uv, shadedColor; qualifiers: smooth, noperspective, flat"};
            settings.qualifiers[found] = *q;
        } else if (a == "--brdf") {
            auto b = parseBrdf(s);
            if (!b) return Error{"--brdf", "unknown BRDF '" + s + "'", "use lambert, phong, blinn-phong or blinn-phong-notes"};
            settings.brdf = *b;
        } else if (a == "--shading") {
            auto r = parseShadingRate(s);
            if (!r) return Error{"--shading", "unknown shading rate '" + s + "'", "use per-fragment or per-vertex"};
            settings.shadingRate = *r;
        } else if (a == "--cull") {
            auto c = parseCullMode(s);
            if (!c) return Error{"--cull", "unknown cull mode '" + s + "'", "use none, back or front"};
            settings.cull = *c;
        } else if (a == "--provoking") {
            if (s == "last") settings.provoking = ProvokingVertex::Last;
            else if (s == "first") settings.provoking = ProvokingVertex::First;
            else return Error{"--provoking", "unknown provoking vertex '" + s + "'", "use first or last"};
        } else if (a == "--method") {
            // Model only: how smooth varyings are carried (the speed/accuracy study).
            if (s == "perspective") settings.interpolation = InterpolationMethod::PerspectiveCorrect;
            else if (s == "affine") settings.interpolation = InterpolationMethod::Affine;
            else if (s == "span") settings.interpolation = InterpolationMethod::SpanSubdivided;
            else return Error{"--method", "unknown method '" + s + "'", "use perspective, affine or span (with --span N)"};
        } else if (a == "--span") {
            // Ranges as validateSettings (model_engine.cpp) checks them.
            auto n = parseWholeNumber(s, a, 1, 4096);
            if (!n) return n.error();
            settings.spanLength = *n;
        } else if (a == "--subpixel-bits") {
            auto n = parseWholeNumber(s, a, kMinSubpixelBits, kMaxSubpixelBits);
            if (!n) return n.error();
            settings.subpixelBits = *n;
        } else if (a == "--precision") {
            if (s == "double") settings.precision = Precision::Double;
            else if (s == "float") settings.precision = Precision::Float;
            else return Error{"--precision", "unknown precision '" + s + "'", "use double or float"};
        } else if (a == "--exposure") {
            // The colour's last step in the fragment shader (RenderSettings::exposure).
            auto e = parseFiniteNumber(s, a, kMinExposure, kMaxExposure);
            if (!e) return e.error();
            settings.exposure = float(*e);
        } else if (a == "--srgb") {
            // Stage 7's sRGB output encoding (on by default for .gltf/.glb files).
            if (s == "on") settings.srgbOutput = true;
            else if (s == "off") settings.srgbOutput = false;
            else return Error{"--srgb", "'" + s + "' is not on or off", "use --srgb on or --srgb off"};
        } else if (a == "--threads") {
            auto n = parseWholeNumber(s, a, 0, 256);  // 0: all cores
            if (!n) return n.error();
            settings.threads = *n;
        }
    }
    return Status::success();
}

Expected<Options> parseOptions(const std::vector<std::string>& args) {
    Options o;
    size_t i = 0;
    if (i < args.size() && args[i].rfind("-", 0) != 0) o.command = args[i++];
    auto value = [&](const std::string& name) -> Expected<std::string> {
        if (i + 1 >= args.size()) return Error{name, "needs a value", "see pipelens " + o.command + " --help"};
        return args[++i];
    };
    for (; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") { o.help = true; continue; }
        if (a == "--json") { o.json = true; continue; }
        if (a == "--shader-record") { o.shaderRecord = true; continue; }
        if (a == "--perf") { o.perf = true; continue; }
        if (a == "--scaling") { o.scaling = true; continue; }
        if (a == "--sweeps") { o.sweeps = true; continue; }
        if (a.rfind("--", 0) != 0) { o.positional.push_back(a); continue; }
        auto v = value(a);
        if (!v) return v.error();
        const std::string& s = *v;
        if (isMethodFlag(a)) {
            o.methodFlags.emplace_back(a, s);
        } else if (a == "--engine") {
            o.engineGiven = true;
            if (s == "model") o.engine = EngineChoice::Model;
            else if (s == "gl") o.engine = EngineChoice::Gl;
            else if (s == "both") o.engine = EngineChoice::Both;
            else return Error{"--engine", "unknown engine '" + s + "'", "use model, gl or both"};
        } else if (a == "--pixel") {
            auto p = parsePair(s, ',', "--pixel");
            if (!p) return p.error();
            o.pixel = *p;
        } else if (a == "--out") {
            o.out = s;
        } else if (a == "--vertex") {
            o.vertexShader = s;
        } else if (a == "--fragment") {
            o.fragmentShader = s;
        } else if (a == "--csv") {
            o.csv = s;
        } else if (a == "--chart") {
            o.chart = s;
        } else if (a == "--budget") {
            auto b = parseFiniteNumber(s, a, 0.0, 1e9);
            if (!b || !(*b > 0.0)) return Error{"--budget", "'" + s + "' is not a positive error budget", "e.g. --budget 0.5"};
            o.budget = *b;
        } else if (a == "--runs") {
            auto n = parseWholeNumber(s, a, 1, 1000);
            if (!n) return n.error();
            o.runs = *n;
        } else {
            return Error{a, "unknown option", "see pipelens " + (o.command.empty() ? std::string("--help") : o.command + " --help")};
        }
    }
    if (Status st = applyMethodFlags(o.settings, o.methodFlags); !st) return *st.error;
    return o;
}

}  // namespace pl::cli
