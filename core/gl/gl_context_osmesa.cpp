// The OSMesa side of GlContext: OSMesa (Mesa's off-screen interface, llvmpipe
// underneath) gives a GL context with no window system at all.
#include "gl/gl_osmesa.h"

#include <GL/osmesa.h>

#include <vector>

namespace pl::osmesa {

struct Context {
    OSMesaContext context = nullptr;
    // OSMesaMakeCurrent wants a colour buffer; the engine draws into its own
    // framebuffer object, so 1×1 is enough.
    std::vector<unsigned char> buffer = std::vector<unsigned char>(4);
};

Context* create(std::string& error, bool compatibility) {
    // GL 4.5 core: the version the glad loader is generated for, and what
    // Mesa 22.3 llvmpipe offers (STACK.md). Its compatibility profile is 4.5
    // too (measured: "4.5 (Compatibility Profile) Mesa 22.3.6").
    const int attribs[] = {OSMESA_FORMAT,                OSMESA_RGBA,
                           OSMESA_DEPTH_BITS,            0,
                           OSMESA_STENCIL_BITS,          0,
                           OSMESA_ACCUM_BITS,            0,
                           OSMESA_PROFILE,               compatibility ? OSMESA_COMPAT_PROFILE : OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4,
                           OSMESA_CONTEXT_MINOR_VERSION, 5,
                           0};
    OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!ctx) {
        error = std::string("OSMesaCreateContextAttribs failed to create a GL 4.5 ") +
                (compatibility ? "compatibility" : "core") + " context";
        return nullptr;
    }
    auto* context = new Context;
    context->context = ctx;
    if (!makeCurrent(context)) {
        error = "OSMesaMakeCurrent failed";
        destroy(context);
        return nullptr;
    }
    return context;
}

void destroy(Context* context) {
    if (!context) return;
    if (OSMesaGetCurrentContext() == context->context) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context->context);
    delete context;
}

bool makeCurrent(Context* context) {
    return OSMesaMakeCurrent(context->context, context->buffer.data(), GL_UNSIGNED_BYTE, 1, 1) == GL_TRUE;
}

GlProcLoader procLoader() { return reinterpret_cast<GlProcLoader>(&OSMesaGetProcAddress); }

}  // namespace pl::osmesa
