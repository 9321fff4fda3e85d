// A model frame trace's records made on demand: what they rerun is stage 1
// (stage1_vertex's runVertexShader) for a vertex, and stage 1 for three vertices
// then stages 2–4 (assembly.cpp: clip, divide + viewport, setup) for one source
// triangle — the frame's own code on the frame's own settings and uniforms.
#include "model/record_source.h"

#include <algorithm>
#include <mutex>
#include <optional>
#include <utility>

#include "model/assembly.h"
#include "model/pixel_candidates.h"
#include "model/stage6_texture.h"

namespace pl {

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

namespace {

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
        // One per thread, reused: made afresh per primitive, clearing its scratch
        // polygon and growing its lists showed in an export's profile (1M triangles).
        thread_local AssemblyOutput out;
        out.reset();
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

}  // namespace

std::shared_ptr<const RecordSource> makeModelRecordSource(std::shared_ptr<const Scene> scene, const FrameState& from,
                                                          uint32_t primitiveCount, std::vector<FanRun> fanRuns,
                                                          std::vector<uint32_t> meshVertexBase) {
    return std::make_shared<const ModelRecordSource>(std::move(scene), from, primitiveCount, std::move(fanRuns),
                                                     std::move(meshVertexBase));
}

}  // namespace pl
