// The GLSL interpreter as a ShaderExecutor: any vertex + fragment pair,
// compiled by glslang, lowered to component instructions (lowering.h), run
// eight lanes at a time (execute.h). Uniforms and attribute locations are set
// by GL's names, as glUniform* and glBindAttribLocation would.
#pragma once
#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "shader/execute.h"
#include "shader/glsl_front_end.h"
#include "shader/lowering.h"
#include "shader/reflection.h"
#include "shader/shader_executor.h"
#include "shader/shader_record.h"
#include "shader/specialize.h"
#include <mutex>

namespace pl::shader {

class GlslInterpreter : public ShaderExecutor {
public:
    // Compiles, links and lowers the pair. `recordable` keeps Record
    // instructions in the program (one branch each when not recording).
    static Expected<std::unique_ptr<GlslInterpreter>> create(std::vector<SourcePiece> vertex,
                                                             std::vector<SourcePiece> fragment,
                                                             bool recordable = true);
    ~GlslInterpreter() override;

    // --- reflection
    const std::vector<ReflectedVariable>& uniforms() const { return uniforms_; }
    const std::vector<ReflectedVariable>& attributes() const { return attributes_; }  // location resolved
    const std::vector<ReflectedVariable>& fragmentOutputs() const { return outputs_; }
    // Sets an attribute's location (glBindAttribLocation); attributes declared
    // with layout(location) keep theirs. Returns false for an unknown name.
    bool bindAttributeLocation(const std::string& name, int location);
    int attributeLocation(const std::string& name) const;  // −1 if none
    // glBindTexture on texture unit `unit` (0..15) for the sampler2D uniforms
    // set to it; null unbinds (texture() then gives (0, 0, 0, 1)).
    void bindTexture(int unit, const Texture* texture);

    // glUniform*: `count` values from the leaf named `name` on ("arr" is
    // "arr[0]"; values run on into the following elements of the array).
    // Values are converted as GL does for the leaf's type (bool: ≠ 0).
    Status setUniform(const std::string& name, const float* values, int count);
    Status setUniform(const std::string& name, const double* values, int count);
    Status setUniform(const std::string& name, const int32_t* values, int count);
    Status setUniform(const std::string& name, const uint32_t* values, int count);
    bool hasUniform(const std::string& name) const;

    // --- ShaderExecutor
    const VaryingLayout& varyingLayout() const override { return layout_; }
    uint32_t attributesRead() const override { return attributesRead_; }
    uint32_t colorOutputsWritten() const override { return colorOutputs_; }
    bool writesFragDepth() const override { return fragDepthRegister_ >= 0; }
    bool usesDiscard() const override { return fs_.program.usesDiscard; }
    void runVertices(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out) override;
    void runFragments(const ShaderFragmentInput& in, ShaderFragmentOutput& out) override;

    // The same, recording every assignment of lane `lane` into `record`.
    void runVerticesRecorded(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out, int lane,
                             ShaderRecord& record);
    void runFragmentsRecorded(const ShaderFragmentInput& in, ShaderFragmentOutput& out, int lane,
                              ShaderRecord& record);

    // Runs stopped at kMaxLoopIterations (execute.h) since creation, all threads.
    uint64_t stoppedRuns() const { return stoppedRuns_.load(); }

    const Program& vertexProgram() const { return vs_.program; }
    const Program& fragmentProgram() const { return fs_.program; }
    // What the last unrecorded batch ran for these uniforms (specialize.h), or
    // null if specializing gave up or no batch ran since they changed.
    const Program* specializedFragmentProgram() const {
        return specializedGeneration_.load() == generation_ && fsSpecialized_ ? &fsSpecial_.program : nullptr;
    }

private:
    GlslInterpreter() = default;
    Status setup();
    Status assignAttributeLocations();
    std::map<std::string, int> boundLocations_;  // glBindAttribLocation's, by name
    template <class T>
    Status setUniformValues(const std::string& name, const T* values, int count);
    ComponentLanes* registersFor(int stage, bool recorded);  // this thread's register file for a stage
    void vertices(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out, const struct RecordSink* sink);
    void fragments(const ShaderFragmentInput& in, ShaderFragmentOutput& out, const struct RecordSink* sink);

    std::unique_ptr<LinkedShaders> linked_;
    LoweredStage vs_, fs_;          // what runs unrecorded (no Record instructions)
    Program vsRecorded_, fsRecorded_;  // the same with the recording's instructions; same registers
    // Each program's code with its handlers (execute.h prepareCode), made when the program is.
    PreparedCode vsCode_, fsCode_, vsRecordedCode_, fsRecordedCode_, fsSpecialCode_;
    // The registers that hold constants and uniforms, copied into each
    // thread's register file when it first runs or after a uniform changed.
    std::vector<ComponentLanes> vsImage_, fsImage_;
    // What depends on uniforms and constants only (compact.h hoistInvariant),
    // run on the images once after the uniforms change instead of in every batch.
    Program vsPrologue_, fsPrologue_;
    void runPrologues();
    // The fragment program specialized for the uniforms of generation_
    // (specialize.h), made by the first unrecorded batch after a change;
    // fsSpecialized_ false: specializing gave up, the batch runs fs_.program.
    std::vector<char> fsKnown_;  // registers the prologue leaves the same for every batch
    std::vector<char> fsPersistent_;  // globals: what outlives a run
    void specializeFragments();
    std::mutex specializeMutex_;
    std::atomic<uint64_t> specializedGeneration_{0};
    bool fsSpecialized_ = false;
    SpecializedProgram fsSpecial_;
    Program fsUnfused_;  // fs_.program before fuseSafeNormalize
    uint64_t generation_ = 0;
    std::atomic<uint64_t> stoppedRuns_{0};

    std::vector<ReflectedVariable> uniforms_;  // leaves, both stages (a uniform in both is listed once)
    struct UniformTarget {
        int stage;
        int firstRegister;
    };
    std::multimap<std::string, UniformTarget> uniformRegisters_;
    std::vector<ReflectedVariable> attributes_, outputs_;
    std::vector<ReflectedVariable> vsOutputs_, fsInputs_;
    struct VaryingCopy {
        int vsRegister = -1, fsRegister = 0, components = 1, slot = 0;
        bool isDouble = false;  // two slots a component
        bool clampToUnit = false;  // gl_Front/BackColor: the compatibility profile's vertex colour clamp
    };
    std::vector<VaryingCopy> varyingCopies_;
    VaryingLayout layout_;
    uint32_t attributesRead_ = 0, colorOutputs_ = 0;
    bool fragColorBroadcast_ = false;
    int positionRegister_ = -1, pointSizeRegister_ = -1, vertexIdRegister_ = -1, instanceIdRegister_ = -1;
    int fragCoordRegister_ = -1, frontFacingRegister_ = -1, fragDepthRegister_ = -1;
};

}  // namespace pl::shader
