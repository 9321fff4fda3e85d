// What the model engine's units share of one frame (internal to core/model:
// model_engine.cpp orders the stages, assembly.cpp runs stages 2–4 (setup),
// record_source.cpp reruns stages 1–4 to make a frame trace's records on demand).
// The types a triangle passes through between stage 1 and stage 4's rasterizer.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <type_traits>
#include <vector>

#include "model/stage1_vertex.h"
#include "model/stage2_clip.h"
#include "model/stage3_viewport.h"
#include "model/stage4_raster.h"
#include "model/stage5_interpolate.h"
#include "model/tiles.h"
#include "trace/trace.h"
#include "uniforms.h"

namespace pl {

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
    // clipOutcode(gl_Position) (stage 2): three outcodes sharing a plane bit make
    // a triangle wholly outside that plane, dropped before any clipping.
    uint8_t outcode = 0;
};

inline VertexInWindow vertexInWindow(const glm::vec4& posClip, const Viewport& viewport, int subpixelBits) {
    VertexInWindow v;
    v.outcode = uint8_t(clipOutcode(posClip));
    if (v.outcode != 0) return v;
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
// A cache line of its own: two threads fill neighbouring jobs' outputs at once
// (each push_back writes the vector's end, each clipped triangle the scratch).
struct alignas(64) AssemblyOutput {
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

// One frame's settings, uniforms and buffers, as every stage of it reads them.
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
    // Their decoded copies (sampler.h's decodedTexelsOf) by scene texture index, or null.
    std::vector<std::shared_ptr<const DecodedTexels>> decodedTextures{};
    // The scene's meshes (their own cull mode and front face: Mesh::cull).
    std::vector<const Mesh*> meshes{};
    // A frame trace whose primitive and vertex records are numbered but not made
    // (ModelRecordSource makes them when asked).
    bool recordsOnDemand = false;
    // A one-pixel trace of a shared scene: its vertex records are made on demand
    // (Trace::vertexSource), its few primitive records kept.
    bool vertexRecordsOnDemand = false;
    std::vector<uint32_t> meshTriangleBase{};  // first source triangle of each mesh, over all meshes
};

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

// The triangles to rasterize, in submission order, with their bounds.
struct KeptTriangles {
    std::vector<const RasterTriangle*> triangles;
    std::vector<PixelBounds> bounds;
};

}  // namespace pl
