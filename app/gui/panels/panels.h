// The panels. Each draws what it is given — a const trace or frame, textures,
// the current selection — and changes only the selection (or, for the
// parameters panel, the scene and settings it is handed). None runs an engine
// or computes pipeline math: values come from the trace or from core.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <imgui.h>

#include "compare/frame_compare.h"
#include "gui/backend/gui_gl.h"
#include "gui/inspector_view.h"
#include "gui/session.h"
#include "gui/student_work.h"
#include "render_settings.h"
#include "scene/scene.h"
#include "trace/trace.h"
#include "trace/trace_steps.h"

namespace pl {
struct Lesson;
}

namespace pl::gui {

// Colours the panels share: roles of values, and the pick marker.
struct PanelStyle {
    bool highContrast = false;
    float scale = 1.0f;  // 1 = 16 px type
};
ImVec4 roleColor(const std::string& role, const PanelStyle& style);

// Layout helpers that keep everything inside the panel (no text is ever cut off
// by its window or table column; the clipping walk in tests/gui_headless_test.cpp
// checks it):
// SameLine when an item `nextWidth` wide still fits on this line, else a new line.
void sameLineIfFits(float nextWidth);
// The width of a button / a checkbox / a radio button with this label.
float buttonWidth(const char* label);
float checkboxWidth(const char* label);
// Buttons that act on the press, as a media player's transport does, not on the
// release (ImGui's default): a click's press and release reach ImGui in two
// frames, so a release button shows its effect a whole UI frame later (issue 13:
// a step within one frame). With `repeat` they fire again while held, at the
// keyboard's repeat delay and rate: hold ▶ to step on.
bool pressButton(const char* label, bool repeat = false);
bool pressArrowButton(const char* id, ImGuiDir dir, bool repeat = false);
// ImGui::SliderFloat with a fine mode: Ctrl pressed while the slider is dragged
// narrows its range ten times around the value it has then (in log space for a
// logarithmic slider), the grab staying under the mouse, so the mouse moves the
// value ten times more finely; Ctrl let go, the whole range is back. (Ctrl held
// at the click is ImGui's own: type a value.)
bool sliderFloatFine(const char* label, float* v, float min, float max, const char* format = "%.3f",
                     ImGuiSliderFlags flags = 0);
// Text wrapped at its spaces only: ImGui's own wrapping also breaks after '.' and
// ',', which splits a number ("-2." / "0629"). Null colour: the text colour.
void textAtSpaces(const std::string& text, const ImVec4* color = nullptr);
// The height textAtSpaces(text) takes at the current type and content width, with
// `trailingWidth` more on its last line (an "ok" button put there by sameLineIfFits):
// for a panel that must leave room for text drawn after it.
float textAtSpacesHeight(const std::string& text, float trailingWidth = 0.0f);
// The same for printf-style text (ImGui::Text's arguments).
void textAtSpacesf(const char* format, ...) IM_FMTARGS(1);
// The words textAtSpaces has drawn wider than their line (ImGui then breaks them
// inside, at a '.' or ','), the first 16 since the last clear(): the clipping walk expects none.
std::vector<std::string>& wordsSplitByWrap();
// BeginChild with the type size of the window it is in: ImGui 1.86 scales a child's
// type by its own and its parent's window scale only, so a child of a child showed
// presentation mode's large font unscaled (the Line by line source, twice too big).
bool beginChildKeepingType(const char* id, ImVec2 size = ImVec2(0, 0), bool border = false);
// The width of the widest space-free word of `text` (a column must be at least that).
float widestWord(const std::string& text);

// Where a Frame-sized image sits on screen, for picking and overlays.
struct ImagePlacement {
    ImVec2 topLeft{0, 0}, size{0, 0};
    int width = 0, height = 0;  // the frame's size in pixels
    // GL window coordinates (y up, pixel centres at +0.5) to the screen.
    ImVec2 toScreen(float xWindow, float yWindow) const {
        return ImVec2(topLeft.x + xWindow / float(width) * size.x, topLeft.y + (1.0f - yWindow / float(height)) * size.y);
    }
};
// Draw a frame texture (row 0 at the bottom) at `size`; returns its placement.
ImagePlacement drawFrameImage(const GuiTexture& texture, int width, int height, ImVec2 size);
// The pixel under the mouse if the last image was clicked, in GL window coordinates.
std::optional<Pick> clickedPixel(const ImagePlacement& image);
void drawPickMarker(const ImagePlacement& image, const Pick& pick);

// Scene view: GL and model side by side, one of them, or the difference.
struct SceneViewInputs {
    const GuiTexture* gl = nullptr;
    const GuiTexture* model = nullptr;  // the partial frame once stepping has moved
    bool partial = false;               // `model` is the frame as it stood after the current step
    const GuiTexture* difference = nullptr;
    int width = 0, height = 0;
    const Trace* modelTrace = nullptr;  // overlays: the current vertex / primitive / fragment
    const FrameComparison* comparison = nullptr;
    std::string glUnavailable;          // why there is no GL image, if not
    bool updating = false;              // newer images are being rendered; these are the last ones
    float reservedBelow = 0;            // the height of what the caller draws below (its message line)
    PanelStyle style;
};
void drawSceneViewPanel(const SceneViewInputs& in, Selection& selection);

// Pipeline stepper: stages in order, element by element.
struct StepperInputs {
    const Trace* trace = nullptr;  // the model's trace; Frame granularity while stepping
    bool haveFrameTrace = false;
    PanelStyle style;
};
void drawStepperPanel(const StepperInputs& in, Selection& selection);

// Vertex table: object → world → view → clip → NDC → window, with the matrices.
struct VertexTableInputs {
    const Trace* trace = nullptr;
    std::vector<uint32_t> highlighted;  // vertex records to mark (current vertex, picked triangle)
    int scrollTo = -1;
    PanelStyle style;
};
void drawVertexTablePanel(const VertexTableInputs& in);

// Rasterizer close-up around one pixel and one primitive.
struct RasterInputs {
    const Trace* trace = nullptr;
    const Frame* frame = nullptr;           // the model's image, for context colours
    std::optional<uint32_t> primitive;      // the primitive being looked at
    std::optional<Pick> pixel;              // the pixel whose edge functions are shown
    PanelStyle style;
};
void drawRasterPanel(const RasterInputs& in);

// Fragment inspector: every fragment at the pick, the shading equation filled in.
struct InspectorInputsUi {
    const InspectorView* view = nullptr;
    bool havePick = false;
    PanelStyle style;
};
void drawFragmentInspectorPanel(const InspectorInputsUi& in, Selection& selection);

// Interpolation comparison: linear against perspective-correct.
struct InterpolationInputs {
    const InterpolationComparison* comparison = nullptr;
    const GuiTexture* linear = nullptr;
    const GuiTexture* perspective = nullptr;
    const GuiTexture* heat = nullptr;
    const std::array<QualifierRun, 3>* runs = nullptr;  // smooth, noperspective, flat at the pick
    bool haveRuns = false;
    std::optional<Pick> pick;
    PanelStyle style;
};
void drawInterpolationPanel(const InterpolationInputs& in, Selection& selection);

// Chart: the speed/accuracy study of the scene — core's chart (error against
// time per frame, Pareto front ringed) as a texture, the table of methods, and
// the cheapest within the budget the slider sets.
struct ChartInputs {
    const StudyRun* run = nullptr;      // null: no study yet
    bool stale = false;                 // the scene or settings changed since it ran
    const GuiTexture* chart = nullptr;  // chartPixels of the selected study
    const study::BudgetChoice* choice = nullptr;
    int* studyIndex = nullptr;          // which of run->results is shown
    float* budget = nullptr;
    PanelStyle style;
};
// Returns true when the user asked to run the study.
bool drawChartPanel(const ChartInputs& in);

// Parameters: returns true when the scene or settings changed (both engines re-render).
struct ParameterInputs {
    Scene* scene = nullptr;
    RenderSettings* settings = nullptr;
    const Lesson* lesson = nullptr;
    std::string* message = nullptr;  // where a rejected lesson value is explained
    // The scene and settings as loaded: a lesson parameter's "reset" goes back to its value there.
    const Scene* loadedScene = nullptr;
    const RenderSettings* loadedSettings = nullptr;
    PanelStyle style;
};
bool drawParametersPanel(const ParameterInputs& in);

// Lesson text (markdown-ish: headings, paragraphs, lists, equations kept as written).
// Below the text, the lesson's "try this" tasks: each with an apply button (its
// `set` on top of the lesson as loaded) and one reset back to the lesson.
struct LessonInputs {
    std::string title;
    std::string markdown;
    const std::vector<std::string>* sceneNotes = nullptr;
    const Lesson* lesson = nullptr;  // its tasks, when a lesson is open
    int appliedTask = -1;            // the task now applied, −1 for none
    bool modified = false;           // the scene or settings differ from the lesson as loaded
    // The text's quoted values (<!-- value … --> tags, in text order) measured at
    // the current pick; a number that differs from the one written is replaced.
    const std::vector<std::vector<double>>* quotedValues = nullptr;
    // Shader checks (issue 14): the last check's status, and whose pair a check runs on.
    const ShaderCheckStatus* shaderCheck = nullptr;
    std::string checkPairName;
    ImFont* headingFont = nullptr;
    PanelStyle style;
};
// What the user asked for in the lesson panel.
struct LessonAction {
    int applyTask = -1;  // apply this task's set
    bool reset = false;  // back to the lesson as loaded
    int checkTask = -1;  // run this shader task's check
    std::optional<Pick> pickPixel;  // "pick that pixel": the check's first difference
};
LessonAction drawLessonPanel(const LessonInputs& in);

// Predict, then reveal (issue 14): the lesson's questions about the picked
// fragment, each with a field for the guess, "guess" and "reveal"; once
// answered, how far off the guess was. Drawn above the fragment inspector,
// whose rows for a hidden quantity show no value (maskPredicted).
struct PredictInputs {
    const PredictSession* predictions = nullptr;
    std::vector<std::array<char, 96>>* inputs = nullptr;  // one text field per entry
    bool havePick = false;
    PanelStyle style;
};
struct PredictAction {
    int submit = -1;  // score the text in inputs[submit]
    int reveal = -1;
};
PredictAction drawPredictSection(const PredictInputs& in);

// The keyboard shortcuts, as a help overlay.
struct Shortcut {
    const char* keys;
    const char* what;
};
const std::vector<Shortcut>& shortcuts();
void drawHelpOverlay(bool* open, const PanelStyle& style);

}  // namespace pl::gui
