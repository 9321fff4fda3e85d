// Internal to core/gl: the GL objects the engine and the raw-draw helper own,
// each deleted with its owner.
#pragma once
#include <glad/gl.h>

namespace pl::gl {

// An off-screen framebuffer: one colour attachment and a 24-bit depth buffer
// with 8 stencil bits (GL_DEPTH24_STENCIL8: the depth bits are those of
// GL_DEPTH_COMPONENT24; the stencil bits count the fragments that passed).
class Framebuffer {
public:
    Framebuffer() = default;
    ~Framebuffer();
    Framebuffer(const Framebuffer&) = delete;
    Framebuffer& operator=(const Framebuffer&) = delete;

    // Binds it for drawing and reading; reallocates when size or format changed.
    // colorFormat: GL_RGBA8 or GL_RGBA32F.
    bool bind(int width, int height, GLenum colorFormat);

private:
    void release();
    GLuint fbo_ = 0, color_ = 0, depthStencil_ = 0;
    int width_ = 0, height_ = 0;
    GLenum colorFormat_ = 0;
};

// A buffer object name, deleted on destruction.
struct Buffer {
    GLuint id = 0;
    Buffer() { glGenBuffers(1, &id); }
    ~Buffer() { glDeleteBuffers(1, &id); }
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
};

struct VertexArray {
    GLuint id = 0;
    VertexArray() { glGenVertexArrays(1, &id); }
    ~VertexArray() { glDeleteVertexArrays(1, &id); }
    VertexArray(const VertexArray&) = delete;
    VertexArray& operator=(const VertexArray&) = delete;
};

}  // namespace pl::gl
