// A lesson: data, not code (lessons/NN-slug/lesson.json + lesson.md + scene data).
// Loading validates everything and reports a bad lesson with file, field and reason.
// The format is documented in lessons/README.md.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "shader_pair.h"
#include "render_settings.h"
#include "scene/scene.h"
#include "util/error.h"

namespace pl {

// A value the learner may change, with its range: `path` names what it sets
// ("lights[0].intensity", "lights[1].position", "material.alpha", "ambient",
// "camera.eye", "settings.brdf", "settings.qualifiers.uv", "scene.segments" …).
struct LessonParameter {
    std::string path;
    std::string label;
    std::string kind;           // "float", "vec3", "color", "choice", "int"
    double min = 0.0, max = 1.0, step = 0.0;
    std::vector<std::string> choices;  // for "choice"
};

// A "try this" task: what to set, and what the learner should see — in words,
// and as a check a test can run.
struct LessonTask {
    std::string title;
    std::string instruction;        // "Move the light twice as far away."
    std::string expectation;        // "β at the picked fragment drops to a quarter."
    nlohmann::json set;             // {path: value, …} applied on top of the lesson
    nlohmann::json check;           // machine-checkable form of the expectation (lessons/README.md)
    // A shader check (issue 14): check = {"reference": {"vertex", "fragment"}, "test": "match", …};
    // the reference pair, files in the lesson's folder read at load through the fence.
    std::optional<ShaderPairFiles> reference;
};

// "Predict, then reveal" (issue 14): a quantity of the picked fragment the
// inspector hides until the learner has typed a guess (or pressed reveal).
struct LessonPrediction {
    std::string quantity;   // a fragment.* check quantity, "fragment.light[0].beta.r"
    std::string prompt;     // "What is β of the key light here?"
    double tolerance = 0.05;  // a guess within this relative error counts as close
};

struct Lesson {
    std::string id;          // the folder name, "05-point-lights"
    std::string folder;      // absolute path
    std::string title;
    std::string textMarkdown;  // lesson.md, equations included
    Scene scene;               // built and with the lesson's camera, lights, material applied
    RenderSettings settings;
    std::vector<std::string> panels;   // which panels open: "scene", "stepper", "vertices", "raster",
                                       // "fragment", "interpolation", "parameters", "lesson", "chart"
    std::string stepperStage = "vertex";  // where the stepper starts
    int stepperElement = 0;
    std::optional<std::pair<int, int>> pick;  // picked pixel, image coordinates (top-left origin)
    std::vector<LessonParameter> parameters;
    std::vector<LessonTask> tasks;
    std::vector<LessonPrediction> predictions;  // lesson.json "predict"
    nlohmann::json raw;        // the lesson file as read, for tools

    // Additions (issue 4): the shader files it names (in shaders/), and the file
    // paths messages are reported against.
    std::string vertexShader = "lit.vert";
    std::string fragmentShader = "lit.frag";
    // Set when the lesson names a pair of its own (files in its folder, read
    // through the fence): the CLI's render/inspect/compare draw with it on both
    // engines; for a lesson whose tasks check the learner's shader it is the starter pair.
    std::optional<ShaderPairFiles> shaders;
    std::string lessonFile;    // folder + "/lesson.json"
    std::string textFile;      // folder + "/lesson.md"

    const LessonParameter* parameter(const std::string& path) const;
};

struct LessonInfo {
    std::string id;
    std::string title;
};

// Lessons in lessonDir() (or `dir`), sorted by id. Folders that fail to load are
// skipped here; `check` reports them.
std::vector<LessonInfo> listLessons(const std::string& dir);

// Every folder in dir holding a lesson.json (loadable or not), sorted: for `check`
// and the tests.
std::vector<std::string> lessonFolders(const std::string& dir);

// Load and validate lessons/ID (an id, or a path to a lesson folder or lesson.json).
Expected<Lesson> loadLesson(const std::string& idOrPath, const std::string& lessonsDir);

// Set one parameter by path (as LessonParameter::path) on a scene and settings.
// Out-of-range or malformed values are an Error naming the path; nothing changes then.
// The range checked here is what the path can take at all (an intensity ≥ 0,
// segments ≥ 3); applyLessonParameter adds the lesson's own range.
Status applyParameter(Scene& scene, RenderSettings& settings, const std::string& path, const nlohmann::json& value);

// As applyParameter, and the path must be one of the lesson's parameters and the
// value inside its min..max (or one of its choices).
Status applyLessonParameter(const Lesson& lesson, Scene& scene, RenderSettings& settings,
                            const std::string& path, const nlohmann::json& value);

// A task's `set` ({path: value, …}) through applyLessonParameter; all or nothing.
Status applyTaskSet(const Lesson& lesson, Scene& scene, RenderSettings& settings, const nlohmann::json& set);

// The current value at a parameter path, as JSON (number, [x,y,z] or string);
// null for an unknown path.
nlohmann::json parameterValue(const Scene& scene, const RenderSettings& settings, const std::string& path);

}  // namespace pl
