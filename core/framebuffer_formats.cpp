#include "framebuffer_formats.h"

#include <cmath>

namespace pl {

uint32_t depth24FromWindowZ(float zWindow) {
    // Written so NaN fails the first test (and becomes 0).
    float z = zWindow > 0.0f ? (zWindow < 1.0f ? zWindow : 1.0f) : 0.0f;
    // std::nearbyint rounds half to even in the default rounding mode.
    return uint32_t(std::nearbyint(z * float(kDepth24Max)));
}

uint8_t unorm8FromFloat(float c) {
    if (!(c > 0.0f)) return 0;
    if (c >= 1.0f) return 255;
    return uint8_t(std::nearbyint(c * 255.0f));
}

std::array<uint8_t, 4> unorm8FromColor(const glm::vec4& color) {
    return {unorm8FromFloat(color.r), unorm8FromFloat(color.g), unorm8FromFloat(color.b), unorm8FromFloat(color.a)};
}

}  // namespace pl
