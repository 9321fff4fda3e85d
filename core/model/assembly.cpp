// Stages 2–4 (setup) of the model engine, per source triangle (assembly.h).
#include "model/assembly.h"

#include <algorithm>
#include <string>

#include "model/parallel.h"
#include "model/pixel_candidates.h"

namespace pl {

namespace {

// Triangles per job of the clip/setup stages (ordered chunks, merged in order).
constexpr int kTrianglesPerJob = 512;

// A new primitive record's local number; the record itself is made only when kept.
template <class MakeRecord>
int numberRecord(const FrameState& st, AssemblyOutput& out, MakeRecord&& make) {
    if (!st.recordsOnDemand) out.primitives.push_back(make());
    return int(out.recordCount++);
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

}  // namespace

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

    auto recordDropped = [&](PrimitiveFate fate) {
        if (fate == PrimitiveFate::NonFinite) ++out.counts.nonFinite;
        if (fate == PrimitiveFate::ClippedAway) ++out.counts.clippedAway;
        if (recordAll)
            numberRecord(st, out, [&] {
                PrimitiveRecord rec = base.record();
                rec.fate = fate;
                rec.fanCount = 0;
                for (int i = 0; i < 3; ++i) rec.v[i] = sourceVertex(i);
                return rec;
            });
    };
    // Stage 2's trivial reject from the vertices' outcodes (classifyTriangle's
    // Outside, without building the clipper's vertices): three vertices outside
    // one same plane leave nothing inside it. Most triangles of a mesh around
    // or behind the camera end here (1M triangles, most off screen: clipping
    // them was a third of setup's instructions, callgrind).
    const uint32_t anyOut = uint32_t(ws[0]->outcode | ws[1]->outcode | ws[2]->outcode);
    if (!(anyOut & kOutcodeNonFinite) && (ws[0]->outcode & ws[1]->outcode & ws[2]->outcode) != 0) {
        base.clipPlanesCrossed = anyOut;
        return recordDropped(PrimitiveFate::ClippedAway);
    }

    // Stage 2: clip in homogeneous space. The polygon is the job's scratch space:
    // a new one per triangle would be a kilobyte to clear each time.
    std::array<ClippedVertex, 3>& source = out.scratchSource;
    for (int i = 0; i < 3; ++i) source[i] = sourceVertex(i);
    ClippedPolygon& polygon = out.scratchPolygon;
    ClipOutcome outcome = clipTriangle(source, settings, polygon);
    base.clipPlanesCrossed = polygon.planesCrossed;
    if (polygon.noperspectiveDivideByZero) ++out.counts.noperspectiveClipDivideByZero;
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
    trace.keptPrimitives().reserve(trace.keptPrimitives().size() + records);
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
        trace.keptPrimitives().insert(trace.keptPrimitives().end(), out.primitives.begin(), out.primitives.end());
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

}  // namespace pl
