#include "study/readout.h"

#include <cmath>

#include "model/stage1_vertex.h"
#include "model/stage2_clip.h"
#include "model/stage3_viewport.h"
#include "model/stage4_raster.h"
#include "model/stage5_interpolate.h"
#include "model/stage7_output.h"
#include "uniforms.h"

namespace pl::study {

VaryingImage readVaryings(const Scene& scene, const RenderSettings& settings) {
    VaryingImage image;
    image.width = settings.width;
    image.height = settings.height;
    const size_t pixels = size_t(settings.width) * settings.height;
    image.covered.assign(pixels, 0);
    image.values.assign(pixels, VaryingValues{});
    std::vector<uint32_t> depth(pixels, kDepth24Max);

    FrameUniforms frame = makeFrameUniforms(scene, settings);
    Viewport viewport = makeViewport(settings);
    for (const Mesh& mesh : scene.meshes) {
        MeshUniforms meshUniforms = makeMeshUniforms(mesh);
        // Stage 1.
        std::vector<VertexOutput> vs(mesh.vertexCount());
        for (size_t i = 0; i < vs.size(); ++i) vs[i] = runVertexShader(vertexInputOf(mesh, i), frame, meshUniforms, settings);
        for (size_t t = 0; t < mesh.triangleCount(); ++t) {
            // Stage 2.
            std::array<ClippedVertex, 3> source;
            bool inRange = true;
            for (int k = 0; k < 3; ++k) {
                uint32_t index = mesh.indices[3 * t + k];
                if (index >= vs.size()) { inRange = false; break; }
                source[k] = sourceVertexOf(vs[index].gl_Position, vs[index].varyings, k);
            }
            if (!inRange) continue;
            ClippedPolygon polygon;
            ClipOutcome outcome = clipTriangle(source, settings, polygon);
            if (outcome == ClipOutcome::NonFinite || outcome == ClipOutcome::Outside) continue;
            // Stage 3.
            bool finite = true;
            for (int k = 0; k < polygon.count; ++k) finite = placeInWindow(polygon.v[k], viewport) && finite;
            if (!finite) continue;
            // Stages 4–5 and the depth test, for each triangle of the fan.
            for (int f = 0; f < polygon.count - 2; ++f) {
                std::array<int, 3> corner = outcome == ClipOutcome::Inside ? std::array<int, 3>{0, 1, 2}
                                                                            : fanTriangle(f, settings.provoking);
                std::array<ClippedVertex, 3> v{polygon.v[corner[0]], polygon.v[corner[1]], polygon.v[corner[2]]};
                TriangleSetup setup = setupTriangle({v[0].posWindow, v[1].posWindow, v[2].posWindow}, settings);
                rasterizeTriangle(setup, [&](int x, int y) {
                    InterpolatedFragment in = interpolateFragment(v, setup, x, y, settings);
                    uint32_t d = depth24FromWindowZ(in.zWindow);
                    size_t p = size_t(y) * settings.width + x;
                    if (settings.depthTest && !depthTestLess(d, depth[p])) return;
                    if (settings.depthTest) depth[p] = d;
                    image.covered[p] = 1;
                    image.values[p] = in.varyings;
                });
            }
        }
    }
    return image;
}

}  // namespace pl::study
