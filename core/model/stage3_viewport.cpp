#include "model/stage3_viewport.h"

#include <cmath>

namespace pl {

Viewport makeViewport(const RenderSettings& settings) {
    // Viewport at (0, 0) with the frame's size: o = (w/2, h/2).
    float halfWidth = float(settings.width) * 0.5f;
    float halfHeight = float(settings.height) * 0.5f;
    float n = settings.depthRangeNear, f = settings.depthRangeFar;
    return Viewport{{halfWidth, halfHeight, (f - n) * 0.5f}, {halfWidth, halfHeight, (n + f) * 0.5f}};
}

WindowPosition windowFromClip(const glm::vec4& posClip, const Viewport& viewport) {
    WindowPosition out;
    out.invW = 1.0f / posClip.w;
    out.posNdc = glm::vec3(posClip) * out.invW;
    for (int i = 0; i < 3; ++i) out.posWindow[i] = std::fma(out.posNdc[i], viewport.scale[i], viewport.translate[i]);
    return out;
}

WindowPosition windowFromClipForClippedVertex(const glm::vec4& posClip, const Viewport& viewport) {
    WindowPosition out;
    out.invW = 1.0f / posClip.w;
    out.posNdc = glm::vec3(posClip) * out.invW;
    for (int i = 0; i < 3; ++i) out.posWindow[i] = out.posNdc[i] * viewport.scale[i] + viewport.translate[i];
    return out;
}

bool isFinite(const WindowPosition& w) {
    return std::isfinite(w.posWindow.x) && std::isfinite(w.posWindow.y) && std::isfinite(w.posWindow.z);
}

bool placeInWindow(ClippedVertex& cv, const Viewport& viewport) {
    WindowPosition w = cv.sourceVertex >= 0 ? windowFromClip(cv.posClip, viewport)
                                            : windowFromClipForClippedVertex(cv.posClip, viewport);
    cv.posWindow = w.posWindow;
    cv.invW = w.invW;
    return isFinite(w);
}

}  // namespace pl
