// The window's GL engine context (issue 13): GL 4.5 core on an X connection of
// its own (app/gui/backend/glx_engine_context.h), so its llvmpipe rasterizer is
// not the UI's. Run under Xvfb by ctest (xvfb-run); skipped without a display.
// The engine drawn there makes the frame the headless (OSMesa) engine makes:
// the same llvmpipe, the same shaders, hence the same pixels and depths.
#include <gtest/gtest.h>

#include <cstdlib>

#include "data_paths.h"
#include "gl/gl_engine.h"
#include "gui/backend/glx_engine_context.h"
#include "lesson/lesson.h"

namespace pl::gui {
namespace {

TEST(GuiGlxEngine, DrawsWhatTheHeadlessEngineDraws) {
    if (!std::getenv("DISPLAY")) GTEST_SKIP() << "no X display (ctest runs this under xvfb-run)";
    auto lesson = loadLesson("05-point-lights", lessonDir());
    ASSERT_TRUE(lesson.ok()) << lesson.error().message();
    const auto [px, py] = lesson->pick.value_or(std::pair{320, 240});
    const TraceRequest probe = TraceRequest::pixel(px, lesson->settings.height - 1 - py);

    std::string why;
    std::unique_ptr<GlxEngineContext> context = GlxEngineContext::create(why);
    ASSERT_TRUE(context) << why;
    std::optional<RenderResult> onOwnConnection;
    {
        auto engine = GlEngine::createInCurrentContext(GlxEngineContext::loader(), shaderDir());
        ASSERT_TRUE(engine.ok()) << engine.error().message();
        EXPECT_NE((*engine)->rendererName().find("llvmpipe"), std::string::npos) << (*engine)->rendererName();
        auto r = (*engine)->render(lesson->scene, lesson->settings, probe);
        ASSERT_TRUE(r.ok()) << r.error().message();
        onOwnConnection = std::move(*r);
    }
    context.reset();  // after its engine, on this thread

    auto headless = GlEngine::createHeadless(shaderDir());
    ASSERT_TRUE(headless.ok()) << headless.error().message();
    auto expected = (*headless)->render(lesson->scene, lesson->settings, probe);
    ASSERT_TRUE(expected.ok()) << expected.error().message();
    ASSERT_EQ(onOwnConnection->frame.width, expected->frame.width);
    EXPECT_TRUE(onOwnConnection->frame.rgba8 == expected->frame.rgba8);
    EXPECT_TRUE(onOwnConnection->frame.depth24 == expected->frame.depth24);
    EXPECT_EQ(onOwnConnection->trace.fragments.size(), expected->trace.fragments.size());
    EXPECT_FALSE(expected->trace.fragments.empty()) << "the lesson's pick should be on the sphere";
}

}  // namespace
}  // namespace pl::gui
