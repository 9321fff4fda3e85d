// Stage 6's texture lookup — texture(baseColorTexture, uv) in lit.frag — as
// llvmpipe runs it (core/texture/sampler.h, docs/textures.md). Fragments are
// shaded in 2×2 quads whose origin (x0, y0) has even window coordinates; the
// implicit derivatives are differences of uv within the quad, taken from its
// origin: ddx = uv(x0 + 1, y0) − uv(x0, y0), ddy = uv(x0, y0 + 1) − uv(x0, y0),
// one pair for all four pixels. A quad pixel outside the triangle is a helper
// invocation: its uv is interpolated all the same, from the same plane
// equations (stage 5 at a pixel the triangle does not cover).
#pragma once
#include <glm/glm.hpp>

#include "model/lanes.h"
#include "model/stage5_interpolate.h"
#include "render_settings.h"
#include "scene/scene.h"
#include "texture/sampler.h"
#include "trace/trace.h"

namespace pl {

// The texture lit.frag samples for `mesh`: its material's base colour texture
// when it has one with levels, and only when shading per fragment (with
// Gouraud, lit.frag samples nothing); else null.
const Texture* baseColorTextureOf(const Scene& scene, const Mesh& mesh, const RenderSettings& settings);

// The quad of pixel (x, y): its origin and uv at the three pixels the derivatives use.
struct FragmentQuad {
    int x0 = 0, y0 = 0;
    QuadUv uv;
};
FragmentQuad fragmentQuadAt(const TriangleVertices& v, const TriangleSetup& setup, int x, int y,
                            const RenderSettings& settings);

// The picked fragment's lookup with its whole story (trace.h's TextureRecord):
// the same result as sampleTextureLanes gives for that pixel.
TextureRecord traceTextureLookup(const Texture& texture, const TriangleVertices& v, const TriangleSetup& setup, int x,
                                 int y, glm::vec2 uv, const RenderSettings& settings);

// The sampled rgb (linear), and alpha when asked, in every lane of `f` (after its varyings are
// interpolated), lane i bit for bit what sampleTexture gives for pixel i; `decoded`
// is decodedTexelsOf(texture) or null (the same bits either way).
void sampleTextureLanes(const Texture& texture, const TriangleVertices& v, const TriangleSetup& setup,
                        const RenderSettings& settings, const FragmentLanes& f, Vec3<FloatLanes>& rgb,
                        FloatLanes* alpha = nullptr, const DecodedTexels* decoded = nullptr);

}  // namespace pl
