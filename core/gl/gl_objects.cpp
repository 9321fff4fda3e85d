#include "gl/gl_objects.h"

namespace pl::gl {

Framebuffer::~Framebuffer() { release(); }

void Framebuffer::release() {
    if (fbo_) glDeleteFramebuffers(1, &fbo_);
    if (color_) glDeleteRenderbuffers(1, &color_);
    if (depthStencil_) glDeleteRenderbuffers(1, &depthStencil_);
    fbo_ = color_ = depthStencil_ = 0;
}

bool Framebuffer::bind(int width, int height, GLenum colorFormat) {
    if (fbo_ == 0 || width != width_ || height != height_ || colorFormat != colorFormat_) {
        release();
        glGenRenderbuffers(1, &color_);
        glBindRenderbuffer(GL_RENDERBUFFER, color_);
        glRenderbufferStorage(GL_RENDERBUFFER, colorFormat, width, height);
        glGenRenderbuffers(1, &depthStencil_);
        glBindRenderbuffer(GL_RENDERBUFFER, depthStencil_);
        glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, width, height);
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glGenFramebuffers(1, &fbo_);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depthStencil_);
        width_ = width;
        height_ = height;
        colorFormat_ = colorFormat;
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    return glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
}

}  // namespace pl::gl
