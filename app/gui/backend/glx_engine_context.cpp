#include "gui/backend/glx_engine_context.h"

#include <X11/Xlib.h>
#include <GL/glx.h>

namespace pl::gui {

struct GlxEngineContext::Impl {
    Display* display = nullptr;
    GLXPbuffer pbuffer = 0;
    GLXContext context = nullptr;
};

GlProcLoader GlxEngineContext::loader() {
    return [](const char* name) -> void* {
        return reinterpret_cast<void*>(glXGetProcAddressARB(reinterpret_cast<const GLubyte*>(name)));
    };
}

std::unique_ptr<GlxEngineContext> GlxEngineContext::create(std::string& why) {
    std::unique_ptr<GlxEngineContext> c(new GlxEngineContext);
    c->impl_ = std::make_unique<Impl>();
    Impl& g = *c->impl_;
    g.display = XOpenDisplay(nullptr);  // $DISPLAY, a connection of its own
    if (!g.display) {
        why = "could not open a second connection to the X display";
        return nullptr;
    }
    const int attributes[] = {GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT, GLX_RENDER_TYPE, GLX_RGBA_BIT, None};
    int count = 0;
    GLXFBConfig* configs = glXChooseFBConfig(g.display, DefaultScreen(g.display), attributes, &count);
    if (!configs || count == 0) {
        if (configs) XFree(configs);
        why = "no GLX pbuffer configuration on the second display connection";
        return nullptr;
    }
    const GLXFBConfig config = configs[0];
    XFree(configs);
    // The engine draws into framebuffer objects: the 16×16 pbuffer only makes the context current.
    const int pbufferSize[] = {GLX_PBUFFER_WIDTH, 16, GLX_PBUFFER_HEIGHT, 16, None};
    g.pbuffer = glXCreatePbuffer(g.display, config, pbufferSize);
    using CreateContext = GLXContext (*)(Display*, GLXFBConfig, GLXContext, Bool, const int*);
    auto createContext = reinterpret_cast<CreateContext>(loader()("glXCreateContextAttribsARB"));
    const int contextAttributes[] = {GLX_CONTEXT_MAJOR_VERSION_ARB, 4, GLX_CONTEXT_MINOR_VERSION_ARB, 5,
                                     GLX_CONTEXT_PROFILE_MASK_ARB, GLX_CONTEXT_CORE_PROFILE_BIT_ARB,
                                     GLX_CONTEXT_FLAGS_ARB, GLX_CONTEXT_FORWARD_COMPATIBLE_BIT_ARB, None};
    if (createContext) g.context = createContext(g.display, config, nullptr, True, contextAttributes);
    if (!g.pbuffer || !g.context || !glXMakeContextCurrent(g.display, g.pbuffer, g.pbuffer, g.context)) {
        why = "could not make a GL 4.5 core context current on the second display connection";
        return nullptr;
    }
    return c;
}

GlxEngineContext::~GlxEngineContext() {
    if (!impl_ || !impl_->display) return;
    Impl& g = *impl_;
    glXMakeContextCurrent(g.display, None, None, nullptr);
    if (g.context) glXDestroyContext(g.display, g.context);
    if (g.pbuffer) glXDestroyPbuffer(g.display, g.pbuffer);
    XCloseDisplay(g.display);
}

}  // namespace pl::gui
