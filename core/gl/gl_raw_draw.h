// Raw triangles through the real GL rasterizer — for tests that hold a
// reference (a fill-rule rasterizer, the model engine's stages) to what
// llvmpipe does with exactly the same clip-space input.
//
// No scene, camera or shading: each vertex is a gl_Position given as is and a
// colour passed through one varying with the chosen qualifier. The drawing
// state is minimal and stated (viewport (0,0,w,h), no depth test, no culling
// unless asked, stencil counting fragments). Typical use:
//
//     auto drawer = GlRawDrawer::createHeadless();   // GTEST_SKIP() if !drawer
//     RawTriangles tris;
//     tris.posClip = {{-1,-1,0,1}, {1,-1,0,1}, {0,1,0,1}};
//     RawDrawOptions options;  options.width = options.height = 16;
//     Expected<RawImage> image = (*drawer)->draw(tris, options);
//     image->fragmentCount(x, y)   // fragments that hit pixel (x, y), y up
//
// To place a vertex at window position (xw, yw) in a w×h viewport give
// clip (2·xw/w − 1, 2·yw/h − 1, z, 1) — exact in float for power-of-two sizes
// and positions on the 1/256 grid; windowToClip() does this.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gl/gl_context.h"
#include "render_settings.h"
#include "util/error.h"

namespace pl {

struct RawTriangles {
    std::vector<glm::vec4> posClip;  // three per triangle, drawn as GL_TRIANGLES in order
    std::vector<glm::vec4> color;    // one per vertex, or empty for white
    Qualifier colorQualifier = Qualifier::Smooth;
};

enum class RawTarget : uint8_t {
    Rgba8,    // GL_RGBA8: colour after unorm conversion (§2.3.5.2)
    Rgba32F,  // GL_RGBA32F: the interpolated colour as the shader wrote it
    Srgb8,    // GL_SRGB8_ALPHA8 with GL_FRAMEBUFFER_SRGB: rgb sRGB-encoded (§17.3.7), read as bytes
};

struct RawDrawOptions {
    int width = 64;
    int height = 64;
    RawTarget target = RawTarget::Rgba32F;
    glm::vec4 clearColor{0.0f};
    // glBlendFunc(GL_ONE, GL_ONE): overlapping fragments add up (CTS-style
    // overlap checks). Off: the last fragment wins.
    bool additiveBlend = false;
    // glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA): src over what is there.
    bool alphaBlend = false;
    CullMode cull = CullMode::None;
    ProvokingVertex provoking = ProvokingVertex::Last;
    bool depthTest = false;  // GL_LESS against a buffer cleared to 1.0
    float depthRangeNear = 0.0f;
    float depthRangeFar = 1.0f;
    bool frontFaceCcw = true;  // glFrontFace(GL_CCW), else GL_CW
    // A program of the test's own instead of the pass-through one: GLSL after
    // "#version 450 core", attributes at location 0 (the clip position) and 1
    // (the colour), colour output at location 0. Empty: the pass-through program.
    std::string vertexShader, fragmentShader;
};

// Row 0 is the bottom row (GL window coordinates, y up).
struct RawImage {
    int width = 0, height = 0;
    RawTarget target = RawTarget::Rgba32F;
    std::vector<float> rgba32f;   // Rgba32F target: width·height·4
    std::vector<uint8_t> rgba8;   // Rgba8 and Srgb8 targets: width·height·4
    // Fragments that reached each pixel (and passed the depth test, if on),
    // counted by the stencil buffer: exact up to its saturation at 255.
    std::vector<uint8_t> fragments;
    std::vector<uint32_t> depth24;  // the 24-bit depth buffer (cleared to 2^24 − 1)

    uint8_t fragmentCount(int x, int y) const { return fragments[size_t(y) * width + x]; }
    const float* texel32f(int x, int y) const { return &rgba32f[(size_t(y) * width + x) * 4]; }
    const uint8_t* texel8(int x, int y) const { return &rgba8[(size_t(y) * width + x) * 4]; }
};

// (xw, yw) in window coordinates of a w×h viewport → clip (x, y, z, 1).
glm::vec4 windowToClip(double xw, double yw, int width, int height, float z = 0.0f);

class GlRawDrawer {
public:
    // Its own OSMesa context (llvmpipe); an Error where none can be made.
    static Expected<std::unique_ptr<GlRawDrawer>> createHeadless();
    ~GlRawDrawer();
    Expected<RawImage> draw(const RawTriangles& triangles, const RawDrawOptions& options);
    std::string rendererName() const;

    struct Impl;
private:
    explicit GlRawDrawer(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace pl
