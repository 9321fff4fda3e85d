// The model's interpolated varyings at every pixel — what renderModel's trace
// no longer keeps frame-wide (FragmentSummary has no varyings). Runs the model
// stages 1–5 and the depth test in the order model_engine.cpp gives them, one
// thread, no shading; tests/study_readout_test.cpp holds it to renderModel's
// picked-pixel records and coverage.
#pragma once
#include <cstdint>
#include <vector>

#include "render_settings.h"
#include "scene/scene.h"
#include "trace/trace.h"

namespace pl::study {

struct VaryingImage {
    int width = 0, height = 0;
    std::vector<uint8_t> covered;        // 1 where a fragment passed the depth test
    std::vector<VaryingValues> values;   // that fragment's interpolated varyings
    const VaryingValues& at(int x, int y) const { return values[size_t(y) * width + x]; }
    bool coveredAt(int x, int y) const { return covered[size_t(y) * width + x] != 0; }
};

VaryingImage readVaryings(const Scene& scene, const RenderSettings& settings);

}  // namespace pl::study
