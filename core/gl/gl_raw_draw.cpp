#include "gl/gl_raw_draw.h"

#include <glad/gl.h>

#include <array>
#include <map>

#include "gl/gl_objects.h"
#include "gl/gl_program.h"

namespace pl {

namespace {

// A pass-through program: gl_Position as given, the colour through one varying.
std::vector<gl::StageSource> rawStages(Qualifier q) {
    const std::string defines = std::string("#version 450 core\n#define QUALIFIER ") + qualifierName(q) + "\n";
    const std::string vert = R"(layout(location = 0) in vec4 inPosClip;
layout(location = 1) in vec4 inColor;
QUALIFIER out vec4 color;
void main() {
    color = inColor;
    gl_Position = inPosClip;
}
)";
    const std::string frag = R"(QUALIFIER in vec4 color;
layout(location = 0) out vec4 fragColor;
void main() {
    fragColor = color;
}
)";
    return {{GL_VERTEX_SHADER, {{"<raw defines>", defines}, {"<raw vertex shader>", vert}}},
            {GL_FRAGMENT_SHADER, {{"<raw defines>", defines}, {"<raw fragment shader>", frag}}}};
}

}  // namespace

glm::vec4 windowToClip(double xw, double yw, int width, int height, float z) {
    // Inverse of §13.8 for viewport (0, 0, w, h): xw = (x + 1) · w/2.
    return glm::vec4(float(2.0 * xw / width - 1.0), float(2.0 * yw / height - 1.0), z, 1.0f);
}

struct GlRawDrawer::Impl {
    std::unique_ptr<GlContext> context;  // first: destroyed last
    std::array<std::unique_ptr<gl::Program>, 3> programs;  // by Qualifier
    std::map<std::string, std::unique_ptr<gl::Program>> customPrograms;  // by vertex + fragment source
    gl::Framebuffer framebuffer;
    explicit Impl(std::unique_ptr<GlContext> c) : context(std::move(c)) {}
    ~Impl() { context->makeCurrent(); }
};

GlRawDrawer::GlRawDrawer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlRawDrawer::~GlRawDrawer() = default;

Expected<std::unique_ptr<GlRawDrawer>> GlRawDrawer::createHeadless() {
    Expected<std::unique_ptr<GlContext>> context = GlContext::createHeadless();
    if (!context) return context.error();
    return std::unique_ptr<GlRawDrawer>(new GlRawDrawer(std::make_unique<Impl>(std::move(*context))));
}

std::string GlRawDrawer::rendererName() const { return impl_->context->renderer(); }

Expected<RawImage> GlRawDrawer::draw(const RawTriangles& triangles, const RawDrawOptions& options) {
    Impl& impl = *impl_;
    if (Status s = impl.context->makeCurrent(); !s) return *s.error;
    if (triangles.posClip.size() % 3 != 0)
        return Error{"raw draw", std::to_string(triangles.posClip.size()) + " positions is not whole triangles", ""};
    if (!triangles.color.empty() && triangles.color.size() != triangles.posClip.size())
        return Error{"raw draw", "give one colour per position, or none", ""};
    if (options.width < 1 || options.height < 1) return Error{"raw draw", "empty size", ""};

    const bool custom = !options.vertexShader.empty() || !options.fragmentShader.empty();
    auto& program = custom ? impl.customPrograms[options.vertexShader + "\n//--\n" + options.fragmentShader]
                           : impl.programs[size_t(triangles.colorQualifier)];
    if (!program) {
        const std::string version = "#version 450 core\n";
        Expected<GLuint> id = gl::buildProgram(
            custom ? std::vector<gl::StageSource>{{GL_VERTEX_SHADER, {{"<version>", version}, {"<test vertex shader>", options.vertexShader}}},
                                                  {GL_FRAGMENT_SHADER, {{"<version>", version}, {"<test fragment shader>", options.fragmentShader}}}}
                   : rawStages(triangles.colorQualifier),
            {});
        if (!id) return id.error();
        program = std::make_unique<gl::Program>(*id);
    }

    const GLenum format = options.target == RawTarget::Rgba8   ? GL_RGBA8
                          : options.target == RawTarget::Srgb8 ? GL_SRGB8_ALPHA8
                                                               : GL_RGBA32F;
    if (!impl.framebuffer.bind(options.width, options.height, format))
        return Error{"raw draw", "the off-screen framebuffer is incomplete", ""};

    // State: viewport and depth range (§13.8), facing and culling (§14.6.1),
    // provoking vertex (§13.6), and the stencil buffer counting fragments.
    glViewport(0, 0, options.width, options.height);
    glDepthRange(options.depthRangeNear, options.depthRangeFar);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_RASTERIZER_DISCARD);
    if (options.depthTest) {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LESS);
        glDepthMask(GL_TRUE);
    } else {
        glDisable(GL_DEPTH_TEST);
    }
    glFrontFace(options.frontFaceCcw ? GL_CCW : GL_CW);
    if (options.cull == CullMode::None) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(options.cull == CullMode::Back ? GL_BACK : GL_FRONT);
    }
    glProvokingVertex(options.provoking == ProvokingVertex::Last ? GL_LAST_VERTEX_CONVENTION
                                                                 : GL_FIRST_VERTEX_CONVENTION);
    if (options.additiveBlend || options.alphaBlend) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        if (options.additiveBlend) glBlendFunc(GL_ONE, GL_ONE);
        else glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glStencilMask(0xFF);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glClearColor(options.clearColor.r, options.clearColor.g, options.clearColor.b, options.clearColor.a);
    glClearDepth(1.0);
    glClearStencil(0);
    // The clear is linear too: with the encoding off, glClear stores the bytes as given.
    glDisable(GL_FRAMEBUFFER_SRGB);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    if (options.target == RawTarget::Srgb8) glEnable(GL_FRAMEBUFFER_SRGB);

    gl::VertexArray vao;
    gl::Buffer positions, colors;
    glBindVertexArray(vao.id);
    glBindBuffer(GL_ARRAY_BUFFER, positions.id);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(triangles.posClip.size() * sizeof(glm::vec4)),
                 triangles.posClip.data(), GL_STREAM_DRAW);
    glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
    glEnableVertexAttribArray(0);
    if (triangles.color.empty()) {
        glDisableVertexAttribArray(1);
        glVertexAttrib4f(1, 1.0f, 1.0f, 1.0f, 1.0f);
    } else {
        glBindBuffer(GL_ARRAY_BUFFER, colors.id);
        glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(triangles.color.size() * sizeof(glm::vec4)),
                     triangles.color.data(), GL_STREAM_DRAW);
        glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
        glEnableVertexAttribArray(1);
    }
    glUseProgram(program->id());
    glDrawArrays(GL_TRIANGLES, 0, GLsizei(triangles.posClip.size()));

    RawImage image;
    image.width = options.width;
    image.height = options.height;
    image.target = options.target;
    const size_t pixels = size_t(options.width) * options.height;
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    // A float target is read as GL_FLOAT (STACK.md: as bytes it is 30× slower).
    glDisable(GL_FRAMEBUFFER_SRGB);
    if (options.target != RawTarget::Rgba32F) {
        image.rgba8.resize(pixels * 4);
        glReadPixels(0, 0, options.width, options.height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba8.data());
    } else {
        image.rgba32f.resize(pixels * 4);
        glReadPixels(0, 0, options.width, options.height, GL_RGBA, GL_FLOAT, image.rgba32f.data());
    }
    image.fragments.resize(pixels);
    glReadPixels(0, 0, options.width, options.height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, image.fragments.data());
    image.depth24.resize(pixels);
    glReadPixels(0, 0, options.width, options.height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, image.depth24.data());
    for (uint32_t& d : image.depth24) d >>= 8;  // (d << 8) | (d >> 16) → d

    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_BLEND);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return image;
}

}  // namespace pl
