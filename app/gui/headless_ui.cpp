#include "gui/headless_ui.h"

#include <cfloat>
#include <chrono>
#include <iostream>

#include <GLFW/glfw3.h>  // key codes only: io.KeysDown is indexed as imgui_impl_glfw fills it
#include <backends/imgui_impl_opengl3.h>

#include "data_paths.h"
#include "gl/gl_engine.h"
#include "gui/backend/fonts.h"
#include "gui/backend/gui_gl.h"
#include "gui/backend/osmesa_surface.h"

namespace pl::gui {

void mapGlfwKeys(ImGuiIO& io) {
    const std::pair<ImGuiKey, int> keys[] = {
        {ImGuiKey_Tab, GLFW_KEY_TAB},         {ImGuiKey_LeftArrow, GLFW_KEY_LEFT}, {ImGuiKey_RightArrow, GLFW_KEY_RIGHT},
        {ImGuiKey_UpArrow, GLFW_KEY_UP},      {ImGuiKey_DownArrow, GLFW_KEY_DOWN}, {ImGuiKey_PageUp, GLFW_KEY_PAGE_UP},
        {ImGuiKey_PageDown, GLFW_KEY_PAGE_DOWN}, {ImGuiKey_Home, GLFW_KEY_HOME},   {ImGuiKey_End, GLFW_KEY_END},
        {ImGuiKey_Insert, GLFW_KEY_INSERT},   {ImGuiKey_Delete, GLFW_KEY_DELETE}, {ImGuiKey_Backspace, GLFW_KEY_BACKSPACE},
        {ImGuiKey_Space, GLFW_KEY_SPACE},     {ImGuiKey_Enter, GLFW_KEY_ENTER},   {ImGuiKey_Escape, GLFW_KEY_ESCAPE},
        {ImGuiKey_KeyPadEnter, GLFW_KEY_KP_ENTER}, {ImGuiKey_A, GLFW_KEY_A},      {ImGuiKey_C, GLFW_KEY_C},
        {ImGuiKey_V, GLFW_KEY_V},             {ImGuiKey_X, GLFW_KEY_X},           {ImGuiKey_Y, GLFW_KEY_Y},
        {ImGuiKey_Z, GLFW_KEY_Z},
    };
    for (auto [key, code] : keys) io.KeyMap[key] = code;
}

Expected<std::unique_ptr<HeadlessUi>> HeadlessUi::create(int width, int height, Scene scene, RenderSettings settings,
                                                        const std::string& label, GuiStart start) {
    std::unique_ptr<HeadlessUi> ui(new HeadlessUi);
    ui->width_ = width;
    ui->height_ = height;
    std::string why;
    ui->surface_ = OsmesaSurface::create(width, height, why);
    if (!ui->surface_) return Error{"headless UI", why, "check that libOSMesa is installed"};
    if (!loadGl(OsmesaSurface::procLoader()))
        return Error{"headless UI", "could not load GL entry points for the OSMesa context", "check libOSMesa"};
    // The GL engine draws on the session's worker thread in an OSMesa context of
    // its own (the same entry points as this surface's, so glad's one table serves both).
    GlWorkerContext gl;
    gl.make = [] { return GlEngine::createHeadless(shaderDir()); };
    ui->session_ = std::make_unique<Session>(std::move(gl));
    // Each frame shows the result of its own inputs (screenshots, tests); the
    // latency measurements turn this off.
    ui->session_->setSynchronous(true);
    ui->session_->setScene(std::move(scene), settings, label);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ui->imgui_ = true;
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout is fixed; nothing to remember
    io.DisplaySize = ImVec2(float(width), float(height));
    mapGlfwKeys(io);
    UiFonts fonts = loadUiFonts();
    if (!fonts.message.empty()) std::cerr << "pipelens gui: " << fonts.message << "\n";
    ImGui_ImplOpenGL3_Init("#version 330");
    ui->backend_ = true;
    ui->app_ = std::make_unique<GuiApp>(*ui->session_, fonts, std::move(start));
    return ui;
}

HeadlessUi::~HeadlessUi() {
    if (surface_) surface_->makeCurrent();
    if (app_) app_->releaseGl();
    app_.reset();
    if (backend_) ImGui_ImplOpenGL3_Shutdown();
    if (imgui_) ImGui::DestroyContext();
    if (session_) session_->releaseGl();  // the engine's GL objects, while the context is current
    session_.reset();
    surface_.reset();
}

double HeadlessUi::frame(const std::function<void(ImGuiIO&)>& input, float dt) {
    auto t0 = std::chrono::steady_clock::now();
    ImGuiIO& io = ImGui::GetIO();
    io.DeltaTime = dt;
    io.DisplaySize = ImVec2(float(width_), float(height_));
    if (input) input(io);
    else io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui::NewFrame();
    app_->frame(dt);
    ImGui::Render();
    auto t1 = std::chrono::steady_clock::now();
    const std::array<float, 3> clear = GuiApp::clearColor();
    clearDefaultFramebuffer(width_, height_, clear[0], clear[1], clear[2]);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    readDefaultFramebuffer(1, 1);  // glFinish: the picture is drawn
    auto t2 = std::chrono::steady_clock::now();
    app_->framePresented();
    app_->recordRenderTime(std::chrono::duration<double, std::milli>(t2 - t1).count());
    return std::chrono::duration<double, std::milli>(t2 - t0).count();
}

std::vector<uint8_t> HeadlessUi::pixels() const { return readDefaultFramebuffer(width_, height_); }

}  // namespace pl::gui
