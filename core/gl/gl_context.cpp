#include "gl/gl_context.h"

#include <glad/gl.h>

#include "gl/gl_osmesa.h"

namespace pl {

namespace {
// The context glad's global table was last loaded for.
const GlContext* gLoadedFor = nullptr;

std::string glString(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}
}  // namespace

Expected<std::unique_ptr<GlContext>> GlContext::createHeadless() { return createHeadlessProfile(false); }
Expected<std::unique_ptr<GlContext>> GlContext::createHeadlessCompatibility() { return createHeadlessProfile(true); }

Expected<std::unique_ptr<GlContext>> GlContext::createHeadlessProfile(bool compatibility) {
    std::string why;
    osmesa::Context* ctx = osmesa::create(why, compatibility);
    if (!ctx)
        return Error{"OSMesa", why,
                     "headless rendering needs Mesa's OSMesa with llvmpipe (Debian: libosmesa6); "
                     "check that LIBGL_ALWAYS_SOFTWARE or GALLIUM_DRIVER do not select a missing driver"};
    std::unique_ptr<GlContext> context(new GlContext);
    context->osmesa_ = ctx;
    context->loader_ = osmesa::procLoader();
    if (Status s = context->load(); !s) return *s.error;
    return context;
}

Expected<std::unique_ptr<GlContext>> GlContext::adoptCurrent(GlProcLoader load) {
    if (!load) return Error{"GL", "no getProcAddress function given", "pass e.g. glfwGetProcAddress"};
    std::unique_ptr<GlContext> context(new GlContext);
    context->loader_ = load;
    if (Status s = context->load(); !s) return *s.error;
    return context;
}

GlContext::~GlContext() {
    if (gLoadedFor == this) gLoadedFor = nullptr;
    osmesa::destroy(osmesa_);
}

Status GlContext::load() {
    // gladLoadGL returns the loaded version as major·10000 + minor; 0 when
    // glGetString(GL_VERSION) itself could not be found or called.
    int version = gladLoadGL(reinterpret_cast<GLADloadfunc>(loader_));
    if (version == 0)
        return Error{"GL", "could not load GL entry points (gladLoadGL failed)",
                     "is a GL context current on this thread?"};
    gLoadedFor = this;
    renderer_ = glString(GL_RENDERER);
    version_ = glString(GL_VERSION);
    if (GLAD_VERSION_MAJOR(version) * 10 + GLAD_VERSION_MINOR(version) < 45)
        return Error{"GL", "GL 4.5 core is needed, the context offers " + version_ + " (" + renderer_ + ")",
                     "update Mesa, or run headless through OSMesa"};
    return Status::success();
}

Status GlContext::makeCurrent() {
    if (osmesa_ && !osmesa::makeCurrent(osmesa_))
        return Error{"OSMesa", "OSMesaMakeCurrent failed", ""};
    if (gLoadedFor != this) return load();
    return Status::success();
}

}  // namespace pl
