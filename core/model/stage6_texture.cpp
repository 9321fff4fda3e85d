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
                        FloatLanes* alpha, const DecodedTexels* decoded) {
    // uv is a function of the pixel alone (stage 5's plane equations), so the
    // quad's other pixels may come from wherever that pixel's uv is at hand.
    // For the fragment at (x, y) they are its row partner (x^1, y), and (x, y^1)
    // and (x^1, y^1) on the quad's other row. The other row is interpolated
    // eight at a time by the frame's own code (the same bits as one at a time;
    // uv alone, no depth). The row partner is mostly a lane of f itself — the
    // tile loop gathers runs of a row — whose other-row pixel is then the same
    // lane's; the few partners not in f (a run's ends, scattered lanes) are
    // interpolated, packed into one group when they fit. f's lanes past its
    // count repeat its last pixel (interpolateDepthLanes): every lane is a real pixel.
    const int u = kVaryingOffset[int(Varying::Uv)];
    // The pixels to interpolate, reused for each interpolation and not zeroed
    // (768 bytes a call were 13 instructions a fragment): stage 5 reads only x
    // and y, which are set, and writes what is read back.
    union Scratch {
        FragmentLanes lanes;
        Scratch() {}
    } scratch;
    FragmentLanes& pixels = scratch.lanes;
    pixels.count = kLanes;
    auto uvAt = [&](IntLanes x, IntLanes y) {
        UvLanes uv;
        interpolateVec2Lanes(v, setup, settings, u, x, y, uv.u, uv.v, pixels);
        return uv;
    };
    const IntLanes partnerX = f.x ^ 1, otherY = f.y ^ 1;
    const UvLanes own{f.varyings[u], f.varyings[u + 1]};
    const UvLanes column = uvAt(f.x, otherY);  // (x, y^1)
    // The lane that would hold the partner in a run: the next one for even x, the previous for odd
    // (an index past the ends wraps, and is used only if it does hold the partner pixel).
    IntLanes lane;
    for (int l = 0; l < kLanes; ++l) lane[l] = l;
    const IntLanes from = lane + 1 - 2 * (f.x & 1);
    const FloatMask found = (__builtin_shuffle(f.x, from) == partnerX) & (__builtin_shuffle(f.y, from) == f.y);
    UvLanes partner{__builtin_shuffle(own.u, from), __builtin_shuffle(own.v, from)};           // (x^1, y)
    UvLanes diagonal{__builtin_shuffle(column.u, from), __builtin_shuffle(column.v, from)};  // (x^1, y^1)
    int missing[kLanes], n = 0;
    for (int l = 0; l < kLanes; ++l)
        if (!found[l]) missing[n++] = l;
    if (n > 0 && n <= kLanes / 2) {
        // Both pixels of each missing lane in one group: partner in lane k, diagonal in lane k + 4.
        IntLanes x = f.x, y = f.y;
        for (int k = 0; k < n; ++k) {
            const int l = missing[k];
            x[k] = x[k + 4] = partnerX[l];
            y[k] = f.y[l], y[k + 4] = otherY[l];
        }
        const UvLanes both = uvAt(x, y);
        for (int k = 0; k < n; ++k) {
            const int l = missing[k];
            partner.u[l] = both.u[k], partner.v[l] = both.v[k];
            diagonal.u[l] = both.u[k + 4], diagonal.v[l] = both.v[k + 4];
        }
    } else if (n > 0) {
        const UvLanes p = uvAt(partnerX, f.y), d = uvAt(partnerX, otherY);
        partner = {select(found, partner.u, p.u), select(found, partner.v, p.v)};
        diagonal = {select(found, diagonal.u, d.u), select(found, diagonal.v, d.v)};
    }
    // The quad's four pixels by the fragment's place in it: (x0, y) and (x0 + 1, y) on its
    // own row, (x0, y^1) and (x0 + 1, y^1) on the other; the origin's row is the even one.
    const FloatMask xEven = (f.x & 1) == 0, yEven = (f.y & 1) == 0;
    auto pick = [](FloatMask m, const UvLanes& a, const UvLanes& b) {
        return UvLanes{select(m, a.u, b.u), select(m, a.v, b.v)};
    };
    const UvLanes rowLeft = pick(xEven, own, partner), rowRight = pick(xEven, partner, own);
    const UvLanes otherLeft = pick(xEven, column, diagonal), otherRight = pick(xEven, diagonal, column);
    const QuadUvLanes quad{pick(yEven, rowLeft, otherLeft), pick(yEven, rowRight, otherRight),
                           pick(yEven, otherLeft, rowLeft)};
    const RgbaLanes c = sampleTexture(texture, own, quad, decoded);
    rgb = {c.r, c.g, c.b};
    if (alpha) *alpha = c.a;
}

}  // namespace pl
