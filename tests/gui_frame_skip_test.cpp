// The window draws only frames that differ from the one on screen (issue 13:
// an idle window redrew the same picture every 250 ms, ~11 ms of llvmpipe each,
// and a click's frame re-uploaded the three unchanged view images). Logic only,
// never a timing: the draw-data digest against ImGui's own draw data, the
// skipper's choices, a texture that is given the same bytes is not uploaded,
// and an idle app frame (lesson 05 open, nothing happening) draws exactly what
// the last one drew and uploads nothing.
#include <gtest/gtest.h>

#include <imgui.h>

#include "data_paths.h"
#include "gui/backend/gui_gl.h"
#include "gui/frame_skip.h"
#include "gui/headless_ui.h"
#include "gui_lesson_ui.h"
#include "lesson/lesson.h"

namespace pl::gui {
namespace {

// One ImGui frame (no GL: only the draw data is read) with `text` in a window.
uint64_t digestOfFrame(const char* text, uint64_t uploads, DrawStats* stats = nullptr) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(10, 10));
    ImGui::SetNextWindowSize(ImVec2(200, 100));
    ImGui::Begin("w");
    ImGui::TextUnformatted(text);
    ImGui::End();
    ImGui::Render();
    if (stats) *stats = drawStatsOf(*ImGui::GetDrawData());
    return drawDigest(*ImGui::GetDrawData(), uploads);
}

TEST(GuiFrameSkip, DigestFollowsWhatIsDrawn) {
    ImGuiContext* context = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(320, 240);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // the atlas ImGui needs to lay out text
    io.Fonts->SetTexID(ImTextureID(intptr_t(1)));
    for (int i = 0; i < 3; ++i) digestOfFrame("abc", 0);  // the window's first frames size it
    DrawStats stats;
    const uint64_t a = digestOfFrame("abc", 0, &stats);
    EXPECT_EQ(digestOfFrame("abc", 0), a) << "the same frame drawn twice digests differently";
    EXPECT_NE(digestOfFrame("abd", 0), a) << "one glyph changed and the digest did not";
    EXPECT_NE(digestOfFrame("abc", 1), a) << "a texture upload since the last frame must change the digest";
    io.DisplaySize = ImVec2(321, 240);
    EXPECT_NE(digestOfFrame("abc", 0), a) << "another display size draws other pixels";
    // One window: its background, border and three glyphs in one list, all from the font atlas.
    EXPECT_EQ(stats.lists, 1);
    EXPECT_GE(stats.commands, 1);
    EXPECT_EQ(stats.textureChanges, 1);
    // The 200x100 background is blended at least once.
    EXPECT_GE(stats.pixelsCovered, 200.0 * 100.0);
    ImGui::DestroyContext(context);
}

TEST(GuiFrameSkip, SkipperDrawsOnlyWhatDiffersFromTheScreen) {
    FrameSkipper s;
    EXPECT_TRUE(s.shouldDraw(1)) << "the first frame is always drawn";
    EXPECT_FALSE(s.shouldDraw(1));
    EXPECT_TRUE(s.shouldDraw(2));
    s.forceNext();  // e.g. the window was uncovered
    EXPECT_TRUE(s.shouldDraw(2));
    EXPECT_FALSE(s.shouldDraw(2));
    // A press and its release together: the press's frame is not drawn, the next one is.
    EXPECT_FALSE(s.shouldDraw(3, true));
    EXPECT_TRUE(s.shouldDraw(4, true)) << "two frames in a row were not drawn";
    EXPECT_FALSE(s.shouldDraw(4));
    // A superseded frame does not become the one on screen: 2 is not shown.
    EXPECT_FALSE(s.shouldDraw(2, true));
    EXPECT_TRUE(s.shouldDraw(2));
}

TEST(GuiFrameSkip, SameBytesAreNotUploadedAgain) {
    auto ui = openLesson("01-vertex-shader");  // for its current GL context
    ASSERT_TRUE(ui);
    GuiTexture t;
    std::vector<uint8_t> image(2 * 2 * 4, 100);
    const uint64_t start = GuiTexture::uploadCount();
    t.upload(2, 2, image);
    EXPECT_EQ(GuiTexture::uploadCount(), start + 1);
    t.upload(2, 2, image);
    EXPECT_EQ(GuiTexture::uploadCount(), start + 1) << "the same bytes were uploaded again";
    image[5] = 101;
    t.upload(2, 2, image);
    EXPECT_EQ(GuiTexture::uploadCount(), start + 2) << "one changed byte was not uploaded";
    std::vector<uint8_t> wide(4 * 1 * 4, 101);
    t.upload(4, 1, wide);
    EXPECT_EQ(GuiTexture::uploadCount(), start + 3) << "another size was not uploaded";
    EXPECT_EQ(t.width(), 4);
    t.release();
    t.upload(4, 1, wide);  // a released texture holds nothing: uploaded again
    EXPECT_EQ(GuiTexture::uploadCount(), start + 4);
    t.release();
}

// Lesson 05 open on its stepper, nothing happening: the next frames are the one
// on screen (the window then draws none of them) and upload no texture. The menu
// bar's timings used to change every frame, and with them every frame's digest.
TEST(GuiFrameSkip, IdleFramesDrawTheSameAndUploadNothing) {
    auto ui = openLesson("05-point-lights");
    ASSERT_TRUE(ui);
    settle(*ui);
    ASSERT_FALSE(ui->session().busy());
    ui->frame();
    const uint64_t uploads = GuiTexture::uploadCount();
    const uint64_t shown = drawDigest(*ImGui::GetDrawData(), uploads);
    FrameSkipper skipper;
    ASSERT_TRUE(skipper.shouldDraw(shown));
    for (int i = 0; i < 5; ++i) {
        ui->frame();
        EXPECT_EQ(GuiTexture::uploadCount(), uploads) << "idle frame " << i << " uploaded a texture";
        EXPECT_FALSE(skipper.shouldDraw(drawDigest(*ImGui::GetDrawData(), GuiTexture::uploadCount())))
            << "idle frame " << i << " differs from the one on screen";
    }
    // A new pick changes the inspector: that frame is drawn.
    const ImVec2 onGlImage(150, 200);  // the side-by-side view's left image at 1280x720, scale 1
    ui->frame([&](ImGuiIO& io) { io.MousePos = onGlImage; });
    ui->frame([&](ImGuiIO& io) {
        io.MousePos = onGlImage;
        io.MouseDown[0] = true;
    });
    EXPECT_TRUE(skipper.shouldDraw(drawDigest(*ImGui::GetDrawData(), GuiTexture::uploadCount())))
        << "the click's frame was taken for the one on screen";
}

// A new pick's follow-up (GL's probe and the what-ifs) waits while a frame is
// built and drawn (GuiApp holds it until framePresented): it is not in that
// frame, and rendered beside the frame's drawing it took llvmpipe's cores.
TEST(GuiFrameSkip, FollowUpsWaitUntilTheFrameIsPresented) {
    auto ui = openLesson("05-point-lights");
    ASSERT_TRUE(ui);
    settle(*ui);
    Session& session = ui->session();
    session.setSynchronous(false);
    Selection sel = ui->app().selection();
    ASSERT_TRUE(sel.pick);
    sel.pick = Pick{sel.pick->x + 7, sel.pick->y + 3};
    // Held from here: the new pick's job goes all the same, its follow-up must not.
    session.setHoldFollowUps(true);
    ASSERT_TRUE(updateAndTakeJob(session, sel)) << "the model's pixel job did not go or was not taken";
    EXPECT_EQ(session.renderedPick(), sel.pick);
    EXPECT_FALSE(session.glMatchesPick());
    session.update(sel);  // the follow-up owed, the frame held: nothing goes
    EXPECT_FALSE(session.busy()) << "a follow-up went while the frame was held";
    session.setHoldFollowUps(false);
    EXPECT_TRUE(updateAndTakeJob(session, sel)) << "the follow-up did not go once the frame was presented";
    EXPECT_TRUE(session.glMatchesPick()) << "GL's probe is not of the new pick";
}

}  // namespace
}  // namespace pl::gui
