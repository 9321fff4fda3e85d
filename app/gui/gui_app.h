// The front end, independent of where it is shown: one call per frame lays out
// the panels, handles the keys, and hands each panel what it shows. The GLFW
// window (gui_window.cpp) and the headless OSMesa runner (gui_headless.cpp)
// both drive it between ImGui::NewFrame and ImGui::Render.
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "gui/backend/fonts.h"
#include "gui/backend/gui_gl.h"
#include "gui/export.h"
#include "gui/inspector_view.h"
#include "gui/line_view.h"
#include "gui/recent_files.h"
#include "gui/session.h"
#include "gui/student_work.h"
#include "gui/shader_editor.h"
#include "trace/trace_steps.h"

namespace pl::gui {

// The UI scale's range (1 = 16 px type); --scale and the sliders are held to it.
constexpr float kMinUiScale = 0.75f, kMaxUiScale = 2.0f;

enum class Tab : int { Fragment, Vertices, Raster, Interpolation, Parameters, Chart, Lesson, Shader, LineByLine };
std::optional<Tab> parseTab(const std::string& text);

struct GuiStart {
    std::optional<std::pair<int, int>> pickImage;  // image coordinates (top-left origin)
    std::optional<PipelineStage> stage;            // start stepping at this stage
    int element = -1;                              // and this element (−1: follow the pick)
    std::optional<Tab> tab;
    bool presentation = false;
    bool play = false;                             // start the stepper playing
    float speed = 60.0f;                           // steps per second
    float scale = 1.0f;
    std::string lessonTitle, lessonText;           // shown in the lesson panel
    std::shared_ptr<const Lesson> lesson;          // its parameters, when a lesson is open
    bool runStudy = false;                         // run the chart's study on the first frame
    float budget = 4.0f;                           // the chart's error budget
    int applyTask = -1;                            // apply this lesson task on the first frame (--apply-task)
    std::string recentFilesPath;                   // File ▸ open recent, kept here ("" : this session only)
};

// What a lesson says about the window it opens: its text, the tab (its text if
// its `panels` list it or list none, else the first listed tab; an explicit
// start.tab stays), where the stepper starts (its `stepper` field), its parameters.
void startWithLesson(GuiStart& start, std::shared_ptr<const Lesson> lesson);

struct FrameTimes {
    double lastUiMs = 0;       // building the UI (panels, textures, any re-render)
    double averageUiMs = 0;    // over the last 120 frames
    double lastRenderMs = 0;   // set by the runner: ImGui draw + swap/finish
    double averageRenderMs = 0;
    int frames = 0;
};

class GuiApp {
public:
    GuiApp(Session& session, UiFonts fonts, GuiStart start);
    ~GuiApp();

    // Build this frame's UI (ImGui::NewFrame has been called). dt in seconds.
    void frame(float dt);
    void recordRenderTime(double ms);
    // The frame is on screen (or was not drawn): the follow-up jobs held during it
    // (Session::setHoldFollowUps) go now. The window and the headless runner call it.
    // True: a result was taken meanwhile, and the next frame should come at once.
    bool framePresented();
    // A key press seen by the window (GLFW key code and modifiers), for the
    // shortcuts: handled in the next frame even if released before it.
    void keyPressed(int keyIndex, bool ctrl, bool shift);
    // Files dropped on the window: the first .gltf/.glb is loaded.
    void dropFiles(const std::vector<std::string>& paths);
    // Delete the GL textures (call with the context current, before it goes).
    void releaseGl();

    bool quitRequested() const { return quit_; }
    // The colour to clear the window to before the UI is drawn (rgb, 0–1): the
    // three tiled windows' background (WindowBg) as it would blend over the old
    // clear colour. The tiled windows draw no background of their own
    // (ImGuiWindowFlags_NoBackground): llvmpipe blended their ~0.9 M pixels at
    // 1280×720 every frame, more than half of a UI frame's pixels (issue 13),
    // where a clear costs next to nothing.
    static std::array<float, 3> clearColor();
    const Selection& selection() const { return sel_; }
    const FrameTimes& times() const { return times_; }
    // What the fragment inspector shows now (the --dump-inspector text).
    const InspectorView& inspectorView();
    // The pick the inspector drawn last is for, and the step the model view's
    // partial frame holds (issue 13: both follow an input within its frame).
    const std::optional<Pick>& inspectedPick() const { return inspectorPick_; }
    const std::optional<Step>& shownStep() const { return uploadedStep_; }
    float uiScale() const { return scale_; }
    bool presentation() const { return presentation_; }
    // Ask for presentation mode on or off / another UI scale; applied when the next frame starts.
    void requestPresentation(bool on) { presentationWanted_ = on; }
    void requestScale(float scale);
    // Open a tab (as a key or --tab would); the tab shown now.
    void showTab(Tab tab) {
        forcedTab_ = tab;
        forceTab_ = 2;
    }
    Tab tab() const { return tab_; }
    // Pick a pixel (GL window coordinates), as a click in the scene view would.
    void pick(Pick p) {
        sel_.pick = p;
        sel_.fragmentAtPick = 0;
    }
    const std::string& message() const { return message_; }
    // What the chart panel shows: the study shown and core's answer for the budget.
    const study::StudyResult* shownStudy() const;
    study::BudgetChoice budgetChoice() const;
    float budget() const { return budget_; }
    // The lesson's task `index`: its set (applyTaskSet) on top of the lesson as
    // loaded; the pick stays. An error (no lesson, no such task, a value out of
    // range) changes nothing.
    Status applyTask(int index);
    // Back to the scene and settings as loaded.
    void resetToLesson();
    int appliedTask() const { return appliedTask_; }

    // Desktop controls. Undo / redo step through the scene and settings as they
    // were before each change (a drag is one change); Ctrl+Z, Ctrl+Shift+Z (or Ctrl+Y).
    void undo();
    void redo();
    size_t undoDepth() const { return undo_.size(); }
    size_t redoDepth() const { return redo_.size(); }
    // Open another lesson in this window (File ▸ open lesson).
    Status openLesson(const std::string& id);
    // Write what the window shows: the GL and model views as `prefix`-gl.png and
    // `prefix`-model.png, the inspector as JSON, the model's frame trace as JSON.
    Status exportViews(const std::string& prefix);
    Status exportInspector(const std::string& path);
    Status exportFrameTrace(const std::string& path);
    // The same off the UI thread (the File menu's): its result shows as the message when done.
    void startFrameTraceExport(const std::string& path);
    bool exportRunning() const { return traceExport_.running(); }
    const std::vector<std::string>& recentFiles() const { return recent_.paths(); }
    const std::string& lessonTitle() const { return start_.lessonTitle; }  // what the Lesson tab heads
    // The Line by line tab: its choices (fragment, stage, step, iterations) and what it shows now.
    LineViewState& lineViewState() { return lineState_; }
    LineView lineView() const;

    // The learner's work (issue 14; gui_app_student.cpp). A shader task's check:
    // Session::shaderPair() (the Shader tab's), else the lesson's own pair,
    // against the task's reference, on a thread of its own; the Lesson tab shows it.
    Status checkTask(int index);
    void waitForShaderCheck();
    const ShaderCheckStatus& shaderCheck() const { return shaderCheck_.status(); }
    // Predict, then reveal: the lesson's predictions at the current pick, a
    // guess scored against the model's value there, or a plain reveal.
    const PredictSession& predictions() const { return predict_; }
    void submitGuess(int index, const std::string& text);
    void revealPrediction(int index);
    // What the inspector panel shows: inspectorView() with predicted values hidden.
    InspectorView shownInspectorView();
    ShaderEditor& shaderEditor() { return shaderEditor_; }  // the Shader tab's texts and uniform values

private:
    void handleKeys();
    struct KeyPress {
        int keyIndex;  // io.KeysDown index (GLFW key code)
        bool ctrl, shift;
    };
    std::vector<KeyPress> pressedKeys_;  // from the window, since the last frame
    void drawFileMenu();
    // The Lesson tab's title and text when no lesson is open (a glTF file, a built-in scene).
    void showNoLesson();
    // Before the scene or settings change: keep them for undo (once per drag).
    void rememberForUndo();
    struct Snapshot {
        Scene scene;
        RenderSettings settings;
        int appliedTask = -1;
    };
    std::vector<Snapshot> undo_, redo_;
    void restoreSnapshot(std::vector<Snapshot>& from, std::vector<Snapshot>& to);
    bool undoOpen_ = false;  // a drag in progress has its snapshot already
    RecentFiles recent_;  // glTF files opened, newest first (kept between sessions: recent_files.h)
    char openPath_[1024] = {};         // the File menu's path field
    void applyStart();
    void uploadTextures();
    void drawMenuBar();
    void drawLayout();
    void drawTabs(bool presentation);

    Session& session_;
    UiFonts fonts_;
    GuiStart start_;
    bool startApplied_ = false;
    Selection sel_;
    // What this frame is drawn with, and what a key, the menu or a button asked
    // for: a request is applied at the next frame boundary (frame()'s start), so
    // the font pushed for a frame is the one popped at its end.
    bool presentation_ = false, presentationWanted_ = false;
    float scale_ = 1.0f, scaleWanted_ = 1.0f;
    float windowFontScale_ = 1.0f;  // presentation type relative to the screen height
    // Stepping shows the partial frame only once the user moved the step (or
    // played): until then the model side shows the finished frame.
    Step openedStep_;
    bool stepTouched_ = false, haveOpenedStep_ = false;
    bool help_ = false;
    bool quit_ = false;
    Tab tab_ = Tab::Fragment;
    Tab forcedTab_ = Tab::Fragment;
    int forceTab_ = 2;  // frames left to force forcedTab_
    double playAccumulator_ = 0;
    std::string message_;  // a dropped file's error, a rejected parameter
    BackgroundExport traceExport_;  // File ▸ export frame trace, off the UI thread
    std::string traceExportPath_;

    // The scene and settings as loaded (the lesson's, with the command line's
    // flags), for the lesson panel's tasks and reset.
    Scene loadedScene_;
    RenderSettings loadedSettings_;
    int appliedTask_ = -1;
    bool modified_ = false;

    // The chart panel: which study of the run is shown, the budget, core's chart as a texture.
    int studyIndex_ = 0;
    float budget_ = 4.0f;
    bool studyRequested_ = false;
    GuiTexture chartTex_;
    int chartSerial_ = -1, chartIndex_ = -1;

    GuiTexture glTex_, modelTex_, partialTex_, diffTex_, linearTex_, perspectiveTex_, heatTex_;
    uint64_t uploadedGeneration_ = ~uint64_t(0);
    std::string timingText_;                      // the menu bar's timings, refreshed per result
    uint64_t timingGeneration_ = ~uint64_t(0);
    std::optional<Step> uploadedStep_;

    ShaderEditor shaderEditor_;  // the Shader tab (issue 14)

    InspectorView inspector_;
    uint64_t inspectorGeneration_ = ~uint64_t(0);
    std::optional<Pick> inspectorPick_;
    bool inspectorRuns_ = false;

    // Issue 14: shader checks and predictions (gui_app_student.cpp).
    void updateStudentWork();
    ShaderCheckJob shaderCheck_;
    PredictSession predict_;
    const Lesson* predictLesson_ = nullptr;
    std::vector<std::array<char, 96>> predictInputs_;
    LineViewState lineState_;

    FrameTimes times_;
    std::vector<double> uiHistory_, renderHistory_;
};

}  // namespace pl::gui
