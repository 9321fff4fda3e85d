// What one UI frame asks llvmpipe to draw, and whether it is the frame already
// on screen (issue 13: a UI frame costs ~11 ms of llvmpipe drawing ImGui; an
// idle window woke every 250 ms and drew the same picture again).
//
// The digest covers everything ImGui's OpenGL3 backend reads from the draw data
// (display size and scale, every list's vertices and indices, every command's
// clip rectangle, texture, offsets and count) plus the texture uploads made since
// the last frame (GuiTexture::uploadCount): equal digests mean the same GL calls
// with the same texture contents, so the same pixels — the frame need not be
// drawn or presented again. No GL here: the window loop decides (gui_window.cpp).
#pragma once
#include <cstdint>

#include <imgui.h>

namespace pl::gui {

// Counts for the latency log: what a frame costs the rasterizer.
struct DrawStats {
    int lists = 0;           // ImDrawLists (one per window, plus popups/menus)
    int commands = 0;        // glDrawElements calls
    int vertices = 0, indices = 0;
    int textureChanges = 0;  // commands whose texture differs from the previous one's
    int clipChanges = 0;     // commands whose clip rectangle differs (a glScissor each)
    double pixelsCovered = 0;  // sum of the triangles' screen areas (pixels blended, overdraw counted)
};
DrawStats drawStatsOf(const ImDrawData& data);

// 64-bit digest of what `data` draws, mixed with `textureUploads` (the upload
// counter after this frame's uploads).
uint64_t drawDigest(const ImDrawData& data, uint64_t textureUploads);

// The window loop's choice: draw a frame only when its digest differs from the
// one on screen, or when the screen's copy may be lost (forceNext: an expose,
// a resize) — and not when the next frame comes at once anyway (a press and its
// release seen together: ImGui 1.86 fires a button in the release's frame, so
// the press's frame would only put its ~11 ms of drawing before the click's
// picture). Never two such frames in a row: something is always drawn.
class FrameSkipper {
public:
    // True: draw and present this frame (its digest becomes the one on screen).
    bool shouldDraw(uint64_t digest, bool nextFrameAtOnce = false) {
        if (nextFrameAtOnce && !lastSuperseded_) {
            lastSuperseded_ = true;
            return false;
        }
        lastSuperseded_ = false;
        if (!force_ && haveShown_ && digest == shown_) return false;
        shown_ = digest;
        haveShown_ = true;
        force_ = false;
        return true;
    }
    void forceNext() { force_ = true; }

private:
    uint64_t shown_ = 0;
    bool haveShown_ = false, force_ = false, lastSuperseded_ = false;
};

}  // namespace pl::gui
