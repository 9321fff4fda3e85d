// The GL engine: the real GLSL in shaders/ on OpenGL (OSMesa llvmpipe headless,
// or the app's own context). It fills the same Trace as the model engine:
// vertices from transform feedback, and for a picked pixel the values the
// fragment shader computed, from a probe buffer written only at that pixel
// (shaders/probe.glsl). No ImGui here; no other module makes gl* calls.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "engine.h"
#include "gl/gl_context.h"
#include "render_settings.h"
#include "scene/scene.h"
#include "shader_pair.h"
#include "util/error.h"

namespace pl {

class GlEngine {
public:
    // Makes its own OSMesa GL 4.5 core context (no window, no display needed).
    static Expected<std::unique_ptr<GlEngine>> createHeadless(const std::string& shaderDir);
    // Uses the caller's current context (the app's GLFW window); `load` is e.g.
    // glfwGetProcAddress. The caller keeps the context current while calling render.
    static Expected<std::unique_ptr<GlEngine>> createInCurrentContext(GlProcLoader load,
                                                                      const std::string& shaderDir);
    ~GlEngine();

    // Draw the scene at settings.width × settings.height into an off-screen
    // framebuffer (RGBA8 colour, 24-bit depth) and read it back into frame
    // (rgba8, depth24, coverage: 1 where a fragment passed the depth test,
    // counted exactly with the stencil buffer).
    // trace, when request.any(): every vertex from transform feedback, counts.
    // Fragments for request.pixelX/Y when the request is Pixel, or Frame with a
    // pixel set: every fragment that reached it (depth-test losers included),
    // in draw order, with its primitive and light terms. Primitives are only
    // those seen at that pixel. What GL cannot show is said in trace.notes.
    // A shader that fails to compile returns an Error naming file and line.
    Expected<RenderResult> render(const Scene& scene, const RenderSettings& settings,
                                  const TraceRequest& request);

    // Forget the built programs, so edited shader files are read again.
    void reloadShaders();

    // Draw with a user's shader pair instead of the lit shaders (issue 11):
    // compiled and linked now (an Error names the file and line); the same
    // uniforms and attribute locations 0–3. nullptr: back to the lit shaders.
    // With a pair, render() records no probe and no transform feedback (a note
    // says so): the model's interpreter records the pair's values.
    // An Error (compile or link) leaves the program drawn before in place.
    Status useShaderPair(const ShaderPairFiles* pair);
    // Values for the user pair's own uniforms, set after the scene's at every
    // render (a name the program lacks is skipped, as glUniform on −1).
    void setUserUniforms(std::vector<UserUniformValue> values);

    // Meshes uploaded to GL buffers since the engine was made: render() keeps
    // a mesh's buffers while its vertices and indices are the ones uploaded.
    uint64_t meshUploads() const;

    // For tests: the probe's record pass drawn over the whole frame instead of
    // scissored to the picked pixel's 2×2 quad (as before session 7), so the
    // scissor can be held to llvmpipe's own unscissored records.
    void setProbeWholeFrame(bool wholeFrame);

    std::string rendererName() const;  // GL_RENDERER
    std::string versionName() const;   // GL_VERSION

    // llvmpipe drawing the frame and nothing else, for `bench --perf` (issue 16).
    // prepareDraw uploads the scene's meshes once and builds the program render()
    // would use without a probe; each draw() then binds that program, the same
    // state and buffers, clears, draws every mesh and waits for it (glFinish):
    // no stencil pass, no read-back, no trace. `readBack` (not part of what is
    // timed) receives colour and depth24; its coverage is not counted (all 0).
    // The scene and this engine must outlive the PreparedDraw, and
    // reloadShaders must not be called while it exists.
    class PreparedDraw {
    public:
        virtual ~PreparedDraw() = default;
        virtual Status draw(Frame* readBack = nullptr) = 0;
    };
    Expected<std::unique_ptr<PreparedDraw>> prepareDraw(const Scene& scene, const RenderSettings& settings);

    struct Impl;
private:
    explicit GlEngine(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace pl
