// The GL engine: the real GLSL in shaders/ on OpenGL (OSMesa llvmpipe headless,
// or the app's own context). It fills the same Trace as the model engine:
// vertices from transform feedback, and for a picked pixel the values the
// fragment shader computed, from a probe buffer written only at that pixel.
// No ImGui here; no other module makes gl* calls.
#pragma once
#include <memory>
#include <string>

#include "engine.h"
#include "render_settings.h"
#include "scene/scene.h"
#include "util/error.h"

namespace pl {

using GlProcLoader = void* (*)(const char* name);

class GlEngine {
public:
    // Makes its own OSMesa GL 4.5 core context (no window, no display needed).
    static Expected<std::unique_ptr<GlEngine>> createHeadless(const std::string& shaderDir);
    // Uses the caller's current context (the app's GLFW window); `load` is e.g.
    // glfwGetProcAddress. The caller keeps the context current while calling render.
    static Expected<std::unique_ptr<GlEngine>> createInCurrentContext(GlProcLoader load,
                                                                      const std::string& shaderDir);
    ~GlEngine();

    // Draw the scene at settings.width × settings.height; fills frame (RGBA8 +
    // depth24) and trace (vertices always when request.any(); fragments for the
    // picked pixel when request is Pixel; Frame granularity records vertices and
    // primitives but fragments only for request.pixelX/Y if set).
    Expected<RenderResult> render(const Scene& scene, const RenderSettings& settings,
                                  const TraceRequest& request);

    std::string rendererName() const;  // GL_RENDERER / GL_VERSION

    struct Impl;
private:
    explicit GlEngine(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace pl
