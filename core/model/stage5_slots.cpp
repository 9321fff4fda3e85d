// Stage 5 for a shader draw's varyings (core/model/shader_draw.cpp): any
// number of slots, each by its qualifier, with the engine's weights and blend
// (stage5_weights.h). A file of its own so that the engine's interpolation
// compiles as before (see stage5_weights.h).
#include "model/stage5_interpolate.h"
#include "model/stage5_weights.h"

namespace pl {

namespace {

// Any slots (a shader draw's varyings), by the same weights and blend.
template <class T>
void slotLanes(const VertexInvW& invW, const std::array<const float*, 3>& vertexSlots, const SlotsByQualifier& slots,
               const TriangleSetup& setup, const RenderSettings& settings, IntLanes x, IntLanes y, FloatLanes* out,
               FloatLanes& invWOut) {
    const Vec3<T> bary = screenBarycentricsAtPixel<T>(setup, x, y);
    const T invWHere = invWAt(invW, bary);
    invWOut = toFloat(invWHere);
    const float *a = vertexSlots[0], *b = vertexSlots[1], *c = vertexSlots[2];
    if (!slots.smooth.empty()) {
        const Vec3<T> smooth = smoothWeights(invW, &setup, x, y, bary, invWHere, settings);
        for (int k : slots.smooth) out[k] = blendComponent(smooth, a[k], b[k], c[k]);
    }
    for (int k : slots.noPerspective) out[k] = blendComponent(bary, a[k], b[k], c[k]);
    const float* p = vertexSlots[provokingIndex(settings.provoking)];
    for (int k : slots.flat) out[k] = splat<FloatLanes>(p[k]);
}

}  // namespace

void interpolateSlotsLanes(const VertexInvW& invW, const std::array<const float*, 3>& vertexSlots,
                           const SlotsByQualifier& slots, const TriangleSetup& setup, const RenderSettings& settings,
                           IntLanes x, IntLanes y, FloatLanes* out, FloatLanes& invWOut) {
    if (settings.precision == Precision::Float)
        slotLanes<FloatLanes>(invW, vertexSlots, slots, setup, settings, x, y, out, invWOut);
    else slotLanes<DoubleLanes>(invW, vertexSlots, slots, setup, settings, x, y, out, invWOut);
}

FloatLanes windowDepthLanes(const TriangleSetup& setup, IntLanes x, IntLanes y) {
    return depthAtPixels<FloatLanes>(setup.depthPlane, x, y);
}

}  // namespace pl
