// drawWithShaders: the model's fixed stages 2–5 and 7 around any ShaderExecutor.
// The same stage code as renderModel (model_engine.cpp), on a program's own
// varyings: a vertex's varyings are VaryingLayout::floatCount floats, each
// slot interpolated by its own qualifier.
#include "model/shader_draw.h"

#include <algorithm>
#include <climits>
#include <cstring>

#include "model/parallel.h"
#include "model/stage2_clip.h"
#include "model/stage3_viewport.h"
#include "model/stage4_raster.h"
#include "model/stage5_interpolate.h"
#include "model/stage7_output.h"
#include "model/tiles.h"

namespace pl {

namespace {

constexpr int kVerticesPerJob = 1024;
constexpr int kTrianglesPerJob = 512;

// A triangle after clipping and setup, ready for stages 4–7.
struct ShaderTriangle {
    TriangleSetup setup;
    VertexInvW invW{};
    // Where each vertex's varyings are: ≥ 0 an offset into its job's pool (a
    // vertex the clipper made), < 0 vertex −(ref + 1) of the draw's outputs.
    std::array<int64_t, 3> ref{};
    std::array<const float*, 3> varyings{};  // resolved once the job's pool stops growing
    std::array<uint32_t, 3> source{};        // the source triangle's vertices (indices into the call's)
};

struct AssemblyJob {
    std::vector<ShaderTriangle> triangles;
    std::vector<PixelBounds> bounds;
    std::vector<float> pool;  // varyings of clipped polygons' vertices
};

struct DrawState {
    ShaderExecutor& shaders;
    const ShaderDrawState& state;
    const RenderSettings& settings;
    Frame& frame;
    Viewport viewport;
    int floatCount;
    std::vector<Qualifier> slotQualifier;  // per float slot; integer slots are Flat (bits copied)
    SlotsByQualifier interpolated;         // the slots the fragment shader reads, by qualifier
    std::vector<ShaderVertexOutput> vertices;
};

float lerp(float t, float out, float in) { return out + t * (in - out); }

// Stage 4 (setup) of one triangle of a fan or an unclipped triangle.
void emitTriangle(const DrawState& st, const std::array<glm::vec3, 3>& posWindow, const VertexInvW& invW,
                  const std::array<int64_t, 3>& ref, const std::array<uint32_t, 3>& source, AssemblyJob& out) {
    ShaderTriangle t;
    t.setup = setupTriangle(posWindow, st.settings, st.state.frontFaceCcw, st.state.cull);
    if (t.setup.fate != PrimitiveFate::Rasterized || t.setup.xMin > t.setup.xMax || t.setup.yMin > t.setup.yMax) return;
    t.invW = invW;
    t.ref = ref;
    t.source = source;
    out.bounds.push_back(pixelBoundsOf(t.setup));
    out.triangles.push_back(t);
}

// Stages 2–4 (setup) of one source triangle, as model_engine.cpp's assembleTriangle.
void assembleTriangle(const DrawState& st, const std::array<uint32_t, 3>& index, AssemblyJob& out,
                      std::vector<float>& scratch) {
    const int n = st.floatCount;
    std::array<glm::vec4, kMaxClipVertexPool> posClip;
    for (int i = 0; i < 3; ++i) posClip[i] = st.vertices[index[i]].position;
    uint32_t planes = 0;
    const ClipOutcome outcome = classifyTriangle(posClip[0], posClip[1], posClip[2], planes);
    if (outcome == ClipOutcome::NonFinite || outcome == ClipOutcome::Outside) return;
    if (outcome == ClipOutcome::Inside) {
        std::array<glm::vec3, 3> posWindow;
        VertexInvW invW;
        for (int i = 0; i < 3; ++i) {
            const WindowPosition w = windowFromClip(posClip[i], st.viewport);
            if (!isFinite(w)) return;  // (0, 0, 0, 0): nothing can be drawn from it
            posWindow[i] = w.posWindow;
            invW[i] = w.invW;
        }
        emitTriangle(st, posWindow, invW, {-int64_t(index[0]) - 1, -int64_t(index[1]) - 1, -int64_t(index[2]) - 1}, index,
                     out);
        return;
    }

    // Stage 2 (stage2_clip.h's core): vertex i's varyings at scratch[i·n].
    // Every vertex carries the provoking vertex's flat values, so new vertices
    // inherit them whichever end they are interpolated from.
    scratch.resize(size_t(kMaxClipVertexPool) * size_t(n));
    const int provoking = provokingIndex(st.settings.provoking);
    for (int i = 0; i < 3; ++i) {
        const std::vector<float>& src = st.vertices[index[i]].varyings;
        const std::vector<float>& prov = st.vertices[index[provoking]].varyings;
        for (int k = 0; k < n; ++k) scratch[size_t(i) * n + k] = st.slotQualifier[k] == Qualifier::Flat ? prov[k] : src[k];
    }
    std::array<int, kMaxClipVertexPool> source{0, 1, 2};
    int poolCount = 3;
    bool degenerateT = false;  // NaN noperspective varyings, as llvmpipe's (stage2_clip.h)
    std::array<int, kMaxClipListLength> list{0, 1, 2};
    const int count = clipPolygonIndices(
        list, 3, planes, [&](int i) -> const glm::vec4& { return posClip[i]; },
        [&](float t, float tScreen, int from, int to, const glm::vec4& pos) {
            const int dst = poolCount++;
            posClip[dst] = pos;
            source[dst] = -1;
            const float *a = &scratch[size_t(from) * n], *b = &scratch[size_t(to) * n];
            float* d = &scratch[size_t(dst) * n];
            for (int k = 0; k < n; ++k) {
                const Qualifier q = st.slotQualifier[k];
                d[k] = q == Qualifier::Flat ? a[k] : lerp(q == Qualifier::NoPerspective ? tScreen : t, a[k], b[k]);
            }
            return dst;
        },
        degenerateT);
    if (count < 3) return;

    // Stage 3: divide and viewport, by the rule of whoever made the vertex.
    std::array<glm::vec3, kMaxClippedVertices> posWindow;
    std::array<float, kMaxClippedVertices> invW;
    std::array<int64_t, kMaxClippedVertices> ref;
    for (int j = 0; j < count; ++j) {
        const int v = list[j];
        const WindowPosition w = source[v] >= 0 ? windowFromClip(posClip[v], st.viewport)
                                                : windowFromClipForClippedVertex(posClip[v], st.viewport);
        if (!isFinite(w)) return;
        posWindow[j] = w.posWindow;
        invW[j] = w.invW;
        ref[j] = int64_t(out.pool.size());
        out.pool.insert(out.pool.end(), scratch.begin() + int64_t(v) * n, scratch.begin() + int64_t(v + 1) * n);
    }
    // Stage 4, setup: each triangle of the polygon's fan, provoking vertex kept.
    for (int k = 0; k < count - 2; ++k) {
        const std::array<int, 3> c = fanTriangle(k, st.settings.provoking);
        emitTriangle(st, {posWindow[c[0]], posWindow[c[1]], posWindow[c[2]]}, {invW[c[0]], invW[c[1]], invW[c[2]]},
                     {ref[c[0]], ref[c[1]], ref[c[2]]}, index, out);
    }
}

// A 2×2 quad of pixels with at least one covered: bit c for corner c
// (0 = (x, y), 1 = (x+1, y), 2 = (x, y+1), 3 = (x+1, y+1)); x, y even.
struct Quad {
    int x, y;
    unsigned covered;
};

struct TileScratch {
    std::vector<FloatLanes> varyings;
    ShaderFragmentOutput out;
};

// Stages 5–7 for one or two quads of a triangle: eight lanes as the executor
// wants them (shader_executor.h), helper lanes where a quad's pixel is not covered.
void shadeQuads(DrawState& st, const ShaderTriangle& t, const Quad* quads, int quadCount, TileScratch& scratch) {
    const RenderSettings& settings = st.settings;
    Frame& frame = st.frame;
    ShaderExecutor& shaders = st.shaders;
    ShaderFragmentInput in;
    // Lanes 0–3 the first quad, 4–7 the second; an absent second quad repeats
    // the first, as helpers. Computed as whole vectors: eight stores of one
    // lane each would stall the vector loads that read them next.
    const IntLanes lane = {0, 1, 2, 3, 4, 5, 6, 7};
    const IntLanes corner = lane & 3, second = lane >= 4;
    const Quad& q0 = quads[0];
    const Quad& q1 = quads[quadCount > 1 ? 1 : 0];
    in.x = (second ? (IntLanes{} + q1.x) : (IntLanes{} + q0.x)) + (corner & 1);
    in.y = (second ? (IntLanes{} + q1.y) : (IntLanes{} + q0.y)) + (corner >> 1);
    const IntLanes bits = second ? (IntLanes{} + int(q1.covered)) : (IntLanes{} + int(q0.covered));
    in.covered = ((bits >> corner) & 1) != 0;
    if (quadCount < 2) in.covered &= ~second;
    const FloatLanes zWindow = windowDepthLanes(t.setup, in.x, in.y);
    const IntLanes depth24 = depth24Lanes(zWindow);
    // The early depth test (§14.9) is allowed when the shader neither discards
    // nor writes gl_FragDepth: a lane that fails it is a helper from then on
    // (llvmpipe masks it off the same way).
    const bool early = !shaders.writesFragDepth() && !shaders.usesDiscard();
    // The picked pixel's lane, found before the early test so that a fragment
    // that fails it is recorded too (as a helper lane: covered 0).
    int pickedLane = -1;
    if (st.state.pickedRun)
        for (int i = 0; i < kLanes; ++i)
            if (in.covered[i] && in.x[i] == st.state.pickedX && in.y[i] == st.state.pickedY) pickedLane = i;
    const bool depthWrite = settings.depthTest && st.state.depthWrite;
    if (early && settings.depthTest) {
        bool any = false;
        for (int i = 0; i < kLanes; ++i) {
            if (!in.covered[i]) continue;
            const size_t pixel = size_t(in.y[i]) * frame.width + in.x[i];
            if (!depthTestLess(uint32_t(depth24[i]), frame.depth24[pixel])) {
                in.covered[i] = 0;
                continue;
            }
            any = true;
            if (depthWrite) frame.depth24[pixel] = uint32_t(depth24[i]);
        }
        if (!any && pickedLane < 0) return;
    }

    // Stage 5: every slot by its qualifier, in every lane (helpers too).
    // Slots the fragment shader does not read stay 0.
    if (scratch.varyings.size() != size_t(st.floatCount)) scratch.varyings.assign(size_t(st.floatCount), FloatLanes{});
    std::array<const float*, 3> vertexSlots = t.varyings;
    interpolateSlotsLanes(t.invW, vertexSlots, st.interpolated, t.setup, settings, in.x, in.y, scratch.varyings.data(),
                          in.fragCoordW);
    in.fragCoordZ = zWindow;
    in.frontFacing = t.setup.frontFacing ? ~IntLanes{} : IntLanes{};
    in.varyings = scratch.varyings.data();

    // Stage 6.
    ShaderFragmentOutput& out = scratch.out;
    out.discarded = IntLanes{};
    out.color[0] = {};
    if (pickedLane >= 0) st.state.pickedRun(in, out, pickedLane, t.source);
    else shaders.runFragments(in, out);

    // Stage 7: discard, the late depth test (gl_FragDepth clamped to [0, 1] by
    // depth24Lanes, as for a fixed-point depth buffer, GL 4.6 §15.2.3; the GL
    // test WritesFragDepth drives it below 0 and above 1), unorm8 colour.
    const IntLanes lateDepth24 = shaders.writesFragDepth() ? depth24Lanes(out.fragDepth) : depth24;
    using UintLanes = Lanes<uint32_t>;
    const UintLanes rgba = UintLanes(unorm8Lanes(out.color[0][0])) | (UintLanes(unorm8Lanes(out.color[0][1])) << 8) |
                           (UintLanes(unorm8Lanes(out.color[0][2])) << 16) |
                           (UintLanes(unorm8Lanes(out.color[0][3])) << 24);
    for (int i = 0; i < kLanes; ++i) {
        if (!in.covered[i] || out.discarded[i]) continue;
        const size_t pixel = size_t(in.y[i]) * frame.width + in.x[i];
        if (!early && settings.depthTest) {
            if (!depthTestLess(uint32_t(lateDepth24[i]), frame.depth24[pixel])) continue;
            if (depthWrite) frame.depth24[pixel] = uint32_t(lateDepth24[i]);
        }
        uint32_t code = rgba[i];
        // Blending and sRGB encoding, lane by lane (stage7_output.h).
        if (st.state.blend || settings.srgbOutput) {
            const glm::vec4 fragColor(out.color[0][0][i], out.color[0][1][i], out.color[0][2][i], out.color[0][3][i]);
            const std::array<uint8_t, 4> stored =
                outputColor(fragColor, st.state.blend, settings.srgbOutput, &frame.rgba8[pixel * 4]);
            std::memcpy(&code, stored.data(), 4);
        }
        std::memcpy(&frame.rgba8[pixel * 4], &code, 4);
        frame.coverage[pixel] = 1;
    }
}

// Stages 4–7 of one tile: each triangle's covered pixels are gathered as 2×2
// quads (aligned to even coordinates: tiles start at multiples of 64), two quads
// to a call of the fragment shader. A triangle is convex, so each row's covered
// pixels are one run (rasterizeTriangle); a quad's corners are tested against
// the runs of its two rows.
void rasterizeTile(DrawState& st, const std::vector<ShaderTriangle*>& triangles, const std::vector<uint32_t>& bin,
                   const PixelRect& rect) {
    TileScratch scratch;
    struct Run {
        int x0 = INT_MAX, x1 = INT_MIN;  // covered pixels x0..x1 of a row (empty: x0 > x1)
        bool holds(int x) const { return x >= x0 && x <= x1; }
    };
    std::array<Run, kTileSize> runs;  // by row from rect.yMin (tiles start at even rows: a quad never leaves its tile)
    for (uint32_t index : bin) {
        const ShaderTriangle& t = *triangles[index];
        int y0 = INT_MAX, y1 = INT_MIN;
        rasterizeTriangle(t.setup, rect, [&](int x, int y) {
            Run& r = runs[size_t(y - rect.yMin)];
            r.x0 = std::min(r.x0, x), r.x1 = std::max(r.x1, x);
            y0 = std::min(y0, y), y1 = std::max(y1, y);
        });
        if (y0 > y1) continue;
        Quad quads[2];
        int quadCount = 0;
        for (int qy = y0 & ~1; qy <= y1; qy += 2) {
            // A quad's top row or right column may lie past the frame's edge or
            // outside the triangle: helpers there.
            Run& lower = runs[size_t(qy - rect.yMin)];
            Run& upper = runs[size_t(qy + 1 - rect.yMin)];
            const int xFirst = std::min(lower.x0, upper.x0) & ~1, xLast = std::max(lower.x1, upper.x1);
            for (int qx = xFirst; qx <= xLast; qx += 2) {
                const unsigned covered = unsigned(lower.holds(qx)) | unsigned(lower.holds(qx + 1)) << 1 |
                                         unsigned(upper.holds(qx)) << 2 | unsigned(upper.holds(qx + 1)) << 3;
                if (!covered) continue;
                quads[quadCount++] = {qx, qy, covered};
                if (quadCount == 2) {
                    shadeQuads(st, t, quads, 2, scratch);
                    quadCount = 0;
                }
            }
            lower = Run{};
            upper = Run{};
        }
        if (quadCount) shadeQuads(st, t, quads, quadCount, scratch);
    }
}

}  // namespace

void drawWithShaders(const ShaderDrawCall& call, ShaderExecutor& shaders, const ShaderDrawState& state,
                     const RenderSettings& settings, Frame& target) {
    const int threads = resolveThreadCount(settings.threads);
    RenderSettings frameSettings = settings;  // the framebuffer's size is the target's
    frameSettings.width = target.width;
    frameSettings.height = target.height;
    if (target.width < 1 || target.height < 1) return;
    DrawState st{shaders, state, frameSettings, target, makeViewport(frameSettings), 0, {}, {}, {}};
    const VaryingLayout& layout = shaders.varyingLayout();
    st.floatCount = layout.floatCount;
    st.slotQualifier.assign(size_t(layout.floatCount), Qualifier::Smooth);
    for (const VaryingSlot& slot : layout.slots) {
        const Qualifier q = slot.isInteger ? Qualifier::Flat : slot.qualifier;
        for (int k = slot.offset; k < slot.offset + slot.components && k < layout.floatCount; ++k) {
            st.slotQualifier[size_t(k)] = q;
            if (!slot.readByFragmentShader) continue;
            (q == Qualifier::Smooth ? st.interpolated.smooth : q == Qualifier::NoPerspective ? st.interpolated.noPerspective
                                                                                              : st.interpolated.flat)
                .push_back(k);
        }
    }

    // Stage 1: the vertex shader, in ordered batches.
    const size_t vertexCount = call.vertices.size();
    st.vertices.resize(vertexCount);
    const int vertexJobs = int((vertexCount + kVerticesPerJob - 1) / kVerticesPerJob);
    parallelFor(vertexJobs, threads, [&](int job, int) {
        const size_t begin = size_t(job) * kVerticesPerJob, end = std::min(vertexCount, begin + kVerticesPerJob);
        shaders.runVertices(call.vertices.data() + begin, end - begin, st.vertices.data() + begin);
        // Every vertex holds floatCount slots from here on, whatever the executor left.
        for (size_t i = begin; i < end; ++i) st.vertices[i].varyings.resize(size_t(st.floatCount), 0.0f);
    });

    // Stages 2–4 (setup), in ordered chunks of triangles.
    const size_t triangleCount = call.indices.empty() ? vertexCount / 3 : call.indices.size() / 3;
    auto vertexOf = [&](size_t corner) -> uint32_t {
        return call.indices.empty() ? uint32_t(corner) : call.indices[corner];
    };
    const int triangleJobs = int((triangleCount + kTrianglesPerJob - 1) / kTrianglesPerJob);
    std::vector<AssemblyJob> jobs(static_cast<size_t>(triangleJobs));
    parallelFor(triangleJobs, threads, [&](int j, int) {
        std::vector<float> scratch;
        AssemblyJob& out = jobs[size_t(j)];
        const size_t end = std::min(triangleCount, size_t(j + 1) * kTrianglesPerJob);
        for (size_t t = size_t(j) * kTrianglesPerJob; t < end; ++t) {
            const std::array<uint32_t, 3> index{vertexOf(3 * t), vertexOf(3 * t + 1), vertexOf(3 * t + 2)};
            if (index[0] >= vertexCount || index[1] >= vertexCount || index[2] >= vertexCount) continue;
            assembleTriangle(st, index, out, scratch);
        }
    });
    std::vector<ShaderTriangle*> triangles;
    std::vector<PixelBounds> bounds;
    for (AssemblyJob& job : jobs) {
        for (ShaderTriangle& t : job.triangles) {
            for (int i = 0; i < 3; ++i)
                t.varyings[i] = t.ref[i] >= 0 ? job.pool.data() + t.ref[i]
                                              : st.vertices[size_t(-(t.ref[i] + 1))].varyings.data();
            triangles.push_back(&t);
        }
        bounds.insert(bounds.end(), job.bounds.begin(), job.bounds.end());
    }

    // Stages 4–7, tile by tile, each tile's triangles in submission order.
    const TileGrid grid(target.width, target.height);
    const std::vector<std::vector<uint32_t>> bins = binByTile(bounds, grid);
    parallelFor(grid.count(), threads, [&](int job, int) {
        const int tile = tileOfJob(job, grid.count());
        const PixelRect rect = grid.rect(tile);
        if (state.pickedTileOnly && !(state.pickedX >= rect.xMin && state.pickedX <= rect.xMax &&
                                      state.pickedY >= rect.yMin && state.pickedY <= rect.yMax))
            return;
        if (!bins[size_t(tile)].empty()) rasterizeTile(st, triangles, bins[size_t(tile)], rect);
    });
}

}  // namespace pl
