#include "gui/shader_editor.h"

#include <algorithm>
#include <cctype>

#include "data_paths.h"
#include "lesson/lesson.h"
#include "util/write_file.h"

namespace pl::gui {

std::vector<ShaderErrorLine> errorLinesOf(const std::string& message, const std::string& fileName,
                                          const std::string& engine) {
    std::vector<ShaderErrorLine> out;
    if (fileName.empty()) return out;
    const std::string key = fileName + ":";
    size_t lineStart = 0;
    while (lineStart < message.size()) {
        size_t lineEnd = message.find('\n', lineStart);
        if (lineEnd == std::string::npos) lineEnd = message.size();
        const std::string line = message.substr(lineStart, lineEnd - lineStart);
        lineStart = lineEnd + 1;
        // The first "NAME:DIGITS" on the line (glslang: "NAME:12: '…'", Mesa mapped: "NAME:12(3): …").
        for (size_t at = line.find(key); at != std::string::npos; at = line.find(key, at + 1)) {
            size_t d = at + key.size(), e = d;
            while (e < line.size() && std::isdigit(static_cast<unsigned char>(line[e])) && e - d < 7) ++e;
            if (e == d) continue;
            out.push_back({std::stoi(line.substr(d, e - d)), engine + ": " + line});
            break;
        }
    }
    return out;
}

bool nameSaysColour(const std::string& name) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* word : {"color", "colour", "albedo", "tint", "rgb", "diffuse", "emissi"})
        if (lower.find(word) != std::string::npos) return true;
    // The course's names for the diffuse and specular colours (docs/shader-uniforms.md).
    return name.rfind("Cd", 0) == 0 || name.rfind("Cs", 0) == 0;
}

// Where the editors start. A lesson's own pair is standalone files already.
// For the course's pair we start from starter.vert/.frag (shaders/), not from
// lit.vert + lit.frag as gl_program assembles them: the assembled text is
// #version, the QUALIFIER_* and PROBE macros, shading.glsl pasted in and #line
// directives — the course's machinery, not the student's shader — and its
// #line numbers would make every error point into another file. The starter
// is the same equation (Blinn-Phong, the documented uniforms) in one readable
// file, so the first edit changes a picture that looks like the course's.
ShaderPairFiles ShaderEditor::startingPair(const Session& session, std::string& why) const {
    if (session.shaderPair()) return *session.shaderPair();
    if (const Lesson* lesson = session.lesson(); lesson && lesson->shaders) return *lesson->shaders;
    auto starter = readShaderPair(shaderDir() + "/starter.vert", shaderDir() + "/starter.frag", shaderDir());
    if (!starter) {
        why = starter.error().message();
        return {};
    }
    starter->vertexName = "starter.vert";
    starter->fragmentName = "starter.frag";
    return *starter;
}

void ShaderEditor::setTexts(const ShaderPairFiles& pair) {
    vertexText = pair.vertexText;
    fragmentText = pair.fragmentText;
    vertexName = pair.vertexName;
    fragmentName = pair.fragmentName;
    ++textsGeneration_;
}

void ShaderEditor::update(Session& session, std::chrono::steady_clock::time_point now) {
    if (session.shaderPairSerial() != followedSerial_) {
        // Someone else set the pair (a lesson opened, the start): the editors follow it.
        followedSerial_ = session.shaderPairSerial();
        std::string why;
        setTexts(startingPair(session, why));
        pending_ = false;
        if (!why.empty()) message_ = "starter shaders: " + why;
    }
    if (pending_ && std::chrono::duration<double, std::milli>(now - lastEdit_).count() >= kShaderDebounceMs)
        applyNow(session);
    if (session.shaderStatus().serial != uniformsForStatus_) {
        // A new reflection: the values that still match a uniform by name and type go to the engines.
        uniformsForStatus_ = session.shaderStatus().serial;
        sendUniforms(session);
    }
}

double ShaderEditor::secondsUntilDue(std::chrono::steady_clock::time_point now) const {
    const double left = kShaderDebounceMs / 1000.0 - std::chrono::duration<double>(now - lastEdit_).count();
    return std::clamp(left, 0.001, kShaderDebounceMs / 1000.0);
}

void ShaderEditor::edited(std::chrono::steady_clock::time_point now) {
    pending_ = true;
    lastEdit_ = now;
}

void ShaderEditor::applyNow(Session& session) {
    pending_ = false;
    session.setShaderPair(ShaderPairFiles{vertexName, vertexText, fragmentName, fragmentText});
    followedSerial_ = session.shaderPairSerial();
}

static std::string uniformKey(const ShaderUniformInfo& u) {
    return u.name + (u.integer ? "/i" : "/f") + std::to_string(u.components);
}

void ShaderEditor::sendUniforms(Session& session) {
    std::vector<UserUniformValue> out;
    for (const ShaderUniformInfo& u : session.shaderUniforms()) {
        if (u.documented || u.columns != 1) continue;
        auto it = values_.find(uniformKey(u));
        if (it != values_.end()) out.push_back(it->second);
    }
    session.setUserUniforms(std::move(out));
}

UserUniformValue& ShaderEditor::valueOf(const ShaderUniformInfo& u) {
    auto [it, added] = values_.try_emplace(uniformKey(u));
    if (added) {
        // An unset uniform is 0 on both engines (GL 4.6 §7.6: initialised to zero at link).
        it->second.name = u.name;
        it->second.integer = u.integer;
        it->second.components = std::clamp(u.components, 1, 4);
    }
    return it->second;
}

bool ShaderEditor::setUniformValue(Session& session, const std::string& name, const std::vector<float>& values) {
    for (const ShaderUniformInfo& u : session.shaderUniforms()) {
        if (u.name != name || u.documented || u.columns != 1) continue;
        UserUniformValue& v = valueOf(u);
        for (int c = 0; c < v.components && c < int(values.size()); ++c) {
            v.f[size_t(c)] = values[size_t(c)];
            v.i[size_t(c)] = int32_t(values[size_t(c)]);
        }
        sendUniforms(session);
        return true;
    }
    return false;
}

Status ShaderEditor::save() {
    for (auto [path, text] : {std::pair{&vertexPath, &vertexText}, std::pair{&fragmentPath, &fragmentText}}) {
        if (path->empty()) return Error{"save", "no file name given", "type a path in the field"};
        if (Status s = writeWholeFile(*path, *text); !s) return s;
    }
    message_ = "saved " + vertexPath + " and " + fragmentPath;
    return Status::success();
}

Status ShaderEditor::load(Session& session) {
    auto pair = readShaderPair(vertexPath, fragmentPath);
    if (!pair) return pair.error();
    setTexts(*pair);
    applyNow(session);
    message_ = "loaded " + vertexPath + " and " + fragmentPath;
    return Status::success();
}

void ShaderEditor::reset(Session& session) {
    const Lesson* lesson = session.lesson();
    // The lesson's pair, or the course's lit shaders (the editors then show the starter).
    session.setShaderPair(lesson && lesson->shaders ? lesson->shaders : std::nullopt);
    message_.clear();
}

}  // namespace pl::gui
