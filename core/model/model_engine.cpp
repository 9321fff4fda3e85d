#include "model/model_engine.h"

#include <algorithm>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>

#include "model/parallel.h"
#include "model/pixel_candidates.h"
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

// The frame is rasterized tile by tile (tiles.h). Triangles per job of the clip/setup stages (ordered chunks, merged in order).
constexpr int kTrianglesPerJob = 512;
constexpr int kVerticesPerJob = 1024;

// A triangle after clipping and setup, ready for stages 4–7.
struct RasterTriangle {
    uint32_t mesh = 0;
    int primitiveRecord = -1;  // into Trace::primitives, or −1 when not recorded
    TriangleVertices v;  // what interpolation reads of the three vertices
    TriangleSetup setup;
};

// Where a source triangle came from: what its PrimitiveRecords start from. Kept
// apart from PrimitiveRecord (~420 bytes, cleared when made) so that a frame
// without a trace does not build one per triangle.
struct TriangleOrigin {
    uint32_t mesh = 0, triangle = 0;
    std::array<uint32_t, 3> vertexRecords{};
    uint32_t clipPlanesCrossed = 0;

    PrimitiveRecord record() const {
        PrimitiveRecord rec;
        rec.mesh = mesh;
        rec.triangle = triangle;
        rec.vertexRecords = vertexRecords;
        rec.clipPlanesCrossed = clipPlanesCrossed;
        return rec;
    }
};

// What stages 2 and 3 need of a vertex, worked out once per vertex in stage 1's
// jobs (as llvmpipe's draw module does after its vertex shader) rather than once
// per triangle: a mesh's vertex is shared by about six triangles, and most
// triangles of a fine mesh are dropped (culled, or covering no pixel centre)
// having read only this much of their vertices.
struct VertexInWindow {
    glm::vec3 posWindow{};   // windowFromClip(gl_Position): meaningful only when inside
    float invW = 0.0f;
    // snapToSubpixel of posWindow.x, .y (stage 4): inside the viewport (≤ 8192 px),
    // at most 2^29 on the finest grid (16 bits), so int32 holds it.
    std::array<int32_t, 2> snapped{};
    bool inside = false;     // gl_Position finite, inside every clip plane, its window position finite
};

VertexInWindow vertexInWindow(const glm::vec4& posClip, const Viewport& viewport, int subpixelBits) {
    VertexInWindow v;
    if (!insideClipVolume(posClip)) return v;
    const WindowPosition w = windowFromClip(posClip, viewport);
    v.posWindow = w.posWindow;
    v.invW = w.invW;
    v.inside = isFinite(w);
    if (v.inside)
        v.snapped = {int32_t(snapToSubpixel(w.posWindow.x, subpixelBits)), int32_t(snapToSubpixel(w.posWindow.y, subpixelBits))};
    return v;
}

// A source triangle that made other than one primitive record (a clipped
// polygon's fan of several, or none when its indices were out of range): what
// numbers a frame's records when they are made on demand. Every other source
// triangle is one record, so the primitives between two runs are numbered as
// their source triangles are.
struct FanRun {
    uint32_t firstPrimitive = 0;
    uint32_t sourceTriangle = 0;  // over all meshes: FrameState::meshTriangleBase[mesh] + triangle
    uint32_t count = 0;
};

// What one clip/setup job produced, in submission order.
struct AssemblyOutput {
    std::vector<RasterTriangle> triangles;
    std::vector<PixelBounds> bounds;  // bounds[i] of triangles[i]
    std::vector<PrimitiveRecord> primitives;  // RasterTriangle::primitiveRecord indexes these, locally
    // Records numbered (made or, on demand, only counted) and the runs that are not one a triangle.
    uint32_t recordCount = 0;
    std::vector<FanRun> fanRuns;
    Trace::Counts counts;
    std::vector<std::string> notes;
    // Reused from triangle to triangle.
    std::array<ClippedVertex, 3> scratchSource;
    ClippedPolygon scratchPolygon;

    // Empty for the next frame, keeping what the vectors hold room for (FrameScratch).
    void reset() {
        triangles.clear();
        bounds.clear();
        primitives.clear();
        recordCount = 0;
        fanRuns.clear();
        counts = {};
        notes.clear();
    }
};

// What one tile recorded while it was shaded.
struct FragmentSink {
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

struct FrameState {
    const RenderSettings& settings;
    const TraceRequest& request;
    FrameUniforms frameUniforms;
    Viewport viewport;
    std::vector<MeshUniforms> meshUniforms;
    Frame& frame;
    uint32_t varyingMask;  // the varyings the fragment shader reads
    std::array<uint8_t, 4> clearRgba8;  // glClear's colour, written tile by tile
    bool pixelOnly = false;  // renderModelPixel: keep only triangles whose bounds hold the picked pixel
    // Each mesh's base colour texture (lit.frag's hasBaseColorTexture), or null;
    // null for all with Gouraud shading (lit.vert samples no texture).
    std::vector<const Texture*> baseColorTextures{};
    // The scene's meshes (their own cull mode and front face: Mesh::cull).
    std::vector<const Mesh*> meshes{};
    // A frame trace whose primitive and vertex records are numbered but not made
    // (ModelRecordSource makes them when asked).
    bool recordsOnDemand = false;
    std::vector<uint32_t> meshTriangleBase{};  // first source triangle of each mesh, over all meshes
};

// A new primitive record's local number; the record itself is made only when kept.
template <class MakeRecord>
int numberRecord(const FrameState& st, AssemblyOutput& out, MakeRecord&& make) {
    if (!st.recordsOnDemand) out.primitives.push_back(make());
    return int(out.recordCount++);
}

// How many triangles ahead a tile fetches the records it will read.
constexpr size_t kPrefetchAhead = 6;

// Ask for every cache line of *record (a hint: no effect on any result).
template <class Record>
void prefetchRecord(const Record* record) {
    const char* p = reinterpret_cast<const char*>(record);
    for (size_t offset = 0; offset < sizeof(Record); offset += 64) __builtin_prefetch(p + offset);
}

template <class Bounds>  // TriangleSetup or CoverageBounds
bool boundsContain(const Bounds& s, int x, int y) {
    return x >= s.xMin && x <= s.xMax && y >= s.yMin && y <= s.yMax;
}

// Stage 4, setup, for one triangle (of a clipped polygon's fan, or a whole
// unclipped triangle): counts, its PrimitiveRecord when the trace wants it, and
// a RasterTriangle when it can cover a pixel. `vertices()` gives what
// interpolation reads of the three vertices, only for a triangle that is kept;
// `clippedVertices()` the vertices as the trace records them, only for a record.
// `snapped` is posWindow snapped (stage 1's, per vertex), or null to snap here.
template <class Vertices, class ClippedVertices>
void emitTriangle(const FrameState& st, const TriangleOrigin& base, int k, int fanCount,
                  const std::array<glm::vec3, 3>& posWindow, const std::array<std::array<int64_t, 2>, 3>* snapped,
                  Vertices&& vertices, ClippedVertices&& clippedVertices, AssemblyOutput& out) {
    // renderModelPixel: a triangle whose window positions lie more than a pixel
    // away from the picked pixel on one side cannot hold its centre (snapping
    // moves a vertex by at most half a subpixel): skip its setup.
    if (st.pixelOnly && farFromPixel(posWindow, st.request.pixelX, st.request.pixelY)) return;
    const Mesh& mesh = *st.meshes[base.mesh];
    std::array<std::array<int64_t, 2>, 3> snappedHere;
    if (!snapped) {
        const int bits = subpixelBitsOf(st.settings);
        for (int i = 0; i < 3; ++i) snappedHere[i] = {snapToSubpixel(posWindow[i].x, bits), snapToSubpixel(posWindow[i].y, bits)};
        snapped = &snappedHere;
    }
    // Area, facing, culling and bounds first: most triangles of a fine mesh end
    // there, before a TriangleSetup is made (profile, 1M triangles: clearing
    // the ~190-byte setup was 40% of setupCoverage).
    const CoverageBounds coverage = coverageBounds(*snapped, st.settings, !mesh.frontFaceClockwise, mesh.cull);
    ++out.counts.trianglesRasterized;
    if (coverage.fate == PrimitiveFate::ZeroArea) ++out.counts.zeroArea;
    if (coverage.fate == PrimitiveFate::CulledBack || coverage.fate == PrimitiveFate::CulledFront) ++out.counts.culled;

    const bool wanted = st.request.granularity == Granularity::Frame ||
                        (st.request.granularity == Granularity::Pixel &&
                         boundsContain(coverage, st.request.pixelX, st.request.pixelY));
    // Neither recorded nor able to cover a pixel centre: done.
    if (!wanted && coverage.holdsNoPixel()) return;
    TriangleSetup setup = setupCoverage(coverage, *snapped, st.settings);

    int primitiveRecord = -1;
    if (wanted) {
        primitiveRecord = numberRecord(st, out, [&] {
            PrimitiveRecord rec = base.record();
            rec.fanIndex = uint8_t(k);
            rec.fanCount = uint8_t(fanCount);
            rec.v = clippedVertices();
            rec.snapped = setup.snapped;
            rec.subpixelBits = setup.subpixelBits;
            rec.doubleAreaSnapped = setup.doubleArea;
            rec.frontFacing = setup.frontFacing;
            rec.fate = setup.fate;
            return rec;
        });
    }
    // Only a triangle whose bounds hold a pixel centre can cover one: the
    // rest (slivers between pixel centres, triangles off screen) are not kept.
    if (st.pixelOnly && !boundsContain(setup, st.request.pixelX, st.request.pixelY)) return;
    // Nor is one that covers no pixel centre (most of a million-triangle mesh's
    // kept triangles before this test): the tiles would only walk its edges.
    if (coversAnyPixel(setup)) {
        // Made in place: a RasterTriangle is ~400 bytes, and a temporary's copy
        // was most of what keeping a triangle cost (profile, 1M triangles).
        RasterTriangle& rt = out.triangles.emplace_back();
        rt.mesh = base.mesh;
        rt.primitiveRecord = primitiveRecord;
        rt.v = vertices();
        rt.setup = setup;
        setupInterpolation(rt.setup, posWindow, st.settings);
        out.bounds.push_back(pixelBoundsOf(rt.setup));
    }
}

// Stages 2–4 (setup) for one source triangle: clip, divide + viewport, and
// triangle setup of each triangle of the clipped polygon's fan.
void assembleSourceTriangle(const FrameState& st, uint32_t meshIndex, uint32_t triangle,
                      const std::array<uint32_t, 3>& vertexRecords, const std::array<const VertexOutput*, 3>& vs,
                      const std::array<const VertexInWindow*, 3>& ws, AssemblyOutput& out) {
    const RenderSettings& settings = st.settings;
    const bool recordAll = st.request.granularity == Granularity::Frame;
    ++out.counts.trianglesSubmitted;
    // What a PrimitiveRecord of this triangle starts from.
    TriangleOrigin base;
    base.mesh = meshIndex;
    base.triangle = triangle;
    base.vertexRecords = vertexRecords;

    auto sourceVertex = [&](int i) { return sourceVertexOf(vs[i]->gl_Position, vs[i]->varyings, i); };

    // Most triangles lie inside every clip plane, and stage 2 passes those on
    // unchanged: their vertices' window positions (stage 3, done per vertex:
    // VertexInWindow) go straight to setup, without a polygon. (A vertex at
    // w = 0 inside every plane is (0,0,0,0); the general path below drops it.)
    if (ws[0]->inside && ws[1]->inside && ws[2]->inside) {
        const std::array<glm::vec3, 3> posWindow{ws[0]->posWindow, ws[1]->posWindow, ws[2]->posWindow};
        std::array<std::array<int64_t, 2>, 3> snapped;
        for (int i = 0; i < 3; ++i) snapped[i] = {ws[i]->snapped[0], ws[i]->snapped[1]};
        emitTriangle(st, base, 0, 1, posWindow, &snapped,
                     [&] {
                         TriangleVertices vertices;
                         for (int i = 0; i < 3; ++i) vertices[i] = {ws[i]->invW, vs[i]->varyings};
                         return vertices;
                     },
                     [&] {
                         std::array<ClippedVertex, 3> v;
                         for (int i = 0; i < 3; ++i) {
                             v[i] = sourceVertex(i);
                             v[i].posWindow = ws[i]->posWindow;
                             v[i].invW = ws[i]->invW;
                         }
                         return v;
                     },
                     out);
        return;
    }

    // Stage 2: clip in homogeneous space. The polygon is the job's scratch space:
    // a new one per triangle would be a kilobyte to clear each time.
    std::array<ClippedVertex, 3>& source = out.scratchSource;
    for (int i = 0; i < 3; ++i) source[i] = sourceVertex(i);
    ClippedPolygon& polygon = out.scratchPolygon;
    ClipOutcome outcome = clipTriangle(source, settings, polygon);
    base.clipPlanesCrossed = polygon.planesCrossed;
    if (polygon.noperspectiveDivideByZero) ++out.counts.noperspectiveClipDivideByZero;
    auto recordDropped = [&](PrimitiveFate fate) {
        if (fate == PrimitiveFate::NonFinite) ++out.counts.nonFinite;
        if (fate == PrimitiveFate::ClippedAway) ++out.counts.clippedAway;
        if (recordAll)
            numberRecord(st, out, [&] {
                PrimitiveRecord rec = base.record();
                rec.fate = fate;
                rec.fanCount = 0;
                for (int i = 0; i < 3; ++i) rec.v[i] = source[i];
                return rec;
            });
    };
    if (outcome == ClipOutcome::NonFinite) return recordDropped(PrimitiveFate::NonFinite);
    if (outcome == ClipOutcome::Outside) return recordDropped(PrimitiveFate::ClippedAway);

    // Stage 3: divide and viewport, for every vertex of the (clipped) polygon.
    for (int i = 0; i < polygon.count; ++i)
        if (!placeInWindow(polygon.v[i], st.viewport)) return recordDropped(PrimitiveFate::NonFinite);

    // Stage 4, setup: each triangle of the polygon's fan.
    const int fanCount = polygon.count - 2;
    for (int k = 0; k < fanCount; ++k) {
        // An unclipped triangle keeps its vertex order; a clipped polygon is a fan.
        std::array<int, 3> corner = outcome == ClipOutcome::Inside ? std::array<int, 3>{0, 1, 2}
                                                                    : fanTriangle(k, settings.provoking);
        const ClippedVertex &a = polygon.v[corner[0]], &b = polygon.v[corner[1]], &c = polygon.v[corner[2]];
        emitTriangle(st, base, k, fanCount, {a.posWindow, b.posWindow, c.posWindow}, nullptr,
                     [&] { return interpolationVertices(a, b, c); },
                     [&] { return std::array<ClippedVertex, 3>{a, b, c}; }, out);
    }
}

// assembleSourceTriangle, noting a source triangle that made other than one
// record of a frame trace whose records are made on demand.
void assembleTriangle(const FrameState& st, uint32_t meshIndex, uint32_t triangle,
                      const std::array<uint32_t, 3>& vertexRecords, const std::array<const VertexOutput*, 3>& vs,
                      const std::array<const VertexInWindow*, 3>& ws, AssemblyOutput& out) {
    const uint32_t first = out.recordCount;
    assembleSourceTriangle(st, meshIndex, triangle, vertexRecords, vs, ws, out);
    if (st.recordsOnDemand && out.recordCount - first != 1)
        out.fanRuns.push_back({first, st.meshTriangleBase[meshIndex] + triangle, out.recordCount - first});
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

// Stages 5–7 for up to eight covered pixels of one triangle, one lane each
// (core/model/lanes.h), the way a GPU shades a group of fragments.
void shadeFragments(const FrameState& st, const RasterTriangle& rt, FragmentLanes& f, FragmentSink& sink) {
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
    if (masked) {
        interpolateVaryingsLanes(rt.v, rt.setup, settings, varyingMask, f);
        if (texture) sampleTextureLanes(*texture, rt.v, rt.setup, settings, f, sample, &sampleAlpha);
        const FloatLanes alpha = fragmentAlpha(material, f.varyings[kVaryingOffset[int(Varying::Color)] + 3],
                                               texture ? &sampleAlpha : nullptr);
        for (int i = 0; i < f.count; ++i) discarded[i] = alpha[i] < material.alphaCutoff;
    }
    std::array<bool, kLanes> passed{};
    std::array<size_t, kLanes> summary{};
    int passedCount = 0;
    // Only lanes that hold a covered pixel and passed are lit.
    FloatMask wanted{};
    const bool plain = !masked && !summarize && !picking;
    // Eight pixels side by side on one row (most groups of a large triangle:
    // the lanes come in raster order, so eight on a row spanning seven columns
    // are consecutive): the depths, colours and coverage are read and written
    // as whole vectors, not lane by lane (a third of shadeFragments' own
    // instructions at 1920×1080 were those lane loops).
    const bool run = plain && f.count == kLanes && f.y[0] == f.y[kLanes - 1] && f.x[kLanes - 1] - f.x[0] == kLanes - 1;
    if (plain) {
        // The frame without a record (nothing discarded, no record to make):
        // the depth test in all lanes at once, then the passing lanes' writes.
        // Depths are below 2^24, so the signed comparison is depthTestLess's.
        const IntLanes laneIndex{0, 1, 2, 3, 4, 5, 6, 7};
        const IntLanes pixel = f.y * frame.width + f.x;  // below 8192² < 2^31
        IntLanes stored;
        if (run) std::memcpy(&stored, &frame.depth24[size_t(pixel[0])], sizeof stored);
        else for (int i = 0; i < kLanes; ++i) stored[i] = int32_t(frame.depth24[size_t(pixel[i])]);
        IntLanes pass = laneIndex < f.count;
        if (settings.depthTest) pass &= fragmentDepth24 < stored;
        if (run) {
            // The failing lanes write back the depth they read: the same bytes.
            const IntLanes depth = pass ? fragmentDepth24 : stored;
            if (settings.depthTest) std::memcpy(&frame.depth24[size_t(pixel[0])], &depth, sizeof depth);
            for (int i = 0; i < kLanes; ++i) {
                passed[i] = pass[i] != 0;
                passedCount += passed[i];
            }
        } else {
            for (int i = 0; i < f.count; ++i) {
                passed[i] = pass[i] != 0;
                passedCount += passed[i];
                if (passed[i] && settings.depthTest) frame.depth24[size_t(pixel[i])] = uint32_t(fragmentDepth24[i]);
            }
        }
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
        if (texture) sampleTextureLanes(*texture, rt.v, rt.setup, settings, f, sample, &sampleAlpha);
    }
    if (!plain)
        for (int i = 0; i < f.count; ++i) wanted[i] = passed[i] ? -1 : 0;
    Vec3<FloatLanes> radiance;
    runFragmentShaderLanes(f.varyings, st.frameUniforms, material, settings, radiance, wanted,
                           texture ? &sample : nullptr, rt.setup.frontFacing);
    // Stage 7. The four unorm8 codes of each lane packed as the bytes r, g, b, a
    // in memory (little-endian); fragColor.a is 1 (unorm8 255) but for BLEND.
    static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "rgba8 packing assumes little-endian lanes");
    const bool blend = material.alphaMode == Material::AlphaMode::Blend;
    IntLanes rgba = unorm8Lanes(radiance.x) | (unorm8Lanes(radiance.y) << 8) | (unorm8Lanes(radiance.z) << 16) |
                    int32_t(0xFF000000u);
    if (blend || settings.srgbOutput) {
        // Blending and sRGB encoding, lane by lane (outputColor).
        const FloatLanes alpha = fragmentAlpha(material, f.varyings[kVaryingOffset[int(Varying::Color)] + 3],
                                               texture ? &sampleAlpha : nullptr);
        for (int i = 0; i < f.count; ++i) {
            if (!passed[i]) continue;
            const glm::vec4 fragColor(radiance.x[i], radiance.y[i], radiance.z[i], blend ? alpha[i] : 1.0f);
            const std::array<uint8_t, 4> out = outputColor(
                fragColor, blend, settings.srgbOutput, &frame.rgba8[(size_t(f.y[i]) * frame.width + f.x[i]) * 4]);
            uint32_t code;
            std::memcpy(&code, out.data(), 4);
            rgba[i] = int32_t(code);
        }
    }
    if (run && !blend && !settings.srgbOutput) {
        // As the loop below, the lanes that failed writing back what they read.
        const size_t first = size_t(f.y[0]) * frame.width + f.x[0];
        IntLanes old;
        std::memcpy(&old, &frame.rgba8[first * 4], sizeof old);
        const IntLanes written = wanted ? rgba : old;
        std::memcpy(&frame.rgba8[first * 4], &written, sizeof written);
        using ByteLanes [[gnu::vector_size(kLanes)]] = uint8_t;
        ByteLanes coverage;
        std::memcpy(&coverage, &frame.coverage[first], sizeof coverage);
        coverage |= __builtin_convertvector(wanted & 1, ByteLanes);
        std::memcpy(&frame.coverage[first], &coverage, sizeof coverage);
        sink.shaded += uint64_t(passedCount);
        sink.passed += uint64_t(passedCount);
        return;
    }
    for (int i = 0; i < f.count; ++i) {
        if (!passed[i]) continue;
        const size_t pixel = size_t(f.y[i]) * frame.width + f.x[i];
        const int32_t code = rgba[i];
        std::memcpy(&frame.rgba8[pixel * 4], &code, 4);
        frame.coverage[pixel] = 1;
        if (summarize) std::memcpy(sink.summaries[summary[i]].rgba8.data(), &code, 4);
    }
    sink.shaded += uint64_t(passedCount);
    sink.passed += uint64_t(passedCount);
}

// Stage 1 for every mesh; the vertex records when the trace wants them (made in
// the same jobs: a picked pixel's trace holds every vertex, and building 10k
// records on one thread cost more than the 5% a one-pixel trace may add).
// A vector whose resize leaves trivially constructible elements uninitialised:
// stage 1 writes every vertex output, and clearing 88 bytes a vertex first was
// a frame's largest memset (1M triangles: 44 MB).
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};
static_assert(std::is_trivially_default_constructible_v<VertexOutput>, "resize would clear VertexOutput anyway");
using VertexOutputs = std::vector<VertexOutput, DefaultInitAllocator<VertexOutput>>;

struct VertexStageOutput {
    std::vector<VertexOutputs> outputs;                   // per mesh, per vertex
    std::vector<std::vector<VertexInWindow>> inWindow;    // the same vertices' clip test, divide and viewport
};

// Stage 1's record of vertex i of mesh m, from its vertex shader outputs.
VertexRecord makeVertexRecord(const Mesh& mesh, uint32_t m, size_t i, const VertexOutput& out, const Viewport& viewport) {
    VertexRecord rec;
    rec.mesh = m;
    rec.index = uint32_t(i);
    rec.posObject = mesh.posObject[i];
    rec.posWorld = getVarying<3>(out.varyings, Varying::PosWorld);
    rec.posView = out.posView;
    rec.posClip = out.gl_Position;
    WindowPosition w = windowFromClip(rec.posClip, viewport);
    rec.posNdc = w.posNdc;
    rec.posWindow = w.posWindow;
    rec.varyings = out.varyings;
    return rec;
}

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
        const size_t recordBase = st.recordsOnDemand ? vertexBase : trace.vertices.size();
        vertexBase += n;
        trace.meshVertexBase.push_back(uint32_t(recordBase));
        const bool records = st.request.any() && !st.recordsOnDemand;
        if (records) trace.vertices.resize(recordBase + n);
        const int jobs = int((n + kVerticesPerJob - 1) / kVerticesPerJob);
        parallelFor(jobs, threads, [&](int job, int) {
            size_t end = std::min(n, size_t(job + 1) * kVerticesPerJob);
            for (size_t i = size_t(job) * kVerticesPerJob; i < end; ++i) {
                const VertexOutput& out = outputs[m][i] =
                    runVertexShader(vertexInputOf(mesh, i), st.frameUniforms, st.meshUniforms[m], st.settings);
                stage.inWindow[m][i] = vertexInWindow(out.gl_Position, st.viewport, subpixelBits);
                if (records) trace.vertices[recordBase + i] = makeVertexRecord(mesh, uint32_t(m), i, out, st.viewport);
            }
        });
    }
}

// The triangles to rasterize, in submission order, with their bounds.
struct KeptTriangles {
    std::vector<const RasterTriangle*> triangles;
    std::vector<PixelBounds> bounds;
};

// Stages 2–4 (setup) for every triangle, in ordered chunks. Fills `outputs` (which
// own the triangles) and `kept`, the triangles to rasterize in submission order
// (both emptied first, keeping their room: FrameScratch); appends records and
// counts to the trace.
void runAssembly(const Scene& scene, const FrameState& st, int threads, const VertexStageOutput& vertexStage,
                 std::vector<AssemblyOutput>& outputs, KeptTriangles& kept, Trace& trace, uint32_t& recordCount,
                 std::vector<FanRun>& fanRuns) {
    struct Job {
        uint32_t mesh, firstTriangle, endTriangle;
    };
    std::vector<Job> jobs;
    for (uint32_t m = 0; m < scene.meshes.size(); ++m)
        for (uint32_t t = 0; t < scene.meshes[m].triangleCount(); t += kTrianglesPerJob)
            jobs.push_back({m, t, std::min<uint32_t>(t + kTrianglesPerJob, uint32_t(scene.meshes[m].triangleCount()))});
    outputs.resize(jobs.size());
    parallelFor(int(jobs.size()), threads, [&](int j, int) {
        const Job& job = jobs[j];
        outputs[j].reset();
        const Mesh& mesh = scene.meshes[job.mesh];
        const VertexOutputs& vs = vertexStage.outputs[job.mesh];
        const std::vector<VertexInWindow>& ws = vertexStage.inWindow[job.mesh];
        const uint32_t base = trace.meshVertexBase[job.mesh];
        outputs[j].triangles.reserve(job.endTriangle - job.firstTriangle);
        outputs[j].bounds.reserve(job.endTriangle - job.firstTriangle);
        if (st.request.wantsFrame() && !st.recordsOnDemand)
            outputs[j].primitives.reserve(job.endTriangle - job.firstTriangle);
        for (uint32_t t = job.firstTriangle; t < job.endTriangle; ++t) {
            std::array<uint32_t, 3> idx{mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
            if (idx[0] >= vs.size() || idx[1] >= vs.size() || idx[2] >= vs.size()) {
                outputs[j].notes.push_back("mesh " + std::to_string(job.mesh) + " triangle " + std::to_string(t) +
                                           ": index out of range, skipped");
                if (st.recordsOnDemand)
                    outputs[j].fanRuns.push_back({outputs[j].recordCount, st.meshTriangleBase[job.mesh] + t, 0});
                continue;
            }
            assembleTriangle(st, job.mesh, t, {base + idx[0], base + idx[1], base + idx[2]},
                             {&vs[idx[0]], &vs[idx[1]], &vs[idx[2]]}, {&ws[idx[0]], &ws[idx[1]], &ws[idx[2]]},
                             outputs[j]);
        }
    });
    // Merge in order; primitive record indices become global. The triangles stay
    // where the jobs made them (copying ~0.5 KB a triangle costs more than it saves).
    kept.triangles.clear();
    kept.bounds.clear();
    size_t total = 0;
    size_t records = 0;
    for (const AssemblyOutput& out : outputs) {
        total += out.triangles.size();
        records += out.primitives.size();
    }
    kept.triangles.reserve(total);
    kept.bounds.reserve(total);
    // One allocation for a frame's records (~420 bytes a triangle): grown job by
    // job, a 1M-triangle frame trace spent most of its time moving them (profile).
    trace.primitives.reserve(trace.primitives.size() + records);
    recordCount = 0;
    for (AssemblyOutput& out : outputs) {
        const int offset = int(recordCount);
        recordCount += out.recordCount;
        // Only a recording frame has indices to shift (and reads the records).
        if (out.recordCount != 0 && offset != 0)
            for (RasterTriangle& rt : out.triangles)
                if (rt.primitiveRecord >= 0) rt.primitiveRecord += offset;
        for (FanRun run : out.fanRuns) {
            run.firstPrimitive += uint32_t(offset);
            fanRuns.push_back(run);
        }
        for (RasterTriangle& rt : out.triangles) kept.triangles.push_back(&rt);
        kept.bounds.insert(kept.bounds.end(), out.bounds.begin(), out.bounds.end());
        trace.primitives.insert(trace.primitives.end(), out.primitives.begin(), out.primitives.end());
        trace.notes.insert(trace.notes.end(), out.notes.begin(), out.notes.end());
        Trace::Counts& c = trace.counts;
        c.trianglesSubmitted += out.counts.trianglesSubmitted;
        c.trianglesRasterized += out.counts.trianglesRasterized;
        c.clippedAway += out.counts.clippedAway;
        c.noperspectiveClipDivideByZero += out.counts.noperspectiveClipDivideByZero;
        c.nonFinite += out.counts.nonFinite;
        c.zeroArea += out.counts.zeroArea;
        c.culled += out.counts.culled;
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
    parallelFor(int(bins.size()), threads, [&](int tile, int) {
        const PixelRect rect = grid.rect(tile);
        FragmentSink& sink = sinks[size_t(tile)];
        sink.reset();
        // glClear of colour, depth (2^24 − 1) and coverage, for this tile: the
        // frame's buffers come uninitialised (runModel), so the clear is written
        // here, in parallel and while the tile is in cache (llvmpipe also clears
        // tile by tile).
        const std::array<uint8_t, 4> clear = st.clearRgba8;
        const size_t tileWidth = size_t(rect.xMax - rect.xMin + 1);
        for (int y = rect.yMin; y <= rect.yMax; ++y) {
            const size_t rowStart = size_t(y) * st.frame.width + rect.xMin;
            uint8_t* row = &st.frame.rgba8[rowStart * 4];
            for (size_t x = 0; x < tileWidth; ++x) std::memcpy(row + 4 * x, clear.data(), 4);
            std::fill_n(&st.frame.depth24[rowStart], tileWidth, 0xFFFFFFu);
            std::memset(&st.frame.coverage[rowStart], 0, tileWidth);
        }
        FragmentLanes lanes;
        const std::vector<uint32_t>& bin = bins[size_t(tile)];
        for (size_t k = 0; k < bin.size(); ++k) {
            // A tile's triangles lie apart in memory, one record each, ~390 bytes:
            // ask for a later one's now, or each small triangle waits on memory
            // (profile, 1M triangles: half the tile loop stalled on its first read).
            if (k + kPrefetchAhead < bin.size()) prefetchRecord(triangles[bin[k + kPrefetchAhead]]);
            const RasterTriangle& rt = *triangles[bin[k]];
            // Covered pixels are gathered eight at a time, in raster order.
            rasterizeTriangle(rt.setup, rect, [&](int x, int y) {
                lanes.x[lanes.count] = x;
                lanes.y[lanes.count] = y;
                if (++lanes.count == kLanes) {
                    shadeFragments(st, rt, lanes, sink);
                    lanes.count = 0;
                }
            });
            if (lanes.count > 0) shadeFragments(st, rt, lanes, sink);
            lanes.count = 0;
        }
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
            for (size_t p = 0; p < trace.primitives.size(); ++p) trace.primitives[p].fragmentCount = count[p];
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
            if (!st.request.wantsFrame()) ++trace.primitives[f.primitive].fragmentCount;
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
    for (const RasterTriangle* rt : triangles) {
        lanes.count = 0;
        rasterizeTriangle(rt->setup, rect, [&](int px, int py) {
            lanes.x[lanes.count] = px;
            lanes.y[lanes.count] = py;
            ++lanes.count;
        });
        if (lanes.count > 0) shadeFragments(st, *rt, lanes, sink);
    }
    trace.counts.fragmentsShaded += sink.shaded;
    trace.counts.fragmentsPassedDepth += sink.passed;
    for (FragmentRecord f : sink.fragments) {
        const LightTermRecord* lights = sink.lightTerms.data() + f.shading.lightBegin;
        f.shading.lightBegin = uint32_t(trace.lightTerms.size());
        trace.lightTerms.insert(trace.lightTerms.end(), lights, lights + f.shading.lightCount);
        trace.fragments.push_back(f);
        ++trace.primitives[f.primitive].fragmentCount;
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
    trace.primitives = std::move(out.primitives);
    trace.notes.insert(trace.notes.end(), candidates.notes.begin(), candidates.notes.end());
    std::vector<const RasterTriangle*> kept;
    for (const RasterTriangle& rt : out.triangles) kept.push_back(&rt);
    runRasterPixel(st, kept, trace);
}

// A frame trace's primitive and vertex records, made when asked for: stage 1
// for the vertices asked about, and stages 2–4 (setup) for one source triangle,
// with the frame's own code, settings and uniforms, on the scene the frame was
// drawn from (shared, never changed: a snapshot). The record is then the one
// the frame would have kept (tests/model_frame_records_test.cpp holds every
// record of every scene and lesson against the kept ones).
class ModelRecordSource final : public RecordSource {
public:
    ModelRecordSource(std::shared_ptr<const Scene> scene, const FrameState& from, uint32_t primitiveCount,
                      std::vector<FanRun> fanRuns, std::vector<uint32_t> meshVertexBase)
        : scene_(std::move(scene)), settings_(from.settings), request_(TraceRequest::frame()),
          st_{settings_, request_, from.frameUniforms, from.viewport, from.meshUniforms, frame_, from.varyingMask,
              from.clearRgba8, false},
          primitiveCount_(primitiveCount), fanRuns_(std::move(fanRuns)), meshVertexBase_(std::move(meshVertexBase)) {
        request_.keepAllRecords = true;
        for (const Mesh& mesh : scene_->meshes) {
            st_.baseColorTextures.push_back(baseColorTextureOf(*scene_, mesh, settings_));
            st_.meshes.push_back(&mesh);
        }
        st_.meshTriangleBase = from.meshTriangleBase;
        vertexCount_ = meshVertexBase_.empty() ? 0 : meshVertexBase_.back() + scene_->meshes.back().vertexCount();
    }
    size_t primitiveCount() const override { return primitiveCount_; }
    size_t vertexCount() const override { return vertexCount_; }

    PrimitiveOrigin origin(size_t index) const override {
        const uint32_t p = uint32_t(index);
        // The last run that starts at or before p (of several at p, the last: a
        // run of none is followed by the triangle after it).
        auto it = std::upper_bound(fanRuns_.begin(), fanRuns_.end(), p,
                                   [](uint32_t v, const FanRun& r) { return v < r.firstPrimitive; });
        uint32_t source = p, fan = 0;
        if (it != fanRuns_.begin()) {
            const FanRun& r = *(it - 1);
            if (p < r.firstPrimitive + r.count) source = r.sourceTriangle, fan = p - r.firstPrimitive;
            else source = r.sourceTriangle + 1 + (p - r.firstPrimitive - r.count);
        }
        const auto& base = st_.meshTriangleBase;
        const size_t mesh = size_t(std::upper_bound(base.begin(), base.end(), source) - base.begin()) - 1;
        return {uint32_t(mesh), source - base[mesh], uint8_t(fan)};
    }

    std::optional<uint32_t> find(const PrimitiveOrigin& o) const override {
        if (o.mesh >= scene_->meshes.size() || o.triangle >= scene_->meshes[o.mesh].triangleCount()) return std::nullopt;
        const uint32_t source = st_.meshTriangleBase[o.mesh] + o.triangle;
        // The last run of a source triangle at or before this one.
        auto it = std::upper_bound(fanRuns_.begin(), fanRuns_.end(), source,
                                   [](uint32_t v, const FanRun& r) { return v < r.sourceTriangle; });
        uint32_t p = source;
        if (it != fanRuns_.begin()) {
            const FanRun& r = *(it - 1);
            if (r.sourceTriangle == source) {
                if (o.fanIndex >= r.count) return std::nullopt;
                return r.firstPrimitive + o.fanIndex;
            }
            p = r.firstPrimitive + r.count + (source - r.sourceTriangle - 1);
        }
        if (o.fanIndex != 0 || p >= primitiveCount_) return std::nullopt;
        return p;
    }

    PrimitiveRecord primitive(size_t index) const override {
        const PrimitiveOrigin o = origin(index);
        const Mesh& mesh = scene_->meshes[o.mesh];
        const int subpixelBits = subpixelBitsOf(settings_);
        std::array<uint32_t, 3> records;
        std::array<VertexOutput, 3> outputs;
        std::array<VertexInWindow, 3> inWindow;
        for (int k = 0; k < 3; ++k) {
            const uint32_t i = mesh.indices[3 * size_t(o.triangle) + k];
            records[k] = meshVertexBase_[o.mesh] + i;
            outputs[k] = runVertexShader(vertexInputOf(mesh, i), st_.frameUniforms, st_.meshUniforms[o.mesh], settings_);
            inWindow[k] = vertexInWindow(outputs[k].gl_Position, st_.viewport, subpixelBits);
        }
        AssemblyOutput out;
        assembleSourceTriangle(st_, o.mesh, o.triangle, records, {&outputs[0], &outputs[1], &outputs[2]},
                               {&inWindow[0], &inWindow[1], &inWindow[2]}, out);
        return out.primitives.at(o.fanIndex);
    }

    VertexRecord vertex(size_t index) const override {
        const size_t m = size_t(std::upper_bound(meshVertexBase_.begin(), meshVertexBase_.end(), uint32_t(index)) -
                                meshVertexBase_.begin()) - 1;
        const Mesh& mesh = scene_->meshes[m];
        const size_t i = index - meshVertexBase_[m];
        const VertexOutput out = runVertexShader(vertexInputOf(mesh, i), st_.frameUniforms, st_.meshUniforms[m], settings_);
        return makeVertexRecord(mesh, uint32_t(m), i, out, st_.viewport);
    }

    std::vector<uint32_t> primitivesNear(int x, int y) const override {
        // The raster panel asks each UI frame for the same pixel: the last answer is kept.
        std::lock_guard<std::mutex> lock(nearMutex_);
        if (nearPixel_ != std::pair{x, y}) {
            nearPixel_ = {x, y};
            nearPrimitives_.clear();
            const PixelCandidates c = findPixelCandidates(*scene_, st_.frameUniforms, st_.meshUniforms, st_.viewport, x,
                                                          y, 1);
            for (const PixelCandidates::Triangle& t : c.triangles)
                for (uint32_t fan = 0; fan < 256; ++fan) {
                    std::optional<uint32_t> p = find({t.mesh, t.triangle, uint8_t(fan)});
                    if (!p) break;
                    nearPrimitives_.push_back(*p);
                }
        }
        return nearPrimitives_;
    }

    size_t bytes() const override {
        return sizeof(*this) + fanRuns_.size() * sizeof(FanRun) +
               (meshVertexBase_.size() + st_.meshTriangleBase.size()) * sizeof(uint32_t) +
               st_.meshUniforms.size() * sizeof(MeshUniforms) + st_.meshes.size() * 2 * sizeof(void*);
    }

private:
    std::shared_ptr<const Scene> scene_;
    RenderSettings settings_;
    TraceRequest request_;
    Frame frame_;  // FrameState's; setup never reads it
    FrameState st_;
    uint32_t primitiveCount_ = 0;
    size_t vertexCount_ = 0;
    std::vector<FanRun> fanRuns_;           // in primitive (and source triangle) order
    std::vector<uint32_t> meshVertexBase_;
    mutable std::mutex nearMutex_;
    mutable std::pair<int, int> nearPixel_{-1, -1};
    mutable std::vector<uint32_t> nearPrimitives_;
};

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
    }
    st.recordsOnDemand = request.wantsFrame() && !request.keepAllRecords && !pixelOnly;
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
        if (st.recordsOnDemand) {
            // The scene the records will be made from: the caller's snapshot, or a copy.
            if (!shared) shared = std::make_shared<const Scene>(scene);
            trace.recordSource = std::make_shared<const ModelRecordSource>(std::move(shared), st, recordCount,
                                                                           std::move(fanRuns), trace.meshVertexBase);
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
