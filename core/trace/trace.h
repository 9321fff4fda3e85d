// The trace: what a frame did, stage by stage. Both engines fill this one type
// (the model from its own stages, the GL engine from transform feedback and the
// fragment probe), so the front end and the tests can hold one against the other.
//
// Records are plain values: ids and indices, never pointers into live objects.
// One record type per stage, in pipeline order.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "render_settings.h"

namespace pl {

// How much to record. Off must cost nothing: the stages test one flag.
enum class Granularity : uint8_t { Off, Pixel, Frame };

// Off: nothing but the frame. Pixel: vertices, the primitives whose bounds hold
// the pixel, and full FragmentRecords for every fragment that reached it.
// Frame: every vertex and primitive, a FragmentSummary for every fragment of the
// frame (what the stepper needs), and full records for the picked pixel if one is set.
struct TraceRequest {
    Granularity granularity = Granularity::Off;
    // The picked pixel in GL window coordinates (origin bottom-left); −1 for none.
    int pixelX = -1;
    int pixelY = -1;
    // Frame: keep every PrimitiveRecord and VertexRecord (~420 and ~100 bytes) in
    // Trace::keptPrimitives / keptVertices, as before session 7. Off (the default), the
    // model makes them on demand (Trace::recordSource); tests compare the two.
    bool keepAllRecords = false;

    static TraceRequest off() { return {}; }
    static TraceRequest frame() { return {Granularity::Frame, -1, -1}; }
    static TraceRequest frame(int pickX, int pickY) { return {Granularity::Frame, pickX, pickY}; }
    static TraceRequest pixel(int x, int y) { return {Granularity::Pixel, x, y}; }
    bool any() const { return granularity != Granularity::Off; }
    bool wantsFrame() const { return granularity == Granularity::Frame; }
    // Full fragment records are kept for the picked pixel only.
    bool wantsPixel(int x, int y) const { return granularity != Granularity::Off && x == pixelX && y == pixelY; }
};

using VaryingValues = std::array<float, kVaryingFloats>;

// Stage 1, vertex shader: one record per mesh vertex.
struct VertexRecord {
    uint32_t mesh = 0;
    uint32_t index = 0;  // within the mesh
    glm::vec3 posObject{0.0f};
    glm::vec3 posWorld{0.0f};
    glm::vec3 posView{0.0f};
    glm::vec4 posClip{0.0f};   // gl_Position
    glm::vec3 posNdc{0.0f};    // posClip.xyz / posClip.w (only meaningful for w > 0)
    glm::vec3 posWindow{0.0f}; // §13.8 viewport transform of posNdc
    VaryingValues varyings{};
};

// Why a primitive produced no fragments, or that it was rasterized.
enum class PrimitiveFate : uint8_t {
    Rasterized,
    ClippedAway,     // wholly outside the clip volume (§13.7)
    NonFinite,       // a NaN or Inf coordinate: dropped, as llvmpipe does
    ZeroArea,        // zero signed area after snapping to the subpixel grid
    CulledBack,      // back-facing with back-face culling on (§14.6.1)
    CulledFront,
};
const char* primitiveFateName(PrimitiveFate fate);

// A vertex of a triangle after clipping: either one of the source triangle's
// vertices or a new one on a clip plane, c = Σ weight_i · c_i (§13.7).
struct ClippedVertex {
    glm::vec4 posClip{0.0f};
    glm::vec3 posWindow{0.0f};
    float invW = 0.0f;             // 1 / w_c, as gl_FragCoord.w carries it
    glm::vec3 clipWeights{0.0f};   // weights of the source vertices 0,1,2
    int sourceVertex = -1;         // 0,1,2 when it is a source vertex, else −1
    VaryingValues varyings{};
};

// Stages 2–4, clip + divide/viewport + triangle setup: one record per triangle
// that reaches the rasterizer (a clipped polygon becomes a fan of them), and one
// per source triangle that was dropped before it.
struct PrimitiveRecord {
    uint32_t mesh = 0;
    uint32_t triangle = 0;          // index within the mesh: gl_PrimitiveID
    std::array<uint32_t, 3> vertexRecords{};  // Trace::vertex(i)'s i
    uint32_t clipPlanesCrossed = 0; // bit i set when the triangle crossed plane i (see clip stage)
    uint8_t fanIndex = 0;           // which triangle of the clipped polygon's fan
    uint8_t fanCount = 1;
    std::array<ClippedVertex, 3> v{};
    // Window positions snapped to the subpixel grid, relative to the centre of
    // pixel (0,0): X = round_half_even((x − 0.5) · 2^subpixelBits).
    std::array<std::array<int64_t, 2>, 3> snapped{};
    int subpixelBits = 8;
    int64_t doubleAreaSnapped = 0;  // 2 · signed area in subpixel² units (eq. 14.8)
    bool frontFacing = true;
    PrimitiveFate fate = PrimitiveFate::Rasterized;
    uint32_t fragmentCount = 0;     // fragments it produced: in the frame (Frame), at the pixel (Pixel)
};

// Discarded: the fragment shader discarded it (a MASK material's alpha below
// alphaCutoff), so it never reached the depth test.
enum class DepthResult : uint8_t { Passed, Failed, Disabled, Discarded };
const char* depthResultName(DepthResult result);  // "passed", "failed", "disabled", "discarded"
// Whether the fragment went on to the colour buffer (passed, or no depth test).
inline bool reachedColorBuffer(DepthResult result) {
    return result == DepthResult::Passed || result == DepthResult::Disabled;
}

// Stage 6, fragment shader: the shading equation's terms for one light.
struct LightTermRecord {
    glm::vec3 positionWorld{0.0f};  // Y
    glm::vec3 phi{0.0f};            // φ = colour · intensity (4π·colour·I for candela); E if directional
    glm::vec3 l{0.0f};              // unit vector from X towards Y (against a directional light's travel)
    float distance = 0.0f;          // |Y − X|
    glm::vec3 beta{0.0f};           // β = φ / (4π |Y − X|²) · spot · window; E if directional
    float nDotL = 0.0f;
    glm::vec3 h{0.0f};              // normalize(l + v)
    glm::vec3 r{0.0f};              // reflect(−l, n)
    float specularCosine = 0.0f;    // r·v, n·h or h·v by BRDF, clamped at 0
    glm::vec3 diffuse{0.0f};        // β · C_d ρ/π · (n·l)
    glm::vec3 specular{0.0f};       // β · C_s · cos^k · (n·l)
    int type = 0;                   // Light::Type: 0 point, 1 spot, 2 directional
    float spotFactor = 1.0f;        // KHR's cone falloff (1 unless a spot)
    float rangeWindow = 1.0f;       // KHR's clamp(1 − (d/range)⁴, 0, 1) (1 without a range)
};

struct ShadingRecord {
    glm::vec3 positionWorld{0.0f};  // X
    glm::vec3 normal{0.0f};         // n (normalised)
    glm::vec3 view{0.0f};           // v, unit vector from X to the eye
    glm::vec3 albedo{0.0f};         // C_d after the checker, if any
    glm::vec3 ambient{0.0f};        // A
    uint32_t lightBegin = 0;        // into Trace::lightTerms
    uint32_t lightCount = 0;
    glm::vec4 color{0.0f};          // exposure · (L_o + emissive), before conversion to unorm8
    glm::vec3 emissive{0.0f};       // the material's emission, added to L_o
    float exposure = 1.0f;          // the colour's last step in the shader
};

// Stage 6, texture(baseColorTexture, uv) at the picked fragment (model engine;
// core/texture/sampler.h): the 2×2 quad its derivatives come from, which quad
// pixels were helpers, ρ and λ, the level(s) and every texel read.
struct TexelRecord {
    uint32_t level = 0;
    int32_t x = 0, y = 0;     // texel indices in that level, after the wrap mode
    float weight = 0.0f;      // its weight in the result (the weights sum to 1)
    glm::vec4 value{0.0f};    // decoded to linear (sRGB decode as llvmpipe's)
};
struct TextureRecord {
    bool sampled = false;          // false: no texture (or not the model's record)
    uint32_t texture = 0;          // index into Scene::textures
    glm::ivec2 quadOrigin{0};      // (x0, y0), both even
    // uv at (x0, y0), (x0+1, y0), (x0, y0+1), (x0+1, y0+1); a helper is a quad
    // pixel the triangle does not cover (interpolated all the same).
    std::array<glm::vec2, 4> quadUv{};
    std::array<bool, 4> helper{};
    glm::vec2 uv{0.0f};                    // the fragment's own
    glm::vec2 dUvDx{0.0f}, dUvDy{0.0f};    // uv(x0+1, y0) − uv(x0, y0), uv(x0, y0+1) − uv(x0, y0)
    float rhoSquared = 0.0f;               // in texels of level 0
    float lambda = 0.0f;
    bool magnified = true;
    uint32_t level0 = 0, level1 = 0;
    float levelWeight = 0.0f;              // weight of level1
    std::vector<TexelRecord> texels;
    glm::vec4 result{0.0f};                // the filtered rgba (linear)
};

// Stages 5–7: one record per fragment, in the order they were produced.
// Stage 7, the output of one fragment, step by step (GL 4.6 §17.3): the alpha
// test's input, blending (§17.3.6) of src over dst, and the sRGB encoding
// (§17.3.7) as the colour's last step.
struct OutputRecord {
    float alpha = 1.0f;            // baseColorFactor.a · vertex a · texture a
    uint8_t alphaMode = 0;         // Material::AlphaMode: 0 opaque, 1 mask, 2 blend
    float alphaCutoff = 0.5f;      // MASK only
    bool discarded = false;        // MASK: alpha < alphaCutoff
    bool blended = false;          // BLEND: src·α + dst·(1 − α), glBlendFunc(SRC_ALPHA, ONE_MINUS_SRC_ALPHA)
    bool srgb = false;             // GL_FRAMEBUFFER_SRGB: rgb encoded on the way in
    glm::vec4 src{0.0f};           // fragColor
    std::array<uint8_t, 4> dst{};  // what the colour buffer held before (blending reads it)
    glm::vec4 dstLinear{0.0f};     // dst as blending reads it (sRGB-decoded when srgb)
    glm::vec4 result{0.0f};        // after blending, before encoding (linear)
};

struct FragmentRecord {
    uint32_t primitive = 0;     // Trace::primitive(i)'s i
    int x = 0, y = 0;           // pixel, GL window coordinates (origin bottom-left)
    glm::vec4 fragCoord{0.0f};  // gl_FragCoord = (x_w, y_w, z_w, 1/w_c), §15.2.2
    glm::vec3 baryScreen{0.0f};       // a, b, c of eq. 14.10 (window space)
    glm::vec3 baryPerspective{0.0f};  // the weights eq. 14.9 gives each vertex value
    VaryingValues varyings{};         // interpolated by each varying's qualifier
    uint32_t depth24 = 0;             // round_half_even(z_w · (2^24 − 1))
    uint32_t depth24Before = 0;       // what the depth buffer held before the test
    DepthResult depthTest = DepthResult::Passed;
    ShadingRecord shading;
    TextureRecord texture;
    OutputRecord output;
    std::array<uint8_t, 4> rgba8{};   // colour stored: after blending and the unorm (or sRGB) conversion
};

// Frame granularity: one per fragment of the frame, small enough to keep them
// all (20 bytes; a full FragmentRecord with its light terms is ~450). Fragments
// that failed an early depth test were not shaded: rgba8 is then 0 and shaded false.
struct FragmentSummary {
    uint32_t primitive = 0;       // Trace::primitive(i)'s i
    uint16_t x = 0, y = 0;        // pixel, GL window coordinates
    uint32_t depth24 = 0;
    std::array<uint8_t, 4> rgba8{};
    DepthResult depthTest = DepthResult::Passed;
    bool shaded = true;
};

// Which source triangle a primitive is, and which piece of its clipped fan.
struct PrimitiveOrigin {
    uint32_t mesh = 0, triangle = 0;
    uint8_t fanIndex = 0;
};

// A frame trace's per-primitive and per-vertex records made when asked for
// rather than kept (a million triangles' records are ~0.5 GB): the engine that
// drew the frame runs the stages again for one triangle or one vertex, with the
// same code and inputs, so a record made here is the one it would have kept.
// Records are numbered as the kept ones would be. Immutable once made.
class RecordSource {
public:
    virtual ~RecordSource() = default;
    virtual size_t primitiveCount() const = 0;
    virtual size_t vertexCount() const = 0;
    // fragmentCount is left 0 (Trace::primitive counts it from frameFragments).
    virtual PrimitiveRecord primitive(size_t index) const = 0;
    virtual VertexRecord vertex(size_t index) const = 0;
    virtual PrimitiveOrigin origin(size_t index) const = 0;  // cheap: no stage is run
    virtual std::optional<uint32_t> find(const PrimitiveOrigin& origin) const = 0;
    // Every primitive that may hold pixel (x, y)'s centre, ascending (a superset:
    // those whose bounds hold it are among them). O(triangles), no setup.
    virtual std::vector<uint32_t> primitivesNear(int x, int y) const = 0;
    virtual size_t bytes() const = 0;  // what it keeps per frame (not the scene it shares)
};

struct Trace {
    std::string engine;  // "model" or "gl"
    TraceRequest request;
    RenderSettings settings;  // what the frame was drawn with (qualifiers, BRDF, …)
    int width = 0, height = 0;
    glm::mat4 viewFromWorld{1.0f};
    glm::mat4 clipFromView{1.0f};
    std::vector<glm::mat4> worldFromObject;  // per mesh
    std::vector<uint32_t> meshVertexBase;    // first VertexRecord of each mesh
    // (Vertex and primitive records: private, read through primitive(i) and vertex(i) below.)
    std::vector<FragmentRecord> fragments;        // full records: the picked pixel's fragments, in draw order
    // Frame granularity: every fragment, in primitive order; within a primitive tile by
    // tile (64×64, in rows from the bottom), rows bottom to top within a tile.
    std::vector<FragmentSummary> frameFragments;
    std::vector<LightTermRecord> lightTerms;
    std::vector<std::string> notes;          // e.g. "GL: depth-test results inferred"
    // Whether primitives carry what clipping and setup made (fan pieces, snapped
    // positions, area). The GL engine sees only the source triangles.
    bool setupObserved = true;

    // Counters, kept whatever the granularity.
    struct Counts {
        uint64_t trianglesSubmitted = 0;
        uint64_t trianglesRasterized = 0;  // after clipping (fan pieces counted)
        uint64_t clippedAway = 0, nonFinite = 0, zeroArea = 0, culled = 0;
        // Clipped triangles whose noperspective varyings llvmpipe's clipper (and
        // so the model) makes NaN: an edge along an x clip plane (stage2_clip.cpp).
        uint64_t noperspectiveClipDivideByZero = 0;
        uint64_t fragmentsShaded = 0;
        uint64_t fragmentsPassedDepth = 0;
    } counts;

    // Set: no vertex or primitive record is kept; they are made on demand from
    // it. Read records through the accessors below, which serve both forms.
    std::shared_ptr<const RecordSource> recordSource;
    // Set (a model one-pixel trace of a shared scene): the primitives are kept,
    // the vertex records made on demand from it (its primitive side unused) —
    // a million-triangle mesh's ~500k records were most of what the trace cost.
    std::shared_ptr<const RecordSource> vertexSource;
    size_t primitiveCount() const { return recordSource ? recordSource->primitiveCount() : primitives_.size(); }
    size_t vertexCount() const {
        return recordSource ? recordSource->vertexCount() : vertexSource ? vertexSource->vertexCount() : vertices_.size();
    }
    PrimitiveRecord primitive(size_t index) const;  // index < primitiveCount()
    VertexRecord vertex(size_t index) const;        // index < vertexCount()
    PrimitiveOrigin primitiveOrigin(size_t index) const;
    // The primitive of that source triangle and fan piece, if the trace has it.
    std::optional<uint32_t> findPrimitive(const PrimitiveOrigin& origin) const;
    // RecordSource::primitivesNear; with the records kept, every primitive.
    std::vector<uint32_t> primitivesNear(int x, int y) const;

    void clear() { *this = Trace{}; }
    std::vector<const FragmentRecord*> fragmentsAt(int x, int y) const;
    // The bytes its records take (vertex, primitive, fragment and light-term
    // records, and what a record source keeps; strings and the texture records'
    // texel lists left out): what a whole-frame trace costs per fragment is this
    // over frameFragments.size().
    size_t recordBytes() const;

    // The records an engine keeps, for that engine to fill: GL's probe, the
    // model's Pixel trace and one-pixel run, a frame with keepAllRecords. Not
    // for reading: a model frame trace keeps none (recordSource makes them), and
    // indexing its empty lists was a crash; primitive(i) and vertex(i) serve
    // both forms. Non-const only, so a reader holding a const Trace& cannot.
    std::vector<VertexRecord>& keptVertices() { return vertices_; }
    std::vector<PrimitiveRecord>& keptPrimitives() { return primitives_; }

private:
    std::vector<VertexRecord> vertices_;      // index = a PrimitiveRecord's vertexRecords[k]
    std::vector<PrimitiveRecord> primitives_;  // index = a FragmentRecord's primitive
};

// std::allocator, except that its memory starts a cache line and resize() leaves new elements uninitialised
// (default-initialised) instead of writing zeros: the model's tile jobs write
// each pixel's clear themselves, in parallel, and a serial fill of the whole
// frame first cost ~27 instructions a fragment on full-screen scenes (issue 16).
template <class T>
struct UninitialisedAllocator : std::allocator<T> {
    template <class U>
    struct rebind { using other = UninitialisedAllocator<U>; };
    UninitialisedAllocator() = default;
    template <class U>
    UninitialisedAllocator(const UninitialisedAllocator<U>&) noexcept {}
    // Cache-line aligned: the tile jobs of two threads write neighbouring tiles'
    // rows at once, and malloc's 16-byte alignment put the end of one tile's row
    // and the start of the next in one cache line, which the two cores then
    // passed back and forth (pipelens_benchmarks model/gltf-Fox/1920x1080, a
    // mostly cleared frame: 4.60 ms on two threads against 3.68 on one; 2.64 ms
    // on two with page-aligned buffers, the first try, and 2.9–3.5 ms in noisier
    // runs with these). With a frame width that is a multiple of 16 every tile
    // row starts a line (runRasterStage also keeps the two threads apart).
    static constexpr std::align_val_t kAlignment{64};
    T* allocate(size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlignment)); }
    void deallocate(T* p, size_t) { ::operator delete(p, kAlignment); }  // unsized: clang (the fuzz build) declares no sized delete by default
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        if constexpr (sizeof...(Args) == 0) ::new (static_cast<void*>(p)) U;
        else ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
    }
};
// A frame's pixels: a vector whose resize() does not initialise.
template <class T>
using PixelBuffer = std::vector<T, UninitialisedAllocator<T>>;

// The finished image: RGBA8 and the 24-bit depth buffer, row 0 at the bottom (GL order).
struct Frame {
    int width = 0, height = 0;
    PixelBuffer<uint8_t> rgba8;     // width · height · 4
    PixelBuffer<uint32_t> depth24;  // width · height
    PixelBuffer<uint8_t> coverage;  // 1 where any fragment passed the depth test

    // Cleared: colour 0, depth 2^24 − 1, no coverage.
    void resize(int w, int h) {
        width = w; height = h;
        rgba8.assign(size_t(w) * h * 4, 0);
        depth24.assign(size_t(w) * h, 0xFFFFFFu);
        coverage.assign(size_t(w) * h, 0);
    }
    // Sized but not written: for a caller that writes every pixel of all three
    // buffers itself (the model's tile jobs write the clear, runModel).
    void resizeUninitialised(int w, int h) {
        width = w; height = h;
        rgba8.resize(size_t(w) * h * 4);
        depth24.resize(size_t(w) * h);
        coverage.resize(size_t(w) * h);
    }
    const uint8_t* pixel(int x, int y) const { return &rgba8[(size_t(y) * width + x) * 4]; }
};

}  // namespace pl
