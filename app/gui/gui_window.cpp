#include "gui/gui_window.h"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <vector>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "data_paths.h"
#include "gl/gl_engine.h"
#include "gui/backend/fonts.h"
#include "gui/backend/glx_engine_context.h"
#include "gui/backend/gui_gl.h"
#include "gui/frame_skip.h"
#include "gui/key_taps.h"
#include "gui/latency_log.h"
#include "gui/session.h"

namespace pl::gui {

namespace {
std::vector<std::string> gDropped;  // filled by the drop callback, drained each frame
GuiApp* gApp = nullptr;              // for the key callback, while the window runs

void onDrop(GLFWwindow*, int count, const char** paths) {
    for (int i = 0; i < count; ++i) gDropped.emplace_back(paths[i]);
}

void onGlfwError(int, const char*) {}

// Installed before ImGui's backend, which calls it after its own: presses reach
// the app even when released before the next frame.
KeyTaps gKeyTaps;  // presses released before the next frame, held for one (key_taps.h)
void onKey(GLFWwindow*, int key, int, int action, int mods) {
    if (gApp && action == GLFW_PRESS && key >= 0 && key < 512)
        gApp->keyPressed(key, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0);
    if (action == GLFW_PRESS) gKeyTaps.pressed(key);
}

// Installed before ImGui's backend, which chains them: the input's arrival, for
// the latency log (latency_log.h) only.
bool gButtonDown = false;
void onMouseButton(GLFWwindow*, int button, int action, int) {
    gButtonDown = action == GLFW_PRESS;
    latencyMark("glfw button %d %s", button, action == GLFW_PRESS ? "press" : "release");
}
void onCursor(GLFWwindow*, double x, double y) {
    if (gButtonDown) latencyMark("glfw motion %.0f %.0f", x, y);
}

constexpr std::chrono::milliseconds kBusyFrameGap{50};

// The window's picture may be lost (uncovered, resized): the next frame is drawn
// even if its draw data is the one on screen.
FrameSkipper gSkipper;
void onRefresh(GLFWwindow*) { gSkipper.forceNext(); }

// ImGui (1.86) saw a button down in the last frame that GLFW already has up: the
// press and its release came together, and the release is ImGui's next frame.
bool mouseReleaseOwed(GLFWwindow* window) {
    bool owed = false;
    for (int b = 0; b < 3; ++b) owed |= ImGui::GetIO().MouseDown[b] && glfwGetMouseButton(window, b) != GLFW_PRESS;
    return owed;
}

// The latency log names the windows whose draw lists differ from the last frame's
// (what made a frame differ from the one on screen).
void logChangedLists(const ImDrawData& data) {
    static std::vector<uint64_t> last;
    std::vector<uint64_t> now;
    for (int l = 0; l < data.CmdListsCount; ++l) {
        ImDrawData one = data;
        one.CmdLists = data.CmdLists + l;
        one.CmdListsCount = 1;
        now.push_back(drawDigest(one, 0));
        if (l >= int(last.size()) || last[size_t(l)] != now.back())
            latencyMark("draw list %d (%s) changed", l, data.CmdLists[l]->_OwnerName);
    }
    last = std::move(now);
}

GlProcLoader glfwLoader() { return reinterpret_cast<GlProcLoader>(&glfwGetProcAddress); }
}  // namespace

bool windowSystemAvailable() {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) return false;
    glfwTerminate();
    return true;
}

int runWindow(const WindowOptions& o, Scene scene, RenderSettings settings, GuiStart start) {
    glfwSetErrorCallback(onGlfwError);
    if (!glfwInit()) {
        std::cerr << "pipelens gui: GLFW could not initialise the window system\n";
        return 1;
    }
    // GL 4.5 core: the GL engine's shaders are GLSL 4.50 and draw in this context.
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    GLFWwindow* window = glfwCreateWindow(o.width, o.height, ("pipelens — " + o.label).c_str(), nullptr, nullptr);
    if (!window) {
        std::cerr << "pipelens gui: could not open a GL 4.5 core window (the headless commands still work: "
                     "pipelens gui SCENE --screenshot out.png)\n";
        glfwTerminate();
        return 1;
    }
    glfwMakeContextCurrent(window);
    glfwSwapInterval(1);
    glfwSetDropCallback(window, onDrop);
    glfwSetKeyCallback(window, onKey);
    glfwSetWindowRefreshCallback(window, onRefresh);
    if (latencyLogOn()) {
        glfwSetMouseButtonCallback(window, onMouseButton);
        glfwSetCursorPosCallback(window, onCursor);
    }
    if (!loadGl(glfwLoader())) {
        std::cerr << "pipelens gui: could not load GL entry points\n";
        glfwDestroyWindow(window);
        glfwTerminate();
        return 1;
    }
    // The GL engine draws on the session's worker thread, in a context of its
    // own: the UI never waits for it. First choice: a context on a display
    // connection of its own, whose llvmpipe rasterizer is not the UI's
    // (glx_engine_context.h); else a hidden GLFW window's context beside the UI's.
    // Both load the same (GLX) entry points into glad's one table.
    glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    GLFWwindow* engineWindow = glfwCreateWindow(16, 16, "pipelens GL engine", nullptr, nullptr);
    glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
    const bool shareRasterizer = std::getenv("PIPELENS_GL_SHARED_RASTERIZER") != nullptr;  // (to measure the difference)
    GlWorkerContext gl;
    auto own = std::make_shared<std::unique_ptr<GlxEngineContext>>();  // made and ended on the worker
    gl.make = [own, engineWindow, shareRasterizer]() -> Expected<std::unique_ptr<GlEngine>> {
        std::string why;
        if (!shareRasterizer) *own = GlxEngineContext::create(why);
        if (*own) return GlEngine::createInCurrentContext(GlxEngineContext::loader(), shaderDir());
        if (!engineWindow) return Error{"GL engine", "could not open a second GL 4.5 context for the GL engine", ""};
        glfwMakeContextCurrent(engineWindow);
        return GlEngine::createInCurrentContext(glfwLoader(), shaderDir());
    };
    gl.done = [own] {
        if (*own) own->reset();
        else glfwMakeContextCurrent(nullptr);
    };

    {
        Session session(std::move(gl));
        session.setOnResult([] { glfwPostEmptyEvent(); });
        session.setScene(std::move(scene), settings, o.label);
        UiFonts fonts;
        {
            IMGUI_CHECKVERSION();
            ImGui::CreateContext();
            ImGui::GetIO().IniFilename = nullptr;
            fonts = loadUiFonts();
            if (!fonts.message.empty()) std::cerr << "pipelens gui: " << fonts.message << "\n";
        }
        // install_callbacks = true; the drop callback above is ours (ImGui installs none for drops).
        ImGui_ImplGlfw_InitForOpenGL(window, true);
        ImGui_ImplOpenGL3_Init("#version 330");
        {
            GuiApp app(session, fonts, start);
            gApp = &app;
            auto last = std::chrono::steady_clock::now();
            auto lastPresented = last;
            int frame = 0;
            // Measuring only: PIPELENS_FRAME_SPLIT (with the latency log) finishes GL before
            // the swap; PIPELENS_NO_FRAME_SKIP draws every frame, as before frame_skip.h.
            const bool splitFrames = latencyLogOn() && std::getenv("PIPELENS_FRAME_SPLIT") != nullptr;
            const bool frameSkipOff = std::getenv("PIPELENS_NO_FRAME_SKIP") != nullptr;
            bool resultNotShown = false;  // framePresented() took a result
            bool keyReleaseOwed = false;  // a key tap is held down for this frame (key_taps.h)
            while (!glfwWindowShouldClose(window) && !app.quitRequested()) {
                // Idle: wait for input (the UI redraws only when something happens);
                // playing: redraw continuously.
                // Idle or rendering on the worker: sleep until input arrives or the
                // worker's result does (it posts an empty event); no redraws in between.
                // A press and its release seen in one frame: ImGui (1.86) sees the button
                // down in that frame and up only in the next, where a button fires —
                // so the next frame comes at once, not at the next event or timeout
                // (a click on the stepper's ▶ showed its step 250 ms late).
                const bool atOnce = mouseReleaseOwed(window) || resultNotShown || keyReleaseOwed;
                resultNotShown = false;
                if (app.selection().playing || frame < 3 || atOnce) glfwPollEvents();
                else if (app.shaderEditor().pending())  // an edit's debounce ends: wake for it
                    glfwWaitEventsTimeout(app.shaderEditor().secondsUntilDue(std::chrono::steady_clock::now()));
                else glfwWaitEventsTimeout(0.25);
                // While the worker renders, input redraws at most every kBusyFrameGap (50 ms):
                // a drag moves the mouse every ~16 ms, and each UI frame (~14 ms of
                // llvmpipe) takes the cores the render needs. The result itself wakes
                // a frame at once (the worker posts an empty event).
                while (!atOnce && session.busy() && !session.resultReady() && !app.selection().playing &&
                       std::chrono::steady_clock::now() - lastPresented < kBusyFrameGap)
                    glfwWaitEventsTimeout(
                        std::chrono::duration<double>(kBusyFrameGap - (std::chrono::steady_clock::now() - lastPresented)).count());
                if (!gDropped.empty()) {
                    app.dropFiles(gDropped);
                    gDropped.clear();
                }
                latencyMark("frame %d start", frame);
                auto now = std::chrono::steady_clock::now();
                float dt = std::chrono::duration<float>(now - last).count();
                last = now;
                ImGui_ImplOpenGL3_NewFrame();
                ImGui_ImplGlfw_NewFrame();
                keyReleaseOwed = gKeyTaps.apply(ImGui::GetIO(), [window](int k) { return glfwGetKey(window, k) == GLFW_PRESS; });
                ImGui::NewFrame();
                app.frame(dt);
                ImGui::Render();
                latencyMark("frame %d built", frame);
                // A frame whose draw data and textures are those on screen is not drawn
                // again (frame_skip.h): an idle window's 250 ms wake-ups and input that
                // changes nothing cost the build alone, not ~11 ms of llvmpipe and the X copy.
                ImDrawData* drawData = ImGui::GetDrawData();
                // A frame whose release is owed is not drawn either: the next frame comes at
                // once and is the click's (FrameSkipper).
                const bool releaseNext = mouseReleaseOwed(window);
                const bool draw = frameSkipOff ||
                                  gSkipper.shouldDraw(drawDigest(*drawData, GuiTexture::uploadCount()), releaseNext);
                if (latencyLogOn()) logChangedLists(*drawData);
                if (latencyLogOn()) {
                    const DrawStats st = drawStatsOf(*drawData);
                    latencyMark("frame %d %s: lists %d draw calls %d vertices %d indices %d texture changes %d "
                                "clip changes %d pixels %.0f", frame, draw ? "drawn" : releaseNext ? "skipped (release next)" : "skipped", st.lists, st.commands,
                                st.vertices, st.indices, st.textureChanges, st.clipChanges, st.pixelsCovered);
                }
                if (draw) {
                    auto t0 = std::chrono::steady_clock::now();
                    int fw = 0, fh = 0;
                    glfwGetFramebufferSize(window, &fw, &fh);
                    const std::array<float, 3> clear = GuiApp::clearColor();
                    clearDefaultFramebuffer(fw, fh, clear[0], clear[1], clear[2]);
                    ImGui_ImplOpenGL3_RenderDrawData(drawData);
                    if (splitFrames) {  // measuring: llvmpipe's drawing apart from the swap's copy
                        finishGl();
                        latencyMark("frame %d rasterized", frame);
                    }
                    glfwSwapBuffers(window);
                    lastPresented = std::chrono::steady_clock::now();
                    latencyMark("frame %d presented", frame);
                    app.recordRenderTime(std::chrono::duration<double, std::milli>(lastPresented - t0).count());
                }
                // The follow-up jobs held while the frame was drawn go now; a result taken
                // meanwhile is not on screen yet: the next frame comes at once.
                resultNotShown = app.framePresented();
                if (o.frames > 0 && ++frame >= o.frames) break;
                if (o.frames == 0) ++frame;
            }
            if (o.printTimes) {
                const FrameTimes& t = app.times();
                std::cout << "frame times at " << o.width << "x" << o.height << " over " << t.frames
                          << " frames: UI build avg " << t.averageUiMs << " ms, ImGui draw + swap avg "
                          << t.averageRenderMs << " ms; last model render " << session.timings().modelMs
                          << " ms, GL " << session.timings().glMs << " ms\n";
            }
            gApp = nullptr;
            app.releaseGl();
        }
        ImGui_ImplOpenGL3_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        session.releaseGl();  // the worker ends; its engine goes with its context
    }
    if (engineWindow) glfwDestroyWindow(engineWindow);
    glfwDestroyWindow(window);
    glfwTerminate();
    return 0;
}

}  // namespace pl::gui
