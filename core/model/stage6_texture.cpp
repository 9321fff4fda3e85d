#include "model/stage6_texture.h"

#include "model/stage1_vertex.h"

namespace pl {

namespace {
constexpr uint32_t kUvMask = 1u << int(Varying::Uv);
glm::vec2 uvOf(const InterpolatedFragment& f) { return getVarying<2>(f.varyings, Varying::Uv); }
}  // namespace

FragmentQuad fragmentQuadAt(const TriangleVertices& v, const TriangleSetup& setup, int x, int y,
                            const RenderSettings& settings) {
    FragmentQuad q;
    q.x0 = x & ~1;
    q.y0 = y & ~1;
    q.uv.atOrigin = uvOf(interpolateFragment(v, setup, q.x0, q.y0, settings, kUvMask));
    q.uv.atRight = uvOf(interpolateFragment(v, setup, q.x0 + 1, q.y0, settings, kUvMask));
    q.uv.atAbove = uvOf(interpolateFragment(v, setup, q.x0, q.y0 + 1, settings, kUvMask));
    return q;
}

TextureRecord traceTextureLookup(const Texture& texture, const TriangleVertices& v, const TriangleSetup& setup, int x,
                                 int y, glm::vec2 uv, const RenderSettings& settings) {
    const FragmentQuad quad = fragmentQuadAt(v, setup, x, y, settings);
    TextureRecord r;
    r.sampled = true;
    r.quadOrigin = {quad.x0, quad.y0};
    r.quadUv = {quad.uv.atOrigin, quad.uv.atRight, quad.uv.atAbove,
                uvOf(interpolateFragment(v, setup, quad.x0 + 1, quad.y0 + 1, settings, kUvMask))};
    for (int k = 0; k < 4; ++k) {
        const int px = quad.x0 + (k & 1), py = quad.y0 + (k >> 1);
        bool covered = false;
        rasterizeTriangle(setup, PixelRect{px, py, px, py}, [&](int, int) { covered = true; });
        r.helper[size_t(k)] = !covered;
    }
    r.uv = uv;
    const TextureSample s = sampleTextureTraced(texture, uv, quad.uv);
    r.dUvDx = s.lod.dUvDx;
    r.dUvDy = s.lod.dUvDy;
    r.rhoSquared = s.lod.rhoSquared;
    r.lambda = s.lod.lambda;
    r.magnified = s.lod.magnified;
    r.level0 = uint32_t(s.lod.level0);
    r.level1 = uint32_t(s.lod.level1);
    r.levelWeight = s.lod.levelWeight;
    for (const TexelRead& t : s.texels) r.texels.push_back({uint32_t(t.level), t.x, t.y, t.weight, t.value});
    r.result = s.color;
    return r;
}

const Texture* baseColorTextureOf(const Scene& scene, const Mesh& mesh, const RenderSettings& settings) {
    const int t = mesh.material.baseColorTexture;
    const bool textured = settings.shadingRate == ShadingRate::PerFragment && t >= 0 &&
                          size_t(t) < scene.textures.size() && scene.textures[size_t(t)] &&
                          !scene.textures[size_t(t)]->levels.empty();
    return textured ? scene.textures[size_t(t)].get() : nullptr;
}

void sampleTextureLanes(const Texture& texture, const TriangleVertices& v, const TriangleSetup& setup,
                        const RenderSettings& settings, const FragmentLanes& f, Vec3<FloatLanes>& rgb,
                        FloatLanes* alpha) {
    // The three quad pixels of every lane, their uv interpolated eight at a
    // time by the frame's own code (the same bits as one at a time; uv alone,
    // no depth). f's lanes past its count repeat its last pixel
    // (interpolateDepthLanes), so every lane is a real quad. One FragmentLanes
    // (768 bytes, zeroed when made) serves the three.
    const int u = kVaryingOffset[int(Varying::Uv)];
    FragmentLanes pixels;
    pixels.count = kLanes;
    auto uvAt = [&](IntLanes x, IntLanes y) {
        pixels.x = x, pixels.y = y;
        interpolateVaryingsLanes(v, setup, settings, kUvMask, pixels);
        return UvLanes{pixels.varyings[u], pixels.varyings[u + 1]};
    };
    const IntLanes x0 = f.x & ~1, y0 = f.y & ~1;
    const QuadUvLanes quad{uvAt(x0, y0), uvAt(x0 + 1, y0), uvAt(x0, y0 + 1)};
    const RgbaLanes c = sampleTexture(texture, UvLanes{f.varyings[u], f.varyings[u + 1]}, quad);
    rgb = {c.r, c.g, c.b};
    if (alpha) *alpha = c.a;
}

}  // namespace pl
