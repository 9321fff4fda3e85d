// The fragment probe, read back: shaders/probe.glsl writes one slot per
// fragment that reaches the probed pixel; here the slots become FragmentRecords
// in draw order, with the primitives they came from and their light terms.
#include "gl/gl_probe.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <map>
#include <string>

#include "framebuffer_formats.h"
#include "model/stage2_clip.h"
#include "model/stage7_output.h"

namespace pl::gl {

namespace {
constexpr size_t kHeaderBytes = 16;  // uvec4 header before the slots
constexpr size_t kSlotsBytes = kHeaderBytes + sizeof(ProbeFragmentRaw) * kProbeCapacity;

glm::vec3 xyz(const glm::vec4& v) { return glm::vec3(v); }
}  // namespace

ProbeBuffers::ProbeBuffers() {
    glGenBuffers(1, &fragments_);
    glGenBuffers(1, &counts_);
}

ProbeBuffers::~ProbeBuffers() {
    glDeleteBuffers(1, &fragments_);
    glDeleteBuffers(1, &counts_);
}

void ProbeBuffers::resetSlots() {
    const std::vector<uint8_t> zeros(kSlotsBytes, 0);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, fragments_);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(kSlotsBytes), zeros.data(), GL_DYNAMIC_READ);
    if (counters_ == 0) resetCounts(1);  // binding 1 must hold a buffer, even one not written
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, fragments_);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, counts_);
}

void ProbeBuffers::resetCounts(size_t primitives) {
    counters_ = std::max<size_t>(primitives, 1);
    const std::vector<uint32_t> zeros(counters_, 0);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counts_);
    glBufferData(GL_SHADER_STORAGE_BUFFER, GLsizeiptr(counters_ * 4), zeros.data(), GL_DYNAMIC_READ);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, counts_);
}

void ProbeBuffers::readSlots(ProbeReadback& out) const {
    // Shader writes to buffers are only visible to later reads after a barrier.
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<uint8_t> bytes(kSlotsBytes);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, fragments_);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(kSlotsBytes), bytes.data());
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    std::memcpy(&out.reached, bytes.data(), sizeof(uint32_t));
    const size_t used = std::min<size_t>(out.reached, kProbeCapacity);
    out.fragments.resize(used);
    if (used) std::memcpy(out.fragments.data(), bytes.data() + kHeaderBytes, used * sizeof(ProbeFragmentRaw));
}

std::vector<uint32_t> ProbeBuffers::readCounts() const {
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::vector<uint32_t> counts(counters_, 0);
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, counts_);
    glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(counters_ * 4), counts.data());
    glBindBuffer(GL_SHADER_STORAGE_BUFFER, 0);
    return counts;
}

std::vector<ProbePrimitive> primitivesAt(const std::vector<ProbeFragmentRaw>& fragments) {
    // Meshes are drawn in order, and within a draw gl_PrimitiveID counts the triangles.
    std::vector<ProbePrimitive> out;
    for (const ProbeFragmentRaw& f : fragments) out.push_back({f.ids.z, f.ids.x});
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

void addProbeRecords(const ProbeReadback& probe, const ProbeContext& context, Trace& trace) {
    const Scene& scene = *context.scene;
    const RenderSettings& settings = *context.settings;

    trace.counts.fragmentsShaded = probe.fragmentsShaded;

    if (probe.reached > probe.fragments.size())
        trace.notes.push_back("GL probe: " + std::to_string(probe.reached) + " fragments reached pixel (" +
                              std::to_string(context.pixelX) + ", " + std::to_string(context.pixelY) +
                              "); only the first " + std::to_string(probe.fragments.size()) +
                              " to run were recorded");

    // Sort the slots into draw order: meshes are drawn in order, and within a
    // draw gl_PrimitiveID counts the triangles. The atomic counter's order is
    // whatever order llvmpipe's threads ran in.
    std::vector<const ProbeFragmentRaw*> ordered;
    for (const ProbeFragmentRaw& f : probe.fragments) ordered.push_back(&f);
    std::stable_sort(ordered.begin(), ordered.end(), [](const ProbeFragmentRaw* a, const ProbeFragmentRaw* b) {
        return std::make_pair(a->ids.z, a->ids.x) < std::make_pair(b->ids.z, b->ids.x);
    });

    // One PrimitiveRecord per (mesh, gl_PrimitiveID) seen at the pixel. GL does
    // not show how (or whether) it clipped the triangle, so the record holds the
    // source triangle's three vertices as transform feedback captured them.
    std::map<std::pair<int, int>, uint32_t> primitiveIndex;
    for (const ProbeFragmentRaw* f : ordered) {
        const auto key = std::make_pair(f->ids.z, f->ids.x);
        if (primitiveIndex.count(key)) continue;
        const uint32_t mesh = uint32_t(f->ids.z), triangle = uint32_t(f->ids.x);
        const Mesh& m = scene.meshes[mesh];
        PrimitiveRecord p;
        p.mesh = mesh;
        p.triangle = triangle;
        for (int k = 0; k < 3; ++k) {
            const uint32_t vertex = m.indices[3 * size_t(triangle) + k];
            p.vertexRecords[k] = trace.meshVertexBase[mesh] + vertex;
            const VertexRecord& v = trace.keptVertices()[p.vertexRecords[k]];
            ClippedVertex& c = p.v[k];
            c = sourceVertexOf(v.posClip, v.varyings, k);
            c.posWindow = v.posWindow;
            c.invW = 1.0f / v.posClip.w;
        }
        p.frontFacing = f->ids.y != 0;
        p.fate = PrimitiveFate::Rasterized;  // it produced a fragment here
        const size_t k = size_t(std::lower_bound(probe.primitives.begin(), probe.primitives.end(),
                                                 ProbePrimitive{int(mesh), int(triangle)}) - probe.primitives.begin());
        p.fragmentCount = k < probe.fragmentsPerPrimitive.size() ? probe.fragmentsPerPrimitive[k] : 0;
        primitiveIndex[key] = uint32_t(trace.keptPrimitives().size());
        trace.keptPrimitives().push_back(p);
    }

    // The depth test cannot be observed per fragment: replay GL_LESS (the
    // engine's depth function) in draw order over the probed depths, starting
    // from the cleared value, 1.0 → 2^24 − 1.
    uint32_t depthBuffer = 0xFFFFFFu;
    size_t lastPassed = SIZE_MAX;  // index into trace.fragments
    // The colour the pixel holds as the replay goes (blending reads it): the clear colour first.
    std::array<uint8_t, 4> colorBuffer = clearRgba8(context.scene->clearColor, settings.srgbOutput);
    const size_t firstFragment = trace.fragments.size();
    for (const ProbeFragmentRaw* f : ordered) {
        FragmentRecord r;
        r.primitive = primitiveIndex[std::make_pair(f->ids.z, f->ids.x)];
        r.x = context.pixelX;
        r.y = context.pixelY;
        r.fragCoord = f->fragCoord;
        r.baryScreen = xyz(f->baryScreen);
        r.baryPerspective = xyz(f->baryPerspective);
        for (int v = 0; v < kVaryingCount; ++v)
            for (int c = 0; c < kVaryingComponents[v]; ++c)
                r.varyings[kVaryingOffset[v] + c] = f->varyings[v][c];
        r.depth24 = depth24FromWindowZ(f->fragCoord.z);
        r.depth24Before = depthBuffer;
        // lit.frag hands the probe its alpha before the MASK test (probe.glsl).
        const Material& material = context.scene->meshes[size_t(f->ids.z)].material;
        r.output.alpha = f->color.a;
        r.output.alphaMode = uint8_t(material.alphaMode);
        r.output.alphaCutoff = material.alphaCutoff;
        r.output.discarded = material.alphaMode == Material::AlphaMode::Mask && f->color.a < material.alphaCutoff;
        if (r.output.discarded) {
            r.depthTest = DepthResult::Discarded;
        } else if (!settings.depthTest) {
            r.depthTest = DepthResult::Disabled;
        } else if (r.depth24 < depthBuffer) {
            r.depthTest = DepthResult::Passed;
            depthBuffer = r.depth24;
        } else {
            r.depthTest = DepthResult::Failed;
        }

        ShadingRecord& s = r.shading;
        if (f->ids.w != 0) {
            s.positionWorld = xyz(f->surface[0]);
            s.normal = xyz(f->surface[1]);
            s.view = xyz(f->surface[2]);
            s.albedo = xyz(f->surface[3]);
            s.ambient = xyz(f->surface[4]);
            s.lightBegin = uint32_t(trace.lightTerms.size());
            s.lightCount = uint32_t(std::clamp(f->counts.x, 0, 8));
            for (uint32_t i = 0; i < s.lightCount; ++i) {
                const ProbeLightRaw& in = f->lights[i];
                LightTermRecord t;
                t.positionWorld = xyz(in.Y);
                t.phi = xyz(in.phi);
                t.l = xyz(in.l);
                t.distance = in.scalars.x;
                t.beta = xyz(in.beta);
                t.nDotL = in.scalars.y;
                t.h = xyz(in.h);
                t.r = xyz(in.r);
                t.specularCosine = in.scalars.z;
                t.diffuse = xyz(in.diffuse);
                t.specular = xyz(in.specular);
                t.spotFactor = in.factors.x;
                t.rangeWindow = in.factors.y;
                t.type = int(in.factors.z);
                trace.lightTerms.push_back(t);
            }
        } else {
            s.lightBegin = uint32_t(trace.lightTerms.size());
        }
        s.emissive = xyz(f->emission);
        s.exposure = f->emission.w;
        // fragColor as lit.frag writes it (alpha 1 but for BLEND), and the
        // output stage over the colour the replay says the pixel held.
        const bool blend = material.alphaMode == Material::AlphaMode::Blend;
        const glm::vec4 fragColor(glm::vec3(f->color), blend ? f->color.a : 1.0f);
        s.color = fragColor;
        r.rgba8 = outputColor(fragColor, blend, settings.srgbOutput, colorBuffer.data(), &r.output);
        trace.fragments.push_back(r);
        if (r.depthTest == DepthResult::Passed || r.depthTest == DepthResult::Disabled) {
            lastPassed = trace.fragments.size() - 1;
            colorBuffer = r.rgba8;
        }
    }
    const bool anyFragment = trace.fragments.size() > firstFragment;

    if (anyFragment) {
        trace.setupObserved = false;
        trace.notes.push_back("GL: depth-test results are inferred by replaying GL_LESS in draw order over "
                              "the probed depths; GL does not report them per fragment");
        trace.notes.push_back("GL: primitives hold the source triangle's vertices from transform feedback; "
                              "clipping and snapping are not observable (snapped positions left 0)");
        if (settings.shadingRate == ShadingRate::PerVertex)
            trace.notes.push_back("GL: Gouraud shading ran per vertex; the probe records the interpolated "
                                  "colour, with no per-fragment shading terms");
    }

    // Hold the inference to what the framebuffer actually holds at the pixel.
    const Frame& frame = *context.frame;
    const size_t at = size_t(context.pixelY) * frame.width + context.pixelX;
    if (anyFragment && settings.depthTest && depthBuffer != frame.depth24[at])
        trace.notes.push_back("GL probe: the replayed depth test ends at " + std::to_string(depthBuffer) +
                              " but the depth buffer holds " + std::to_string(frame.depth24[at]) +
                              " — the inferred depth results are wrong here");
    if (lastPassed != SIZE_MAX && !std::equal(trace.fragments[lastPassed].rgba8.begin(),
                                              trace.fragments[lastPassed].rgba8.end(),
                                              frame.pixel(context.pixelX, context.pixelY)))
        trace.notes.push_back("GL probe: the last fragment to pass has a colour other than the framebuffer's");
}

}  // namespace pl::gl
