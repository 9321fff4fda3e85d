#include "gui/backend/gui_gl.h"

#include <glad/gl.h>

#include <cstring>

namespace pl::gui {

uint64_t GuiTexture::uploads_ = 0;

GuiTexture::~GuiTexture() {
    // Textures are released explicitly while the context is current (release()).
}

void GuiTexture::upload(int width, int height, const uint8_t* rgba8, size_t size) {
    if (width <= 0 || height <= 0 || size < size_t(width) * height * 4) return;
    const size_t bytes = size_t(width) * height * 4;
    if (texture_ != 0 && width == width_ && height == height_ && std::memcmp(uploaded_.data(), rgba8, bytes) == 0) return;
    uploaded_.assign(rgba8, rgba8 + bytes);
    ++uploads_;
    if (texture_ == 0) glGenTextures(1, &texture_);
    glBindTexture(GL_TEXTURE_2D, texture_);
    // Nearest: a zoomed frame shows its pixels as squares, as a pipeline teacher wants.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
    if (width == width_ && height == height_) {
        glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba8);
    } else {
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, rgba8);
        width_ = width;
        height_ = height;
    }
    glBindTexture(GL_TEXTURE_2D, 0);
}

void GuiTexture::release() {
    if (texture_) glDeleteTextures(1, &texture_);
    texture_ = 0;
    width_ = height_ = 0;
    uploaded_.clear();
}

bool loadGl(void* (*load)(const char*)) { return gladLoadGL(reinterpret_cast<GLADloadfunc>(load)) != 0; }

std::vector<uint8_t> readDefaultFramebuffer(int width, int height) {
    std::vector<uint8_t> pixels(size_t(width) * height * 4);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glFinish();
    glPixelStorei(GL_PACK_ALIGNMENT, 4);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
    return pixels;
}

void clearDefaultFramebuffer(int width, int height, float r, float g, float b) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(r, g, b, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
}

}  // namespace pl::gui

namespace pl::gui {
void finishGl() { glFinish(); }
}  // namespace pl::gui
