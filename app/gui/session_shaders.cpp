// The session's worker with a user's shader pair (issue 14): the pair compiled
// on both engines off the UI thread, and the model's frame drawn with it on the
// GLSL interpreter (core/model/scene_shaders.h). The last pair that built on
// both engines stays drawn on both when a newer one fails on either, so the two
// views never show different shaders.
#include <chrono>

#include "gl/gl_engine.h"
#include "gui/session.h"
#include "model/scene_shaders.h"
#include "shader/interpreter.h"
#include "uniforms.h"

namespace pl::gui {

namespace {
std::vector<ShaderUniformInfo> uniformsOf(const shader::GlslInterpreter* interpreter) {
    std::vector<ShaderUniformInfo> out;
    if (!interpreter) return out;
    for (const shader::ReflectedVariable& u : interpreter->uniforms()) {
        ShaderUniformInfo info;
        info.name = u.name;
        info.integer = u.shape.type != shader::BasicType::Float && u.shape.type != shader::BasicType::Double;
        info.components = u.shape.rows;
        info.columns = u.shape.columns;
        info.documented = isDocumentedUniform(u.name);
        out.push_back(std::move(info));
    }
    return out;
}
}  // namespace

ShaderPairStatus Session::usePair(const Job& job, std::vector<ShaderUniformInfo>& uniforms) {
    triedPairSerial_ = job.pairSerial;
    ShaderPairStatus status;
    status.serial = job.pairSerial;
    if (!job.pair) {
        // Back to the course's lit shaders.
        interpreter_.reset();
        goodPair_ = nullptr;
        if (glEngine_) (void)glEngine_->useShaderPair(nullptr);
        return status;
    }
    auto made = makeSceneInterpreter(*job.pair);
    if (!made) status.modelError = made.error().message();
    // Always compiled on GL too, so both engines' messages are shown. A GL
    // failure keeps GL's last program (useShaderPair builds before it replaces).
    if (glEngine_) {
        Status s = glEngine_->useShaderPair(job.pair.get());
        if (!s) status.glError = s.error->message();
        // GL took a pair the model refused: back to the pair the model still draws.
        else if (!made) (void)glEngine_->useShaderPair(goodPair_.get());
    }
    if (made && status.glError.empty()) {
        interpreter_ = std::move(*made);
        goodPair_ = job.pair;
    }
    status.active = interpreter_ != nullptr;
    uniforms = uniformsOf(interpreter_.get());
    return status;
}

Expected<RenderResult> Session::renderModelWithPair(const Job& job, std::vector<PickedShaderFragment>& picked) {
    shader::GlslInterpreter& shaders = *interpreter_;
    for (const UserUniformValue& v : job.userUniforms) {
        if (!shaders.hasUniform(v.name)) continue;
        Status s = v.integer ? shaders.setUniform(v.name, v.i.data(), v.components)
                             : shaders.setUniform(v.name, v.f.data(), v.components);
        if (!s) return *s.error;
    }
    std::vector<RecordedFragment> recorded;
    const int x = job.pick ? job.pick->x : -1, y = job.pick ? job.pick->y : -1;
    auto frame = drawSceneWithInterpreter(*job.scene, job.settings, shaders, x, y, job.pick ? &recorded : nullptr);
    if (!frame) return frame.error();
    RenderResult r;
    r.frame = std::move(*frame);
    // No twin trace for a user's pair: the trace holds the frame's facts only
    // (the inspector reads coverage, depth and colour from the frame itself).
    Trace& t = r.trace;
    t.engine = "model";
    t.settings = job.settings;
    t.request = job.pick ? TraceRequest::pixel(x, y) : TraceRequest::off();
    t.width = job.settings.width;
    t.height = job.settings.height;
    t.notes.push_back("drawn with the user's shader pair on the GLSL interpreter: no stage records "
                      "(the Shader tab's pair; the line view shows its values)");
    for (const RecordedFragment& f : recorded) {
        PickedShaderFragment p;
        p.mesh = f.mesh;
        p.fragCoordZ = f.fragCoordZ;
        p.frontFacing = f.frontFacing;
        p.discarded = f.discarded;
        p.failedEarlyDepth = f.failedEarlyDepth;
        p.color = {f.color.r, f.color.g, f.color.b, f.color.a};
        picked.push_back(p);
    }
    return r;
}

}  // namespace pl::gui
