// A GL context the engine draws in, with the glad entry points loaded for it:
// either its own OSMesa GL 4.5 core context (headless: tests, CLI), or the
// caller's current context (the app's GLFW window).
//
// glad2 keeps one global table of function pointers, filled through a
// getProcAddress function (STACK.md: the one way that works under both OSMesa
// and GLFW). makeCurrent() reloads the table whenever another GlContext was the
// last one made current, so several contexts can live in one program.
#pragma once
#include <memory>
#include <string>

#include "util/error.h"

namespace pl {

namespace osmesa { struct Context; }  // gl_osmesa.h

using GlProcLoader = void* (*)(const char* name);

class GlContext {
public:
    // Creates an OSMesa context, GL 4.5 core profile, no window and no display.
    static Expected<std::unique_ptr<GlContext>> createHeadless();
    // The same with the compatibility profile (GL 4.5 compatibility on
    // llvmpipe), for piglit's shader tests below GL 3.1; glad's table holds
    // the core entry points, the caller loads others through procLoader().
    static Expected<std::unique_ptr<GlContext>> createHeadlessCompatibility();
    // Wraps the caller's current context; `load` is e.g. glfwGetProcAddress.
    // The caller keeps that context current while the engine draws.
    static Expected<std::unique_ptr<GlContext>> adoptCurrent(GlProcLoader load);
    ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    // Headless: binds the OSMesa context to this thread. Both: makes sure glad's
    // table was loaded for this context.
    Status makeCurrent();

    bool headless() const { return osmesa_ != nullptr; }
    std::string renderer() const { return renderer_; }  // GL_RENDERER
    std::string version() const { return version_; }    // GL_VERSION
    GlProcLoader procLoader() const { return loader_; }

private:
    GlContext() = default;
    static Expected<std::unique_ptr<GlContext>> createHeadlessProfile(bool compatibility);
    Status load();

    osmesa::Context* osmesa_ = nullptr;  // owned; null when adopted
    GlProcLoader loader_ = nullptr;
    std::string renderer_, version_;
};

}  // namespace pl
