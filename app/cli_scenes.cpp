#include "cli_scenes.h"

#include <filesystem>
#include <iostream>

#include "data_paths.h"
#include "lesson/lesson.h"
#include "lesson/lesson_check.h"
#include "lesson/shader_check.h"
#include "gl/gl_engine.h"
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
    if (!scene) {
        // A mistyped lesson id lands here too ("05-lighting"): name the lessons as well.
        Error e = scene.error();
        if (!makeBuiltinScene(sceneArg) && e.what.rfind("unknown scene", 0) == 0) {
            std::string lessons;
            for (const LessonInfo& l : listLessons(lessonDir())) lessons += (lessons.empty() ? "" : ", ") + l.id;
            if (!lessons.empty()) {
                e.what = "unknown scene or lesson: neither a built-in scene id, a lesson nor a .gltf/.glb file";
                e.hint += "; lessons: " + lessons + " (`pipelens list` lists both)";
            }
        }
        return e;
    }
    RenderSettings settings = defaultSettingsFor(sceneArg);
    settings.exposure = scene->exposure;  // a glTF file's own (candela lights); --exposure goes on top
    ResolvedScene r{std::move(*scene), settings, std::nullopt, std::nullopt};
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

namespace {

// The GL side of a shader check: both pairs drawn by llvmpipe, judged as the
// model's frames are (matchFrames). Empty when there is no GL here.
Expected<std::optional<FrameMatch>> glShaderCheck(const Lesson& lesson, size_t index, const ShaderPairFiles& student,
                                                  std::unique_ptr<GlEngine>& gl, bool& glMissing) {
    if (!gl && !glMissing) {
        auto made = GlEngine::createHeadless(shaderDir());
        if (!made) {
            glMissing = true;
            std::cerr << "note: no OpenGL here (" << made.error().message() << "): shader checks run on the model only\n";
        } else {
            gl = std::move(*made);
        }
    }
    if (!gl) return std::optional<FrameMatch>{};
    Scene scene;
    RenderSettings settings;
    if (Status s = taskState(lesson, index, scene, settings); !s) return *s.error;
    auto draw = [&](const ShaderPairFiles& pair) -> Expected<Frame> {
        if (Status s = gl->useShaderPair(&pair); !s) return *s.error;
        auto r = gl->render(scene, settings, TraceRequest::off());
        if (!r) return r.error();
        return std::move(r->frame);
    };
    auto yours = draw(student);
    auto reference = yours ? draw(*lesson.tasks[index].reference) : Expected<Frame>(yours.error());
    (void)gl->useShaderPair(nullptr);
    if (!yours) return Error{"your shader (GL)", yours.error().message(), ""};
    if (!reference) return Error{"the reference (GL)", reference.error().message(), ""};
    return std::optional<FrameMatch>{
        matchFrames(*yours, *reference, lesson.tasks[index].check.value("tolerance", kDefaultShaderCheckTolerance))};
}

}  // namespace

int runCheck(const Options& o) {
    if (o.positional.size() != 1) {
        std::cerr << "pipelens: check: give one lesson (an id from 'pipelens list', or a lesson folder)\n";
        return 2;
    }
    if (o.vertexShader.empty() != o.fragmentShader.empty()) {
        std::cerr << "pipelens: " << (o.vertexShader.empty() ? "--fragment" : "--vertex")
                  << ": a shader pair needs both files (give --vertex FILE and --fragment FILE)\n";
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
    // The learner's pair for shader checks: --vertex/--fragment, else the lesson's starter.
    std::optional<ShaderPairFiles> student = lesson->shaders;
    size_t shaderTasks = 0;
    for (const LessonTask& t : lesson->tasks) shaderTasks += isShaderCheck(t) ? 1 : 0;
    if (!o.vertexShader.empty()) {
        if (shaderTasks == 0) {
            std::cerr << "pipelens: " << lesson->lessonFile << ": no task checks a shader pair, so --vertex/--fragment "
                      << "have nothing to be checked against\n";
            return 1;
        }
        auto pair = readShaderPair(o.vertexShader, o.fragmentShader);
        if (!pair) {
            std::cerr << "pipelens: " << pair.error().message() << "\n";
            return 1;
        }
        student = std::move(*pair);
    }
    std::unique_ptr<GlEngine> gl;
    bool glMissing = false;
    for (size_t i = 0; i < lesson->tasks.size(); ++i) {
        const std::string task = lesson->lessonFile + ": tasks[" + std::to_string(i) + "]";
        if (isShaderCheck(lesson->tasks[i])) {
            auto outcome = runShaderTaskCheck(*lesson, i, *student);
            if (!outcome) {
                std::cerr << "pipelens: " << task << " (\"" << lesson->tasks[i].title << "\"): " << outcome.error().message() << "\n";
                return 1;
            }
            auto glMatch = glShaderCheck(*lesson, i, *student, gl, glMissing);
            if (!glMatch) {
                std::cerr << "pipelens: " << task << ": " << glMatch.error().message() << "\n";
                return 1;
            }
            const bool glPassed = !*glMatch || (*glMatch)->match;
            if (outcome->passed && glPassed) {
                std::cout << "task " << i + 1 << " \"" << lesson->tasks[i].title << "\": right: " << outcome->detail;
                if (*glMatch) std::cout << "; GL (llvmpipe): " << describeMatch(**glMatch);
                std::cout << "\n";
                continue;
            }
            std::cerr << "pipelens: " << task << " (\"" << lesson->tasks[i].title << "\"): not yet: your "
                      << std::filesystem::path(student->fragmentName).filename().string() << " "
                      << (outcome->passed ? "matches on the model but not on GL" : "does not match the reference") << "\n  "
                      << outcome->detail << "\n";
            if (*glMatch) std::cerr << "  GL (llvmpipe): " << describeMatch(**glMatch) << "\n";
            if (outcome->model.first) {
                std::cerr << "  yours at that pixel (model):\n";
                for (const std::string& l : describeStory(outcome->studentStory, outcome->studentPieces)) std::cerr << l << "\n";
                std::cerr << "  the reference at that pixel (model):\n";
                for (const std::string& l : describeStory(outcome->referenceStory, outcome->referencePieces)) std::cerr << l << "\n";
            }
            std::cerr << "  the task: " << lesson->tasks[i].instruction << "\n";
            return 1;
        }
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
