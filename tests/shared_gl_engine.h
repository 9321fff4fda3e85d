// One headless GL engine per test program, made on first use and destroyed in a
// test environment's TearDown: tearing an OSMesa context down during static
// destruction crashes inside Mesa. Tests skip (GTEST_SKIP) when it is null.
#pragma once
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "compare/frame_compare.h"
#include "data_paths.h"
#include "gl/gl_engine.h"
#include "model/model_engine.h"

namespace pl::testing_support {

inline std::unique_ptr<GlEngine>& sharedGlSlot() {
    static std::unique_ptr<GlEngine> gl;
    return gl;
}

inline GlEngine* sharedGl() {
    static bool tried = false;
    if (!tried) {
        tried = true;
        auto made = GlEngine::createHeadless(shaderDir());
        if (made) sharedGlSlot() = std::move(*made);
        else std::fprintf(stderr, "no GL: %s\n", made.error().message().c_str());
    }
    return sharedGlSlot().get();
}

class ReleaseSharedGl : public ::testing::Environment {
public:
    void TearDown() override { sharedGlSlot().reset(); }
};
inline const auto* const kReleaseSharedGl = ::testing::AddGlobalTestEnvironment(new ReleaseSharedGl);

// The core issue's bounds, model against GL over a whole frame: zero coverage
// mismatches; colour |Δ| ≤ 1/255 on ≥ 99.9% of covered pixels, ≤ 2/255 on all.
// Prints one line of figures under `name`.
inline void expectFramesAgree(const std::string& name, const Scene& scene, const RenderSettings& settings,
                              GlEngine& gl) {
    auto model = renderModel(scene, settings, TraceRequest::off());
    ASSERT_TRUE(model.ok()) << model.error().message();
    auto glr = gl.render(scene, settings, TraceRequest::off());
    ASSERT_TRUE(glr.ok()) << glr.error().message();
    FrameComparison c = compareFrames(model->frame, glr->frame);
    double share1 = c.coveredBoth ? double(c.within(1)) / double(c.coveredBoth) : 0.0;
    std::printf("%s: covered %llu, max |delta| %d/255, share within 1/255 %.6f\n", name.c_str(),
                (unsigned long long)c.coveredBoth, c.maxDelta, share1);
    ASSERT_GT(c.coveredBoth, 1000u) << "the scene should cover a good part of the frame";
    EXPECT_EQ(c.coveredOnlyA, 0u) << "pixels only the model covered";
    EXPECT_EQ(c.coveredOnlyB, 0u) << "pixels only GL covered";
    EXPECT_GE(double(c.within(1)), 0.999 * double(c.coveredBoth)) << describeComparison(c, "model", "gl");
    EXPECT_LE(c.maxDelta, 2) << describeComparison(c, "model", "gl");
}

}  // namespace pl::testing_support
