#include "gui/backend/osmesa_surface.h"

#include <GL/osmesa.h>

#include <vector>

namespace pl::gui {

struct OsmesaSurface::Impl {
    OSMesaContext context = nullptr;
    std::vector<unsigned char> buffer;
};

std::unique_ptr<OsmesaSurface> OsmesaSurface::create(int width, int height, std::string& error) {
    // GL 4.5 core, as the engine's own OSMesa context (STACK.md); a depth buffer is
    // not needed: the UI draws without one and the engine draws into its own FBO.
    const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 0, OSMESA_STENCIL_BITS, 0,
                           OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                           OSMESA_CONTEXT_MAJOR_VERSION, 4, OSMESA_CONTEXT_MINOR_VERSION, 5, 0};
    std::unique_ptr<OsmesaSurface> s(new OsmesaSurface);
    s->impl_ = std::make_unique<Impl>();
    s->impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
    if (!s->impl_->context) {
        error = "OSMesaCreateContextAttribs failed to create a GL 4.5 core context";
        return nullptr;
    }
    s->width_ = width;
    s->height_ = height;
    s->impl_->buffer.assign(size_t(width) * height * 4, 0);
    if (!s->makeCurrent()) {
        error = "OSMesaMakeCurrent failed for a " + std::to_string(width) + "x" + std::to_string(height) + " buffer";
        return nullptr;
    }
    return s;
}

OsmesaSurface::~OsmesaSurface() {
    if (!impl_ || !impl_->context) return;
    if (OSMesaGetCurrentContext() == impl_->context) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(impl_->context);
}

bool OsmesaSurface::makeCurrent() {
    return OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_) == GL_TRUE;
}

void* (*OsmesaSurface::procLoader())(const char*) { return reinterpret_cast<void* (*)(const char*)>(&OSMesaGetProcAddress); }

}  // namespace pl::gui
