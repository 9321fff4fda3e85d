// The front end's desktop commands: lesson tasks and reset, undo/redo, opening
// another lesson or a dropped / recent glTF file, and the exports of File ▸.
// (gui_app.cpp lays out the frame; these change what it shows.)
#include <algorithm>
#include <functional>

#include "data_paths.h"
#include "gui/export.h"
#include "gui/gui_app.h"
#include "gui/panels/panels.h"
#include "lesson/lesson.h"
#include "model/model_engine.h"

namespace pl::gui {

Status GuiApp::applyTask(int index) {
    const Lesson* lesson = session_.lesson();
    if (!lesson) return Error{"task " + std::to_string(index + 1), "no lesson is open", "open a lesson to try its tasks"};
    if (index < 0 || index >= int(lesson->tasks.size()))
        return Error{"task " + std::to_string(index + 1), "no such task",
                     "the lesson has " + std::to_string(lesson->tasks.size()) + " task(s)"};
    Scene scene = loadedScene_;
    RenderSettings settings = loadedSettings_;
    if (Status s = applyTaskSet(*lesson, scene, settings, lesson->tasks[size_t(index)].set); !s) return s;
    rememberForUndo();
    undoOpen_ = false;
    session_.editScene() = std::move(scene);
    session_.editSettings() = settings;
    appliedTask_ = index;
    modified_ = true;
    return Status::success();
}

void GuiApp::resetToLesson() {
    rememberForUndo();
    undoOpen_ = false;
    session_.editScene() = loadedScene_;
    session_.editSettings() = loadedSettings_;
    appliedTask_ = -1;
    modified_ = false;
}

void GuiApp::rememberForUndo() {
    if (undoOpen_) return;
    undo_.push_back({session_.scene(), session_.settings(), appliedTask_});
    if (undo_.size() > 100) undo_.erase(undo_.begin());
    redo_.clear();
    undoOpen_ = true;
}

// Undo and redo are one move: the current state goes onto `to`, the newest of
// `from` becomes current.
void GuiApp::restoreSnapshot(std::vector<Snapshot>& from, std::vector<Snapshot>& to) {
    if (from.empty()) return;
    to.push_back({session_.scene(), session_.settings(), appliedTask_});
    Snapshot& s = from.back();
    session_.editScene() = std::move(s.scene);
    session_.editSettings() = s.settings;
    appliedTask_ = s.appliedTask;
    from.pop_back();
    undoOpen_ = false;
    modified_ = true;
}

void GuiApp::undo() { restoreSnapshot(undo_, redo_); }

void GuiApp::redo() { restoreSnapshot(redo_, undo_); }

Status GuiApp::openLesson(const std::string& id) {
    auto lesson = loadLesson(id, lessonDir());
    if (!lesson) return lesson.error();
    GuiStart start;
    start.scale = scaleWanted_;
    start.presentation = presentationWanted_;
    if (lesson->pick) start.pickImage = lesson->pick;
    Scene scene = lesson->scene;
    RenderSettings settings = lesson->settings;
    startWithLesson(start, std::make_shared<const Lesson>(std::move(*lesson)));
    session_.setScene(std::move(scene), settings, id);
    session_.setLesson(start.lesson);
    session_.setShaderPair(start.lesson->shaders);  // its own pair, or the lit shaders
    start_ = start;
    startApplied_ = false;
    sel_ = Selection{};
    if (start.pickImage) sel_.pick = Pick{start.pickImage->first, settings.height - 1 - start.pickImage->second};
    sel_.stepping = start.stage.has_value();
    loadedScene_ = session_.scene();
    loadedSettings_ = settings;
    appliedTask_ = -1;
    modified_ = false;
    undo_.clear();
    redo_.clear();
    if (start.tab) showTab(*start.tab);
    message_ = "opened lesson " + id;
    return Status::success();
}

Status GuiApp::exportViews(const std::string& prefix) {
    if (Status s = writeFramePng(prefix + "-model.png", session_.model().frame); !s) return s;
    if (const RenderResult* g = session_.gl())
        if (Status s = writeFramePng(prefix + "-gl.png", g->frame); !s) return s;
    return Status::success();
}

Status GuiApp::exportInspector(const std::string& path) {
    const std::optional<Pick>& pick = session_.renderedPick();
    const int h = session_.settings().height;
    return writeJsonFile(path, inspectorViewJson(inspectorView(), pick ? pick->x : -1, pick ? h - 1 - pick->y : -1));
}

Status GuiApp::exportFrameTrace(const std::string& path) {
    if (session_.modelHasFrameTrace()) return writeFrameTraceJson(path, session_.model().trace);
    auto r = session_.frameTrace(sel_.pick);
    if (!r) return r.error();
    return writeFrameTraceJson(path, r->trace);
}

void GuiApp::startFrameTraceExport(const std::string& path) {
    std::function<Status()> work;
    if (session_.modelHasFrameTrace()) {
        // The trace in hand, copied (its records are made from the shared scene).
        work = [trace = session_.model().trace, path] { return writeFrameTraceJson(path, trace); };
    } else {
        // Rendered on the export's thread from a snapshot of the scene as it is now.
        const std::optional<Pick> pick = sel_.pick;
        work = [scene = std::make_shared<const Scene>(session_.scene()), settings = session_.settings(),
                request = pick ? TraceRequest::frame(pick->x, pick->y) : TraceRequest::frame(), path]() -> Status {
            auto r = renderModel(scene, settings, request);
            if (!r) return r.error();
            return writeFrameTraceJson(path, r->trace);
        };
    }
    if (!traceExport_.start(std::move(work))) return;
    traceExportPath_ = path;
    message_ = "exporting the frame trace to " + path + "…";
}

void GuiApp::dropFiles(const std::vector<std::string>& paths) {
    for (const std::string& p : paths) {
        std::string lower = p;
        std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
        bool gltf = lower.size() > 5 && (lower.rfind(".gltf") == lower.size() - 5 || lower.rfind(".glb") == lower.size() - 4);
        if (!gltf) {
            message_ = p + ": not a .gltf or .glb file (the scene is unchanged)";
            continue;
        }
        Status s = session_.loadSceneFile(p);
        message_ = s ? "loaded " + p : s.error->message() + " — the previous scene stays";
        if (s) {
            sel_.pick.reset();
            sel_.step = Step{};
            // The file is no lesson: the Lesson tab says so instead of showing the old one.
            start_.lesson.reset();
            showNoLesson();
            loadedScene_ = session_.scene();
            loadedSettings_ = session_.settings();
            appliedTask_ = -1;
            modified_ = false;
            undo_.clear();
            redo_.clear();
            if (Status saved = recent_.add(p); !saved) message_ += "; " + saved.error->message();
        }
        return;
    }
}

void GuiApp::showNoLesson() {
    const std::string& label = session_.label();
    std::string lower = label;
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    const bool file = lower.find(".gltf") != std::string::npos || lower.find(".glb") != std::string::npos;
    start_.lessonTitle = label;
    start_.lessonText = file ? "No lesson is open: this is the file " + label +
                                   ". Its notes (what the loader used and ignored) are below. Open a lesson from the File menu."
                             : "No lesson is open: this is the scene " + label + ". Open a lesson from the File menu.";
}

void GuiApp::drawFileMenu() {
    if (!ImGui::BeginMenu("File")) return;
    if (ImGui::BeginMenu("open lesson")) {
        for (const LessonInfo& l : listLessons(lessonDir()))
            if (ImGui::MenuItem((l.id + "  " + l.title).c_str()))
                if (Status s = openLesson(l.id); !s) message_ = s.error->message();
        ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("open recent", !recent_.paths().empty())) {
        for (const std::string& r : std::vector<std::string>(recent_.paths()))
            if (ImGui::MenuItem(r.c_str())) dropFiles({r});
        ImGui::EndMenu();
    }
    ImGui::SetNextItemWidth(280 * scale_);
    // Enter in the field opens the file as the button does; either closes the menu
    // (a menu left open over the views took the next click to close it).
    const bool entered = ImGui::InputTextWithHint("##path", ".gltf / .glb path (or drop a file)", openPath_,
                                                  sizeof openPath_, ImGuiInputTextFlags_EnterReturnsTrue);
    ImGui::SameLine();
    if ((ImGui::Button("open") || entered) && openPath_[0]) {
        dropFiles({std::string(openPath_)});
        ImGui::CloseCurrentPopup();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("undo", "Ctrl+Z", false, !undo_.empty())) undo();
    if (ImGui::MenuItem("redo", "Ctrl+Shift+Z", false, !redo_.empty())) redo();
    ImGui::Separator();
    // Exports go to the working folder, named after the scene; the message names the folder.
    const std::string base = exportPrefix(session_.label());
    auto report = [&](const Status& s, const std::string& what) { message_ = s ? "wrote " + what : s.error->message(); };
    if (ImGui::MenuItem("export views (PNG)")) report(exportViews(base), base + "-gl.png and " + base + "-model.png");
    if (ImGui::MenuItem("export inspector (JSON)")) report(exportInspector(base + "-inspector.json"), base + "-inspector.json");
    if (ImGui::MenuItem("export frame trace (JSON)", nullptr, false, !traceExport_.running()))
        startFrameTraceExport(base + "-trace.json");
    ImGui::Separator();
    if (ImGui::MenuItem("quit")) quit_ = true;
    ImGui::EndMenu();
}

}  // namespace pl::gui
