// Loading a lesson: lesson.json read field by field, every value checked, every
// unknown field refused (a typo is an error, not a silent default), and each
// problem reported as "FILE: FIELD: reason". The scene is built from a built-in
// id, a procedural description or a glTF file beside the lesson, then the
// lesson's camera, lights and material are applied on top.
#include "lesson/lesson.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "data_paths.h"
#include "lesson/lesson_check.h"
#include "lesson/predict.h"
#include "lesson/lesson_texture_paths.h"
#include "scene/builtin_scenes.h"
#include "scene/gltf_loader.h"
#include "scene/procedural.h"
#include "util/file_fence.h"
#include "util/json_depth.h"
#include "util/safe_text.h"

namespace pl {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr float kPi = 3.14159265358979f;
// shaders/shading.glsl: MAX_LIGHTS (and core/uniforms.h kMaxLights).
constexpr int kMaxLights = 8;
constexpr int kMaxSegments = 1024;
constexpr int kMaxCells = 1024;
// The largest lesson.json and lesson.md read (the biggest lesson today is 4 KB).
constexpr size_t kMaxLessonFileBytes = size_t(1) << 20;  // 1 MiB

const std::vector<std::string> kPanels = {"scene",  "stepper",       "vertices",   "raster", "fragment",
                                          "interpolation", "parameters", "lesson", "chart"};
const std::vector<std::string> kStages = {"vertex",      "clip",     "viewport", "raster",
                                          "interpolate", "fragment", "output"};

// The error at one field of one file.
struct Where {
    std::string file;
    Error at(const std::string& field, const std::string& what, const std::string& hint = "") const {
        return Error{escapeForMessage(field.empty() ? file : file + ": " + field), escapeForMessage(what),
                     escapeForMessage(hint)};
    }
};

std::string joinNames(const std::vector<std::string>& names) {
    std::string out;
    for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
    return out;
}

std::string typeName(const json& j) {
    if (j.is_null()) return "null";
    if (j.is_boolean()) return "a boolean";
    if (j.is_number()) return "a number";
    if (j.is_string()) return "a string";
    if (j.is_array()) return "an array";
    return "an object";
}

// Refuse any key of `object` not in `allowed`.
Status onlyKeys(const json& object, const std::vector<std::string>& allowed, const Where& w,
                const std::string& field) {
    for (auto it = object.begin(); it != object.end(); ++it) {
        if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
            return w.at(field.empty() ? it.key() : field + "." + it.key(), "unknown field",
                        "known fields here: " + joinNames(allowed));
    }
    return {};
}

Expected<double> number(const json& j, const std::string& field, const Where& w, double min, double max,
                        const std::string& rangeText) {
    if (!j.is_number() || !std::isfinite(j.get<double>()))
        return w.at(field, "must be a number " + rangeText, "it is " + typeName(j));
    double x = j.get<double>();
    if (x < min || x > max) return w.at(field, "must be a number " + rangeText, "it is " + j.dump());
    return x;
}

Expected<int> integer(const json& j, const std::string& field, const Where& w, int min, int max) {
    std::string range = "from " + std::to_string(min) + " to " + std::to_string(max);
    if (!j.is_number_integer() && !(j.is_number() && std::floor(j.get<double>()) == j.get<double>()))
        return w.at(field, "must be a whole number " + range, "it is " + (j.is_number() ? j.dump() : typeName(j)));
    double x = j.get<double>();
    if (x < min || x > max) return w.at(field, "must be a whole number " + range, "it is " + j.dump());
    return int(x);
}

Expected<glm::vec3> vec3(const json& j, const std::string& field, const Where& w, double min = -1e6,
                         double max = 1e6, const std::string& what = "an array of three numbers") {
    if (!j.is_array() || j.size() != 3) return w.at(field, "must be " + what, "e.g. [0, 1, 0]; it is " + j.dump());
    glm::vec3 v;
    for (int k = 0; k < 3; ++k) {
        if (!j[k].is_number() || !std::isfinite(j[k].get<double>()) || j[k].get<double>() < min ||
            j[k].get<double>() > max)
            return w.at(field + "[" + std::to_string(k) + "]", "must be " + what, "it is " + j[k].dump());
        v[k] = j[k].get<float>();
    }
    return v;
}

Expected<glm::vec3> color(const json& j, const std::string& field, const Where& w) {
    return vec3(j, field, w, 0.0, 1e6, "three numbers ≥ 0 (r, g, b)");
}

Expected<std::string> text(const json& j, const std::string& field, const Where& w, bool nonEmpty = true) {
    if (!j.is_string()) return w.at(field, "must be a string", "it is " + typeName(j));
    if (nonEmpty && j.get<std::string>().empty()) return w.at(field, "must not be empty");
    return j.get<std::string>();
}

Expected<std::string> oneOf(const json& j, const std::string& field, const Where& w,
                            const std::vector<std::string>& choices) {
    auto s = text(j, field, w);
    if (!s) return s.error();
    if (std::find(choices.begin(), choices.end(), *s) == choices.end())
        return w.at(field, "'" + *s + "' is not one of " + joinNames(choices));
    return *s;
}

std::vector<std::string> varyingNames() {
    std::vector<std::string> out;
    for (int i = 0; i < kVaryingCount; ++i) out.push_back(varyingName(Varying(i)));
    return out;
}

const std::vector<std::string> kQualifierChoices = {"smooth", "noperspective", "flat"};
const std::vector<std::string> kBrdfChoices = {"lambert", "phong", "blinn-phong", "blinn-phong-notes"};
const std::vector<std::string> kShadingChoices = {"per-fragment", "per-vertex"};
const std::vector<std::string> kCullChoices = {"none", "back", "front"};
const std::vector<std::string> kProvokingChoices = {"last", "first"};

// ---- Parameter paths -------------------------------------------------------

// What a path is: its kind, the choices of a "choice", and the range any value
// must be in whatever the lesson says.
struct PathInfo {
    std::string kind;  // float, int, vec3, color, choice
    double min = -1e6, max = 1e6;
    std::vector<std::string> choices;
    int light = -1;        // for lights[i].*
    std::string field;     // the last part: "intensity", "eye", "brdf", "uv" …
    std::string group;     // lights, material, camera, settings, qualifiers, scene, ambient
};

std::optional<PathInfo> pathInfo(const std::string& path) {
    PathInfo p;
    if (path == "ambient") return PathInfo{"color", 0.0, 1e6, {}, -1, "ambient", "ambient"};
    if (path.rfind("lights[", 0) == 0) {
        size_t close = path.find(']');
        if (close == std::string::npos || close + 1 >= path.size() || path[close + 1] != '.') return std::nullopt;
        std::string index = path.substr(7, close - 7);
        if (index.empty() || index.size() > 1 || !std::isdigit(static_cast<unsigned char>(index[0]))) return std::nullopt;
        p.light = index[0] - '0';
        p.field = path.substr(close + 2);
        p.group = "lights";
        if (p.field == "intensity") { p.kind = "float"; p.min = 0.0; }
        else if (p.field == "position") p.kind = "vec3";
        else if (p.field == "color") { p.kind = "color"; p.min = 0.0; }
        else return std::nullopt;
        return p;
    }
    auto dot = path.find('.');
    if (dot == std::string::npos) return std::nullopt;
    p.group = path.substr(0, dot);
    p.field = path.substr(dot + 1);
    if (p.group == "material") {
        if (p.field == "Cd" || p.field == "Cs" || p.field == "checkerCd2") { p.kind = "color"; p.min = 0.0; }
        else if (p.field == "rho" || p.field == "alpha" || p.field == "checkerCount") { p.kind = "float"; p.min = 0.0; }
        else return std::nullopt;
        return p;
    }
    if (p.group == "camera") {
        if (p.field == "eye" || p.field == "target") p.kind = "vec3";
        else if (p.field == "fovYDegrees") { p.kind = "float"; p.min = 1.0; p.max = 170.0; }
        else if (p.field == "near" || p.field == "far") { p.kind = "float"; p.min = 1e-4; p.max = 1e5; }
        else return std::nullopt;
        return p;
    }
    if (p.group == "scene") {
        if (p.field == "segments") { p.kind = "int"; p.min = 3; p.max = kMaxSegments; }
        else if (p.field == "cells") { p.kind = "int"; p.min = 1; p.max = kMaxCells; }
        else return std::nullopt;
        return p;
    }
    if (p.group == "texture") {
        const std::vector<std::string>* choices = textureFieldChoices(p.field);
        if (!choices) return std::nullopt;
        p.kind = "choice";
        p.choices = *choices;
        return p;
    }
    if (path == "settings.exposure") return PathInfo{"float", kMinExposure, kMaxExposure, {}, -1, "exposure", "settings"};
    if (p.group == "settings") {
        p.kind = "choice";
        if (p.field == "brdf") p.choices = kBrdfChoices;
        else if (p.field == "shading") p.choices = kShadingChoices;
        else if (p.field == "cull") p.choices = kCullChoices;
        else if (p.field == "provoking") p.choices = kProvokingChoices;
        else if (p.field == "interpolation") p.choices = kQualifierChoices;
        else if (p.field.rfind("qualifiers.", 0) == 0) {
            std::string name = p.field.substr(11);
            std::vector<std::string> names = varyingNames();
            if (std::find(names.begin(), names.end(), name) == names.end()) return std::nullopt;
            p.choices = kQualifierChoices;
            p.group = "qualifiers";
            p.field = name;
        } else return std::nullopt;
        return p;
    }
    return std::nullopt;
}

const char* kPathHint =
    "paths: ambient, lights[i].intensity|position|color, material.Cd|Cs|rho|alpha|checkerCount|checkerCd2, "
    "camera.eye|target|fovYDegrees|near|far, settings.brdf|shading|cull|provoking|interpolation|exposure, "
    "settings.qualifiers.<varying>, scene.segments (uv-sphere), scene.cells (plane), "
    "texture.minFilter|magFilter|wrapS|wrapT|mipmaps";

// Check a value against a path's kind and range; `min`/`max` narrow the range.
Status checkValue(const PathInfo& info, const std::string& path, const json& value, double min, double max,
                  const std::vector<std::string>& choices) {
    Where w{""};
    auto rangeText = [&]() {
        std::ostringstream s;
        s << "from " << min << " to " << max;
        return s.str();
    };
    if (info.kind == "float") {
        auto x = number(value, path, w, min, max, rangeText());
        if (!x) return x.error();
    } else if (info.kind == "int") {
        auto x = integer(value, path, w, int(std::ceil(min)), int(std::floor(max)));
        if (!x) return x.error();
    } else if (info.kind == "vec3" || info.kind == "color") {
        auto v = vec3(value, path, w, min, max, "three numbers " + rangeText());
        if (!v) return v.error();
    } else {
        auto s = oneOf(value, path, w, choices);
        if (!s) return s.error();
    }
    return {};
}

// Rebuild mesh 0 (a lesson's procedural "uv-sphere" or "plane") with new detail,
// keeping its material and transform. The radius, size and uv scale are read
// back from the mesh itself (makeUvSphere's poles sit at ±radius; makePlane's
// corners at ±size/2 with u running 0..uvScale).
Status rebuildProcedural(Scene& scene, const PathInfo& info, int detail, const std::string& path, bool apply) {
    const std::string want = info.field == "segments" ? "uv-sphere" : "plane";
    if (scene.meshes.size() != 1 || scene.meshes[0].name != want)
        return Error{path, "this scene has no procedural " + want + " to rebuild",
                     "scene.segments needs a lesson scene {\"kind\": \"uv-sphere\"}, scene.cells one of kind \"plane\""};
    if (!apply) return {};
    Mesh& old = scene.meshes[0];
    Mesh made;
    if (want == "uv-sphere") {
        float radius = 0.0f;
        for (const glm::vec3& p : old.posObject) radius = std::max(radius, glm::length(p));
        made = makeUvSphere(radius, detail);
    } else {
        float half = 0.0f, uvScale = 0.0f;
        for (const glm::vec3& p : old.posObject) half = std::max(half, std::abs(p.x));
        for (const glm::vec2& t : old.uv) uvScale = std::max(uvScale, t.x);
        made = makePlane(2.0f * half, detail, uvScale);
    }
    made.name = old.name;
    made.material = old.material;
    made.worldFromObject = old.worldFromObject;
    old = std::move(made);
    return {};
}

// Validate (apply = false) or set (apply = true) one path; the checks are the
// same both times so that a failed call changes nothing.
Status setPath(Scene& scene, RenderSettings& settings, const std::string& path, const json& value, bool apply) {
    std::optional<PathInfo> info = pathInfo(path);
    if (!info) return Error{path, "unknown parameter path", kPathHint};
    if (Status s = checkValue(*info, path, value, info->min, info->max, info->choices); !s) return s;
    if (info->group == "lights" && info->light >= int(scene.lights.size()))
        return Error{path, "the scene has " + std::to_string(scene.lights.size()) + " light(s)",
                     "lights are numbered from 0"};
    if (info->group == "scene") return rebuildProcedural(scene, *info, value.get<int>(), path, apply);
    if (info->group == "texture") return setTextureField(scene, info->field, value.get<std::string>(), path, apply);
    if (info->group == "camera" && (info->field == "near" || info->field == "far")) {
        float n = info->field == "near" ? value.get<float>() : scene.camera.zNear;
        float f = info->field == "far" ? value.get<float>() : scene.camera.zFar;
        if (!(n < f)) return Error{path, "camera.near must be less than camera.far", ""};
    }
    if (!apply) return {};
    auto v3 = [&]() { return glm::vec3(value[0].get<float>(), value[1].get<float>(), value[2].get<float>()); };
    if (info->group == "ambient") scene.ambient = v3();
    else if (info->group == "lights") {
        Light& l = scene.lights[size_t(info->light)];
        if (info->field == "intensity") l.intensity = value.get<float>();
        else if (info->field == "position") l.positionWorld = v3();
        else l.color = v3();
    } else if (info->group == "material") {
        for (Mesh& m : scene.meshes) {
            if (info->field == "Cd") m.material.Cd = v3();
            else if (info->field == "Cs") m.material.Cs = v3();
            else if (info->field == "checkerCd2") m.material.checkerCd2 = v3();
            else if (info->field == "rho") m.material.rho = value.get<float>();
            else if (info->field == "alpha") m.material.alpha = value.get<float>();
            else m.material.checkerCount = value.get<float>();
        }
    } else if (info->group == "camera") {
        if (info->field == "eye") scene.camera.eyeWorld = v3();
        else if (info->field == "target") scene.camera.targetWorld = v3();
        else if (info->field == "fovYDegrees") scene.camera.fovYRadians = value.get<float>() * kPi / 180.0f;
        else if (info->field == "near") scene.camera.zNear = value.get<float>();
        else scene.camera.zFar = value.get<float>();
    } else if (info->group == "qualifiers") {
        for (int i = 0; i < kVaryingCount; ++i)
            if (info->field == varyingName(Varying(i))) settings.qualifiers[i] = *parseQualifier(value.get<std::string>());
    } else if (info->field == "exposure") {
        settings.exposure = value.get<float>();
    } else {
        const std::string s = value.get<std::string>();
        if (info->field == "brdf") settings.brdf = *parseBrdf(s);
        else if (info->field == "shading") settings.shadingRate = *parseShadingRate(s);
        else if (info->field == "cull") settings.cull = *parseCullMode(s);
        else if (info->field == "provoking") settings.provoking = s == "first" ? ProvokingVertex::First : ProvokingVertex::Last;
        else settings.setAllQualifiers(*parseQualifier(s));
    }
    return {};
}

// ---- The parts of lesson.json ------------------------------------------------

glm::mat4 transformFrom(const json& t, const Where& w, const std::string& field, Status& status) {
    glm::mat4 m(1.0f);
    if (Status s = onlyKeys(t, {"translate", "rotateDegrees", "scale"}, w, field); !s) { status = s; return m; }
    glm::vec3 translate{0.0f}, rotate{0.0f};
    float scale = 1.0f;
    if (t.contains("translate")) {
        auto v = vec3(t["translate"], field + ".translate", w);
        if (!v) { status = v.error(); return m; }
        translate = *v;
    }
    if (t.contains("rotateDegrees")) {
        auto v = vec3(t["rotateDegrees"], field + ".rotateDegrees", w, -360.0, 360.0, "three angles in degrees (x, y, z)");
        if (!v) { status = v.error(); return m; }
        rotate = *v;
    }
    if (t.contains("scale")) {
        auto s = number(t["scale"], field + ".scale", w, 1e-4, 1e4, "from 0.0001 to 10000");
        if (!s) { status = s.error(); return m; }
        scale = float(*s);
    }
    // world ← translate · Rz · Ry · Rx · scale: rotations about the object's own axes, x first.
    m = glm::translate(m, translate);
    m = glm::rotate(m, rotate.z * kPi / 180.0f, glm::vec3(0, 0, 1));
    m = glm::rotate(m, rotate.y * kPi / 180.0f, glm::vec3(0, 1, 0));
    m = glm::rotate(m, rotate.x * kPi / 180.0f, glm::vec3(1, 0, 0));
    m = glm::scale(m, glm::vec3(scale));
    return m;
}

Expected<Scene> sceneFrom(const json& j, const Where& w, const std::string& folder, bool& framed) {
    framed = false;
    if (!j.is_object()) return w.at("scene", "must be an object", "e.g. {\"kind\": \"builtin\", \"id\": \"sphere\"}");
    if (!j.contains("kind")) return w.at("scene.kind", "missing", "builtin, gltf, plane, cube or uv-sphere");
    auto kind = oneOf(j["kind"], "scene.kind", w, {"builtin", "gltf", "plane", "cube", "uv-sphere"});
    if (!kind) return kind.error();
    Scene scene;
    if (*kind == "builtin") {
        if (Status s = onlyKeys(j, {"kind", "id", "transform"}, w, "scene"); !s) return *s.error;
        if (!j.contains("id")) return w.at("scene.id", "missing", "a built-in scene id from 'pipelens list'");
        auto id = text(j["id"], "scene.id", w);
        if (!id) return id.error();
        std::optional<Scene> made = makeBuiltinScene(*id);
        if (!made) {
            std::vector<std::string> ids;
            for (const BuiltinSceneInfo& b : builtinScenes()) ids.push_back(b.id);
            return w.at("scene.id", "'" + *id + "' is not a built-in scene", "built-in scenes: " + joinNames(ids));
        }
        scene = std::move(*made);
    } else if (*kind == "gltf") {
        if (Status s = onlyKeys(j, {"kind", "file", "transform"}, w, "scene"); !s) return *s.error;
        if (!j.contains("file")) return w.at("scene.file", "missing", "a .gltf or .glb file in the lesson's folder");
        auto file = text(j["file"], "scene.file", w);
        if (!file) return file.error();
        fs::path rel(*file);
        bool escapes = rel.is_absolute();
        for (const fs::path& part : rel) escapes = escapes || part == "..";
        if (escapes) return w.at("scene.file", "'" + *file + "' leaves the lesson's folder", "give a path inside the folder");
        std::string ext = rel.extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        if (ext != ".gltf" && ext != ".glb") return w.at("scene.file", "'" + *file + "' is not a .gltf or .glb file");
        std::string full = (fs::path(folder) / rel).string();
        std::error_code ec;
        if (!fs::exists(fs::symlink_status(full, ec)))
            return w.at("scene.file", "'" + *file + "' does not exist in " + folder);
        // Through the same fence as the lesson's own files: inside the lesson's
        // folder after links are resolved (a link, or a linked folder, may not
        // lead out of it), a regular file.
        auto loaded = loadGltf(full, folder);
        if (!loaded) return w.at("scene.file", loaded.error().message());
        scene = std::move(*loaded);
    } else {
        std::vector<std::string> keys = {"kind", "transform", "texture"};
        if (*kind == "plane") keys.insert(keys.end(), {"size", "cells", "uvScale"});
        if (*kind == "cube") keys.push_back("size");
        if (*kind == "uv-sphere") keys.insert(keys.end(), {"radius", "segments"});
        if (Status s = onlyKeys(j, keys, w, "scene"); !s) return *s.error;
        auto num = [&](const char* key, double dflt, double lo, double hi) -> Expected<double> {
            if (!j.contains(key)) return dflt;
            std::ostringstream range;
            range << "from " << lo << " to " << hi;
            return number(j[key], std::string("scene.") + key, w, lo, hi, range.str());
        };
        Mesh mesh;
        if (*kind == "plane") {
            auto size = num("size", 4.0, 1e-3, 1e4);
            if (!size) return size.error();
            int cells = 1;
            if (j.contains("cells")) {
                auto c = integer(j["cells"], "scene.cells", w, 1, kMaxCells);
                if (!c) return c.error();
                cells = *c;
            }
            auto uvScale = num("uvScale", 1.0, 1e-3, 1e3);
            if (!uvScale) return uvScale.error();
            mesh = makePlane(float(*size), cells, float(*uvScale));
            mesh.name = "plane";
        } else if (*kind == "cube") {
            auto size = num("size", 1.0, 1e-3, 1e4);
            if (!size) return size.error();
            mesh = makeCube(float(*size));
            mesh.name = "cube";
        } else {
            auto radius = num("radius", 1.0, 1e-3, 1e4);
            if (!radius) return radius.error();
            int segments = 32;
            if (j.contains("segments")) {
                auto c = integer(j["segments"], "scene.segments", w, 3, kMaxSegments);
                if (!c) return c.error();
                segments = *c;
            }
            mesh = makeUvSphere(float(*radius), segments);
            mesh.name = "uv-sphere";
        }
        if (j.contains("texture")) {
            // The program's checker (the textured-plane's), as the base colour texture.
            auto t = oneOf(j["texture"], "scene.texture", w, {"checker"});
            if (!t) return t.error();
            scene.textures.push_back(proceduralCheckerTexture());
            mesh.material.baseColorTexture = 0;
        }
        scene.id = *kind;
        scene.source = "procedural:" + *kind;
        scene.meshes.push_back(std::move(mesh));
        framed = true;  // camera and lights: from the lesson, or made for the bounds below
    }
    if (j.contains("transform")) {
        if (!j["transform"].is_object()) return w.at("scene.transform", "must be an object");
        Status st;
        glm::mat4 m = transformFrom(j["transform"], w, "scene.transform", st);
        if (!st) return *st.error;
        for (Mesh& mesh : scene.meshes) mesh.worldFromObject = m * mesh.worldFromObject;
    }
    return scene;
}

Status applyCamera(const json& j, Scene& scene, const Where& w) {
    if (!j.is_object()) return w.at("camera", "must be an object");
    if (Status s = onlyKeys(j, {"eye", "target", "up", "fovYDegrees", "near", "far"}, w, "camera"); !s) return s;
    Camera c = scene.camera;
    if (j.contains("eye")) { auto v = vec3(j["eye"], "camera.eye", w); if (!v) return v.error(); c.eyeWorld = *v; }
    if (j.contains("target")) { auto v = vec3(j["target"], "camera.target", w); if (!v) return v.error(); c.targetWorld = *v; }
    if (j.contains("up")) { auto v = vec3(j["up"], "camera.up", w); if (!v) return v.error(); c.upWorld = *v; }
    if (j.contains("fovYDegrees")) {
        auto f = number(j["fovYDegrees"], "camera.fovYDegrees", w, 1.0, 170.0, "from 1 to 170 (degrees)");
        if (!f) return f.error();
        c.fovYRadians = float(*f) * kPi / 180.0f;
    }
    if (j.contains("near")) { auto f = number(j["near"], "camera.near", w, 1e-4, 1e5, "> 0"); if (!f) return f.error(); c.zNear = float(*f); }
    if (j.contains("far")) { auto f = number(j["far"], "camera.far", w, 1e-4, 1e5, "> 0"); if (!f) return f.error(); c.zFar = float(*f); }
    if (!(c.zNear < c.zFar)) return w.at("camera.far", "must be greater than camera.near");
    if (glm::length(c.eyeWorld - c.targetWorld) == 0.0f) return w.at("camera.target", "must differ from camera.eye");
    if (glm::length(glm::cross(c.targetWorld - c.eyeWorld, c.upWorld)) == 0.0f)
        return w.at("camera.up", "must not be parallel to the view direction");
    scene.camera = c;
    return {};
}

Status applyLights(const json& j, Scene& scene, const Where& w) {
    if (!j.is_array()) return w.at("lights", "must be an array of point lights");
    if (j.size() > size_t(kMaxLights)) return w.at("lights", "at most " + std::to_string(kMaxLights) + " lights", "shading.glsl's MAX_LIGHTS");
    std::vector<Light> lights;
    for (size_t i = 0; i < j.size(); ++i) {
        const std::string f = "lights[" + std::to_string(i) + "]";
        const json& l = j[i];
        if (!l.is_object()) return w.at(f, "must be an object {name, position, color, intensity}");
        if (Status s = onlyKeys(l, {"name", "position", "color", "intensity"}, w, f); !s) return s;
        Light light;
        light.name = "light " + std::to_string(i);
        if (l.contains("name")) { auto n = text(l["name"], f + ".name", w); if (!n) return n.error(); light.name = escapeForMessage(*n, 256); }
        if (!l.contains("position")) return w.at(f + ".position", "missing", "where the light is, [x, y, z] in world space");
        auto p = vec3(l["position"], f + ".position", w);
        if (!p) return p.error();
        light.positionWorld = *p;
        if (l.contains("color")) { auto c = color(l["color"], f + ".color", w); if (!c) return c.error(); light.color = *c; }
        if (!l.contains("intensity")) return w.at(f + ".intensity", "missing", "a number ≥ 0: φ = color · intensity");
        auto in = number(l["intensity"], f + ".intensity", w, 0.0, 1e9, "≥ 0");
        if (!in) return in.error();
        light.intensity = float(*in);
        lights.push_back(light);
    }
    scene.lights = std::move(lights);
    return {};
}

Status applyMaterial(const json& j, Scene& scene, const Where& w) {
    if (!j.is_object()) return w.at("material", "must be an object");
    if (Status s = onlyKeys(j, {"Cd", "Cs", "rho", "alpha", "checkerCount", "checkerCd2"}, w, "material"); !s) return s;
    std::vector<Mesh> meshes = scene.meshes;
    for (auto it = j.begin(); it != j.end(); ++it) {
        std::string f = "material." + it.key();
        if (it.key() == "Cd" || it.key() == "Cs" || it.key() == "checkerCd2") {
            auto c = color(*it, f, w);
            if (!c) return c.error();
            for (Mesh& m : meshes) (it.key() == "Cd" ? m.material.Cd : it.key() == "Cs" ? m.material.Cs : m.material.checkerCd2) = *c;
        } else {
            auto x = number(*it, f, w, 0.0, 1e4, "≥ 0");
            if (!x) return x.error();
            for (Mesh& m : meshes)
                (it.key() == "rho" ? m.material.rho : it.key() == "alpha" ? m.material.alpha : m.material.checkerCount) = float(*x);
        }
    }
    scene.meshes = std::move(meshes);
    return {};
}

Status applySettings(const json& j, RenderSettings& s, const Where& w) {
    if (!j.is_object()) return w.at("settings", "must be an object");
    if (Status st = onlyKeys(j, {"size", "brdf", "shading", "interpolation", "qualifiers", "cull", "provoking", "depthTest",
                                 "exposure", "srgbOutput"},
                             w, "settings"); !st)
        return st;
    if (j.contains("exposure")) {
        auto e = number(j["exposure"], "settings.exposure", w, kMinExposure, kMaxExposure, "from 1e-6 to 1e6");
        if (!e) return e.error();
        s.exposure = float(*e);
    }
    if (j.contains("size")) {
        const json& z = j["size"];
        if (!z.is_array() || z.size() != 2) return w.at("settings.size", "must be [width, height]", "e.g. [640, 480]");
        auto wd = integer(z[0], "settings.size[0]", w, 16, 4096);
        if (!wd) return wd.error();
        auto ht = integer(z[1], "settings.size[1]", w, 16, 4096);
        if (!ht) return ht.error();
        s.width = *wd;
        s.height = *ht;
    }
    if (j.contains("brdf")) { auto b = oneOf(j["brdf"], "settings.brdf", w, kBrdfChoices); if (!b) return b.error(); s.brdf = *parseBrdf(*b); }
    if (j.contains("shading")) { auto b = oneOf(j["shading"], "settings.shading", w, kShadingChoices); if (!b) return b.error(); s.shadingRate = *parseShadingRate(*b); }
    if (j.contains("cull")) { auto b = oneOf(j["cull"], "settings.cull", w, kCullChoices); if (!b) return b.error(); s.cull = *parseCullMode(*b); }
    if (j.contains("provoking")) {
        auto b = oneOf(j["provoking"], "settings.provoking", w, kProvokingChoices);
        if (!b) return b.error();
        s.provoking = *b == "first" ? ProvokingVertex::First : ProvokingVertex::Last;
    }
    if (j.contains("depthTest")) {
        if (!j["depthTest"].is_boolean()) return w.at("settings.depthTest", "must be true or false");
        s.depthTest = j["depthTest"].get<bool>();
    }
    if (j.contains("srgbOutput")) {
        if (!j["srgbOutput"].is_boolean()) return w.at("settings.srgbOutput", "must be true or false");
        s.srgbOutput = j["srgbOutput"].get<bool>();
    }
    if (j.contains("interpolation")) {
        auto q = oneOf(j["interpolation"], "settings.interpolation", w, kQualifierChoices);
        if (!q) return q.error();
        s.setAllQualifiers(*parseQualifier(*q));
    }
    if (j.contains("qualifiers")) {
        const json& q = j["qualifiers"];
        if (!q.is_object()) return w.at("settings.qualifiers", "must be an object {varying: qualifier}", "e.g. {\"uv\": \"noperspective\"}");
        if (Status st = onlyKeys(q, varyingNames(), w, "settings.qualifiers"); !st) return st;
        for (int i = 0; i < kVaryingCount; ++i) {
            const char* name = varyingName(Varying(i));
            if (!q.contains(name)) continue;
            auto v = oneOf(q[name], std::string("settings.qualifiers.") + name, w, kQualifierChoices);
            if (!v) return v.error();
            s.qualifiers[i] = *parseQualifier(*v);
        }
    }
    return {};
}

Expected<LessonParameter> parameterFrom(const json& j, const std::string& f, const Where& w, const Scene& scene,
                                        const RenderSettings& settings) {
    if (!j.is_object()) return w.at(f, "must be an object {path, label, kind, …}");
    if (Status s = onlyKeys(j, {"path", "label", "kind", "min", "max", "step", "choices"}, w, f); !s) return *s.error;
    LessonParameter p;
    if (!j.contains("path")) return w.at(f + ".path", "missing", kPathHint);
    auto path = text(j["path"], f + ".path", w);
    if (!path) return path.error();
    p.path = *path;
    std::optional<PathInfo> info = pathInfo(p.path);
    if (!info) return w.at(f + ".path", "'" + p.path + "' is not a parameter path", kPathHint);
    if (!j.contains("label")) return w.at(f + ".label", "missing", "what the slider is called on screen");
    auto label = text(j["label"], f + ".label", w);
    if (!label) return label.error();
    p.label = escapeForMessage(*label, 256);
    p.kind = info->kind;
    if (j.contains("kind")) {
        auto kind = oneOf(j["kind"], f + ".kind", w, {"float", "int", "vec3", "color", "choice"});
        if (!kind) return kind.error();
        if (*kind != info->kind) return w.at(f + ".kind", "'" + p.path + "' is a " + info->kind + ", not a " + *kind);
    }
    if (p.kind == "choice") {
        for (const char* key : {"min", "max", "step"})
            if (j.contains(key)) return w.at(f + "." + key, "a choice has no range", "give choices instead");
        p.choices = info->choices;
        if (j.contains("choices")) {
            if (!j["choices"].is_array() || j["choices"].empty()) return w.at(f + ".choices", "must be a non-empty array of strings");
            p.choices.clear();
            for (size_t i = 0; i < j["choices"].size(); ++i) {
                auto c = oneOf(j["choices"][i], f + ".choices[" + std::to_string(i) + "]", w, info->choices);
                if (!c) return c.error();
                p.choices.push_back(*c);
            }
        }
    } else {
        if (j.contains("choices")) return w.at(f + ".choices", "only a choice has choices");
        if (!j.contains("min") || !j.contains("max")) return w.at(f + (j.contains("min") ? ".max" : ".min"), "missing", "a " + p.kind + " needs min and max");
        std::ostringstream range;
        range << "from " << info->min << " to " << info->max;
        auto lo = number(j["min"], f + ".min", w, info->min, info->max, range.str());
        if (!lo) return lo.error();
        auto hi = number(j["max"], f + ".max", w, info->min, info->max, range.str());
        if (!hi) return hi.error();
        if (!(*lo < *hi)) return w.at(f + ".max", "must be greater than min");
        p.min = *lo;
        p.max = *hi;
        if (j.contains("step")) {
            auto st = number(j["step"], f + ".step", w, 0.0, *hi - *lo, "from 0 to max − min");
            if (!st) return st.error();
            p.step = *st;
        }
    }
    // The lesson's own value must be one the parameter can show.
    json current = parameterValue(scene, settings, p.path);
    if (current.is_null())
        return w.at(f + ".path", "'" + p.path + "' does not exist in this scene",
                    info->group == "lights"    ? "the scene has " + std::to_string(scene.lights.size()) + " light(s)"
                    : info->group == "texture" ? "the scene has no texture (a procedural scene can add \"texture\": \"checker\")"
                                               : "scene.segments needs a uv-sphere scene, scene.cells a plane");
    if (Status s = checkValue(*info, p.path, current, p.min, p.max, p.choices); !s && p.kind != "choice")
        return w.at(f, "the lesson's value " + current.dump() + " is outside min..max");
    else if (!s)
        return w.at(f + ".choices", "the lesson's value " + current.dump() + " is not among the choices");
    return p;
}

Expected<LessonTask> taskFrom(const json& j, const std::string& f, const Where& w) {
    if (!j.is_object()) return w.at(f, "must be an object {title, instruction, expectation, set, check}");
    if (Status s = onlyKeys(j, {"title", "instruction", "expectation", "set", "check"}, w, f); !s) return *s.error;
    LessonTask t;
    for (const char* key : {"title", "instruction", "expectation"}) {
        if (!j.contains(key)) return w.at(f + "." + key, "missing");
        auto s = text(j[key], f + "." + key, w);
        if (!s) return s.error();
        (std::string(key) == "title" ? t.title : std::string(key) == "instruction" ? t.instruction : t.expectation) =
            escapeForMessage(*s);
    }
    if (!j.contains("set")) return w.at(f + ".set", "missing", "{path: value, …}; {} to change nothing");
    if (!j["set"].is_object()) return w.at(f + ".set", "must be an object {path: value, …}");
    t.set = j["set"];
    if (!j.contains("check")) return w.at(f + ".check", "missing", "what a test measures (lessons/README.md)");
    if (Status s = validateCheck(j["check"], w.file + ": " + f + ".check"); !s) return *s.error;
    t.check = j["check"];
    return t;
}

// A lesson file's text through the file fence: a regular file inside the
// lesson's folder (after links are resolved), at most 1 MiB.
Expected<std::string> readLessonFile(const std::string& path, const std::string& folder, const char* role) {
    return readFenced(path, FileFence{folder, kMaxLessonFileBytes, role});
}

// lesson.json: fenced, its nesting depth checked before nlohmann's recursive
// parser sees it, then parsed.
Expected<json> readJson(const std::string& path, const std::string& folder) {
    Expected<std::string> text = readLessonFile(path, folder, "lesson file");
    if (!text) return text.error();
    if (Status depth = checkJsonDepth(*text, escapeForMessage(path)); !depth) return *depth.error;
    try {
        return json::parse(*text);
    } catch (const json::parse_error& e) {
        // nlohmann's byte offset to a line number; its message quotes the file's
        // bytes ("last read: ..."), so it is escaped.
        size_t upto = std::min(text->size(), size_t(e.byte));
        int line = 1 + int(std::count(text->begin(), text->begin() + long(upto), '\n'));
        return Error{escapeForMessage(path) + ":" + std::to_string(line),
                     escapeForMessage(std::string("not valid JSON: ") + e.what()), ""};
    } catch (const json::exception& e) {
        // Valid syntax that nlohmann cannot hold, e.g. a number beyond double's range (1e400).
        return Error{escapeForMessage(path), escapeForMessage(std::string("not readable JSON: ") + e.what()),
                     "numbers must fit in a double (|x| < 1.8e308)"};
    }
}

}  // namespace

const LessonParameter* Lesson::parameter(const std::string& path) const {
    for (const LessonParameter& p : parameters)
        if (p.path == path) return &p;
    return nullptr;
}

json parameterValue(const Scene& scene, const RenderSettings& settings, const std::string& path) {
    std::optional<PathInfo> info = pathInfo(path);
    if (!info) return nullptr;
    auto arr = [](glm::vec3 v) { return json::array({v.x, v.y, v.z}); };
    if (info->group == "ambient") return arr(scene.ambient);
    if (info->group == "lights") {
        if (info->light >= int(scene.lights.size())) return nullptr;
        const Light& l = scene.lights[size_t(info->light)];
        if (info->field == "intensity") return l.intensity;
        return arr(info->field == "position" ? l.positionWorld : l.color);
    }
    if (info->group == "material") {
        if (scene.meshes.empty()) return nullptr;
        const Material& m = scene.meshes[0].material;
        if (info->field == "Cd") return arr(m.Cd);
        if (info->field == "Cs") return arr(m.Cs);
        if (info->field == "checkerCd2") return arr(m.checkerCd2);
        return info->field == "rho" ? m.rho : info->field == "alpha" ? m.alpha : m.checkerCount;
    }
    if (info->group == "camera") {
        const Camera& c = scene.camera;
        if (info->field == "eye") return arr(c.eyeWorld);
        if (info->field == "target") return arr(c.targetWorld);
        if (info->field == "fovYDegrees") return c.fovYRadians * 180.0f / kPi;
        return info->field == "near" ? c.zNear : c.zFar;
    }
    if (info->group == "texture") return textureFieldValue(scene, info->field);
    if (info->group == "scene") {
        if (scene.meshes.size() != 1) return nullptr;
        const Mesh& m = scene.meshes[0];
        // makeUvSphere: (segments + 1) · (segments/2 + 1) vertices; makePlane: (cells + 1)².
        if (info->field == "segments" && m.name == "uv-sphere") {
            for (int s = 3; s <= kMaxSegments; ++s)
                if (size_t(s + 1) * size_t(s / 2 + 1) == m.vertexCount()) return s;
            return nullptr;
        }
        if (info->field == "cells" && m.name == "plane") {
            int side = int(std::lround(std::sqrt(double(m.vertexCount()))));
            return side - 1;
        }
        return nullptr;
    }
    if (info->group == "qualifiers") {
        for (int i = 0; i < kVaryingCount; ++i)
            if (info->field == varyingName(Varying(i))) return qualifierName(settings.qualifiers[i]);
        return nullptr;
    }
    if (info->field == "brdf") return brdfName(settings.brdf);
    if (info->field == "exposure") return settings.exposure;
    if (info->field == "shading") return shadingRateName(settings.shadingRate);
    if (info->field == "cull") return cullModeName(settings.cull);
    if (info->field == "provoking") return settings.provoking == ProvokingVertex::First ? "first" : "last";
    // "interpolation": the qualifier every varying shares, if they do.
    for (int i = 1; i < kVaryingCount; ++i)
        if (settings.qualifiers[i] != settings.qualifiers[0]) return "mixed";
    return qualifierName(settings.qualifiers[0]);
}

Status applyParameter(Scene& scene, RenderSettings& settings, const std::string& path, const json& value) {
    if (Status s = setPath(scene, settings, path, value, false); !s) return s;
    return setPath(scene, settings, path, value, true);
}

Status applyLessonParameter(const Lesson& lesson, Scene& scene, RenderSettings& settings, const std::string& path,
                            const json& value) {
    const LessonParameter* p = lesson.parameter(path);
    if (!p) {
        std::vector<std::string> paths;
        for (const LessonParameter& q : lesson.parameters) paths.push_back(q.path);
        return Error{path, "not one of this lesson's parameters",
                     paths.empty() ? "the lesson has none" : "its parameters: " + joinNames(paths)};
    }
    std::optional<PathInfo> info = pathInfo(path);
    if (Status s = checkValue(*info, path, value, p->min, p->max, p->choices); !s) return s;
    return applyParameter(scene, settings, path, value);
}

Status applyTaskSet(const Lesson& lesson, Scene& scene, RenderSettings& settings, const json& set) {
    if (!set.is_object()) return Error{"set", "must be an object {path: value, …}", ""};
    Scene s = scene;
    RenderSettings r = settings;
    for (auto it = set.begin(); it != set.end(); ++it)
        if (Status st = applyLessonParameter(lesson, s, r, it.key(), it.value()); !st) return st;
    scene = std::move(s);
    settings = r;
    return {};
}

std::vector<std::string> lessonFolders(const std::string& dir) {
    std::vector<std::string> out;
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        // Any lesson.json, even one that is not a regular file (a FIFO, a link to a
        // device), so that `check` reports it; loading refuses it through the fence.
        std::error_code entryError;
        if (e.is_directory(ec) && fs::symlink_status(e.path() / "lesson.json", entryError).type() != fs::file_type::not_found &&
            !entryError)
            out.push_back(e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<LessonInfo> listLessons(const std::string& dir) {
    std::vector<LessonInfo> out;
    for (const std::string& folder : lessonFolders(dir)) {
        // Only the title is needed: a full load builds scenes, which `list` need not.
        auto j = readJson(folder + "/lesson.json", folder);
        if (!j || !j->is_object() || !j->contains("title") || !(*j)["title"].is_string()) continue;
        out.push_back({fs::path(folder).filename().string(), escapeForMessage((*j)["title"].get<std::string>(), 256)});
    }
    return out;
}

Expected<Lesson> loadLesson(const std::string& idOrPath, const std::string& lessonsDir) {
    // An id in lessonsDir, a folder, or a lesson.json.
    std::error_code ec;
    fs::path folder;
    if (fs::exists(idOrPath, ec) && !fs::is_directory(idOrPath, ec) && fs::path(idOrPath).filename() == "lesson.json")
        folder = fs::path(idOrPath).parent_path();
    else if (fs::is_directory(idOrPath, ec) && idOrPath.find('/') != std::string::npos) folder = idOrPath;
    else if (idOrPath.find('/') == std::string::npos && !idOrPath.empty() && fs::is_directory(fs::path(lessonsDir) / idOrPath, ec))
        folder = fs::path(lessonsDir) / idOrPath;
    else {
        std::vector<std::string> ids;
        for (const LessonInfo& l : listLessons(lessonsDir)) ids.push_back(l.id);
        return Error{idOrPath, "no such lesson", ids.empty() ? "no lessons in " + lessonsDir : "lessons: " + joinNames(ids)};
    }
    folder = fs::absolute(folder, ec).lexically_normal();
    if (!folder.empty() && folder.filename().empty()) folder = folder.parent_path();

    Lesson lesson;
    lesson.folder = folder.string();
    lesson.id = folder.filename().string();
    lesson.lessonFile = (folder / "lesson.json").string();
    Where w{lesson.lessonFile};
    auto parsed = readJson(lesson.lessonFile, lesson.folder);
    if (!parsed) return parsed.error();
    // Moved, not copied: the lesson keeps the file as read, for tools.
    lesson.raw = std::move(*parsed);
    const json& j = lesson.raw;
    if (!j.is_object()) return w.at("", "must hold a JSON object", "see lessons/README.md");
    if (Status s = onlyKeys(j, {"title", "text", "scene", "shaders", "camera", "lights", "ambient", "material",
                                "settings", "panels", "stepper", "pick", "parameters", "tasks", "predict", "comment"},
                            w, "");
        !s)
        return *s.error;

    if (!j.contains("title")) return w.at("title", "missing", "the lesson's title, shown in lists");
    auto title = text(j["title"], "title", w);
    if (!title) return title.error();
    lesson.title = escapeForMessage(*title, 256);

    // The text, with its equation tags checked against the equations the code evaluates.
    std::string textName = "lesson.md";
    if (j.contains("text")) {
        auto t = text(j["text"], "text", w);
        if (!t) return t.error();
        if (t->find('/') != std::string::npos || t->find("..") != std::string::npos)
            return w.at("text", "must be a file name in the lesson's folder");
        textName = *t;
    }
    lesson.textFile = (folder / textName).string();
    {
        std::error_code missing;
        if (!fs::exists(fs::symlink_status(lesson.textFile, missing)))
            return w.at("text", "'" + textName + "' is missing from " + lesson.folder, "write the lesson text there");
        Expected<std::string> markdown = readLessonFile(lesson.textFile, lesson.folder, "lesson text");
        if (!markdown) return markdown.error();
        lesson.textMarkdown = std::move(*markdown);
        if (lesson.textMarkdown.find_first_not_of(" \t\r\n") == std::string::npos)
            return Error{lesson.textFile, "is empty", "write the lesson text"};
        if (Status st = checkEquationTags(lesson.textMarkdown, lesson.textFile); !st) return *st.error;
    }

    // The shaders it runs: lit.vert + lit.frag (in shaders/), or a pair of its
    // own, file names in the lesson's folder read through the fence (issue 11).
    if (!j.contains("shaders")) return w.at("shaders", "missing", "{\"vertex\": \"lit.vert\", \"fragment\": \"lit.frag\"}");
    {
        const json& sh = j["shaders"];
        if (!sh.is_object()) return w.at("shaders", "must be an object {vertex, fragment}");
        if (Status s = onlyKeys(sh, {"vertex", "fragment"}, w, "shaders"); !s) return *s.error;
        for (const char* key : {"vertex", "fragment"}) {
            const std::string f = std::string("shaders.") + key;
            if (!sh.contains(key)) return w.at(f, "missing");
            auto name = text(sh[key], f, w);
            if (!name) return name.error();
            if (name->empty() || name->find('/') != std::string::npos || *name == "." || *name == "..")
                return w.at(f, "must be a file name (lit.vert/lit.frag in shaders/, or a file in the lesson's folder)");
            (std::string(key) == "vertex" ? lesson.vertexShader : lesson.fragmentShader) = *name;
        }
        const bool litVertex = lesson.vertexShader == "lit.vert", litFragment = lesson.fragmentShader == "lit.frag";
        // lit.vert and lit.frag are built together (with shading.glsl and the
        // defines); neither runs with a shader of the lesson's own.
        if (litVertex != litFragment)
            return w.at(litVertex ? "shaders.fragment" : "shaders.vertex",
                        "'" + (litVertex ? lesson.fragmentShader : lesson.vertexShader) + "' cannot run with " +
                            (litVertex ? "lit.vert" : "lit.frag"),
                        "name lit.vert and lit.frag, or two files of the lesson's own in its folder");
        if (litVertex) {
            for (const std::string& name : {lesson.vertexShader, lesson.fragmentShader})
                if (!fs::is_regular_file(fs::path(shaderDir()) / name, ec))
                    return w.at("shaders", "'" + name + "' is not in " + shaderDir(), "set PIPELENS_DATA_DIR");
        } else {
            ShaderPairFiles pair;
            for (const char* key : {"vertex", "fragment"}) {
                const bool vertex = std::string(key) == "vertex";
                const std::string path = (fs::path(lesson.folder) / (vertex ? lesson.vertexShader : lesson.fragmentShader)).string();
                auto source = readFenced(path, FileFence{lesson.folder, kMaxShaderFileBytes, std::string(key) + " shader"});
                if (!source)
                    return w.at(std::string("shaders.") + key,
                                "a pair of the lesson's own (not lit.vert + lit.frag) is read from its folder: " +
                                    source.error().message());
                (vertex ? pair.vertexName : pair.fragmentName) = path;
                (vertex ? pair.vertexText : pair.fragmentText) = std::move(*source);
            }
            lesson.shaders = std::move(pair);
        }
    }

    if (!j.contains("scene")) return w.at("scene", "missing", "{\"kind\": \"builtin\", \"id\": \"sphere\"} or a glTF file");
    bool made = false;
    auto scene = sceneFrom(j["scene"], w, lesson.folder, made);
    if (!scene) return scene.error();
    lesson.scene = std::move(*scene);
    lesson.scene.id = lesson.id;
    if (j.contains("material")) if (Status s = applyMaterial(j["material"], lesson.scene, w); !s) return *s.error;
    if (j.contains("ambient")) {
        auto a = color(j["ambient"], "ambient", w);
        if (!a) return a.error();
        lesson.scene.ambient = *a;
    }
    if (j.contains("lights")) {
        if (Status s = applyLights(j["lights"], lesson.scene, w); !s) return *s.error;
    } else if (made) {
        addDefaultLightRig(lesson.scene);
    }
    if (made) frameCameraOnBounds(lesson.scene);
    if (j.contains("camera")) {
        if (Status s = applyCamera(j["camera"], lesson.scene, w); !s) return *s.error;
        // The lesson placed the eye itself: the framing's note (its eye, near, far) no longer holds.
        if (j["camera"].contains("eye") && j["camera"].contains("target")) {
            auto& notes = lesson.scene.notes;
            notes.erase(std::remove_if(notes.begin(), notes.end(),
                                       [](const std::string& n) { return n.rfind("camera: framed on the bounds", 0) == 0; }),
                        notes.end());
        }
    }

    if (j.contains("settings")) if (Status s = applySettings(j["settings"], lesson.settings, w); !s) return *s.error;

    if (j.contains("panels")) {
        if (!j["panels"].is_array()) return w.at("panels", "must be an array of panel names", joinNames(kPanels));
        for (size_t i = 0; i < j["panels"].size(); ++i) {
            auto p = oneOf(j["panels"][i], "panels[" + std::to_string(i) + "]", w, kPanels);
            if (!p) return p.error();
            lesson.panels.push_back(*p);
        }
    }
    if (j.contains("stepper")) {
        const json& st = j["stepper"];
        if (!st.is_object()) return w.at("stepper", "must be an object {stage, element}");
        if (Status s = onlyKeys(st, {"stage", "element"}, w, "stepper"); !s) return *s.error;
        if (st.contains("stage")) {
            auto s = oneOf(st["stage"], "stepper.stage", w, kStages);
            if (!s) return s.error();
            lesson.stepperStage = *s;
        }
        if (st.contains("element")) {
            auto e = integer(st["element"], "stepper.element", w, 0, 100000000);
            if (!e) return e.error();
            lesson.stepperElement = *e;
        }
    }
    if (j.contains("pick")) {
        const json& p = j["pick"];
        if (!p.is_array() || p.size() != 2) return w.at("pick", "must be [x, y]", "image coordinates, from the top-left");
        auto x = integer(p[0], "pick[0]", w, 0, lesson.settings.width - 1);
        if (!x) return x.error();
        auto y = integer(p[1], "pick[1]", w, 0, lesson.settings.height - 1);
        if (!y) return y.error();
        lesson.pick = std::make_pair(*x, *y);
    }
    if (j.contains("parameters")) {
        if (!j["parameters"].is_array()) return w.at("parameters", "must be an array");
        std::set<std::string> seen;
        for (size_t i = 0; i < j["parameters"].size(); ++i) {
            std::string f = "parameters[" + std::to_string(i) + "]";
            auto p = parameterFrom(j["parameters"][i], f, w, lesson.scene, lesson.settings);
            if (!p) return p.error();
            if (!seen.insert(p->path).second) return w.at(f + ".path", "'" + p->path + "' is given twice");
            lesson.parameters.push_back(*p);
        }
    }
    if (j.contains("tasks")) {
        if (!j["tasks"].is_array()) return w.at("tasks", "must be an array");
        for (size_t i = 0; i < j["tasks"].size(); ++i) {
            std::string f = "tasks[" + std::to_string(i) + "]";
            auto t = taskFrom(j["tasks"][i], f, w);
            if (!t) return t.error();
            // Every value a task sets must be one the learner can set: a parameter, in range.
            Scene s = lesson.scene;
            RenderSettings r = lesson.settings;
            for (auto it = t->set.begin(); it != t->set.end(); ++it) {
                if (Status st = applyLessonParameter(lesson, s, r, it.key(), it.value()); !st)
                    return w.at(f + ".set." + it.key(), st.error->what, st.error->hint);
            }
            if (t->check.contains("against")) {
                for (auto it = t->check["against"].begin(); it != t->check["against"].end(); ++it)
                    if (Status st = applyParameter(s, r, it.key(), it.value()); !st)
                        return w.at(f + ".check.against." + it.key(), st.error->what, st.error->hint);
            }
            if ((t->check.value("quantity", "").rfind("fragment.", 0) == 0 ||
                 t->check.value("quantity", "").rfind("pixel.", 0) == 0) &&
                !lesson.pick && !t->check.contains("pixel"))
                return w.at(f + ".check", "measures at the picked pixel, but the lesson has no pick", "add \"pick\": [x, y]");
            if (t->check.contains("reference")) {
                // A shader check: the reference pair from the lesson's folder, and a
                // starter pair of the lesson's own for the learner to start from.
                if (!lesson.shaders)
                    return w.at(f + ".check.reference", "a shader check needs the lesson's own starter pair",
                                "name two files of the lesson's folder in \"shaders\"");
                const json& r = t->check["reference"];
                const std::string vertex = (fs::path(lesson.folder) / r["vertex"].get<std::string>()).string();
                const std::string fragment = (fs::path(lesson.folder) / r["fragment"].get<std::string>()).string();
                auto pair = readShaderPair(vertex, fragment, lesson.folder);
                if (!pair) return w.at(f + ".check.reference", pair.error().message());
                t->reference = std::move(*pair);
            }
            lesson.tasks.push_back(*t);
        }
    }
    if (j.contains("predict")) {
        auto predictions = predictionsFrom(j["predict"], w.file + ": predict");
        if (!predictions) return predictions.error();
        lesson.predictions = std::move(*predictions);
    }
    // Notes repeated per mesh (or by the framing and the loader) once each, with a count.
    lesson.scene.notes = collapseRepeats(lesson.scene.notes);
    return lesson;
}

}  // namespace pl
