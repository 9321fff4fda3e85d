// Stage 6 — the fragment shader (the CPU twin of shaders/lit.frag): the
// shading equation at the fragment from its interpolated inputs, or the
// interpolated per-vertex colour with Gouraud shading.
#pragma once
#include <glm/glm.hpp>

#include "render_settings.h"
#include "trace/trace.h"
#include "uniforms.h"

namespace pl {

// Returns fragColor. When `record` is non-null the shading terms are written to
// it and to lights[0 .. frame.lightCount) (which must have room).
glm::vec4 runFragmentShader(const VaryingValues& in, const FrameUniforms& frame, const Material& material,
                            const RenderSettings& settings, ShadingRecord* record, LightTermRecord* lights);

}  // namespace pl
