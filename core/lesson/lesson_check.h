// Running a lesson's "try this" checks and the numbers its text quotes, with the
// model engine. The vocabulary (quantities, tests) is in lessons/README.md.
//
//   quantity  fragment.light[0].beta.x   the visible fragment at the picked pixel
//             pixel.fragments            fragments that reached the picked pixel
//             frame.covered              pixels covered in the whole frame
//             frame.max:light[0].specularCosine   a fragment field over the frame
//             difference.max             |Δ| (1/255) between the task and `against`
//             light[0].covered           1 if the pixel light 0 projects to is covered
//             study.segments             the tessellation core/study's cheapestWithin picks for `budget`
//   test      ratio | equal | greater | less   (the task against the lesson as loaded)
//             at-least | at-most | near        (the task against `value`)
// Two libraries share this header: validateCheck, equations() and the text tags
// are in pipelens_lesson (lesson_vocabulary.cpp, no renderer); the rest needs
// the model engine and is in pipelens_lesson_check (lesson_check.cpp).
#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "lesson/lesson.h"
#include "trace/trace.h"
#include "util/error.h"

namespace pl {

// A quantity name, parsed (the grammar is in lessons/README.md).
struct QuantitySpec {
    enum class Scope { Fragment, Pixel, Frame, Difference, LightCovered, Study };
    Scope scope = Scope::Fragment;
    std::string field;     // fragment: "light.beta", "color", "varying.uv" …; pixel/frame/difference: the name
    int light = -1;        // light[i]
    int component = -1;    // .x/.r … ; −1: every component
    int components = 1;    // how many the field has
};
Expected<QuantitySpec> parseQuantity(const std::string& quantity);

// Whether `check` is well formed (names a known quantity and test with the
// fields that test needs). `where` prefixes the messages ("…/lesson.json: tasks[0].check").
Status validateCheck(const nlohmann::json& check, const std::string& where);

struct CheckOutcome {
    bool passed = false;
    std::vector<double> baseline;  // the quantity in the lesson as loaded (empty for value tests)
    std::vector<double> value;     // the quantity with the task's `set` applied
    std::string detail;            // "fragment.light[0].beta.x: 0.601 against 2.40, ratio 0.2504 (wanted 0.25 ± 0.01)"
};

// Measure a quantity on a scene and settings (the model engine). `pick` is the
// picked pixel in image coordinates; `against` the second state for difference.*;
// `budget` the error budget of study.* (1/255 colour steps).
Expected<std::vector<double>> measureQuantity(const std::string& quantity, const Scene& scene,
                                              const RenderSettings& settings,
                                              std::optional<std::pair<int, int>> pick,
                                              const Scene* againstScene, const RenderSettings* againstSettings,
                                              std::optional<double> budget = std::nullopt);

// A fragment.* quantity read from a trace the caller has (the GUI's model
// result at the pick): the visible fragment at window pixel (x, y), as
// measureQuantity reads it. Predict, then reveal compares guesses with it.
Expected<std::vector<double>> fragmentQuantityAt(const std::string& quantity, const Trace& trace, int windowX, int windowY);

// study.segments, in the open: the segments tried and the frame the error is
// measured on (small, so a check takes about a second).
constexpr int kStudyCheckSegments[] = {8, 16, 32, 64, 128, 256};
constexpr int kStudyCheckWidth = 320, kStudyCheckHeight = 240, kStudyCheckRuns = 3;

// Run task `index` of the lesson: apply its set, measure, compare.
Expected<CheckOutcome> runTaskCheck(const Lesson& lesson, size_t index);

// Tags in lesson.md, checked against the code:
//   an equation line ending in  "[eq:NAME]"  must read exactly as kEquations' NAME;
//   "<!-- value QUANTITY = NUMBER ± TOL -->"  is measured on the lesson as loaded.
struct EquationInfo {
    const char* name;
    const char* text;      // as the lesson writes it
    bool evaluatedByCode;  // false: the course notes' literal form, shown for comparison
    const char* where;     // the code that evaluates it
};
const std::vector<EquationInfo>& equations();

struct TextTag {
    int line = 0;
    std::string kind;      // "eq" or "value"
    std::string name;      // equation name, or quantity
    std::string text;      // the equation as written, or the number
    double number = 0.0, tolerance = 0.0;
};
// The tags of a lesson text; malformed tags are an Error naming lesson.md:line.
Expected<std::vector<TextTag>> textTags(const std::string& markdown, const std::string& file);

// Validate the equation tags (names known, text verbatim) — part of loadLesson.
Status checkEquationTags(const std::string& markdown, const std::string& file);
// Measure every value tag on the lesson as loaded.
Status checkQuotedValues(const Lesson& lesson);

}  // namespace pl
