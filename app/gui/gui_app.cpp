#include "gui/gui_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "data_paths.h"
#include "gui/export.h"
#include "gui/latency_log.h"
#include "gui/panels/line_view_panel.h"
#include "gui/panels/panels.h"
#include "lesson/lesson.h"
#include "study/chart.h"

namespace pl::gui {

namespace {
// imgui_impl_glfw 1.86 fills io.KeysDown by GLFW key code; F1 is GLFW_KEY_F1.
constexpr int kKeyF1 = 290;

double average(std::vector<double>& history, double value) {
    history.push_back(value);
    if (history.size() > 120) history.erase(history.begin());
    double sum = 0;
    for (double v : history) sum += v;
    return sum / double(history.size());
}

// A tab's scrolling area: text wraps at its edge (nothing runs past it).
void beginPanelChild(const char* id) {
    ImGui::BeginChild(id);
    ImGui::PushTextWrapPos(0.0f);
}
void endPanelChild() {
    ImGui::PopTextWrapPos();
    ImGui::EndChild();
}

// A fixed window's start: its type size (presentation mode scales with the
// screen) and text wrapping at its edge.
void beginWindowContent(float fontScale) {
    ImGui::SetWindowFontScale(fontScale);
    ImGui::PushTextWrapPos(0.0f);
}

// A slider or drag held with the mouse (a focused text field is active too, but
// is not a drag: its follow-ups must not wait for it to lose focus).
bool widgetHeld() { return ImGui::IsAnyItemActive() && ImGui::IsMouseDown(ImGuiMouseButton_Left); }

std::array<uint8_t, 4> clearRgba8(const Scene& scene) {
    std::array<uint8_t, 4> c{};
    for (int i = 0; i < 4; ++i) c[size_t(i)] = uint8_t(std::clamp(scene.clearColor[i], 0.0f, 1.0f) * 255.0f + 0.5f);
    return c;
}

void applyStyle(bool presentation, float scale) {
    ImGuiStyle style;
    if (presentation) {
        // High contrast for a projector: black ground, white type, strong borders.
        ImGui::StyleColorsDark(&style);
        style.Colors[ImGuiCol_WindowBg] = ImVec4(0, 0, 0, 1);
        style.Colors[ImGuiCol_ChildBg] = ImVec4(0, 0, 0, 1);
        style.Colors[ImGuiCol_Text] = ImVec4(1, 1, 1, 1);
        style.Colors[ImGuiCol_Border] = ImVec4(1, 1, 1, 0.8f);
        style.Colors[ImGuiCol_Button] = ImVec4(0.15f, 0.3f, 0.7f, 1);
        style.Colors[ImGuiCol_Header] = ImVec4(0.15f, 0.3f, 0.7f, 1);
        style.Colors[ImGuiCol_TableRowBgAlt] = ImVec4(0.12f, 0.12f, 0.12f, 1);
        style.WindowBorderSize = 2.0f;
        style.FrameBorderSize = 1.0f;
    } else {
        ImGui::StyleColorsDark(&style);
    }
    style.ScaleAllSizes(scale);
    ImGui::GetStyle() = style;
}
}  // namespace

std::optional<Tab> parseTab(const std::string& t) {
    if (t == "fragment" || t == "inspector") return Tab::Fragment;
    if (t == "vertices" || t == "vertex") return Tab::Vertices;
    if (t == "raster" || t == "rasterizer") return Tab::Raster;
    if (t == "interpolation") return Tab::Interpolation;
    if (t == "parameters") return Tab::Parameters;
    if (t == "chart") return Tab::Chart;
    if (t == "lesson") return Tab::Lesson;
    if (t == "lines" || t == "line-by-line") return Tab::LineByLine;
    if (t == "shader") return Tab::Shader;
    return std::nullopt;
}

void startWithLesson(GuiStart& start, std::shared_ptr<const Lesson> lesson) {
    start.lessonTitle = lesson->title;
    start.lessonText = lesson->textMarkdown;
    if (!start.tab) {
        const auto& panels = lesson->panels;
        if (panels.empty() || std::find(panels.begin(), panels.end(), "lesson") != panels.end()) {
            start.tab = Tab::Lesson;
        } else {
            for (const std::string& p : panels)
                if (auto t = parseTab(p); t && !start.tab) start.tab = t;
        }
    }
    if (!start.stage && lesson->raw.contains("stepper")) {
        if (auto stage = parsePipelineStage(lesson->stepperStage)) {
            start.stage = stage;
            start.element = lesson->stepperElement;
        }
    }
    start.lesson = std::move(lesson);
}

GuiApp::GuiApp(Session& session, UiFonts fonts, GuiStart start)
    : session_(session), fonts_(std::move(fonts)), start_(std::move(start)) {
    recent_ = RecentFiles(start_.recentFilesPath);
    if (start_.lesson) session_.setLesson(start_.lesson);
    else if (start_.lessonTitle.empty() && start_.lessonText.empty()) showNoLesson();  // started on a file: say so, as a dropped one does
    if (start_.lesson && start_.lesson->shaders) session_.setShaderPair(start_.lesson->shaders);  // its own pair
    presentation_ = presentationWanted_ = start_.presentation;
    requestScale(start_.scale);
    scale_ = scaleWanted_;
    if (start_.tab) tab_ = *start_.tab;
    else if (start_.stage && (*start_.stage == PipelineStage::Vertex)) tab_ = Tab::Vertices;
    else if (start_.stage && (*start_.stage == PipelineStage::Raster)) tab_ = Tab::Raster;
    forcedTab_ = tab_;
    if (start_.pickImage) {
        const int h = session_.settings().height;
        sel_.pick = Pick{start_.pickImage->first, h - 1 - start_.pickImage->second};
    }
    if (start_.stage) sel_.stepping = true;
    sel_.playing = start_.play && sel_.stepping;
    // NaN passes through std::clamp (issue 15): the values the widgets get are finite.
    sel_.stepsPerSecond = std::isfinite(start_.speed) ? std::clamp(start_.speed, 1.0f, 20000.0f) : 60.0f;
    if (!std::isfinite(start_.budget) || start_.budget <= 0) start_.budget = 4.0f;
    budget_ = start_.budget;
    studyRequested_ = start_.runStudy;
    applyStyle(presentation_, scale_);
    loadedScene_ = session_.scene();
    loadedSettings_ = session_.settings();
    if (start_.applyTask >= 0)
        if (Status s = applyTask(start_.applyTask); !s) message_ = s.error->message();
}

GuiApp::~GuiApp() = default;

void GuiApp::requestScale(float scale) {
    // NaN passes through std::clamp, and ImGui asserts on a non-finite font scale.
    scaleWanted_ = std::isfinite(scale) ? std::clamp(scale, kMinUiScale, kMaxUiScale) : 1.0f;
    if (!std::isfinite(scale)) message_ = "UI scale " + std::to_string(scale) + " is not a finite number: using 1";
}

void GuiApp::releaseGl() {
    for (GuiTexture* t : {&chartTex_, &glTex_, &modelTex_, &partialTex_, &diffTex_, &linearTex_, &perspectiveTex_, &heatTex_})
        t->release();
}

void GuiApp::recordRenderTime(double ms) {
    times_.lastRenderMs = ms;
    times_.averageRenderMs = average(renderHistory_, ms);
}

// Once the first frame is rendered: put the stepper where --stage asked,
// following the pick (its fragment, its primitive, that primitive's vertex).
void GuiApp::applyStart() {
    if (startApplied_) return;
    if (start_.stage && !session_.modelHasFrameTrace()) return;
    startApplied_ = true;
    if (!start_.stage) return;
    const Trace& t = session_.model().trace;
    PipelineStage st = *start_.stage;
    Step step = firstStep(t, st);
    if (start_.element >= 0) {
        step.element = start_.element;
    } else if (sel_.pick) {
        if (auto fi = firstFragmentAt(t, sel_.pick->x, sel_.pick->y)) {
            // The fragment the pixel shows (the last to pass the depth test), else the first.
            uint32_t shown = *fi;
            for (uint32_t i = *fi; i < t.frameFragments.size(); ++i)
                if (t.frameFragments[i].x == sel_.pick->x && t.frameFragments[i].y == sel_.pick->y &&
                    reachedColorBuffer(t.frameFragments[i].depthTest))
                    shown = i;
            const FragmentSummary& f = t.frameFragments[shown];
            switch (stepElementOf(st)) {
                case StepElement::Fragment: step.element = int(shown); break;
                case StepElement::Primitive: step.element = int(f.primitive); break;
                case StepElement::Vertex: step.element = int(t.primitive(f.primitive).vertexRecords[0]); break;
            }
        }
    }
    sel_.step = clampStep(t, step);
}

void GuiApp::keyPressed(int keyIndex, bool ctrl, bool shift) { pressedKeys_.push_back({keyIndex, ctrl, shift}); }

void GuiApp::handleKeys() {
    ImGuiIO& io = ImGui::GetIO();
    std::vector<KeyPress> latched;
    latched.swap(pressedKeys_);
    if (io.WantTextInput) return;
    // A key is pressed this frame if ImGui saw it go down, or if the window saw a
    // press that was released again before the frame began (ImGui 1.86 keeps only
    // the key's state at NewFrame: a quick tap between two frames is lost).
    auto pressedWith = [&](ImGuiKey k, bool ctrl, bool shift) {
        const int index = ImGui::GetKeyIndex(k);
        if (ImGui::IsKeyPressed(index) && io.KeyCtrl == ctrl && io.KeyShift == shift) return true;
        for (const KeyPress& p : latched)
            if (p.keyIndex == index && p.ctrl == ctrl && p.shift == shift) return true;
        return false;
    };
    auto pressed = [&](ImGuiKey k) { return pressedWith(k, false, false) || pressedWith(k, false, true); };
    const Trace& t = session_.model().trace;
    const bool canStep = sel_.stepping && session_.modelHasFrameTrace();
    if (canStep) {
        if (pressed(ImGuiKey_RightArrow)) sel_.step = nextStep(t, sel_.step);
        if (pressed(ImGuiKey_LeftArrow)) sel_.step = previousStep(t, sel_.step);
        if (pressed(ImGuiKey_UpArrow) && int(sel_.step.stage) + 1 < kPipelineStageCount)
            sel_.step = firstStep(t, PipelineStage(int(sel_.step.stage) + 1));
        if (pressed(ImGuiKey_DownArrow) && int(sel_.step.stage) > 0)
            sel_.step = firstStep(t, PipelineStage(int(sel_.step.stage) - 1));
        if (pressed(ImGuiKey_Home)) sel_.step = stepAt(t, 0);
        if (pressed(ImGuiKey_End)) sel_.step = lastStep(t);
    }
    if (pressed(ImGuiKey_Space)) {
        if (!sel_.stepping) sel_.stepping = true;
        sel_.playing = !sel_.playing;
    }
    // Escape closes the help, else a menu (ImGui does that), else clears the pick.
    if (pressed(ImGuiKey_Escape) && !ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId)) {
        if (help_) help_ = false;
        else sel_.pick.reset();
    }
    if (ImGui::IsKeyPressed(kKeyF1)) help_ = !help_;
    if (pressedWith(ImGuiKey_Z, true, false)) undo();
    if (pressedWith(ImGuiKey_Z, true, true) || pressedWith(ImGuiKey_Y, true, false)) redo();
    for (int i = 0; i < io.InputQueueCharacters.Size; ++i) {
        ImWchar c = io.InputQueueCharacters[i];
        switch (c) {
            case '?': case 'h': help_ = !help_; break;
            case 's': case 'S': sel_.stepping = !sel_.stepping; sel_.playing = false; break;
            case 'p': case 'P': presentationWanted_ = !presentationWanted_; break;
            case '+': case '=': sel_.stepsPerSecond = std::min(20000.0f, sel_.stepsPerSecond * 2.0f); break;
            case '-': sel_.stepsPerSecond = std::max(1.0f, sel_.stepsPerSecond * 0.5f); break;
            case '1': sel_.view = SceneView::SideBySide; break;
            case '2': sel_.view = SceneView::Gl; break;
            case '3': sel_.view = SceneView::Model; break;
            case '4': sel_.view = SceneView::Difference; break;
            case '[': case ']':  // the Line by line tab's step cursor
                if (tab_ == Tab::LineByLine && session_.lineRecord())
                    if (const shader::ShaderRecord* run = selectedRecord(*session_.lineRecord(), lineState_))
                        stepLineView(lineState_, *run, c == ']' ? 1 : -1);
                break;
            default: break;
        }
    }
}

const study::StudyResult* GuiApp::shownStudy() const {
    const StudyRun* run = session_.study();
    if (!run || run->results.empty()) return nullptr;
    return &run->results[size_t(std::clamp(studyIndex_, 0, int(run->results.size()) - 1))];
}

study::BudgetChoice GuiApp::budgetChoice() const {
    const study::StudyResult* shown = shownStudy();
    if (!shown) return study::BudgetChoice{};
    return study::cheapestWithin(session_.study()->results, shown->scene, double(budget_));
}

void GuiApp::uploadTextures() {
    // The chart: redrawn by core (chartPixels) only when another study or run is shown.
    if (const study::StudyResult* shown = shownStudy();
        shown && (session_.study()->serial != chartSerial_ || studyIndex_ != chartIndex_)) {
        constexpr int kChartW = 720, kChartH = 450;
        chartTex_.upload(kChartW, kChartH, study::chartPixels(study::studyChart(*shown), kChartW, kChartH));
        chartSerial_ = session_.study()->serial;
        chartIndex_ = studyIndex_;
    }
    if (session_.generation() != uploadedGeneration_) {
        const uint64_t uploadsBefore = GuiTexture::uploadCount();
        const RenderResult& m = session_.model();
        modelTex_.upload(m.frame.width, m.frame.height, m.frame.rgba8);
        if (const RenderResult* g = session_.gl()) glTex_.upload(g->frame.width, g->frame.height, g->frame.rgba8);
        const FrameComparison& d = session_.difference();
        if (d.width > 0) diffTex_.upload(d.width, d.height, d.diffImage);
        if (const InterpolationComparison* c = session_.interpolation()) {
            linearTex_.upload(c->linear.width, c->linear.height, c->linear.rgba8);
            perspectiveTex_.upload(c->perspective.width, c->perspective.height, c->perspective.rgba8);
            heatTex_.upload(c->linear.width, c->linear.height, c->heatRgba8);
        }
        uploadedGeneration_ = session_.generation();
        uploadedStep_.reset();
        latencyMark("views uploaded (%d uploads since the last frame)", int(GuiTexture::uploadCount() - uploadsBefore));
    }
    if (sel_.stepping && session_.modelHasFrameTrace() && (!uploadedStep_ || *uploadedStep_ != sel_.step)) {
        Frame partial = partialFrame(session_.model().trace, sel_.step, clearRgba8(session_.scene()));
        partialTex_.upload(partial.width, partial.height, partial.rgba8);
        uploadedStep_ = sel_.step;
        latencyMark("partial frame uploaded");
    }
}

const InspectorView& GuiApp::inspectorView() {
    // The pick the results are for: while a new pick renders, the last one stays up.
    const std::optional<Pick>& pick = session_.renderedPick();
    const bool runs = session_.haveQualifierRuns();
    if (inspectorGeneration_ != session_.generation() || inspectorPick_.has_value() != pick.has_value() ||
        (pick && *inspectorPick_ != *pick) || inspectorRuns_ != runs) {
        InspectorInputs in;
        in.scene = &session_.scene();
        in.model = &session_.model();
        in.gl = session_.glMatchesPick() ? session_.gl() : nullptr;  // GL's probe for this pick follows
        if (runs)
            for (int q = 0; q < 3; ++q) in.underQualifier[q] = &session_.qualifierRuns()[size_t(q)].trace;
        if (pick) {
            in.windowX = pick->x;
            in.windowY = pick->y;
        }
        inspector_ = buildInspectorView(in);
        inspectorGeneration_ = session_.generation();
        inspectorPick_ = pick;
        inspectorRuns_ = runs;
    }
    return inspector_;
}

void GuiApp::frame(float dt) {
    auto t0 = std::chrono::steady_clock::now();
    session_.setHoldFollowUps(true);  // until framePresented()
    // A frame boundary: mode and scale asked for during the last frame apply now,
    // before anything is pushed, and stay fixed until this frame ends.
    if (presentationWanted_ != presentation_ || scaleWanted_ != scale_) {
        presentation_ = presentationWanted_;
        scale_ = scaleWanted_;
        applyStyle(presentation_, scale_);
    }
    ImGui::GetIO().FontGlobalScale = scale_;
    // Presentation type is a fixed share of the screen's height (28 px at 1080
    // lines): what the back row sees does not depend on the projector's resolution.
    windowFontScale_ = presentation_ ? std::clamp(ImGui::GetIO().DisplaySize.y / 1080.0f, 0.6f, 2.0f) : 1.0f;
    handleKeys();
    updateStudentWork();

    // Play: advance by speed · dt steps (several per frame at high speed).
    if (sel_.stepping && sel_.playing && session_.modelHasFrameTrace()) {
        playAccumulator_ += double(dt) * sel_.stepsPerSecond;
        const Trace& t = session_.model().trace;
        size_t n = size_t(playAccumulator_);
        playAccumulator_ -= double(n);
        if (n > 0) {
            size_t i = std::min(stepIndex(t, sel_.step) + n, stepCount(t) - 1);
            sel_.step = stepAt(t, i);
            if (i + 1 == stepCount(t)) sel_.playing = false;
        }
    }
    session_.setWantInterpolation(tab_ == Tab::Interpolation);
    session_.setWantQuotedValues(tab_ == Tab::Lesson);
    shaderEditor_.update(session_, std::chrono::steady_clock::now());
    session_.setWantLineRecord(tab_ == Tab::LineByLine);
    sel_.partialShown = stepTouched_;
    session_.setInteracting(widgetHeld());  // held in the last frame
    session_.update(sel_);
    if (studyRequested_) {
        // Pressed last frame (or --run-study): the study blocks this one frame.
        session_.runStudy();
        studyRequested_ = false;
        if (const StudyRun* run = session_.study()) studyIndex_ = std::clamp(studyIndex_, 0, std::max(0, int(run->results.size()) - 1));
    }
    applyStart();
    if (!ImGui::IsAnyItemActive()) undoOpen_ = false;  // a drag ended: the next change is a new undo step
    if (!sel_.stepping || !session_.modelHasFrameTrace() || !startApplied_) {
        stepTouched_ = haveOpenedStep_ = false;
    } else if (!haveOpenedStep_) {
        openedStep_ = sel_.step;
        haveOpenedStep_ = true;
    } else if (sel_.playing || sel_.step != openedStep_) {
        stepTouched_ = true;
    }
    uploadTextures();
    drawMenuBar();  // in the UI's own type: its controls stay where they are in both modes
    ImFont* const pushedFont = presentation_ && fonts_.large ? fonts_.large : nullptr;
    if (pushedFont) ImGui::PushFont(pushedFont);
    drawLayout();
    drawHelpOverlay(&help_, PanelStyle{presentation_, scale_});
    if (pushedFont) ImGui::PopFont();
    // What this frame's widgets changed (a drag step, a click in a view) goes to
    // the worker now rather than at the next frame's start: the window may sleep
    // until the next input, and the result shows one frame sooner.
    sel_.partialShown = stepTouched_;
    session_.setInteracting(widgetHeld());  // let go in this frame: the follow-ups go now
    session_.update(sel_);
    // A step taken by this frame's widgets (the stepper's buttons, a key) is in
    // this frame's picture too: ImGui draws the textures only at Render().
    uploadTextures();
    times_.lastUiMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    times_.averageUiMs = average(uiHistory_, times_.lastUiMs);
    ++times_.frames;
}

bool GuiApp::framePresented() {
    session_.setHoldFollowUps(false);
    session_.setInteracting(widgetHeld());
    return session_.update(sel_);
}

void GuiApp::drawMenuBar() {
    if (!ImGui::BeginMainMenuBar()) return;
    // Items left to right, each only if it still fits (the bar cannot wrap); the
    // View menu holds everything the bar drops.
    auto fits = [](float w) { return ImGui::GetContentRegionAvail().x >= w + ImGui::GetStyle().ItemSpacing.x; };
    ImGui::TextColored(ImVec4(1, 0.8f, 0.3f, 1), "pipelens");
    drawFileMenu();
    if (ImGui::BeginMenu("View")) {
        bool pres = presentationWanted_;
        if (ImGui::MenuItem("presentation mode (P)", nullptr, &pres)) presentationWanted_ = pres;
        ImGui::SetNextItemWidth(120);
        float scale = scaleWanted_;
        if (ImGui::SliderFloat("UI scale", &scale, kMinUiScale, kMaxUiScale, "%.2f")) requestScale(scale);
        ImGui::MenuItem("keyboard shortcuts (F1, ?)", nullptr, &help_);
        ImGui::EndMenu();
    }
    const float sliderW = 110 * scale_;
    if (fits(sliderW + ImGui::CalcTextSize("scale").x)) {
        ImGui::SetNextItemWidth(sliderW);
        float scale = scaleWanted_;
        if (ImGui::SliderFloat("scale", &scale, kMinUiScale, kMaxUiScale, "UI %.2f×")) requestScale(scale);
    }
    const char* presLabel = presentation_ ? "presentation: on" : "presentation";
    if (fits(buttonWidth(presLabel)) && ImGui::Button(presLabel)) presentationWanted_ = !presentation_;
    if (fits(buttonWidth("help (F1)")) && ImGui::Button("help (F1)")) help_ = !help_;
    if (fits(ImGui::CalcTextSize(session_.label().c_str()).x)) ImGui::TextDisabled("%s", session_.label().c_str());
    // Refreshed with each new result, not every frame: a line that changed every
    // frame made every idle frame differ from the one on screen, and the window
    // draws only frames that differ (frame_skip.h).
    if (timingGeneration_ != session_.generation()) {
        const Timings& tm = session_.timings();
        char timing[160];
        std::snprintf(timing, sizeof timing, "UI %.1f ms (avg %.1f) · draw %.1f ms · model %.0f ms, GL %.0f ms · last change %.0f ms",
                      times_.lastUiMs, times_.averageUiMs, times_.averageRenderMs, tm.modelMs, tm.glMs, tm.latencyMs);
        timingText_ = timing;
        timingGeneration_ = session_.generation();
    }
    if (fits(ImGui::CalcTextSize(timingText_.c_str()).x)) ImGui::TextDisabled("%s", timingText_.c_str());
    ImGui::EndMainMenuBar();
}

void GuiApp::drawTabs(bool presentation) {
    const PanelStyle style{presentation, scale_};
    // Every tab's whole label shows: shorter labels when the full ones do not fit,
    // and smaller type for the tab row if even those do not.
    static const char* const kFull[] = {"Fragment inspector", "Vertices", "Rasterizer", "Interpolation", "Parameters",
                                        "Chart", "Lesson", "Shader", "Line by line"};
    static const char* const kShort[] = {"Fragment", "Vertices", "Raster", "Interp.", "Params", "Chart", "Lesson",
                                         "Shader", "Lines"};
    constexpr int kTabCount = int(sizeof kFull / sizeof kFull[0]);
    auto rowWidth = [](const char* const* labels) {
        float w = 0;
        for (int i = 0; i < kTabCount; ++i) w += buttonWidth(labels[i]) + ImGui::GetStyle().ItemInnerSpacing.x;
        return w;
    };
    const float avail = ImGui::GetContentRegionAvail().x - 4;
    const char* const* labels = rowWidth(kFull) <= avail ? kFull : kShort;
    // (A tenth to spare: the tab bar's own measure of a label runs a little wider.)
    const float labelScale = std::min(1.0f, 0.9f * avail / rowWidth(labels));
    if (!ImGui::BeginTabBar("panels")) return;
    auto tab = [&](Tab which, const char*) {
        // The tab asked for at start (or by a key) is forced for the first frames.
        ImGuiTabItemFlags flags = forceTab_ > 0 && forcedTab_ == which ? ImGuiTabItemFlags_SetSelected : 0;
        char label[48];
        std::snprintf(label, sizeof label, "%s###tab%d", labels[int(which)], int(which));
        ImGui::SetWindowFontScale(windowFontScale_ * labelScale);
        bool open = ImGui::BeginTabItem(label, nullptr, flags);
        ImGui::SetWindowFontScale(windowFontScale_);
        if (open) tab_ = which;
        return open;
    };
    const Trace& trace = session_.model().trace;
    std::optional<uint32_t> primitive;
    if (sel_.stepping && session_.modelHasFrameTrace()) primitive = stepPrimitive(trace, sel_.step);
    const InspectorView& view = inspectorView();
    if (!primitive && !view.fragments.empty()) {
        int k = std::clamp(sel_.fragmentAtPick, 0, int(view.fragments.size()) - 1);
        primitive = view.fragments[size_t(k)].primitive;
    }
    if (tab(Tab::Fragment, "Fragment inspector")) {
        beginPanelChild("frag");
        if (session_.drawsUserPair()) {
            ShaderEditor::drawPickWithUserPair(session_, sel_.pick, style);
        } else {
            // Predict, then reveal (issue 14): the lesson's questions first, and the
            // rows that would answer them without values until answered.
            const PredictAction predicted = drawPredictSection({&predict_, &predictInputs_, sel_.pick.has_value(), style});
            if (predicted.submit >= 0) submitGuess(predicted.submit, predictInputs_[size_t(predicted.submit)].data());
            if (predicted.reveal >= 0) revealPrediction(predicted.reveal);
            const InspectorView masked = predict_.entries().empty() ? InspectorView{} : maskPredicted(view, predict_);
            drawFragmentInspectorPanel({predict_.entries().empty() ? &view : &masked, sel_.pick.has_value(), style}, sel_);
        }
        endPanelChild();
        ImGui::EndTabItem();
    }
    if (tab(Tab::Vertices, "Vertices")) {
        VertexTableInputs in;
        in.trace = &trace;
        in.style = style;
        if (sel_.stepping && session_.modelHasFrameTrace() && stepElementOf(sel_.step.stage) == StepElement::Vertex &&
            sel_.step.element >= 0)
            in.highlighted.push_back(uint32_t(sel_.step.element));
        else if (primitive && *primitive < trace.primitiveCount())
            for (uint32_t r : trace.primitive(*primitive).vertexRecords) in.highlighted.push_back(r);
        drawVertexTablePanel(in);
        ImGui::EndTabItem();
    }
    if (tab(Tab::Raster, "Rasterizer")) {
        beginPanelChild("raster");
        std::optional<Pick> pixel = sel_.pick;
        if (sel_.stepping && session_.modelHasFrameTrace() && stepElementOf(sel_.step.stage) == StepElement::Fragment &&
            sel_.step.element >= 0) {
            const FragmentSummary& f = trace.frameFragments[size_t(sel_.step.element)];
            pixel = Pick{f.x, f.y};
        }
        drawRasterPanel({&trace, &session_.model().frame, primitive, pixel, style});
        endPanelChild();
        ImGui::EndTabItem();
    }
    if (tab(Tab::Interpolation, "Interpolation")) {
        beginPanelChild("interp");
        InterpolationInputs in;
        in.comparison = session_.interpolation();
        in.linear = &linearTex_;
        in.perspective = &perspectiveTex_;
        in.heat = &heatTex_;
        in.runs = &session_.qualifierRuns();
        in.haveRuns = session_.haveQualifierRuns();
        in.pick = sel_.pick;
        in.style = style;
        drawInterpolationPanel(in, sel_);
        endPanelChild();
        ImGui::EndTabItem();
    }
    if (tab(Tab::Parameters, "Parameters")) {
        beginPanelChild("params");
        ParameterInputs in;
        // The panel edits copies; a change is handed to the session, which re-renders.
        Scene scene = session_.scene();
        RenderSettings settings = session_.settings();
        in.scene = &scene;
        in.settings = &settings;
        in.lesson = session_.lesson();
        in.message = &message_;
        in.style = style;
        in.loadedScene = &loadedScene_;
        in.loadedSettings = &loadedSettings_;
        shaderEditor_.drawUniforms(session_, style);  // a user pair's own uniforms first, if any
        if (drawParametersPanel(in)) {
            latencyMark("parameter changed");
            rememberForUndo();
            session_.editScene() = std::move(scene);
            session_.editSettings() = settings;
            modified_ = true;
        }
        endPanelChild();
        ImGui::EndTabItem();
    }
    if (tab(Tab::Chart, "Chart")) {
        beginPanelChild("chart");
        const study::BudgetChoice choice = budgetChoice();
        ChartInputs in;
        in.run = session_.study();
        in.stale = session_.studyStale();
        in.chart = &chartTex_;
        in.choice = &choice;
        in.studyIndex = &studyIndex_;
        in.budget = &budget_;
        in.style = style;
        if (drawChartPanel(in)) studyRequested_ = true;
        endPanelChild();
        ImGui::EndTabItem();
    }
    if (tab(Tab::Lesson, "Lesson")) {
        beginPanelChild("lesson");
        LessonInputs in;
        in.title = start_.lessonTitle;
        in.markdown = start_.lessonText;
        in.sceneNotes = &session_.scene().notes;
        in.lesson = session_.lesson();
        in.appliedTask = appliedTask_;
        in.modified = modified_;
        in.quotedValues = &session_.quotedValues();
        in.shaderCheck = &shaderCheck_.status();
        if (in.lesson) pairToCheck(session_.shaderPair(), *in.lesson, &in.checkPairName);
        in.headingFont = fonts_.large;
        in.style = style;
        const LessonAction action = drawLessonPanel(in);
        if (action.reset) resetToLesson();
        if (action.checkTask >= 0)
            if (Status s = checkTask(action.checkTask); !s) message_ = s.error->message();
        if (action.pickPixel) pick(*action.pickPixel);
        if (action.applyTask >= 0)
            if (Status s = applyTask(action.applyTask); !s) message_ = s.error->message();
        endPanelChild();
        ImGui::EndTabItem();
    }
    if (tab(Tab::Shader, "Shader")) {
        ImGui::PushTextWrapPos(0.0f);
        shaderEditor_.drawTab(session_, style);
        ImGui::PopTextWrapPos();
        ImGui::EndTabItem();
    }
    if (tab(Tab::LineByLine, "Line by line")) {
        beginPanelChild("lines");
        const LineView view = lineView();
        drawLineViewPanel({&view, session_.lineRecord(), sel_.pick.has_value(), session_.busy(), style}, lineState_);
        endPanelChild();
        ImGui::EndTabItem();
    }
    if (forceTab_ > 0) --forceTab_;
    ImGui::EndTabBar();
}

LineView GuiApp::lineView() const {
    LineViewInputs in;
    in.record = session_.lineRecord();
    // GL's probe values are of the same pick (and, for the course's pair, of the same shaders).
    if (session_.gl() && session_.glMatchesPick()) in.glTrace = &session_.gl()->trace;
    in.state = lineState_;
    if (in.record && (in.record->x != lineState_.recordX || in.record->y != lineState_.recordY)) {
        in.state = LineViewState{};  // the panel resets its choices for a new pick
        in.state.vertexStage = lineState_.vertexStage;
    }
    return buildLineView(in);
}

std::array<float, 3> GuiApp::clearColor() {
    constexpr float under[3] = {0.08f, 0.08f, 0.1f};  // the clear colour before the windows lost their background
    const ImVec4 bg = ImGui::GetStyle().Colors[ImGuiCol_WindowBg];
    const float bgRgb[3] = {bg.x, bg.y, bg.z};
    std::array<float, 3> rgb{};
    for (int i = 0; i < 3; ++i) rgb[size_t(i)] = bgRgb[i] * bg.w + under[i] * (1.0f - bg.w);
    return rgb;
}

void GuiApp::drawLayout() {
    ImGuiIO& io = ImGui::GetIO();
    const ImGuiStyle& st = ImGui::GetStyle();
    const float top = ImGui::GetFrameHeight();
    const float W = io.DisplaySize.x, H = io.DisplaySize.y - top;
    const bool pres = presentation_;
    const float leftW = std::floor(W * (pres ? 0.62f : 0.5f));
    // The scene view as tall as its two images need at this width (they are
    // width-bound side by side), the stepper below gets the rest but never less
    // than its controls and a few lines of description.
    const RenderResult& shown = session_.model();
    const float aspect = shown.frame.width > 0 ? float(shown.frame.height) / float(shown.frame.width) : 0.75f;
    const float imageW = (leftW - 2 * st.WindowPadding.x - st.ItemSpacing.x - st.ScrollbarSize) * 0.5f;
    const float line = ImGui::GetTextLineHeightWithSpacing();
    const float sceneNeeds = ImGui::GetFrameHeight() + 2 * st.WindowPadding.y + 2 * ImGui::GetFrameHeightWithSpacing() +
                             line + imageW * aspect + 3.5f * line;
    const float stepperNeeds = 2 * st.WindowPadding.y + ImGui::GetFrameHeight() + 4 * ImGui::GetFrameHeightWithSpacing() +
                               3 * line;
    const float sceneH = std::floor(std::clamp(sceneNeeds, H * 0.6f, std::max(H * 0.6f, H - stepperNeeds)));
    // No background: the window is cleared to it (clearColor).
    const ImGuiWindowFlags fixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoBackground;
    const PanelStyle style{pres, scale_};

    ImGui::SetNextWindowPos(ImVec2(0, top));
    ImGui::SetNextWindowSize(ImVec2(leftW, sceneH));
    if (ImGui::Begin("Scene view", nullptr, fixed)) {
        beginWindowContent(windowFontScale_);
        SceneViewInputs in;
        const RenderResult& m = session_.model();
        in.width = m.frame.width;
        in.height = m.frame.height;
        in.gl = session_.gl() ? &glTex_ : nullptr;
        in.partial = sel_.stepping && session_.modelHasFrameTrace() && stepTouched_;
        in.model = in.partial ? &partialTex_ : &modelTex_;
        in.difference = &diffTex_;
        in.modelTrace = &m.trace;
        in.comparison = session_.gl() ? &session_.difference() : nullptr;
        in.glUnavailable = session_.glError();
        in.updating = session_.busy();
        in.style = style;
        // The lines below the images (the session's error, the message) get their room first.
        if (std::optional<Status> s = traceExport_.takeResult())
            message_ = *s ? "wrote " + traceExportPath_ : s->error->message();
        const float okW = ImGui::CalcTextSize("ok").x + 2 * ImGui::GetStyle().FramePadding.x;
        if (!session_.error().empty())
            in.reservedBelow += ImGui::CalcTextSize(session_.error().c_str(), nullptr, false, ImGui::GetContentRegionAvail().x).y +
                                ImGui::GetStyle().ItemSpacing.y;
        if (!message_.empty()) in.reservedBelow += textAtSpacesHeight(message_, okW);
        const std::optional<Pick> pickBefore = sel_.pick;
        drawSceneViewPanel(in, sel_);
        // A click picked a new pixel: its job (the model's pixel alone, ~1 ms)
        // goes now, with a short bounded wait, so the inspector drawn below in
        // this same frame has the new pick's rows (issue 13: a pick within 20 ms).
        if (sel_.pick != pickBefore) session_.update(sel_);
        if (!session_.error().empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", session_.error().c_str());
        if (!message_.empty()) {
            // Wrapped at spaces (a long path stays whole), "ok" after it only where it fits.
            const ImVec4 messageColor(1, 0.75f, 0.3f, 1);
            textAtSpaces(message_, &messageColor);
            sameLineIfFits(okW);
            if (ImGui::SmallButton("ok")) message_.clear();
        }
        ImGui::PopTextWrapPos();
    }
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(0, top + sceneH));
    ImGui::SetNextWindowSize(ImVec2(leftW, H - sceneH));
    if (ImGui::Begin("Pipeline stepper", nullptr, fixed)) {
        beginWindowContent(windowFontScale_);
        if (session_.drawsUserPair())  // no stage records on the interpreter's path (session_shaders.cpp)
            textAtSpaces("The stepper walks the course's lit shaders stage by stage; your shader pair is drawn "
                         "without stage records. Reset to the lit shaders (Shader tab) to step.");
        else drawStepperPanel({&session_.model().trace, session_.modelHasFrameTrace(), style}, sel_);
        ImGui::PopTextWrapPos();
    }
    ImGui::End();

    ImGui::SetNextWindowPos(ImVec2(leftW, top));
    ImGui::SetNextWindowSize(ImVec2(W - leftW, H));
    if (ImGui::Begin("Inspect", nullptr, fixed | ImGuiWindowFlags_NoTitleBar)) {
        beginWindowContent(windowFontScale_);
        drawTabs(pres);
        ImGui::PopTextWrapPos();
    }
    ImGui::End();
}

}  // namespace pl::gui
