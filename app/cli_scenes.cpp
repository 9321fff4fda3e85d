#include "cli_scenes.h"

#include <filesystem>
#include <iostream>

#include "data_paths.h"
#include "lesson/lesson.h"
#include "lesson/lesson_check.h"
#include "scene/builtin_scenes.h"

namespace pl::cli {

namespace {

// A lesson id ("05-point-lights"), or a folder or lesson.json holding one.
bool namesLesson(const std::string& arg) {
    std::error_code ec;
    namespace fs = std::filesystem;
    if (arg.empty()) return false;
    if (arg.find('/') == std::string::npos) return fs::is_regular_file(fs::path(lessonDir()) / arg / "lesson.json", ec);
    return fs::is_regular_file(fs::path(arg) / "lesson.json", ec) ||
           (fs::path(arg).filename() == "lesson.json" && fs::is_regular_file(arg, ec));
}

}  // namespace

namespace {

Expected<ResolvedScene> resolveSceneOnly(const std::string& sceneArg, const Options& o) {
    if (!makeBuiltinScene(sceneArg) && namesLesson(sceneArg)) {
        auto lesson = loadLesson(sceneArg, lessonDir());
        if (!lesson) return lesson.error();
        // The lesson's settings take the place of the defaults; the flags go on top.
        ResolvedScene r{std::move(lesson->scene), lesson->settings, lesson->pick, lesson->shaders};
        if (Status s = applyMethodFlags(r.settings, o.methodFlags); !s) return *s.error;
        // A pick made for the lesson's frame size may fall outside another --size.
        if (r.pick && (r.pick->first >= r.settings.width || r.pick->second >= r.settings.height)) r.pick.reset();
        return r;
    }
    auto scene = loadScene(sceneArg);
    if (!scene) return scene.error();
    ResolvedScene r{std::move(*scene), defaultSettingsFor(sceneArg), std::nullopt, std::nullopt};
    if (Status s = applyMethodFlags(r.settings, o.methodFlags); !s) return *s.error;
    return r;
}

}  // namespace

Expected<ResolvedScene> resolveScene(const std::string& sceneArg, const Options& o) {
    if (o.vertexShader.empty() != o.fragmentShader.empty())
        return Error{o.vertexShader.empty() ? "--fragment" : "--vertex", "a shader pair needs both files",
                     "give --vertex FILE and --fragment FILE"};
    auto r = resolveSceneOnly(sceneArg, o);
    if (!r) return r;
    if (!o.vertexShader.empty()) {
        auto pair = readShaderPair(o.vertexShader, o.fragmentShader);
        if (!pair) return pair.error();
        r->shaders = std::move(*pair);
    }
    return r;
}

int runList(const Options&) {
    for (const BuiltinSceneInfo& s : builtinScenes()) std::cout << s.id << "\tscene\t" << s.description << "\n";
    for (const LessonInfo& l : listLessons(lessonDir())) std::cout << l.id << "\tlesson\t" << l.title << "\n";
    return 0;
}

int runCheck(const Options& o) {
    if (o.positional.size() != 1) {
        std::cerr << "pipelens: check: give one lesson (an id from 'pipelens list', or a lesson folder)\n";
        return 2;
    }
    auto lesson = loadLesson(o.positional[0], lessonDir());
    if (!lesson) {
        std::cerr << "pipelens: " << lesson.error().message() << "\n";
        return 1;
    }
    if (Status s = checkQuotedValues(*lesson); !s) {
        std::cerr << "pipelens: " << s.error->message() << "\n";
        return 1;
    }
    for (size_t i = 0; i < lesson->tasks.size(); ++i) {
        auto outcome = runTaskCheck(*lesson, i);
        if (!outcome) {
            std::cerr << "pipelens: " << outcome.error().message() << "\n";
            return 1;
        }
        if (!outcome->passed) {
            std::cerr << "pipelens: " << lesson->lessonFile << ": tasks[" << i << "].check: fails: " << outcome->detail
                      << " (the task's expectation: " << lesson->tasks[i].expectation << ")\n";
            return 1;
        }
    }
    std::cout << "OK " << lesson->id << ": \"" << lesson->title << "\", " << lesson->parameters.size()
              << " parameter(s), " << lesson->tasks.size() << " task(s), every check passes\n";
    return 0;
}

}  // namespace pl::cli
