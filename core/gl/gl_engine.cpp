// GlEngine::render: one frame of the lit shaders on GL, in this order —
//   1. draw every mesh into the off-screen framebuffer and read colour, depth,
//      stencil back; when a pixel is traced, draw them again with the fragment
//      probe compiled in, writing nothing but the probe's buffers: the frame's
//      fragment count (1b), the pixel's quad (1c), the fragments of each
//      triangle seen at the pixel (1d);
//   2. when tracing, a transform-feedback pass over every vertex (rasterizer
//      discarded) for the vertex records;
//   3. when probing, turn the probe buffer into fragment records (gl_probe.cpp).
#include "gl/gl_engine.h"

#include <glad/gl.h>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>

#include "gl/gl_meshes.h"
#include "gl/gl_objects.h"
#include "gl/gl_probe.h"
#include "gl/gl_program.h"
#include "gl/gl_textures.h"
#include "gl/gl_user_program.h"
#include "model/stage3_viewport.h"
#include "uniforms.h"

namespace pl {

using gl::Buffer;
using gl::MeshArrays;
using gl::uploadMesh;
using gl::Program;
using gl::VertexArray;

struct GlEngine::Impl {
    // Declared first so it is destroyed last: the GL objects below are deleted
    // in their destructors, with this context current.
    std::unique_ptr<GlContext> context;
    gl::LitProgramCache programs;
    gl::Framebuffer framebuffer;
    gl::TextureCache textures;
    gl::MeshCache meshes;  // the scene's vertex arrays, kept while its geometry is unchanged
    std::unique_ptr<gl::ProbeBuffers> probe;
    std::unique_ptr<Program> userProgram;  // useShaderPair's, drawn instead of the lit program
    std::vector<UserUniformValue> userUniforms;  // setUserUniforms'
    bool probeWholeFrame = false;  // setProbeWholeFrame's (tests)

    Impl(std::unique_ptr<GlContext> c, const std::string& shaderDir)
        : context(std::move(c)), programs(shaderDir) {}
    ~Impl() { context->makeCurrent(); }
};

namespace {

// Bad input is an Error, not undefined behaviour in the driver.
Status validateScene(const Scene& scene, const RenderSettings& settings) {
    const std::string where = scene.source.empty() ? scene.id : scene.source;
    if (settings.width < 1 || settings.height < 1)
        return Error{"render settings", "size " + std::to_string(settings.width) + "×" +
                                            std::to_string(settings.height) + " is empty",
                     "give a width and height of at least 1"};
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (settings.width > maxSize || settings.height > maxSize)
        return Error{"render settings", "size exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(maxSize), ""};
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        const Mesh& mesh = scene.meshes[m];
        const std::string name = where + ": mesh " + std::to_string(m) + " (" + mesh.name + ")";
        const size_t n = mesh.vertexCount();
        auto sized = [&](size_t count, const char* field) -> Status {
            if (count != 0 && count != n)
                return Error{name, std::string(field) + " has " + std::to_string(count) + " entries for " +
                                       std::to_string(n) + " vertices", "give one per vertex, or none"};
            return Status::success();
        };
        for (Status s : {sized(mesh.normalObject.size(), "normalObject"), sized(mesh.color.size(), "color"),
                         sized(mesh.uv.size(), "uv")})
            if (!s) return s;
        if (mesh.indices.size() % 3 != 0)
            return Error{name, "index count " + std::to_string(mesh.indices.size()) + " is not a multiple of 3",
                         "indices list whole triangles"};
        for (uint32_t i : mesh.indices)
            if (i >= n)
                return Error{name, "index " + std::to_string(i) + " is out of range (" + std::to_string(n) +
                                       " vertices)", ""};
    }
    return Status::success();
}

void setFrameUniforms(Program& p, const FrameUniforms& u) {
    glUniformMatrix4fv(p.uniform("viewFromWorld"), 1, GL_FALSE, glm::value_ptr(u.viewFromWorld));
    glUniformMatrix4fv(p.uniform("clipFromView"), 1, GL_FALSE, glm::value_ptr(u.clipFromView));
    glUniform3fv(p.uniform("eyeWorld"), 1, glm::value_ptr(u.eyeWorld));
    glUniform3fv(p.uniform("ambient"), 1, glm::value_ptr(u.ambient));
    glUniform1i(p.uniform("lightCount"), u.lightCount);
    if (u.lightCount > 0) {
        glUniform3fv(p.uniform("lightPositionWorld"), u.lightCount, glm::value_ptr(u.lightPositionWorld[0]));
        glUniform3fv(p.uniform("lightPhi"), u.lightCount, glm::value_ptr(u.lightPhi[0]));
        glUniform1iv(p.uniform("lightType"), u.lightCount, u.lightType.data());
        glUniform3fv(p.uniform("lightDirectionWorld"), u.lightCount, glm::value_ptr(u.lightDirectionWorld[0]));
        glUniform1fv(p.uniform("lightRange"), u.lightCount, u.lightRange.data());
        glUniform1fv(p.uniform("lightSpotScale"), u.lightCount, u.lightSpotScale.data());
        glUniform1fv(p.uniform("lightSpotOffset"), u.lightCount, u.lightSpotOffset.data());
    }
    glUniform1f(p.uniform("exposure"), u.exposure);
    // The BRDF_* constants of shading.glsl are the Brdf enum's values.
    glUniform1i(p.uniform("brdf"), int(u.brdf));
}

void setMeshUniforms(Program& p, const MeshUniforms& u) {
    glUniformMatrix4fv(p.uniform("worldFromObject"), 1, GL_FALSE, glm::value_ptr(u.worldFromObject));
    glUniformMatrix3fv(p.uniform("normalWorldFromObject"), 1, GL_FALSE, glm::value_ptr(u.normalWorldFromObject));
    glUniform3fv(p.uniform("Cd"), 1, glm::value_ptr(u.material.Cd));
    glUniform3fv(p.uniform("Cs"), 1, glm::value_ptr(u.material.Cs));
    glUniform1f(p.uniform("rho"), u.material.rho);
    glUniform1f(p.uniform("alpha"), u.material.alpha);
    glUniform1f(p.uniform("checkerCount"), u.material.checkerCount);
    glUniform3fv(p.uniform("checkerCd2"), 1, glm::value_ptr(u.material.checkerCd2));
    glUniform3fv(p.uniform("emissive"), 1, glm::value_ptr(u.material.emissive));
    glUniform1i(p.uniform("alphaMode"), int(u.material.alphaMode));
    glUniform1f(p.uniform("alphaCutoff"), u.material.alphaCutoff);
    glUniform1f(p.uniform("baseAlpha"), u.material.baseAlpha);
    glUniform1i(p.uniform("doubleSided"), u.material.doubleSided ? 1 : 0);
}

// A mesh's own state: faces (Mesh::cull, Mesh::frontFaceClockwise: a glTF
// file's doubleSided and mirrored nodes; else the settings' cull mode and
// GL_CCW) and blending for a BLEND material (§17.3.6).
void setMeshFaceState(const Mesh& mesh, const RenderSettings& settings) {
    if (mesh.material.alphaMode == Material::AlphaMode::Blend) {
        glEnable(GL_BLEND);
        glBlendEquation(GL_FUNC_ADD);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    } else {
        glDisable(GL_BLEND);
    }
    const CullMode cull = mesh.cull.value_or(settings.cull);
    if (cull == CullMode::None) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(cull == CullMode::Back ? GL_BACK : GL_FRONT);
    }
    glFrontFace(mesh.frontFaceClockwise ? GL_CW : GL_CCW);  // §14.6.1
}

// The colour buffer: sRGB-encoded when the output stage encodes (its bytes are
// then what GL_FRAMEBUFFER_SRGB wrote), else plain unorm8.
GLenum colorFormatOf(const RenderSettings& settings) { return settings.srgbOutput ? GL_SRGB8_ALPHA8 : GL_RGBA8; }

// The fixed-function state both engines share (RenderSettings).
void setPipelineState(const Scene& scene, const RenderSettings& settings) {
    glViewport(0, 0, settings.width, settings.height);
    glDepthRange(settings.depthRangeNear, settings.depthRangeFar);  // §13.8
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    if (settings.depthTest) glEnable(GL_DEPTH_TEST); else glDisable(GL_DEPTH_TEST);
    if (settings.cull == CullMode::None) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(settings.cull == CullMode::Back ? GL_BACK : GL_FRONT);
    }
    glFrontFace(GL_CCW);  // §14.6.1: counter-clockwise is front
    glProvokingVertex(settings.provoking == ProvokingVertex::Last ? GL_LAST_VERTEX_CONVENTION
                                                                  : GL_FIRST_VERTEX_CONVENTION);
    glDisable(GL_BLEND);
    // Stage 7's sRGB encoding (§17.3.7): only into an sRGB colour buffer.
    if (settings.srgbOutput) glEnable(GL_FRAMEBUFFER_SRGB); else glDisable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_RASTERIZER_DISCARD);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    // The stencil buffer counts, per pixel, the fragments that passed the depth
    // test (zpass → increment): the exact coverage, whatever depth they wrote.
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xFF);
    glStencilOp(GL_KEEP, GL_KEEP, GL_INCR);
    glStencilMask(0xFF);
    glClearColor(scene.clearColor.r, scene.clearColor.g, scene.clearColor.b, scene.clearColor.a);
    glClearDepth(1.0);
    glClearStencil(0);
}

void readFrame(Frame& frame, int width, int height) {
    // Every byte of the three buffers is read back (pack alignment 1, the whole
    // frame), so they are sized without being cleared first, and depth and
    // stencil are read into the frame's own buffers and converted in place:
    // clearing 19 MB at 1920×1080 and two temporaries of the same size were a
    // GL render's largest costs after the draw (perf, TwoSidedPlane).
    frame.resizeUninitialised(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, frame.rgba8.data());
    // As GL_UNSIGNED_INT a 24-bit depth d reads as (d << 8) | (d >> 16)
    // (REFERENCE.md, measured), so d = value >> 8.
    glReadPixels(0, 0, width, height, GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, frame.depth24.data());
    for (uint32_t& d : frame.depth24) d >>= 8;
    glReadPixels(0, 0, width, height, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, frame.coverage.data());
    for (uint8_t& c : frame.coverage) c = c > 0 ? 1 : 0;
}

// posView from the captured posWorld; NDC and window positions by the model's
// own §13.8 stage (stage3_viewport: true-division 1/w, float FMA, as llvmpipe's
// vertex stage does), since GL does not hand them back.
void fillVertexSpaces(VertexRecord& v, const glm::mat4& viewFromWorld, const Viewport& viewport) {
    v.posView = glm::vec3(viewFromWorld * glm::vec4(v.posWorld, 1.0f));
    WindowPosition w = windowFromClip(v.posClip, viewport);
    v.posNdc = w.posNdc;
    v.posWindow = w.posWindow;
}

}  // namespace

GlEngine::GlEngine(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GlEngine::~GlEngine() = default;

Expected<std::unique_ptr<GlEngine>> GlEngine::createHeadless(const std::string& shaderDir) {
    Expected<std::unique_ptr<GlContext>> context = GlContext::createHeadless();
    if (!context) return context.error();
    return std::unique_ptr<GlEngine>(new GlEngine(std::make_unique<Impl>(std::move(*context), shaderDir)));
}

Expected<std::unique_ptr<GlEngine>> GlEngine::createInCurrentContext(GlProcLoader load,
                                                                     const std::string& shaderDir) {
    Expected<std::unique_ptr<GlContext>> context = GlContext::adoptCurrent(load);
    if (!context) return context.error();
    return std::unique_ptr<GlEngine>(new GlEngine(std::make_unique<Impl>(std::move(*context), shaderDir)));
}

uint64_t GlEngine::meshUploads() const { return impl_->meshes.uploads(); }

void GlEngine::setProbeWholeFrame(bool wholeFrame) { impl_->probeWholeFrame = wholeFrame; }
std::string GlEngine::rendererName() const { return impl_->context->renderer(); }
std::string GlEngine::versionName() const { return impl_->context->version(); }

void GlEngine::reloadShaders() {
    if (impl_->context->makeCurrent()) impl_->programs.clear();
}

Status GlEngine::useShaderPair(const ShaderPairFiles* pair) {
    if (Status s = impl_->context->makeCurrent(); !s) return s;
    if (!pair) {
        impl_->userProgram.reset();
        return Status::success();
    }
    // Built before the old one goes: a failed edit keeps the last good program (the GUI's editor).
    Expected<GLuint> id = gl::buildUserProgram(*pair);
    if (!id) return id.error();
    impl_->userProgram = std::make_unique<Program>(*id);
    return Status::success();
}

void GlEngine::setUserUniforms(std::vector<UserUniformValue> values) { impl_->userUniforms = std::move(values); }

namespace {
void setUserUniformValues(Program& p, const std::vector<UserUniformValue>& values) {
    for (const UserUniformValue& v : values) {
        const GLint at = p.uniform(v.name);
        if (at < 0) continue;
        if (v.integer) {
            void (*const set[4])(GLint, GLsizei, const GLint*) = {glUniform1iv, glUniform2iv, glUniform3iv, glUniform4iv};
            if (v.components >= 1 && v.components <= 4) set[v.components - 1](at, 1, v.i.data());
        } else {
            void (*const set[4])(GLint, GLsizei, const GLfloat*) = {glUniform1fv, glUniform2fv, glUniform3fv, glUniform4fv};
            if (v.components >= 1 && v.components <= 4) set[v.components - 1](at, 1, v.f.data());
        }
    }
}
}  // namespace

Expected<RenderResult> GlEngine::render(const Scene& scene, const RenderSettings& settings,
                                        const TraceRequest& request) {
    Impl& impl = *impl_;
    if (Status s = impl.context->makeCurrent(); !s) return *s.error;
    if (Status s = validateScene(scene, settings); !s) return *s.error;

    Program* userProgram = impl.userProgram.get();
    const bool probing = !userProgram && (request.granularity == Granularity::Pixel ||
                         (request.granularity == Granularity::Frame && request.pixelX >= 0 && request.pixelY >= 0));
    // The frame is drawn with the program without the probe, whatever is
    // traced: the probe's side effects would turn llvmpipe's early depth test
    // off for every fragment. The probe has draws of its own (1b–1d).
    Expected<Program*> built = userProgram ? Expected<Program*>(userProgram) : impl.programs.get(settings, gl::LitVariant::Frame);
    if (!built) return built.error();
    Program& program = **built;
    Expected<Program*> probeBuilt = probing ? impl.programs.get(settings, gl::LitVariant::Probe) : Expected<Program*>(nullptr);
    if (!probeBuilt) return probeBuilt.error();
    Expected<Program*> countBuilt = probing ? impl.programs.get(settings, gl::LitVariant::CountOnly) : Expected<Program*>(nullptr);
    if (!countBuilt) return countBuilt.error();

    RenderResult result;
    Trace& trace = result.trace;
    const FrameUniforms frameUniforms = makeFrameUniforms(scene, settings);
    trace.engine = "gl";
    trace.settings = settings;
    trace.request = request;
    trace.width = settings.width;
    trace.height = settings.height;
    trace.viewFromWorld = frameUniforms.viewFromWorld;
    trace.clipFromView = frameUniforms.clipFromView;

    // Mesh vertex arrays (kept from the last render where the geometry is the
    // same), and the running vertex / triangle bases.
    impl.meshes.useScene(scene);
    uint32_t vertexTotal = 0, triangleTotal = 0;
    for (const Mesh& mesh : scene.meshes) {
        trace.meshVertexBase.push_back(vertexTotal);
        trace.worldFromObject.push_back(mesh.worldFromObject);
        vertexTotal += uint32_t(mesh.vertexCount());
        triangleTotal += uint32_t(mesh.triangleCount());
    }
    trace.counts.trianglesSubmitted = triangleTotal;

    // 1. Draw.
    if (!impl.framebuffer.bind(settings.width, settings.height, colorFormatOf(settings)))
        return Error{"GL", "the off-screen framebuffer (RGBA8 + DEPTH24_STENCIL8) is incomplete", ""};
    setPipelineState(scene, settings);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glUseProgram(program.id());
    setFrameUniforms(program, frameUniforms);
    if (userProgram) setUserUniformValues(program, impl.userUniforms);
    GLuint samplesPassed = 0;
    glGenQueries(1, &samplesPassed);
    glBeginQuery(GL_SAMPLES_PASSED, samplesPassed);
    impl.textures.useScene(scene);
    for (size_t m = 0; m < scene.meshes.size(); ++m) {
        setMeshUniforms(program, makeMeshUniforms(scene.meshes[m]));
        setMeshFaceState(scene.meshes[m], settings);
        impl.textures.bindForMesh(scene, scene.meshes[m], program.uniform("hasBaseColorTexture"));
        const MeshArrays& a = impl.meshes.indexed(m);
        glBindVertexArray(a.vao.id);
        glDrawElements(GL_TRIANGLES, a.count, GL_UNSIGNED_INT, nullptr);
    }
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint64 passed = 0;
    glGetQueryObjectui64v(samplesPassed, GL_QUERY_RESULT, &passed);
    glDeleteQueries(1, &samplesPassed);
    trace.counts.fragmentsPassedDepth = passed;  // one sample a pixel: fragments
    glDisable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_BLEND);
    readFrame(result.frame, settings.width, settings.height);

    // 1b–1d. The probe: the frame's triangles again after the frame was read,
    // with colour, depth and stencil writes off and no depth test, in three
    // draws that each do little (issue 13: one pass that ran every fragment
    // through the probe's shader cost more than the frame's own draw):
    // 1b. every mesh with the count-only program (its fragments end at once), an
    //     occlusion query counting them: with no depth test, every fragment the
    //     rasterizer produced — the frame's fragmentsShaded;
    // 1c. every mesh with the probe, scissored to the probed pixel's 2×2 quad:
    //     the fragments the frame's draw ran at the pixel, depth-test losers
    //     included, with the same inputs, recorded in the probe's slots;
    // 1d. each triangle seen at the pixel alone (first = 3 × its index) with
    //     probeCounting on: its fragments over the frame, a counter for each.
    // 1c and 1d need gl_VertexID % 3 to name a triangle's corner, so they draw
    // the triangles de-indexed: the same vertices in the same order, hence the
    // same rasterization and gl_PrimitiveID.
    const bool pixelInFrame = request.pixelX >= 0 && request.pixelY >= 0 && request.pixelX < settings.width &&
                              request.pixelY < settings.height;
    gl::ProbeReadback probed;
    if (probing && pixelInFrame) {
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_STENCIL_TEST);
        glDepthMask(GL_FALSE);
        glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
        auto drawMeshes = [&](Program& p, bool deIndexed) {
            for (size_t m = 0; m < scene.meshes.size(); ++m) {
                setMeshUniforms(p, makeMeshUniforms(scene.meshes[m]));
                setMeshFaceState(scene.meshes[m], settings);
                impl.textures.bindForMesh(scene, scene.meshes[m], p.uniform("hasBaseColorTexture"));
                glUniform1i(p.uniform("probeMesh"), int(m));
                const MeshArrays& a = deIndexed ? impl.meshes.deIndexed(m, scene.meshes[m]) : impl.meshes.indexed(m);
                glBindVertexArray(a.vao.id);
                if (deIndexed) glDrawArrays(GL_TRIANGLES, 0, a.count);
                else glDrawElements(GL_TRIANGLES, a.count, GL_UNSIGNED_INT, nullptr);
            }
        };

        Program& count = **countBuilt;
        glUseProgram(count.id());
        setFrameUniforms(count, frameUniforms);
        GLuint rasterized = 0;
        glGenQueries(1, &rasterized);
        glBeginQuery(GL_SAMPLES_PASSED, rasterized);
        drawMeshes(count, false);
        glEndQuery(GL_SAMPLES_PASSED);

        Program& probe = **probeBuilt;
        if (!impl.probe) impl.probe = std::make_unique<gl::ProbeBuffers>();
        impl.probe->resetSlots();
        glUseProgram(probe.id());
        setFrameUniforms(probe, frameUniforms);
        glUniform2i(probe.uniform("probePixel"), request.pixelX, request.pixelY);
        glUniform1i(probe.uniform("probeCounting"), 0);
        if (!impl.probeWholeFrame) glEnable(GL_SCISSOR_TEST);
        glScissor(request.pixelX & ~1, request.pixelY & ~1, 2, 2);  // the quad: x and y rounded down to even
        drawMeshes(probe, true);
        glDisable(GL_SCISSOR_TEST);
        GLuint64 fragments = 0;
        glGetQueryObjectui64v(rasterized, GL_QUERY_RESULT, &fragments);
        glDeleteQueries(1, &rasterized);
        probed.fragmentsShaded = fragments;
        impl.probe->readSlots(probed);

        probed.primitives = gl::primitivesAt(probed.fragments);
        impl.probe->resetCounts(probed.primitives.size());
        glUniform1i(probe.uniform("probeCounting"), 1);
        int boundMesh = -1;
        for (size_t k = 0; k < probed.primitives.size(); ++k) {
            const gl::ProbePrimitive& p = probed.primitives[k];
            const size_t m = size_t(p.mesh);
            if (p.mesh != boundMesh) {
                setMeshUniforms(probe, makeMeshUniforms(scene.meshes[m]));
                setMeshFaceState(scene.meshes[m], settings);
                glUniform1i(probe.uniform("probeMesh"), p.mesh);
                glBindVertexArray(impl.meshes.deIndexed(m, scene.meshes[m]).vao.id);
                boundMesh = p.mesh;
            }
            glUniform1ui(probe.uniform("probePrimitiveBase"), GLuint(k));  // gl_PrimitiveID is 0 in a one-triangle draw
            glDrawArrays(GL_TRIANGLES, GLint(3 * p.triangle), 3);
        }
        probed.fragmentsPerPrimitive = impl.probe->readCounts();
        glDisable(GL_BLEND);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glUseProgram(program.id());
    }

    // 2. Transform feedback: every vertex of every mesh once, as points, with
    // the rasterizer off; the program captures gl_Position and the varyings.
    if (userProgram && request.any())
        trace.notes.push_back("GL: a user's shader pair is drawn without the probe and transform feedback; "
                              "the model's interpreter records its values");
    if (request.any() && vertexTotal > 0 && !userProgram) {
        const GLsizeiptr stride = gl::kXfbFloatsPerVertex * sizeof(float);
        Buffer captured;
        glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, captured.id);
        glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER, stride * vertexTotal, nullptr, GL_STREAM_READ);
        glEnable(GL_RASTERIZER_DISCARD);
        for (size_t m = 0; m < scene.meshes.size(); ++m) {
            const Mesh& mesh = scene.meshes[m];
            if (mesh.vertexCount() == 0) continue;
            // The mesh's own vertex arrays (not the probe's de-indexed copy).
            setMeshUniforms(program, makeMeshUniforms(mesh));
            glBindBufferRange(GL_TRANSFORM_FEEDBACK_BUFFER, 0, captured.id, stride * trace.meshVertexBase[m],
                              stride * GLsizeiptr(mesh.vertexCount()));
            glBindVertexArray(impl.meshes.indexed(m).vao.id);
            glBeginTransformFeedback(GL_POINTS);
            glDrawArrays(GL_POINTS, 0, GLsizei(mesh.vertexCount()));
            glEndTransformFeedback();
        }
        glDisable(GL_RASTERIZER_DISCARD);
        std::vector<float> values(size_t(gl::kXfbFloatsPerVertex) * vertexTotal);
        glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, captured.id);
        glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0, stride * vertexTotal, values.data());
        glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0);

        trace.keptVertices().reserve(vertexTotal);
        const Viewport viewport = makeViewport(settings);
        for (size_t m = 0; m < scene.meshes.size(); ++m) {
            const Mesh& mesh = scene.meshes[m];
            for (size_t i = 0; i < mesh.vertexCount(); ++i) {
                const float* x = &values[(trace.meshVertexBase[m] + i) * gl::kXfbFloatsPerVertex];
                VertexRecord v;
                v.mesh = uint32_t(m);
                v.index = uint32_t(i);
                v.posObject = mesh.posObject[i];
                v.posClip = glm::vec4(x[0], x[1], x[2], x[3]);
                for (int k = 0; k < kVaryingFloats; ++k) v.varyings[k] = x[4 + k];
                const int w = kVaryingOffset[int(Varying::PosWorld)];
                v.posWorld = glm::vec3(x[4 + w], x[4 + w + 1], x[4 + w + 2]);
                fillVertexSpaces(v, frameUniforms.viewFromWorld, viewport);
                trace.keptVertices().push_back(v);
            }
        }
        trace.notes.push_back("GL: posView, posNdc and posWindow are computed on the CPU from the captured "
                              "posWorld and gl_Position (window: float fma, as llvmpipe)");
    }

    // 3. The probed pixel's fragments.
    if (probing) {
        gl::ProbeContext context;
        context.scene = &scene;
        context.settings = &settings;
        context.frame = &result.frame;
        context.pixelX = request.pixelX;
        context.pixelY = request.pixelY;
        if (pixelInFrame)
            gl::addProbeRecords(probed, context, trace);
        else
            trace.notes.push_back("GL probe: pixel (" + std::to_string(request.pixelX) + ", " +
                                  std::to_string(request.pixelY) + ") is outside the frame");
    }

    glBindVertexArray(0);
    glUseProgram(0);
    glDisable(GL_STENCIL_TEST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    return result;
}

// llvmpipe's draw alone (GlEngine::prepareDraw, for bench --perf): render()'s
// step 1 without the stencil count and the read-backs, with the buffers uploaded
// once beforehand.
namespace {

class PreparedDrawOnGl final : public GlEngine::PreparedDraw {
public:
    PreparedDrawOnGl(GlEngine::Impl& impl, const Scene& scene, const RenderSettings& settings, Program& program)
        : impl_(impl), scene_(scene), settings_(settings), program_(program),
          frameUniforms_(makeFrameUniforms(scene, settings)) {
        for (const Mesh& mesh : scene.meshes) {
            arrays_.push_back(std::make_unique<MeshArrays>());
            uploadMesh(*arrays_.back(), mesh, false);
            meshUniforms_.push_back(makeMeshUniforms(mesh));
        }
    }

    // The mesh buffers are deleted with the engine's context current.
    ~PreparedDrawOnGl() override { impl_.context->makeCurrent(); }

    Status draw(Frame* readBack) override {
        if (Status s = impl_.context->makeCurrent(); !s) return s;
        if (!impl_.framebuffer.bind(settings_.width, settings_.height, colorFormatOf(settings_)))
            return Error{"GL", "the off-screen framebuffer (RGBA8 + DEPTH24_STENCIL8) is incomplete", ""};
        setPipelineState(scene_, settings_);
        glDisable(GL_STENCIL_TEST);  // no coverage count
        // Stencil is cleared with depth: they share one buffer, which llvmpipe
        // then clears whole instead of masking the stencil bits out.
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
        glUseProgram(program_.id());
        setFrameUniforms(program_, frameUniforms_);
        impl_.textures.useScene(scene_);
        for (size_t m = 0; m < arrays_.size(); ++m) {
            setMeshUniforms(program_, meshUniforms_[m]);
            setMeshFaceState(scene_.meshes[m], settings_);
            impl_.textures.bindForMesh(scene_, scene_.meshes[m], program_.uniform("hasBaseColorTexture"));
            const MeshArrays& a = *arrays_[m];
            glBindVertexArray(a.vao.id);
            if (a.indexed) glDrawElements(GL_TRIANGLES, a.count, GL_UNSIGNED_INT, nullptr);
            else glDrawArrays(GL_TRIANGLES, 0, a.count);
        }
        glFinish();
        glDisable(GL_FRAMEBUFFER_SRGB);  // read the stored bytes; leave the context as found
        glDisable(GL_BLEND);
        if (readBack) readFrame(*readBack, settings_.width, settings_.height);
        glBindVertexArray(0);
        glUseProgram(0);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        return Status::success();
    }

private:
    GlEngine::Impl& impl_;
    const Scene& scene_;
    const RenderSettings settings_;
    Program& program_;
    const FrameUniforms frameUniforms_;
    std::vector<MeshUniforms> meshUniforms_;
    std::vector<std::unique_ptr<MeshArrays>> arrays_;
};

}  // namespace

Expected<std::unique_ptr<GlEngine::PreparedDraw>> GlEngine::prepareDraw(const Scene& scene,
                                                                        const RenderSettings& settings) {
    Impl& impl = *impl_;
    if (Status s = impl.context->makeCurrent(); !s) return *s.error;
    if (Status s = validateScene(scene, settings); !s) return *s.error;
    Expected<Program*> built = impl.programs.get(settings, gl::LitVariant::Frame);
    if (!built) return built.error();
    std::unique_ptr<PreparedDraw> draw = std::make_unique<PreparedDrawOnGl>(impl, scene, settings, **built);
    return draw;
}

}  // namespace pl
