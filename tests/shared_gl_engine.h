// One headless GL engine per test program, made on first use and destroyed in a
// test environment's TearDown: tearing an OSMesa context down during static
// destruction crashes inside Mesa. Tests skip (GTEST_SKIP) when it is null.
#pragma once
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "data_paths.h"
#include "gl/gl_engine.h"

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

}  // namespace pl::testing_support
