#include "model/model_engine.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>

#include "model/assembly.h"
#include "model/frame_clear.h"
#include "model/frame_state.h"
#include "model/parallel.h"
#include "model/pixel_candidates.h"
#include "model/record_source.h"
#include "model/stage1_vertex.h"
#include "model/stage2_clip.h"
#include "model/stage3_viewport.h"
#include "model/stage4_raster.h"
#include "model/stage5_interpolate.h"
#include "model/stage6_fragment.h"
#include "model/stage6_texture.h"
#include "model/stage7_output.h"
#include "model/tiles.h"
#include "uniforms.h"

namespace pl {

Status validateSettings(const RenderSettings& s) {
    if (s.width < 1 || s.height < 1 || s.width > kMaxFrameSide || s.height > kMaxFrameSide)
        return Error{"--size", "frame size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                                   " is out of range", "use 1..8192 on each side, e.g. 640x480"};
    if (!(s.depthRangeNear >= 0.0f && s.depthRangeNear <= 1.0f && s.depthRangeFar >= 0.0f && s.depthRangeFar <= 1.0f))
        return Error{"depth range", "glDepthRange values must lie in [0, 1]", ""};
    if (s.spanLength < 1 || s.spanLength > 4096)
        return Error{"--span", "span length " + std::to_string(s.spanLength) + " is out of range", "use 1..4096 pixels"};
    if (s.subpixelBits < kMinSubpixelBits || s.subpixelBits > kMaxSubpixelBits)
        return Error{"--subpixel-bits", std::to_string(s.subpixelBits) + " subpixel bits is out of range",
                     "use " + std::to_string(kMinSubpixelBits) + ".." + std::to_string(kMaxSubpixelBits)};
    if (s.threads < 0 || s.threads > 256) return Error{"--threads", "thread count out of range", "use 0 (all cores) to 256"};
    if (!(s.exposure >= kMinExposure && s.exposure <= kMaxExposure))
        return Error{"--exposure", "exposure " + std::to_string(s.exposure) + " is out of range", "use 1e-6 to 1e6"};
    return Status::success();
}

namespace {

// The frame is rasterized tile by tile (tiles.h). Vertices per job of stage 1.
constexpr int kVerticesPerJob = 1024;

// What one tile recorded while it was shaded.
// A cache line of its own: neighbouring tiles' sinks are counted into by two
// threads at once.
struct alignas(64) FragmentSink {
    std::vector<FragmentSummary> summaries;
    std::vector<FragmentRecord> fragments;
    std::vector<LightTermRecord> lightTerms;
    uint64_t shaded = 0, passed = 0;

    void reset() {  // as AssemblyOutput::reset
        summaries.clear();
        fragments.clear();
        lightTerms.clear();
        shaded = passed = 0;
    }
};

// How many triangles ahead a tile fetches the records it will read.
constexpr size_t kPrefetchAhead = 6;

// Ask for every cache line of *record (a hint: no effect on any result).
template <class Record>
void prefetchRecord(const Record* record) {
    const char* p = reinterpret_cast<const char*>(record);
    for (size_t offset = 0; offset < sizeof(Record); offset += 64) __builtin_prefetch(p + offset);
}

// The full record of one fragment at the picked pixel: every varying, every
// shading term. Only the picked pixel pays for it.
void recordFragment(const FrameState& st, const RasterTriangle& rt, int x, int y, uint32_t depth24,
                    uint32_t stored, DepthResult depthResult, FragmentSink& sink) {
    const RenderSettings& settings = st.settings;
    InterpolatedFragment in = interpolateFragment(rt.v, rt.setup, x, y, settings, kAllVaryings);
    FragmentRecord rec;
    std::array<LightTermRecord, kMaxLights> lights;
    const Texture* texture = st.baseColorTextures[rt.mesh];
    const Material& material = st.meshUniforms[rt.mesh].material;
    glm::vec3 sample(0.0f);
    float sampleAlpha = 1.0f;
    if (texture) {
        rec.texture = traceTextureLookup(*texture, rt.v, rt.setup, x, y, getVarying<2>(in.varyings, Varying::Uv),
                                         settings);
        rec.texture.texture = uint32_t(material.baseColorTexture);
        sample = glm::vec3(rec.texture.result);
        sampleAlpha = rec.texture.result.a;
    }
    glm::vec4 color = runFragmentShader(in.varyings, st.frameUniforms, material, settings, &rec.shading, lights.data(),
                                        texture ? &sample : nullptr, rt.setup.frontFacing, sampleAlpha);
    // Stage 7: the alpha test's input, blending over what the pixel holds now
    // (this fragment has not been written yet), the encoding.
    const float colorAlpha = in.varyings[kVaryingOffset[int(Varying::Color)] + 3];
    rec.output.alpha = fragmentAlpha(material, colorAlpha, texture ? &sampleAlpha : nullptr);
    rec.output.alphaMode = uint8_t(material.alphaMode);
    rec.output.alphaCutoff = material.alphaCutoff;
    rec.output.discarded = depthResult == DepthResult::Discarded;
    const uint8_t* dst = &st.frame.rgba8[(size_t(y) * st.frame.width + x) * 4];
    const std::array<uint8_t, 4> written =
        outputColor(color, material.alphaMode == Material::AlphaMode::Blend, settings.srgbOutput, dst, &rec.output);
    rec.primitive = uint32_t(rt.primitiveRecord);
    rec.x = x;
    rec.y = y;
    rec.fragCoord = glm::vec4(float(x) + 0.5f, float(y) + 0.5f, in.zWindow, in.invW);
    rec.baryScreen = glm::vec3(in.baryScreen);
    rec.baryPerspective = in.baryPerspective;
    rec.varyings = in.varyings;
    rec.depth24 = depth24;
    rec.depth24Before = stored;
    rec.depthTest = depthResult;
    rec.rgba8 = written;
    rec.shading.lightBegin = uint32_t(sink.lightTerms.size());
    rec.shading.lightCount = settings.shadingRate == ShadingRate::PerFragment ? uint32_t(st.frameUniforms.lightCount) : 0;
    for (uint32_t i = 0; i < rec.shading.lightCount; ++i) sink.lightTerms.push_back(lights[i]);
    sink.fragments.push_back(rec);
}

// Stages 6–7 for lanes whose varyings are in: the lit fragment shader on the
// `wanted` lanes, then their colour (blended and encoded as the material and
// settings ask) and coverage written. `run`: the eight lanes are one row's
// consecutive pixels. `summary` (a frame trace): each lane's FragmentSummary.
// (Inlined: called for most groups, and its arguments cost ~30 instructions a call.)
[[gnu::always_inline]] inline void shadeLanes(const FrameState& st, uint32_t mesh, bool frontFacing,
                                              const VaryingLanes& varyings, const IntLanes& x,
                const IntLanes& y, int count, const Vec3<FloatLanes>* sample, FloatLanes sampleAlpha, FloatMask wanted,
                int passedCount, bool run, const size_t* summary, FragmentSink& sink) {
    const RenderSettings& settings = st.settings;
    Frame& frame = st.frame;
    const Material& material = st.meshUniforms[mesh].material;
    const bool textured = sample != nullptr;
    Vec3<FloatLanes> radiance;
    runFragmentShaderLanes(varyings, st.frameUniforms, material, settings, radiance, wanted, sample, frontFacing);
    // Stage 7. The four unorm8 codes of each lane packed as the bytes r, g, b, a
    // in memory (little-endian); fragColor.a is 1 (unorm8 255) but for BLEND.
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "rgba8 packing assumes little-endian lanes");
    const bool blend = material.alphaMode == Material::AlphaMode::Blend;
    // Not blended, the encoding is lane-wise (outputColor's, rgb by srgb8Lanes with sRGB output).
    auto encode = [&](FloatLanes c) { return settings.srgbOutput ? srgb8Lanes(c) : unorm8Lanes(c); };
    IntLanes rgba = encode(radiance.x) | (encode(radiance.y) << 8) | (encode(radiance.z) << 16) | int32_t(0xFF000000u);
    if (blend) {
        // Blending, lane by lane (outputColor).
        const FloatLanes alpha = fragmentAlpha(material, varyings[kVaryingOffset[int(Varying::Color)] + 3],
                                               textured ? &sampleAlpha : nullptr);
        for (int i = 0; i < count; ++i) {
            if (!wanted[i]) continue;
            const glm::vec4 fragColor(radiance.x[i], radiance.y[i], radiance.z[i], blend ? alpha[i] : 1.0f);
            const std::array<uint8_t, 4> out = outputColor(
                fragColor, blend, settings.srgbOutput, &frame.rgba8[(size_t(y[i]) * frame.width + x[i]) * 4]);
            uint32_t code;
            std::memcpy(&code, out.data(), 4);
            rgba[i] = int32_t(code);
        }
    }
    if (run && !blend) {
        // As the loop below, the lanes that failed writing back what they read.
        const size_t first = size_t(y[0]) * frame.width + x[0];
        IntLanes old;
        std::memcpy(&old, &frame.rgba8[first * 4], sizeof old);
        const IntLanes written = wanted ? rgba : old;
        std::memcpy(&frame.rgba8[first * 4], &written, sizeof written);
        ByteLanes coverage;
        std::memcpy(&coverage, &frame.coverage[first], sizeof coverage);
        coverage |= lowBytes(wanted & 1);
        std::memcpy(&frame.coverage[first], &coverage, sizeof coverage);
        sink.shaded += uint64_t(passedCount);
        sink.passed += uint64_t(passedCount);
        return;
    }
    for (int i = 0; i < count; ++i) {
        if (!wanted[i]) continue;
        const size_t pixel = size_t(y[i]) * frame.width + x[i];
        const int32_t code = rgba[i];
        std::memcpy(&frame.rgba8[pixel * 4], &code, 4);
        frame.coverage[pixel] = 1;
        if (summary) std::memcpy(sink.summaries[summary[i]].rgba8.data(), &code, 4);
    }
    sink.shaded += uint64_t(passedCount);
    sink.passed += uint64_t(passedCount);
}

// The passing lanes of small triangles, gathered until eight (or a triangle of
// another mesh or facing) come: a mesh of a million triangles at 1920×1080
// made one group per kept triangle, each shading all eight lanes for one or two
// fragments (callgrind, torus.glb: 180,086 groups for 179,899 triangles). Each
// lane is its own computation, so where it is shaded changes no bit; the depth
// test has been made triangle by triangle in order, and the colours are
// written lane by lane in the order they came (a later triangle's fragment at
// the same pixel, having passed against the earlier one's depth, wins).
struct PendingLanes {
    int count = 0;
    uint32_t mesh = 0;
    bool frontFacing = true;
    IntLanes x{}, y{};
    VaryingLanes varyings{};
    Vec3<FloatLanes> sample{};
};

// Whether a waiting lane is at one of the first `count` pixels (x[i], y[i]).
bool sharesPixel(const PendingLanes& p, const IntLanes& x, const IntLanes& y, int count) {
    const IntLanes inGroup = IntLanes{0, 1, 2, 3, 4, 5, 6, 7} < count;
    for (int j = 0; j < p.count; ++j)
        if (anyLane((x == p.x[j]) & (y == p.y[j]) & inGroup)) return true;
    return false;
}

void shadePending(const FrameState& st, PendingLanes& p, FragmentSink& sink) {
    if (p.count == 0) return;
    const bool textured = st.baseColorTextures[p.mesh] != nullptr;
    const FloatMask wanted = IntLanes{0, 1, 2, 3, 4, 5, 6, 7} < p.count;
    // The sample's alpha matters only to BLEND, which is never pending.
    shadeLanes(st, p.mesh, p.frontFacing, p.varyings, p.x, p.y, p.count, textured ? &p.sample : nullptr,
               splat<FloatLanes>(1.0f), wanted, p.count, false, nullptr, sink);
    p.count = 0;
}

// Stages 5–7 for up to eight covered pixels of one triangle, one lane each
// (core/model/lanes.h), the way a GPU shades a group of fragments.
void shadeFragments(const FrameState& st, const RasterTriangle& rt, FragmentLanes& f, FragmentSink& sink,
                    PendingLanes& pending) {
    const RenderSettings& settings = st.settings;
    Frame& frame = st.frame;
    const bool summarize = st.request.wantsFrame();
    // Whether these lanes hold the picked pixel's record: checked per group of
    // eight, not per triangle, or the whole of a large triangle under the pick
    // (a screen-filling floor) took the lane-by-lane path below (1920×1080:
    // a one-pixel trace cost 1.3–1.5× a frame without one). The lanes come in
    // raster order (rows bottom to top), so a group whose rows miss the pick's
    // is passed over before its lanes are compared.
    const int pickX = st.request.pixelX, pickY = st.request.pixelY;
    const bool picking = rt.primitiveRecord >= 0 && st.request.granularity != Granularity::Off &&
                         f.y[0] <= pickY && pickY <= f.y[f.count - 1] &&
                         anyLane((f.x == pickX) & (f.y == pickY) & (IntLanes{0, 1, 2, 3, 4, 5, 6, 7} < f.count));
    // Early depth test (§14.9 allows it: lit.frag writes no depth and has no side
    // effects): only z is interpolated until a lane has passed.
    interpolateDepthLanes(rt.setup, f);
    const IntLanes fragmentDepth24 = depth24Lanes(f.zWindow);
    const Material& material = st.meshUniforms[rt.mesh].material;
    const Texture* texture = st.baseColorTextures[rt.mesh];
    const size_t textureIndex = size_t(material.baseColorTexture);
    const DecodedTexels* decoded =
        texture && textureIndex < st.decodedTextures.size() ? st.decodedTextures[textureIndex].get() : nullptr;
    // lit.frag reads uv only for the texture and the procedural checker
    // (albedoAt): without either, its two components are not interpolated.
    uint32_t varyingMask = st.varyingMask;
    if (!texture && !(material.checkerCount > 0.0f)) varyingMask &= ~(1u << int(Varying::Uv));
    Vec3<FloatLanes> sample;
    FloatLanes sampleAlpha = splat<FloatLanes>(1.0f);
    // A MASK material's fragment shader discards where alpha < alphaCutoff, so
    // the alpha is worked out before the depth test (the early test of §14.9
    // is not allowed with discard); a discarded lane is never depth-tested.
    const bool masked = material.alphaMode == Material::AlphaMode::Mask;
    std::array<bool, kLanes> discarded{};
    FloatMask discardedLanes{};  // the same, as a lane mask
    if (masked) {
        interpolateVaryingsLanes(rt.v, rt.setup, settings, varyingMask, f);
        if (texture) sampleTextureLanes(*texture, rt.v, rt.setup, settings, f, sample, &sampleAlpha, decoded);
        const FloatLanes alpha = fragmentAlpha(material, f.varyings[kVaryingOffset[int(Varying::Color)] + 3],
                                               texture ? &sampleAlpha : nullptr);
        discardedLanes = alpha < material.alphaCutoff;
        for (int i = 0; i < f.count; ++i) discarded[i] = discardedLanes[i] != 0;
    }
    std::array<bool, kLanes> passed{};
    std::array<size_t, kLanes> summary{};
    int passedCount = 0;
    // Only lanes that hold a covered pixel and passed are lit.
    FloatMask wanted{};
    const bool plain = !summarize && !picking;
    // Eight pixels side by side on one row (most groups of a large triangle:
    // the lanes come in raster order, so eight on a row spanning seven columns
    // are consecutive): the depths, colours and coverage are read and written
    // as whole vectors, not lane by lane (a third of shadeFragments' own
    // instructions at 1920×1080 were those lane loops).
    const bool run = plain && f.count == kLanes && f.y[0] == f.y[kLanes - 1] && f.x[kLanes - 1] - f.x[0] == kLanes - 1;
    // A record reads the frame as the triangles before left it.
    if (!plain) shadePending(st, pending, sink);
    if (plain) {
        // The frame without a record (no record to make): the depth test in all
        // lanes at once (a MASK material's discarded lanes never take it), then
        // the passing lanes' writes.
        // Depths are below 2^24, so the signed comparison is depthTestLess's.
        const IntLanes laneIndex{0, 1, 2, 3, 4, 5, 6, 7};
        const IntLanes pixel = f.y * frame.width + f.x;  // below 8192² < 2^31
        IntLanes stored;
        if (run) std::memcpy(&stored, &frame.depth24[size_t(pixel[0])], sizeof stored);
        else for (int i = 0; i < kLanes; ++i) stored[i] = int32_t(frame.depth24[size_t(pixel[i])]);
        IntLanes pass = (laneIndex < f.count) & ~discardedLanes;
        if (settings.depthTest) pass &= fragmentDepth24 < stored;
        if (run) {
            // The failing lanes write back the depth they read: the same bytes.
            const IntLanes depth = pass ? fragmentDepth24 : stored;
            if (settings.depthTest) std::memcpy(&frame.depth24[size_t(pixel[0])], &depth, sizeof depth);
        } else if (settings.depthTest) {
            for (int i = 0; i < f.count; ++i)
                if (pass[i]) frame.depth24[size_t(pixel[i])] = uint32_t(fragmentDepth24[i]);
        }
        // From here on the lanes that passed are `wanted` (passed[] is the
        // recording path's): counted, not copied out lane by lane.
        passedCount = countLanes(pass);
        wanted = pass;
    }
    for (int i = 0; i < f.count && !plain; ++i) {
        const int x = f.x[i], y = f.y[i];
        const size_t pixel = size_t(y) * frame.width + x;
        const uint32_t depth24 = uint32_t(fragmentDepth24[i]);
        const uint32_t stored = frame.depth24[pixel];
        passed[i] = !discarded[i] && (!settings.depthTest || depthTestLess(depth24, stored));
        passedCount += passed[i];
        const DepthResult depthResult = discarded[i]        ? DepthResult::Discarded
                                        : !settings.depthTest ? DepthResult::Disabled
                                        : passed[i]         ? DepthResult::Passed
                                                            : DepthResult::Failed;
        if (picking && st.request.wantsPixel(x, y))
            recordFragment(st, rt, x, y, depth24, stored, depthResult, sink);
        if (passed[i] && settings.depthTest) frame.depth24[pixel] = depth24;
        if (summarize) {
            // The colour is filled in once the lanes are shaded.
            summary[i] = sink.summaries.size();
            sink.summaries.push_back({uint32_t(rt.primitiveRecord), uint16_t(x), uint16_t(y), depth24, {0, 0, 0, 0},
                                      depthResult, passed[i]});
        }
    }
    if (passedCount == 0) return;

    // Only the varyings the fragment shader reads (a masked triangle's are in already).
    if (!masked) {
        interpolateVaryingsLanes(rt.v, rt.setup, settings, varyingMask, f);
        if (texture) sampleTextureLanes(*texture, rt.v, rt.setup, settings, f, sample, &sampleAlpha, decoded);
    }
    if (!plain)
        for (int i = 0; i < f.count; ++i) wanted[i] = passed[i] ? -1 : 0;
    // A small triangle's plain group with at most half its lanes passing waits
    // to be shaded with the next ones' passing lanes (PendingLanes). A fuller
    // group gains less than its copy costs, and a large triangle's partial
    // groups (depth-stress: lanes behind the plate drawn before) seldom meet
    // others that fit (callgrind: 36,989 shader runs became 36,350, and the
    // frame cost 6% more instructions).
    const TriangleSetup& s = rt.setup;
    if (plain && passedCount <= kLanes / 2 && (s.xMax - s.xMin + 1) * (s.yMax - s.yMin + 1) <= 2 * kLanes &&
        material.alphaMode != Material::AlphaMode::Blend) {
        if (pending.count + passedCount > kLanes || pending.mesh != rt.mesh || pending.frontFacing != rt.setup.frontFacing)
            shadePending(st, pending, sink);
        pending.mesh = rt.mesh;
        pending.frontFacing = rt.setup.frontFacing;
        for (int i = 0; i < f.count; ++i) {
            if (!wanted[i]) continue;
            const int j = pending.count++;
            pending.x[j] = f.x[i];
            pending.y[j] = f.y[i];
            for (int k = 0; k < kVaryingFloats; ++k) pending.varyings[size_t(k)][j] = f.varyings[size_t(k)][i];
            if (texture) {
                pending.sample.x[j] = sample.x[i];
                pending.sample.y[j] = sample.y[i];
                pending.sample.z[j] = sample.z[i];
            }
        }
        if (pending.count == kLanes) shadePending(st, pending, sink);
        return;
    }
    // Anything else is shaded now. It writes only its own pixels: the lanes
    // waiting go first only if one of them is at one of those (so that a
    // pixel's writes stay in submission order); else they wait on for lanes to
    // join them (depth-stress: full groups between partial ones).
    if (pending.count > 0 && sharesPixel(pending, f.x, f.y, f.count)) shadePending(st, pending, sink);
    shadeLanes(st, rt.mesh, rt.setup.frontFacing, f.varyings, f.x, f.y, f.count, texture ? &sample : nullptr,
               sampleAlpha, wanted, passedCount, run, summarize ? summary.data() : nullptr, sink);
}

// Stage 1 for every mesh; the vertex records when the trace wants them (made in
// the same jobs: a picked pixel's trace holds every vertex, and building 10k
// records on one thread cost more than the 5% a one-pixel trace may add).
// Into `stage`, whose vectors keep their room from the frame before (FrameScratch).
void runVertexStage(const Scene& scene, const FrameState& st, int threads, Trace& trace, VertexStageOutput& stage) {
    std::vector<VertexOutputs>& outputs = stage.outputs;
    outputs.resize(scene.meshes.size());
    stage.inWindow.resize(scene.meshes.size());
    size_t vertexBase = 0;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        const size_t n = mesh.vertexCount();
        outputs[m].resize(n);
        stage.inWindow[m].resize(n);
        const int subpixelBits = subpixelBitsOf(st.settings);
        trace.worldFromObject.push_back(mesh.worldFromObject);
        // Records made on demand are numbered as kept ones would be.
        const bool onDemand = st.recordsOnDemand || st.vertexRecordsOnDemand;
        const size_t recordBase = onDemand ? vertexBase : trace.keptVertices().size();
        vertexBase += n;
        trace.meshVertexBase.push_back(uint32_t(recordBase));
        const bool records = st.request.any() && !onDemand;
        if (records) trace.keptVertices().resize(recordBase + n);
        std::vector<VertexRecord>& kept = trace.keptVertices();
        const int jobs = int((n + kVerticesPerJob - 1) / kVerticesPerJob);
        parallelFor(jobs, threads, [&](int job, int) {
            size_t end = std::min(n, size_t(job + 1) * kVerticesPerJob);
            for (size_t i = size_t(job) * kVerticesPerJob; i < end; ++i) {
                const VertexOutput& out = outputs[m][i] =
                    runVertexShader(vertexInputOf(mesh, i), st.frameUniforms, st.meshUniforms[m], st.settings);
                stage.inWindow[m][i] = vertexInWindow(out.gl_Position, st.viewport, subpixelBits);
                if (records) kept[recordBase + i] = makeVertexRecord(mesh, uint32_t(m), i, out, st.viewport);
            }
        });
    }
}

// Stages 4–7 tile by tile. Each tile lists the triangles whose bounds touch it,
// in submission order, and is shaded by one worker. `bins` and `sinks` are
// FrameScratch's, refilled.
void runRasterStage(const FrameState& st, int threads, const KeptTriangles& kept, uint32_t recordCount,
                    std::vector<std::vector<uint32_t>>& bins, std::vector<FragmentSink>& sinks, Trace& trace) {
    const std::vector<const RasterTriangle*>& triangles = kept.triangles;
    const TileGrid grid(st.settings.width, st.settings.height);
    binByTile(kept.bounds, grid, bins);
    // One sink per tile: a tile's records come out in primitive order already.
    sinks.resize(bins.size());
    parallelFor(int(bins.size()), threads, [&](int job, int) {
        const int tile = tileOfJob(job, int(bins.size()));
        const PixelRect rect = grid.rect(tile);
        FragmentSink& sink = sinks[size_t(tile)];
        sink.reset();
        // glClear of colour, depth (2^24 − 1) and coverage, for this tile: the
        // frame's buffers come uninitialised (runModel), so the clear is written
        // here, in parallel and while the tile is in cache (llvmpipe also clears
        // tile by tile; frame_clear.h).
        const std::vector<uint32_t>& bin = bins[size_t(tile)];
        if (bin.empty()) clearUntouchedTile(st.frame, rect, st.clearRgba8);
        else clearTile(st.frame, rect, st.clearRgba8);
        FragmentLanes lanes;
        PendingLanes pending;
        for (size_t k = 0; k < bin.size(); ++k) {
            // A tile's triangles lie apart in memory, one record each, ~390 bytes:
            // ask for a later one's now, or each small triangle waits on memory
            // (profile, 1M triangles: half the tile loop stalled on its first read).
            if (k + kPrefetchAhead < bin.size()) prefetchRecord(triangles[bin[k + kPrefetchAhead]]);
            const RasterTriangle& rt = *triangles[bin[k]];
            // Covered pixels are gathered eight at a time, in raster order, a
            // run at a time: eight of a run fill the lanes as one vector each
            // for x and y (pixel by pixel, filling them cost a tenth of a large
            // triangle's fragment, 1920×1080).
            rasterizeTriangleSpans(rt.setup, rect, [&](int y, int xBegin, int xEnd) {
                for (int x = xBegin; x <= xEnd;) {
                    if (lanes.count == 0 && xEnd - x + 1 >= kLanes) {
                        lanes.x = x + IntLanes{0, 1, 2, 3, 4, 5, 6, 7};
                        lanes.y = IntLanes{} + y;  // y in every lane
                        lanes.count = kLanes;
                        x += kLanes;
                    } else {
                        lanes.x[lanes.count] = x;
                        lanes.y[lanes.count] = y;
                        ++lanes.count;
                        ++x;
                    }
                    if (lanes.count == kLanes) {
                        shadeFragments(st, rt, lanes, sink, pending);
                        lanes.count = 0;
                    }
                }
            });
            if (lanes.count > 0) shadeFragments(st, rt, lanes, sink, pending);
            lanes.count = 0;
        }
        shadePending(st, pending, sink);
    });

    // Gather the records in primitive order; within a primitive, tile by tile
    // (tiles in rows, bottom to top) and rows bottom to top within a tile — the
    // order llvmpipe's tiled rasterizer produces them in. A counting sort by
    // primitive keeps that order and costs one pass.
    for (const FragmentSink& sink : sinks) {
        trace.counts.fragmentsShaded += sink.shaded;
        trace.counts.fragmentsPassedDepth += sink.passed;
    }
    if (st.request.wantsFrame()) {
        // Fragments per primitive (kept in the records when they are kept).
        std::vector<uint32_t> count(recordCount, 0);
        for (const FragmentSink& sink : sinks)
            for (const FragmentSummary& f : sink.summaries) ++count[f.primitive];
        if (!st.recordsOnDemand)
            for (size_t p = 0; p < trace.keptPrimitives().size(); ++p) trace.keptPrimitives()[p].fragmentCount = count[p];
        std::vector<size_t> next(size_t(recordCount) + 1, 0);
        for (size_t p = 0; p < recordCount; ++p) next[p + 1] = next[p] + count[p];
        trace.frameFragments.resize(next.back());
        for (const FragmentSink& sink : sinks)
            for (const FragmentSummary& f : sink.summaries) trace.frameFragments[next[f.primitive]++] = f;
    }
    // The picked pixel lies in one tile, whose records are in primitive order.
    for (const FragmentSink& sink : sinks)
        for (FragmentRecord f : sink.fragments) {
            const LightTermRecord* lights = sink.lightTerms.data() + f.shading.lightBegin;
            f.shading.lightBegin = uint32_t(trace.lightTerms.size());
            trace.lightTerms.insert(trace.lightTerms.end(), lights, lights + f.shading.lightCount);
            trace.fragments.push_back(f);
            if (!st.request.wantsFrame()) ++trace.keptPrimitives()[f.primitive].fragmentCount;
        }
}

// Stages 4–7 at the picked pixel alone (renderModelPixel): the kept triangles
// are those whose bounds hold it, in submission order; each is tested for
// coverage at that one pixel centre and shaded there with the frame's code.
void runRasterPixel(const FrameState& st, const std::vector<const RasterTriangle*>& triangles, Trace& trace) {
    const int x = st.request.pixelX, y = st.request.pixelY;
    const PixelRect rect{x, y, x, y};
    std::memcpy(&st.frame.rgba8[(size_t(y) * st.frame.width + x) * 4], st.clearRgba8.data(), 4);
    FragmentSink sink;
    FragmentLanes lanes;
    PendingLanes pending;
    for (const RasterTriangle* rt : triangles) {
        lanes.count = 0;
        rasterizeTriangle(rt->setup, rect, [&](int px, int py) {
            lanes.x[lanes.count] = px;
            lanes.y[lanes.count] = py;
            ++lanes.count;
        });
        if (lanes.count > 0) shadeFragments(st, *rt, lanes, sink, pending);
    }
    shadePending(st, pending, sink);
    trace.counts.fragmentsShaded += sink.shaded;
    trace.counts.fragmentsPassedDepth += sink.passed;
    for (FragmentRecord f : sink.fragments) {
        const LightTermRecord* lights = sink.lightTerms.data() + f.shading.lightBegin;
        f.shading.lightBegin = uint32_t(trace.lightTerms.size());
        trace.lightTerms.insert(trace.lightTerms.end(), lights, lights + f.shading.lightCount);
        trace.fragments.push_back(f);
        ++trace.keptPrimitives()[f.primitive].fragmentCount;
    }
}

// renderModelPixel: the whole vertex shader only for the vertices of triangles
// that can hold the pixel (pixel_candidates.h: gl_Position alone for the rest),
// then stages 2–4 for those triangles as the frame runs them and 4–7 at the
// pixel. Records are numbered as the frame's trace numbers them (vertex records
// from each mesh's base, though none are kept).
void runPixelOnly(const Scene& scene, const FrameState& st, int threads, Trace& trace) {
    const PixelCandidates candidates = findPixelCandidates(scene, st.frameUniforms, st.meshUniforms, st.viewport,
                                                           st.request.pixelX, st.request.pixelY, threads);
    std::vector<std::vector<VertexOutput>> outputs(scene.meshes.size());
    std::vector<std::vector<VertexInWindow>> inWindow(scene.meshes.size());
    const int subpixelBits = subpixelBitsOf(st.settings);
    uint32_t vertexBase = 0;
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        trace.worldFromObject.push_back(mesh.worldFromObject);
        trace.meshVertexBase.push_back(vertexBase);
        vertexBase += uint32_t(mesh.vertexCount());
        for (uint32_t i : candidates.vertices[m]) {
            outputs[m].push_back(runVertexShader(vertexInputOf(mesh, i), st.frameUniforms, st.meshUniforms[m], st.settings));
            inWindow[m].push_back(vertexInWindow(outputs[m].back().gl_Position, st.viewport, subpixelBits));
        }
    }
    AssemblyOutput out;
    for (const PixelCandidates::Triangle& c : candidates.triangles) {
        const Mesh& mesh = scene.meshes[c.mesh];
        const std::vector<uint32_t>& used = candidates.vertices[c.mesh];
        std::array<uint32_t, 3> records;
        std::array<const VertexOutput*, 3> vs;
        std::array<const VertexInWindow*, 3> ws;
        for (int k = 0; k < 3; ++k) {
            const uint32_t index = mesh.indices[3 * c.triangle + k];
            records[k] = trace.meshVertexBase[c.mesh] + index;
            const size_t slot = size_t(std::lower_bound(used.begin(), used.end(), index) - used.begin());
            vs[k] = &outputs[c.mesh][slot];
            ws[k] = &inWindow[c.mesh][slot];
        }
        assembleTriangle(st, c.mesh, c.triangle, records, vs, ws, out);
    }
    out.counts.trianglesSubmitted = candidates.trianglesSubmitted;
    trace.counts = out.counts;
    trace.keptPrimitives() = std::move(out.primitives);
    trace.notes.insert(trace.notes.end(), candidates.notes.begin(), candidates.notes.end());
    std::vector<const RasterTriangle*> kept;
    for (const RasterTriangle& rt : out.triangles) kept.push_back(&rt);
    runRasterPixel(st, kept, trace);
}

// Every buffer a frame's stages fill, kept from render to render: reused, its
// pages stay mapped and resident. Made afresh each render, a 1M-triangle frame
// at 1280×720 took 4 000–19 000 fresh-page faults (16–75 MB: the kept triangles
// and the 44 MB of vertex outputs), which a worker thread's malloc arena hands
// back to the kernel as soon as they are freed (glibc unmaps a per-thread heap
// once it is empty, whatever M_TRIM_THRESHOLD says) — measured with
// bench/pause_probe.cpp. llvmpipe keeps its scene bins the same way.
struct FrameScratch {
    VertexStageOutput vertex;
    std::vector<AssemblyOutput> assembled;  // one per clip/setup job
    KeptTriangles kept;
    std::vector<std::vector<uint32_t>> bins;  // per tile
    std::vector<FragmentSink> sinks;          // per tile
    size_t sizedFor = 0;  // the most source triangles a frame drawn with it had
};

// Scratch not in use. A render takes one (or makes one) and gives it back, so
// renders that run at once (the GUI's jobs) never share one, and as many are
// kept as ever ran at once.
class ScratchPool {
public:
    std::unique_ptr<FrameScratch> take() {
        std::lock_guard<std::mutex> lock(m_);
        if (free_.empty()) return std::make_unique<FrameScratch>();
        std::unique_ptr<FrameScratch> s = std::move(free_.back());
        free_.pop_back();
        return s;
    }
    void give(std::unique_ptr<FrameScratch> s) {
        std::lock_guard<std::mutex> lock(m_);
        free_.push_back(std::move(s));
    }

private:
    std::mutex m_;
    std::vector<std::unique_ptr<FrameScratch>> free_;
};

// One render's scratch, sized to its scene: scratch grown by a scene more than
// eight times this one's triangle count is let go and made anew (a small scene
// after the 1M sphere does not keep ~200 MB).
class ScratchLease {
public:
    explicit ScratchLease(const Scene& scene) : s_(pool().take()) {
        const size_t triangles = scene.triangleCount();
        if (s_->sizedFor > 8 * std::max<size_t>(triangles, 4096)) s_ = std::make_unique<FrameScratch>();
        s_->sizedFor = std::max(s_->sizedFor, triangles);
    }
    ~ScratchLease() { pool().give(std::move(s_)); }
    ScratchLease(const ScratchLease&) = delete;
    ScratchLease& operator=(const ScratchLease&) = delete;
    FrameScratch* operator->() { return s_.get(); }

private:
    static ScratchPool& pool() {
        static ScratchPool p;
        return p;
    }
    std::unique_ptr<FrameScratch> s_;
};

}  // namespace

namespace {
Expected<RenderResult> runModel(const Scene& scene, std::shared_ptr<const Scene> shared, const RenderSettings& settings,
                                const TraceRequest& request, bool pixelOnly) {
    if (Status s = validateSettings(settings); !s) return *s.error;
    const int threads = resolveThreadCount(settings.threads);
    RenderResult result;
    Frame& frame = result.frame;
    Trace& trace = result.trace;
    // The whole frame's tile jobs write every pixel's clear (runRasterStage);
    // the pixel-only run writes one pixel, so its frame is cleared here.
    if (pixelOnly) frame.resize(settings.width, settings.height);
    else frame.resizeUninitialised(settings.width, settings.height);

    trace.engine = "model";
    trace.request = request;
    trace.settings = settings;
    trace.width = settings.width;
    trace.height = settings.height;
    FrameState st{settings, request, makeFrameUniforms(scene, settings), makeViewport(settings), {}, frame,
                  varyingsReadByFragmentShader(settings), clearRgba8(scene.clearColor, settings.srgbOutput), pixelOnly};
    for (const Mesh& mesh : scene.meshes) {
        st.meshTriangleBase.push_back(0);
        st.meshUniforms.push_back(makeMeshUniforms(mesh));
        st.baseColorTextures.push_back(baseColorTextureOf(scene, mesh, settings));
        st.meshes.push_back(&mesh);
        // The texture's decoded copy, looked up once a texture (instanced meshes share one).
        if (const Texture* t = st.baseColorTextures.back()) {
            st.decodedTextures.resize(scene.textures.size());
            std::shared_ptr<const DecodedTexels>& d = st.decodedTextures[size_t(mesh.material.baseColorTexture)];
            if (!d) d = decodedTexelsOf(*t);
        }
    }
    st.recordsOnDemand = request.wantsFrame() && !request.keepAllRecords && !pixelOnly;
    st.vertexRecordsOnDemand = request.granularity == Granularity::Pixel && shared && !pixelOnly;
    for (size_t m = 1; m < scene.meshes.size(); ++m)
        st.meshTriangleBase[m] = st.meshTriangleBase[m - 1] + uint32_t(scene.meshes[m - 1].triangleCount());
    trace.viewFromWorld = st.frameUniforms.viewFromWorld;
    trace.clipFromView = st.frameUniforms.clipFromView;
    if (int(scene.lights.size()) > kMaxLights)
        trace.notes.push_back("only the first " + std::to_string(kMaxLights) + " lights are used");

    if (pixelOnly) {
        runPixelOnly(scene, st, threads, trace);
    } else {
        // Stage 1: the vertex shader, once per vertex.
        ScratchLease scratch(scene);
        runVertexStage(scene, st, threads, trace, scratch->vertex);
        // Stages 2–4 (setup): clip, divide + viewport, triangle setup, in submission order.
        uint32_t recordCount = 0;
        std::vector<FanRun> fanRuns;
        runAssembly(scene, st, threads, scratch->vertex, scratch->assembled, scratch->kept, trace, recordCount, fanRuns);
        // Stages 4–7: coverage, interpolation, fragment shader, depth test and output.
        runRasterStage(st, threads, scratch->kept, recordCount, scratch->bins, scratch->sinks, trace);
        if (st.vertexRecordsOnDemand)
            trace.vertexSource = makeModelRecordSource(shared, st, 0, {}, trace.meshVertexBase);
        if (st.recordsOnDemand) {
            // The scene the records will be made from: the caller's snapshot, or a copy.
            if (!shared) shared = std::make_shared<const Scene>(scene);
            trace.recordSource = makeModelRecordSource(std::move(shared), st, recordCount, std::move(fanRuns),
                                                        trace.meshVertexBase);
        }
    }
    if (uint64_t n = trace.counts.noperspectiveClipDivideByZero)
        trace.notes.push_back(std::to_string(n) + " clipped triangle(s) have NaN noperspective varyings at new vertices: "
                              "an edge along an x clip plane makes Mesa's screen-space t 0/0 (stage2_clip.cpp); "
                              "llvmpipe draws the same");
    return result;
}

}  // namespace

Expected<RenderResult> renderModel(const Scene& scene, const RenderSettings& settings, const TraceRequest& request) {
    return runModel(scene, nullptr, settings, request, false);
}

Expected<RenderResult> renderModel(std::shared_ptr<const Scene> scene, const RenderSettings& settings,
                                   const TraceRequest& request) {
    const Scene& s = *scene;
    return runModel(s, std::move(scene), settings, request, false);
}

Expected<RenderResult> renderModelPixel(const Scene& scene, const RenderSettings& settings, int x, int y) {
    if (x < 0 || y < 0 || x >= settings.width || y >= settings.height)
        return Error{"pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")", "outside the frame",
                     "pick a pixel of the " + std::to_string(settings.width) + "x" + std::to_string(settings.height) + " frame"};
    return runModel(scene, nullptr, settings, TraceRequest::pixel(x, y), true);
}

}  // namespace pl
