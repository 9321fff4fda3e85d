#include "model/pixel_candidates.h"

#include <algorithm>
#include <cmath>

#include "model/lanes.h"
#include "model/parallel.h"
#include "model/stage1_vertex.h"
#include "model/stage2_clip.h"
#include "model/stage3_viewport.h"

namespace pl {

namespace {
// Jobs of the two passes (ordered chunks, merged in order).
constexpr size_t kVerticesPerJob = 2048;
constexpr uint32_t kTrianglesPerJob = 8192;

// What the triangle test needs of a vertex, in 16 bits: clipMask's six planes
// (bits 0–5); farFromPixel's four sides of the pixel (bits 6–9: the window
// position more than a pixel left, right, below, above it); a NaN or Inf clip
// coordinate (bit 10; stage 2 drops the triangle); a non-finite window position
// (bit 11; w = 0, which the frame sends down its general path).
constexpr uint16_t kPlaneBits = 0x3F, kSideBits = 0xF << 6, kClipNonFinite = 1 << 10, kWindowNonFinite = 1 << 11;

uint16_t vertexCode(const glm::vec4& posClip, const Viewport& viewport, int x, int y) {
    if (!(std::isfinite(posClip.x) && std::isfinite(posClip.y) && std::isfinite(posClip.z) && std::isfinite(posClip.w)))
        return kClipNonFinite;
    uint16_t code = uint16_t(clipMask(posClip));
    const WindowPosition w = windowFromClip(posClip, viewport);
    if (!isFinite(w)) return code | kWindowNonFinite;
    // The same comparisons as farFromPixel, one vertex at a time.
    const float x0 = float(x) - 1.0f, x1 = float(x) + 2.0f, y0 = float(y) - 1.0f, y1 = float(y) + 2.0f;
    const glm::vec3& p = w.posWindow;
    code |= uint16_t((p.x < x0) << 6 | (p.x > x1) << 7 | (p.y < y0) << 8 | (p.y > y1) << 9);
    return code;
}
// mulColumns (stage1_vertex.cpp) on eight vectors at once: column by column,
// products summed left to right, each rounded to float, in every lane.
void mulColumnsLanes(const glm::mat4& m, const std::array<FloatLanes, 4>& v, std::array<FloatLanes, 4>& out) {
    for (int r = 0; r < 4; ++r)
        out[size_t(r)] = ((splat<FloatLanes>(m[0][r]) * v[0] + splat<FloatLanes>(m[1][r]) * v[1]) +
                          splat<FloatLanes>(m[2][r]) * v[2]) +
                         splat<FloatLanes>(m[3][r]) * v[3];
}
}  // namespace

void clipPositionsOf(const Mesh& mesh, const FrameUniforms& frame, const MeshUniforms& uniforms, size_t begin,
                     size_t end, glm::vec4* posClip) {
    for (size_t first = begin; first < end; first += kLanes) {
        const int count = int(std::min<size_t>(kLanes, end - first));
        std::array<FloatLanes, 4> object{}, world, view, clip;
        object[3] = splat<FloatLanes>(1.0f);
        for (int i = 0; i < count; ++i)
            for (int c = 0; c < 3; ++c) object[size_t(c)][i] = mesh.posObject[first + size_t(i)][c];
        mulColumnsLanes(uniforms.worldFromObject, object, world);
        mulColumnsLanes(frame.viewFromWorld, world, view);
        mulColumnsLanes(frame.clipFromView, view, clip);
        for (int i = 0; i < count; ++i) posClip[i] = {clip[0][i], clip[1][i], clip[2][i], clip[3][i]};
        posClip += count;
    }
}

bool farFromPixel(const std::array<glm::vec3, 3>& p, int x, int y) {
    auto all = [&](auto&& test) { return test(p[0]) && test(p[1]) && test(p[2]); };
    const float x0 = float(x) - 1.0f, x1 = float(x) + 2.0f, y0 = float(y) - 1.0f, y1 = float(y) + 2.0f;
    return all([&](const glm::vec3& v) { return v.x < x0; }) || all([&](const glm::vec3& v) { return v.x > x1; }) ||
           all([&](const glm::vec3& v) { return v.y < y0; }) || all([&](const glm::vec3& v) { return v.y > y1; });
}

PixelCandidates findPixelCandidates(const Scene& scene, const FrameUniforms& frame,
                                    const std::vector<MeshUniforms>& meshes, const Viewport& viewport, int x, int y,
                                    int threads) {
    PixelCandidates out;
    out.vertices.resize(scene.meshes.size());
    std::vector<uint16_t> codes;  // reused from mesh to mesh
    for (uint32_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        // gl_Position of every vertex: lit.vert's first three lines (stage1_vertex.cpp,
        // the same products in the same order), none of its shading; kept as its code.
        const size_t n = mesh.vertexCount();
        codes.resize(n);
        parallelFor(int((n + kVerticesPerJob - 1) / kVerticesPerJob), threads, [&](int job, int) {
            const size_t begin = size_t(job) * kVerticesPerJob, end = std::min(n, begin + kVerticesPerJob);
            std::array<glm::vec4, kVerticesPerJob> posClip;
            clipPositionsOf(mesh, frame, meshes[m], begin, end, posClip.data());
            for (size_t i = begin; i < end; ++i) codes[i] = vertexCode(posClip[i - begin], viewport, x, y);
        });
        // The test per triangle, in ordered chunks: classifyTriangle's outcome,
        // then farFromPixel for a triangle inside every plane, from the codes alone.
        const uint32_t count = uint32_t(mesh.triangleCount());
        out.trianglesSubmitted += count;
        const int jobs = int((count + kTrianglesPerJob - 1) / kTrianglesPerJob);
        std::vector<std::vector<uint32_t>> kept(static_cast<size_t>(jobs));
        std::vector<std::vector<std::string>> notes(static_cast<size_t>(jobs));
        parallelFor(jobs, threads, [&](int job, int) {
            const uint32_t end = std::min(count, uint32_t(job + 1) * kTrianglesPerJob);
            for (uint32_t t = uint32_t(job) * kTrianglesPerJob; t < end; ++t) {
                const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
                if (i0 >= n || i1 >= n || i2 >= n) {
                    notes[size_t(job)].push_back("mesh " + std::to_string(m) + " triangle " + std::to_string(t) +
                                                 ": index out of range, skipped");
                    continue;
                }
                const uint16_t any = codes[i0] | codes[i1] | codes[i2], all = codes[i0] & codes[i1] & codes[i2];
                if (any & kClipNonFinite) continue;  // ClipOutcome::NonFinite
                if (all & kPlaneBits) continue;      // ClipOutcome::Outside
                // Inside every plane, every divide finite, and all three corners on one far side.
                if (!(any & (kPlaneBits | kWindowNonFinite)) && (all & kSideBits)) continue;
                kept[size_t(job)].push_back(t);
            }
        });
        std::vector<uint32_t>& used = out.vertices[m];
        for (int j = 0; j < jobs; ++j) {
            for (uint32_t t : kept[size_t(j)]) {
                out.triangles.push_back({m, t});
                for (int k = 0; k < 3; ++k) used.push_back(mesh.indices[3 * t + k]);
            }
            out.notes.insert(out.notes.end(), notes[size_t(j)].begin(), notes[size_t(j)].end());
        }
        std::sort(used.begin(), used.end());
        used.erase(std::unique(used.begin(), used.end()), used.end());
    }
    return out;
}

}  // namespace pl
