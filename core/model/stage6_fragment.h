// Stage 6 — the fragment shader (the CPU twin of shaders/lit.frag): the
// shading equation at the fragment from its interpolated inputs, or the
// interpolated per-vertex colour with Gouraud shading.
// Like the GPU, the frame runs it on eight fragments at once (core/model/lanes.h);
// the one-fragment form is the same code with F = float.
#pragma once
#include <array>

#include <glm/glm.hpp>

#include "model/lanes.h"
#include "model/stage5_interpolate.h"
#include "render_settings.h"
#include "trace/trace.h"
#include "uniforms.h"

namespace pl {

// Returns fragColor. When `record` is non-null the shading terms are written to
// it and to lights[0 .. frame.lightCount) (which must have room).
// `baseColorSample`: texture(baseColorTexture, uv).rgb when the material has a
// texture (sampled by stage6_texture, which knows the fragment's quad), else null.
// frontFacing is gl_FrontFacing (a doubleSided material's back face is lit
// with the normal flipped); baseColorAlpha the texture's alpha. fragColor.a is
// the fragment's alpha (fragmentAlpha) for a BLEND material, else 1.
glm::vec4 runFragmentShader(const VaryingValues& in, const FrameUniforms& frame, const Material& material,
                            const RenderSettings& settings, ShadingRecord* record, LightTermRecord* lights,
                            const glm::vec3* baseColorSample = nullptr, bool frontFacing = true,
                            float baseColorAlpha = 1.0f);

// lit.frag's alpha: baseColorFactor.a · vertex colour a · texture a (null: no texture).
template <class F>
F fragmentAlpha(const Material& material, F colorAlpha, const F* baseColorAlpha);

// Eight fragments: in[k] holds varying component k of every lane. fragColor's
// alpha is 1 in every lane; its rgb goes to `radiance`, exactly in the lanes of
// `wanted` (the others are not lit: shading::shadePoint).
void runFragmentShaderLanes(const VaryingLanes& in, const FrameUniforms& frame, const Material& material,
                            const RenderSettings& settings, Vec3<FloatLanes>& radiance,
                            FloatMask wanted = allLanes<FloatLanes>(),
                            const Vec3<FloatLanes>* baseColorSample = nullptr, bool frontFacing = true);

}  // namespace pl
