#include "model/model_engine.h"

#include <string>

#include "model/stage1_vertex.h"
#include "model/stage2_clip.h"
#include "model/stage3_viewport.h"
#include "model/stage4_raster.h"
#include "model/stage5_interpolate.h"
#include "model/stage6_fragment.h"
#include "model/stage7_output.h"
#include "uniforms.h"

namespace pl {

Status validateSettings(const RenderSettings& s) {
    if (s.width < 1 || s.height < 1 || s.width > kMaxFrameSide || s.height > kMaxFrameSide)
        return Error{"--size", "frame size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                                   " is out of range", "use 1..8192 on each side, e.g. 640x480"};
    if (!(s.depthRangeNear >= 0.0f && s.depthRangeNear <= 1.0f && s.depthRangeFar >= 0.0f && s.depthRangeFar <= 1.0f))
        return Error{"depth range", "glDepthRange values must lie in [0, 1]", ""};
    return Status::success();
}

namespace {

// Everything one frame's stages share; the recorder's choices are made here.
struct FrameState {
    const RenderSettings& settings;
    const TraceRequest& request;
    FrameUniforms frameUniforms;
    Viewport viewport;
    Frame& frame;
    Trace& trace;
};

bool boundsContain(const TriangleSetup& s, int x, int y) {
    return x >= s.xMin && x <= s.xMax && y >= s.yMin && y <= s.yMax;
}

// Stages 5–7 for one covered pixel.
void shadeFragment(FrameState& st, const MeshUniforms& mesh, const std::array<ClippedVertex, 3>& tri,
                   const TriangleSetup& setup, int primitiveRecord, int x, int y) {
    const RenderSettings& settings = st.settings;
    glm::dvec3 baryScreen = screenBarycentrics(setup, x, y);
    InterpolatedFragment in = interpolateFragment(tri, baryScreen, settings);
    uint32_t depth24 = depth24FromWindowZ(in.zWindow);
    size_t pixel = size_t(y) * st.frame.width + x;
    uint32_t stored = st.frame.depth24[pixel];
    bool passed = !settings.depthTest || depthTestLess(depth24, stored);
    bool record = st.request.wantsPixel(x, y) && primitiveRecord >= 0;
    // Early depth test: lit.frag has no side effects, so a fragment that fails
    // is not shaded at all unless the trace wants to show it.
    if (!passed && !record) return;

    FragmentRecord rec;
    LightTermRecord lights[kMaxLights];
    glm::vec4 color = runFragmentShader(in.varyings, st.frameUniforms, mesh.material, settings,
                                        record ? &rec.shading : nullptr, lights);
    std::array<uint8_t, 4> rgba8 = unorm8FromColor(color);
    ++st.trace.counts.fragmentsShaded;
    if (passed) {
        if (settings.depthTest) st.frame.depth24[pixel] = depth24;
        for (int c = 0; c < 4; ++c) st.frame.rgba8[pixel * 4 + c] = rgba8[c];
        st.frame.coverage[pixel] = 1;
        ++st.trace.counts.fragmentsPassedDepth;
    }
    if (record) {
        rec.primitive = uint32_t(primitiveRecord);
        rec.x = x;
        rec.y = y;
        rec.fragCoord = glm::vec4(float(x) + 0.5f, float(y) + 0.5f, in.zWindow, in.invW);
        rec.baryScreen = glm::vec3(baryScreen);
        rec.baryPerspective = in.baryPerspective;
        rec.varyings = in.varyings;
        rec.depth24 = depth24;
        rec.depth24Before = stored;
        rec.depthTest = !settings.depthTest ? DepthResult::Disabled : passed ? DepthResult::Passed : DepthResult::Failed;
        rec.rgba8 = rgba8;
        rec.shading.lightBegin = uint32_t(st.trace.lightTerms.size());
        rec.shading.lightCount = settings.shadingRate == ShadingRate::PerFragment ? uint32_t(st.frameUniforms.lightCount) : 0;
        for (uint32_t i = 0; i < rec.shading.lightCount; ++i) st.trace.lightTerms.push_back(lights[i]);
        st.trace.fragments.push_back(rec);
        ++st.trace.primitives[size_t(primitiveRecord)].fragmentCount;
    }
}

// Stages 2–7 for one source triangle.
void drawTriangle(FrameState& st, uint32_t meshIndex, const MeshUniforms& mesh, uint32_t triangle,
                  const std::array<uint32_t, 3>& vertexRecords, const std::array<const VertexOutput*, 3>& vs) {
    Trace& trace = st.trace;
    const RenderSettings& settings = st.settings;
    const bool recordAll = st.request.granularity == Granularity::Frame;
    ++trace.counts.trianglesSubmitted;

    PrimitiveRecord base;
    base.mesh = meshIndex;
    base.triangle = triangle;
    base.vertexRecords = vertexRecords;

    // Stage 2: clip in homogeneous space.
    std::array<ClippedVertex, 3> source;
    for (int i = 0; i < 3; ++i) {
        source[i].posClip = vs[i]->gl_Position;
        source[i].varyings = vs[i]->varyings;
        source[i].clipWeights = glm::vec3(0.0f);
        source[i].clipWeights[i] = 1.0f;
        source[i].sourceVertex = i;
    }
    ClippedPolygon polygon;
    ClipOutcome outcome = clipTriangle(source, settings, polygon);
    base.clipPlanesCrossed = polygon.planesCrossed;
    auto recordDropped = [&](PrimitiveFate fate) {
        if (fate == PrimitiveFate::NonFinite) ++trace.counts.nonFinite;
        if (fate == PrimitiveFate::ClippedAway) ++trace.counts.clippedAway;
        if (recordAll) {
            PrimitiveRecord rec = base;
            rec.fate = fate;
            rec.fanCount = 0;
            for (int i = 0; i < 3; ++i) rec.v[i] = source[i];
            trace.primitives.push_back(rec);
        }
    };
    if (outcome == ClipOutcome::NonFinite) return recordDropped(PrimitiveFate::NonFinite);
    if (outcome == ClipOutcome::Outside) return recordDropped(PrimitiveFate::ClippedAway);

    // Stage 3: divide and viewport, for every vertex of the (clipped) polygon.
    for (int i = 0; i < polygon.count; ++i) {
        ClippedVertex& cv = polygon.v[i];
        WindowPosition w = cv.sourceVertex >= 0 ? windowFromClip(cv.posClip, st.viewport)
                                                : windowFromClipForClippedVertex(cv.posClip, st.viewport);
        cv.posWindow = w.posWindow;
        cv.invW = w.invW;
        // w = 0 at a vertex inside every plane, i.e. (0,0,0,0): nothing can be drawn.
        if (!std::isfinite(w.posWindow.x) || !std::isfinite(w.posWindow.y) || !std::isfinite(w.posWindow.z))
            return recordDropped(PrimitiveFate::NonFinite);
    }

    // Stages 4–7 for each triangle of the polygon's fan.
    const int fanCount = polygon.count - 2;
    for (int k = 0; k < fanCount; ++k) {
        // An unclipped triangle keeps its vertex order; a clipped polygon is a fan.
        std::array<int, 3> corner = outcome == ClipOutcome::Inside ? std::array<int, 3>{0, 1, 2}
                                                                    : fanTriangle(k, settings.provoking);
        std::array<ClippedVertex, 3> tri{polygon.v[corner[0]], polygon.v[corner[1]], polygon.v[corner[2]]};
        TriangleSetup setup = setupTriangle({tri[0].posWindow, tri[1].posWindow, tri[2].posWindow}, settings);
        ++trace.counts.trianglesRasterized;
        if (setup.fate == PrimitiveFate::ZeroArea) ++trace.counts.zeroArea;
        if (setup.fate == PrimitiveFate::CulledBack || setup.fate == PrimitiveFate::CulledFront) ++trace.counts.culled;

        int primitiveRecord = -1;
        bool wanted = recordAll || (st.request.granularity == Granularity::Pixel &&
                                    boundsContain(setup, st.request.pixelX, st.request.pixelY));
        if (wanted) {
            PrimitiveRecord rec = base;
            rec.fanIndex = uint8_t(k);
            rec.fanCount = uint8_t(fanCount);
            rec.v = tri;
            rec.snapped = setup.snapped;
            rec.subpixelBits = kSubpixelBits;
            rec.doubleAreaSnapped = setup.doubleArea;
            rec.frontFacing = setup.frontFacing;
            rec.fate = setup.fate;
            primitiveRecord = int(trace.primitives.size());
            trace.primitives.push_back(rec);
        }
        if (setup.fate != PrimitiveFate::Rasterized) continue;
        rasterizeTriangle(setup, [&](int x, int y) { shadeFragment(st, mesh, tri, setup, primitiveRecord, x, y); });
    }
}

}  // namespace

Expected<RenderResult> renderModel(const Scene& scene, const RenderSettings& settings, const TraceRequest& request) {
    if (Status s = validateSettings(settings); !s) return *s.error;
    RenderResult result;
    Frame& frame = result.frame;
    Trace& trace = result.trace;
    frame.resize(settings.width, settings.height);
    std::array<uint8_t, 4> clear = unorm8FromColor(scene.clearColor);
    for (size_t i = 0; i < frame.rgba8.size(); i += 4)
        for (int c = 0; c < 4; ++c) frame.rgba8[i + c] = clear[c];

    trace.engine = "model";
    trace.request = request;
    trace.settings = settings;
    trace.width = settings.width;
    trace.height = settings.height;
    FrameState st{settings, request, makeFrameUniforms(scene, settings), makeViewport(settings), frame, trace};
    trace.viewFromWorld = st.frameUniforms.viewFromWorld;
    trace.clipFromView = st.frameUniforms.clipFromView;
    if (int(scene.lights.size()) > kMaxLights)
        trace.notes.push_back("only the first " + std::to_string(kMaxLights) + " lights are used");

    std::vector<VertexOutput> vertexOutputs;
    for (uint32_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        MeshUniforms meshUniforms = makeMeshUniforms(mesh);
        trace.worldFromObject.push_back(mesh.worldFromObject);
        trace.meshVertexBase.push_back(uint32_t(trace.vertices.size()));

        // Stage 1: the vertex shader, once per vertex.
        const size_t n = mesh.vertexCount();
        vertexOutputs.resize(n);
        for (size_t i = 0; i < n; ++i) {
            VertexInput in{mesh.posObject[i], i < mesh.normalObject.size() ? mesh.normalObject[i] : glm::vec3(0, 0, 1),
                           i < mesh.color.size() ? mesh.color[i] : glm::vec4(1.0f),
                           i < mesh.uv.size() ? mesh.uv[i] : glm::vec2(0.0f)};
            vertexOutputs[i] = runVertexShader(in, st.frameUniforms, meshUniforms, settings);
        }
        if (request.any()) {
            for (size_t i = 0; i < n; ++i) {
                VertexRecord rec;
                rec.mesh = m;
                rec.index = uint32_t(i);
                rec.posObject = mesh.posObject[i];
                rec.posWorld = getVarying<3>(vertexOutputs[i].varyings, Varying::PosWorld);
                rec.posView = vertexOutputs[i].posView;
                rec.posClip = vertexOutputs[i].gl_Position;
                WindowPosition w = windowFromClip(rec.posClip, st.viewport);
                rec.posNdc = w.posNdc;
                rec.posWindow = w.posWindow;
                rec.varyings = vertexOutputs[i].varyings;
                trace.vertices.push_back(rec);
            }
        }

        // Stages 2–7, triangle by triangle in submission order (the depth test's order).
        const uint32_t base = trace.meshVertexBase.back();
        for (uint32_t t = 0; t < mesh.triangleCount(); ++t) {
            std::array<uint32_t, 3> idx{mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]};
            if (idx[0] >= n || idx[1] >= n || idx[2] >= n) {
                trace.notes.push_back("mesh " + std::to_string(m) + " triangle " + std::to_string(t) +
                                      ": index out of range, skipped");
                continue;
            }
            drawTriangle(st, m, meshUniforms, t, {base + idx[0], base + idx[1], base + idx[2]},
                         {&vertexOutputs[idx[0]], &vertexOutputs[idx[1]], &vertexOutputs[idx[2]]});
        }
    }
    return result;
}

}  // namespace pl
