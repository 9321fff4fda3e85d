// Shader checks (issue 14, item 3): a task whose check names a reference pair
// ({"reference": {"vertex", "fragment"}, "test": "match", "tolerance": E})
// renders the learner's pair and the reference on the same scene and compares
// the two frames. The verdict: the same coverage and every colour channel
// within E/255 (E = 1 by default). Where they part, the first differing pixel
// — in reading order: image rows from the top, left to right in each row — is
// reported with both fragments' stories (every value the interpreter recorded
// at that pixel for the learner's pair and for the reference: RecordedFragment).
//
// The model's side runs here (the GLSL interpreter, drawSceneWithInterpreter);
// a caller with a GL engine renders both pairs there too (GlEngine::useShaderPair)
// and judges its frames with the same matchFrames (the CLI does).
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "lesson/lesson.h"
#include "model/scene_shaders.h"
#include "trace/trace.h"
#include "util/error.h"

namespace pl {

constexpr int kDefaultShaderCheckTolerance = 1;  // 1/255 steps: the engines' own agreement bound

struct PixelDifference {
    int imageX = 0, imageY = 0;    // image coordinates (from the top-left), as a lesson's pick
    int windowX = 0, windowY = 0;  // GL window coordinates (from the bottom-left)
    bool studentCovered = false, referenceCovered = false;
    std::array<uint8_t, 4> student{}, reference{};
    int delta = 0;                 // max channel |Δ| in 1/255 steps (where both cover the pixel)
};

struct FrameMatch {
    bool match = false;
    int tolerance = kDefaultShaderCheckTolerance;
    int maxDelta = 0;                  // over pixels both cover
    uint64_t pixelsDiffering = 0;      // coverage differs, or a channel beyond the tolerance
    uint64_t coverageDiffers = 0;
    std::optional<PixelDifference> first;  // the first differing pixel in reading order
};
// Compare the learner's frame with the reference's (same size). Scan order:
// image row 0 (the top, window row height − 1) first, each row left to right.
FrameMatch matchFrames(const Frame& student, const Frame& reference, int tolerance);

// One engine's verdict in words: "matches the reference (max |Δ| 0/255)" or
// "differs at 1240 pixel(s); first at image (12, 40): yours (…), reference (…)".
std::string describeMatch(const FrameMatch& m);

struct ShaderCheckOutcome {
    bool passed = false;
    FrameMatch model;  // the interpreter's frames
    // At the first differing pixel: every fragment shader run there, for each pair.
    std::vector<RecordedFragment> studentStory, referenceStory;
    std::vector<std::string> studentPieces, referencePieces;  // file names the records' pieces index
    std::string detail;
};

bool isShaderCheck(const LessonTask& task);

// The scene and settings of task `index` (the lesson with the task's `set` applied).
Status taskState(const Lesson& lesson, size_t index, Scene& scene, RenderSettings& settings);

// Run shader check `index` with the learner's pair on the model engine. A pair
// that does not compile is an Error naming its file:line (a wrong answer too).
Expected<ShaderCheckOutcome> runShaderTaskCheck(const Lesson& lesson, size_t index, const ShaderPairFiles& student);

// A story as lines: for each fragment at the pixel, each variable's last value
// and the line that assigned it ("  n_dot_l = 0.7071   (lambert.frag:14)").
std::vector<std::string> describeStory(const std::vector<RecordedFragment>& story, const std::vector<std::string>& pieces);

}  // namespace pl
