// The GL engine's context in the window (issue 13): GL 4.5 core on an X display
// connection of its own. llvmpipe has one rasterizer per screen, shared by every
// context on it, which runs their scenes one after another: with the engine's
// context beside the window's (a hidden GLFW window, the same connection), each
// of the engine's flushes — the frame's read-back, the probe's queries — waited
// behind the UI frames drawn meanwhile (a drag draws one per mouse move), and a
// drag's first picture came ~150 ms late. A second connection is a second Mesa
// screen, with a rasterizer and threads of its own. Entry points are the same
// GLX ones (glXGetProcAddress does not depend on the connection), so glad's one
// table serves both contexts.
#pragma once
#include <memory>
#include <string>

#include "gl/gl_context.h"

namespace pl::gui {

class GlxEngineContext {
public:
    // On the thread that will draw with it; made current there. Null and `why` on failure.
    static std::unique_ptr<GlxEngineContext> create(std::string& why);
    ~GlxEngineContext();  // on the same thread, after the engine is gone
    GlxEngineContext(const GlxEngineContext&) = delete;
    GlxEngineContext& operator=(const GlxEngineContext&) = delete;

    static GlProcLoader loader();  // glXGetProcAddressARB

private:
    GlxEngineContext() = default;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pl::gui
