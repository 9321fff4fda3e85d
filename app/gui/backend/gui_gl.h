// The front end's few GL calls besides the ImGui OpenGL3 backend: images the
// panels show as ImGui textures, and finishing a frame before it is read.
// Panels see only an ImTextureID. (STYLE.md: no gl* in UI code.)
#pragma once
#include <cstdint>
#include <vector>

#include <imgui.h>

namespace pl::gui {

// An RGBA8 image as a GL texture, row 0 at the bottom (Frame order): draw it
// with uv (0,1)–(1,0) so the top row shows at the top.
class GuiTexture {
public:
    GuiTexture() = default;
    ~GuiTexture();
    GuiTexture(const GuiTexture&) = delete;
    GuiTexture& operator=(const GuiTexture&) = delete;

    // rgba8 holds `size` bytes; fewer than width · height · 4 and nothing is uploaded.
    // The same size and bytes as the last upload: nothing is uploaded either (a
    // new pick's result carries the views' frames unchanged, and uploading the
    // three of them took ~6 ms of the click's frame; the bytes are compared, not hashed).
    void upload(int width, int height, const uint8_t* rgba8, size_t size);
    // Any vector of bytes: std::vector or a Frame's PixelBuffer (trace.h).
    template <class Allocator>
    void upload(int width, int height, const std::vector<uint8_t, Allocator>& rgba8) {
        upload(width, height, rgba8.data(), rgba8.size());
    }
    // Delete the GL texture (the context must be current).
    void release();
    ImTextureID id() const { return (ImTextureID)(intptr_t)texture_; }
    bool valid() const { return texture_ != 0 && width_ > 0; }
    int width() const { return width_; }
    int height() const { return height_; }
    // Uploads made by every GuiTexture so far (the window's frame digest takes it:
    // a frame whose draw data and textures are unchanged need not be drawn again).
    static uint64_t uploadCount() { return uploads_; }

private:
    static uint64_t uploads_;
    std::vector<uint8_t> uploaded_;  // what the texture holds
    unsigned texture_ = 0;
    int width_ = 0, height_ = 0;
};

// Load glad's table for the current context through `load` (e.g. glfwGetProcAddress).
bool loadGl(void* (*load)(const char*));
// glFinish + read the default framebuffer's pixels (RGBA8, row 0 at the bottom).
std::vector<uint8_t> readDefaultFramebuffer(int width, int height);
void clearDefaultFramebuffer(int width, int height, float r, float g, float b);
// glFinish: the latency log's split of a frame into llvmpipe's drawing and the swap.
void finishGl();

}  // namespace pl::gui
