#include "shader/interpreter.h"

#include <atomic>
#include <array>
#include <cstring>
#include <map>
#include <regex>
#include <set>

#include <glslang/Include/Types.h>
#include <glslang/MachineIndependent/localintermediate.h>

#include "shader/compact.h"
#include "shader/compatibility_state.h"
#include "shader/execute.h"

namespace pl::shader {

using namespace glslang;

namespace {

std::atomic<uint64_t> gGenerations{0};

enum Stage { kVertexStage = 0, kFragmentStage = 1 };

// Compatibility-profile names a fragment input takes from the vertex stage
// (GL 2.1 §2.14.1: gl_Color is the front colour with two-sided lighting off).
std::string vertexNameOf(const std::string& fragmentInput) {
    if (fragmentInput == "gl_Color") return "gl_FrontColor";
    if (fragmentInput == "gl_SecondaryColor") return "gl_FrontSecondaryColor";
    return fragmentInput;
}

// The built-ins a stage redeclares with `smooth` written out. glslang (12.0)
// marks the colour built-ins smooth with or without a redeclaration, and the
// linker rule below tells `smooth` from no qualifier, so it is read from the
// text (comments removed first).
std::set<std::string> smoothRedeclaredBuiltIns(const std::vector<SourcePiece>& pieces) {
    static const std::regex kComment(R"(//[^\n]*|/\*[\s\S]*?\*/)");
    static const std::regex kSmooth(
        R"(\bsmooth\s+(?:centroid\s+)?(?:in|out|varying)\s+(?:(?:highp|mediump|lowp)\s+)?vec4\s+(gl_\w+)\s*;)");
    std::set<std::string> names;
    for (const SourcePiece& p : pieces) {
        const std::string code = std::regex_replace(p.text, kComment, " ");
        for (std::sregex_iterator m(code.begin(), code.end(), kSmooth), end; m != end; ++m) names.insert((*m)[1]);
    }
    return names;
}

void writeComponent(ComponentLanes& r, BasicType t, double v) {
    for (int l = 0; l < kLanes; ++l) {
        switch (t) {
            case BasicType::Float: r.f[l] = float(v); break;
            case BasicType::Double: r.d[l] = v; break;
            case BasicType::Int: r.i[l] = int32_t(v); break;
            case BasicType::Uint: r.u[l] = uint32_t(int64_t(v)); break;
            case BasicType::Bool: r.u[l] = v != 0.0; break;
        }
    }
}

std::string baseName(const std::string& leaf) {
    size_t bracket = leaf.rfind('[');
    return bracket == std::string::npos ? leaf : leaf.substr(0, bracket);
}

}  // namespace

GlslInterpreter::~GlslInterpreter() = default;

Expected<std::unique_ptr<GlslInterpreter>> GlslInterpreter::create(std::vector<SourcePiece> vertex,
                                                                   std::vector<SourcePiece> fragment,
                                                                   bool recordable) {
    Expected<std::unique_ptr<LinkedShaders>> linked = compileAndLink(std::move(vertex), std::move(fragment));
    if (!linked) return linked.error();
    std::unique_ptr<GlslInterpreter> self(new GlslInterpreter);
    self->linked_ = std::move(*linked);
    Expected<LoweredStage> vs = lowerStage(*self->linked_->vertex(), self->linked_->vertexPieces(), recordable);
    if (!vs) return vs.error();
    Expected<LoweredStage> fs = lowerStage(*self->linked_->fragment(), self->linked_->fragmentPieces(), recordable);
    if (!fs) return fs.error();
    self->vs_ = std::move(*vs);
    self->fs_ = std::move(*fs);
    self->fs_.program.quadLanes = true;
    self->vsRecorded_ = self->vs_.program;
    self->fsRecorded_ = self->fs_.program;
    compactProgram(self->vsRecorded_, true);
    compactProgram(self->fsRecorded_, true);
    compactProgram(self->vs_.program, false);
    compactProgram(self->fs_.program, false);
    if (Status s = self->setup(); !s) return *s.error;
    return self;
}

void GlslInterpreter::runPrologues() {
    if (vsPrologue_.code.size() > 1) execute(vsPrologue_, vsImage_.data(), nullptr);
    if (fsPrologue_.code.size() > 1) execute(fsPrologue_, fsImage_.data(), nullptr);
}

Status GlslInterpreter::setup() {
    auto image = [](const Program& p) {
        std::vector<ComponentLanes> regs(size_t(p.registerCount));
        std::memset(static_cast<void*>(regs.data()), 0, regs.size() * sizeof(ComponentLanes));
        for (const Program::Constant& c : p.constants) regs[size_t(c.reg)] = c.value;
        return regs;
    };
    vsImage_ = image(vs_.program);
    fsImage_ = image(fs_.program);

    // A uniform is the program's, not a stage's: an initializer written in one
    // stage sets the uniform that the other stage declares without one (GLSL 4.50
    // §4.3.5; piglit's uniform-initializer/*-set-by-other-stage).
    std::map<std::string, const glslang::TConstUnionArray*> initializers;
    for (const std::vector<GlobalSymbol>* globals : {&vs_.globals, &fs_.globals})
        for (const GlobalSymbol& g : *globals)
            if (g.type->getQualifier().storage == EvqUniform && g.initializer) initializers.emplace(g.name, g.initializer);
    auto addUniform = [&](const GlobalSymbol& g, int stage) {
        std::vector<ComponentLanes>& img = stage == kVertexStage ? vsImage_ : fsImage_;
        std::vector<BasicType> types;
        componentTypes(*g.type, types);
        const auto initializer = initializers.find(g.name);
        if (initializer != initializers.end()) {  // uniform float x = 1.0; (GLSL 4.50 §4.3.5)
            const glslang::TConstUnionArray& values = *initializer->second;
            for (int i = 0; i < g.components && i < values.size(); ++i) {
                const TConstUnion& u = values[i];
                double v = u.getType() == EbtInt ? u.getIConst() : u.getType() == EbtUint ? u.getUConst()
                           : u.getType() == EbtBool ? u.getBConst() : u.getDConst();
                writeComponent(img[size_t(g.firstRegister + i)], types[size_t(i)], v);
            }
        }
        for (const ReflectedVariable& leaf : leavesOf(g)) {
            // Compatibility matrices (gl_ModelViewProjectionMatrix …) start as the identity.
            if (leaf.name.rfind("gl_", 0) == 0 && leaf.shape.columns > 1)
                for (int c = 0; c < leaf.shape.columns; ++c)
                    writeComponent(img[size_t(leaf.firstRegister + c * leaf.shape.rows + c)], leaf.shape.type, 1.0);
            // The other state (lights, material, fog, depth range) as a GL context starts it.
            if (leaf.name.rfind("gl_", 0) == 0 && leaf.shape.columns == 1) {
                const std::vector<double> initial = initialStateValue(leaf.name);
                for (size_t i = 0; i < initial.size() && int(i) < leaf.shape.rows; ++i)
                    writeComponent(img[size_t(leaf.firstRegister) + i], leaf.shape.type, initial[i]);
            }
            uniformRegisters_.emplace(leaf.name, UniformTarget{stage, leaf.firstRegister});
            bool known = false;
            for (const ReflectedVariable& u : uniforms_) known |= u.name == leaf.name;
            if (!known) uniforms_.push_back(leaf);
        }
    };

    for (const GlobalSymbol& g : vs_.globals) {
        TStorageQualifier storage = g.type->getQualifier().storage;
        if (storage == EvqUniform) {
            addUniform(g, kVertexStage);
            continue;
        }
        for (const ReflectedVariable& leaf : leavesOf(g)) {
            switch (leaf.builtIn) {
                case EbvPosition: positionRegister_ = leaf.firstRegister; continue;
                case EbvPointSize: pointSizeRegister_ = leaf.firstRegister; continue;
                case EbvVertexId: case EbvVertexIndex: vertexIdRegister_ = leaf.firstRegister; continue;
                case EbvInstanceId: case EbvInstanceIndex: instanceIdRegister_ = leaf.firstRegister; continue;
                default: break;
            }
            if (storage == EvqVaryingIn || storage == EvqIn) attributes_.push_back(leaf);
            else vsOutputs_.push_back(leaf);
        }
    }
    for (ReflectedVariable& a : attributes_) {
        if (a.builtIn == EbvVertex) a.location = 0;
        a.locationDeclared = a.location >= 0;
    }
    if (Status st = assignAttributeLocations(); !st) return st;

    int nextOutput = 0;
    for (const GlobalSymbol& g : fs_.globals) {
        TStorageQualifier storage = g.type->getQualifier().storage;
        if (storage == EvqUniform) {
            addUniform(g, kFragmentStage);
            continue;
        }
        for (ReflectedVariable leaf : leavesOf(g)) {
            switch (leaf.builtIn) {
                case EbvFragCoord: fragCoordRegister_ = leaf.firstRegister; continue;
                case EbvFace: frontFacingRegister_ = leaf.firstRegister; continue;
                case EbvFragDepth: fragDepthRegister_ = leaf.firstRegister; continue;
                case EbvFragColor:
                    leaf.location = 0;
                    fragColorBroadcast_ = true;
                    outputs_.push_back(leaf);
                    continue;
                case EbvFragData:
                    leaf.location = int(outputs_.size());  // gl_FragData[n] is draw buffer n
                    outputs_.push_back(leaf);
                    continue;
                default: break;
            }
            if (storage == EvqVaryingIn || storage == EvqIn) {
                fsInputs_.push_back(leaf);
            } else if (storage == EvqVaryingOut || storage == EvqOut) {
                if (leaf.location < 0) leaf.location = nextOutput;
                nextOutput = leaf.location + 1;
                outputs_.push_back(leaf);
            }
        }
    }
    for (const ReflectedVariable& o : outputs_)
        if (o.location >= 0 && o.location < kMaxColorOutputs) colorOutputs_ |= 1u << o.location;

    // GLSL 1.30 §4.3.7 (unchanged in 4.x): gl_Color redeclared with an
    // interpolation qualifier needs gl_FrontColor and gl_BackColor, where the
    // vertex shader writes them, redeclared with the same one, and vice versa;
    // likewise the secondary colours; "only required for variables that are
    // statically used". glslang's linker does not check it; a GL linker must
    // (piglit's linker/interpolation-qualifiers tests). As Mesa's linker
    // (cross_validate_front_and_back_color): when the fragment shader uses
    // gl_Color, each of gl_FrontColor and gl_BackColor the vertex shader writes
    // is held to it, and no qualifier is not the same as `smooth` written out.
    const std::pair<TBuiltInVariable, std::array<TBuiltInVariable, 2>> kColorPairs[] = {
        {EbvColor, {EbvFrontColor, EbvBackColor}},
        {EbvSecondaryColor, {EbvFrontSecondaryColor, EbvBackSecondaryColor}}};
    const std::set<std::string> vsSmooth = smoothRedeclaredBuiltIns(linked_->vertexPieces());
    const std::set<std::string> fsSmooth = smoothRedeclaredBuiltIns(linked_->fragmentPieces());
    // (glslang marks these built-ins smooth whether or not the text says so.)
    auto qualifierText = [](const ReflectedVariable& v, const std::set<std::string>& smooth) -> std::string {
        if (v.interpolation != Qualifier::Smooth) return qualifierName(v.interpolation);
        return smooth.count(v.name) ? "smooth" : "unqualified";
    };
    for (const auto& [fsColor, vsColors] : kColorPairs)
        for (const ReflectedVariable& in : fsInputs_) {
            if (in.builtIn != fsColor || !in.staticallyUsed) continue;
            const std::string inText = qualifierText(in, fsSmooth);
            for (const ReflectedVariable& out : vsOutputs_) {
                if ((out.builtIn != vsColors[0] && out.builtIn != vsColors[1]) || !out.written) continue;
                const std::string outText = qualifierText(out, vsSmooth);
                if (outText != inText)
                    return Error{in.name + " / " + out.name,
                                 "link failed: " + out.name + " is " + outText + " but " + in.name + " is " + inText,
                                 "redeclare them with the same interpolation qualifier (GLSL 1.30 §4.3.7)"};
            }
        }

    // Varyings: the fragment inputs in declaration order, one slot per vector or
    // matrix column. A double (flat by GLSL 4.00 §4.3.4) travels as its bits in
    // two slots, low word first, as a double attribute does (shader_executor.h).
    for (const ReflectedVariable& in : fsInputs_) {
        const ReflectedVariable* from = nullptr;
        for (const ReflectedVariable& out : vsOutputs_)
            if (out.name == vertexNameOf(in.name)) from = &out;
        // Else by layout(location) (GL 4.6 §7.4.1: an interface matches by
        // location where both declare one), the same type at the same location.
        for (const ReflectedVariable& out : vsOutputs_)
            if (!from && in.location >= 0 && out.location == in.location && out.shape.type == in.shape.type &&
                out.shape.rows == in.shape.rows && out.shape.columns == in.shape.columns)
                from = &out;
        const bool isDouble = in.shape.type == BasicType::Double;
        for (int c = 0; c < in.shape.columns; ++c) {
            VaryingSlot slot;
            slot.name = in.shape.columns > 1 ? in.name + "[" + std::to_string(c) + "]" : in.name;
            slot.offset = layout_.floatCount;
            slot.components = in.shape.rows * (isDouble ? 2 : 1);
            slot.qualifier = in.interpolation;
            slot.isInteger = in.shape.type != BasicType::Float;
            layout_.slots.push_back(slot);
            VaryingCopy copy;
            copy.vsRegister = from ? from->firstRegister + c * in.shape.rows : -1;
            copy.fsRegister = in.firstRegister + c * in.shape.rows;
            copy.components = in.shape.rows;
            copy.slot = slot.offset;
            copy.isDouble = isDouble;
            // CLAMP_VERTEX_COLOR starts TRUE (ARB_color_buffer_float, GL 3.0 glClampColor; compatibility profile):
            // the colours a vertex shader writes are clamped to [0, 1] before they are interpolated.
            copy.clampToUnit = in.builtIn == EbvColor || in.builtIn == EbvSecondaryColor;
            varyingCopies_.push_back(copy);
            layout_.floatCount += slot.components;
        }
    }
    // Uniforms and constants are the same in every lane of a draw; globals
    // other than uniforms are set or read per batch and stay in the loop.
    auto hoist = [](LoweredStage& stage, Program& prologue) {
        Program& p = stage.program;
        std::vector<char> invariant(size_t(p.registerCount), 0), fixed(size_t(p.registerCount), 0);
        for (const Program::Constant& c : p.constants) invariant[size_t(c.reg)] = 1;
        for (const GlobalSymbol& g : stage.globals) {
            const bool uniform = g.type->getQualifier().storage == EvqUniform;
            for (int r = g.firstRegister; r < g.firstRegister + g.components; ++r) (uniform ? invariant : fixed)[size_t(r)] = 1;
        }
        std::vector<char> known = invariant;
        prologue.code = hoistInvariant(p, std::move(invariant), std::move(fixed));
        prologue.registerCount = p.registerCount;
        known.resize(size_t(p.registerCount), 0);
        for (const Instr& in : prologue.code) forEachWrite(prologue, in, [&](int r) { known[size_t(r)] = 1; });
        return known;
    };
    hoist(vs_, vsPrologue_);
    fsKnown_ = hoist(fs_, fsPrologue_);
    fsPersistent_.assign(size_t(fs_.program.registerCount), 0);
    for (const GlobalSymbol& g : fs_.globals)
        for (int r = g.firstRegister; r < g.firstRegister + g.components; ++r) fsPersistent_[size_t(r)] = 1;
    fuseIfHeads(vs_.program);
    fuseIfHeads(fs_.program);
    fsUnfused_ = fs_.program;  // what specializeFragments starts from (it knows no SafeNormalize)
    fuseSafeNormalize(vs_.program);
    fuseSafeNormalize(fs_.program);
    // A varying whose registers the fragment program never reads (lit.frag's
    // shadedColor without GOURAUD) is not interpolated: drawWithShaders skips
    // the slot (VaryingSlot::readByFragmentShader), as the twin's stage 5 does.
    std::vector<char> read(size_t(fs_.program.registerCount), 0);
    for (const Program* p : {&fs_.program, &fsPrologue_})
        for (const Instr& in : p->code) forEachRead(*p, in, [&](int r) { read[size_t(r)] = 1; });
    for (size_t k = 0; k < varyingCopies_.size(); ++k) {
        const VaryingCopy& v = varyingCopies_[k];
        bool any = false;
        for (int c = 0; c < v.components; ++c) any |= read[size_t(v.fsRegister + c)] != 0;
        layout_.slots[k].readByFragmentShader = any;
    }
    prepareCode(vs_.program, vsCode_);
    prepareCode(fs_.program, fsCode_);
    prepareCode(vsRecorded_, vsRecordedCode_);
    prepareCode(fsRecorded_, fsRecordedCode_);
    vsImage_.resize(size_t(vs_.program.registerCount));  // the hoisted values' fresh registers
    fsImage_.resize(size_t(fs_.program.registerCount));
    runPrologues();
    generation_ = ++gGenerations;
    return Status::success();
}

namespace {
// A column takes one location, a dvec3/dvec4 column two (GL 4.6 §11.1.1).
int locationsOf(const ReflectedVariable& a) {
    return a.shape.columns * (a.shape.type == BasicType::Double && a.shape.rows > 2 ? 2 : 1);
}
}  // namespace

// As a GL linker: layout(location) and gl_Vertex (generic attribute 0, GL 2.1
// §2.7) first, then glBindAttribLocation's bindings, then the rest given the
// lowest free locations in declaration order.
Status GlslInterpreter::assignAttributeLocations() {
    uint32_t taken = 0;
    for (ReflectedVariable& a : attributes_) {
        auto bound = boundLocations_.find(a.name);
        if (!a.locationDeclared) a.location = bound != boundLocations_.end() ? bound->second : -1;
        if (a.location >= 0) taken |= ((1u << locationsOf(a)) - 1) << a.location;
    }
    for (ReflectedVariable& a : attributes_) {
        if (a.location >= 0) continue;
        int need = locationsOf(a);
        for (int l = 0; l + need <= kMaxVertexAttributes; ++l)
            if (((taken >> l) & ((1u << need) - 1)) == 0) {
                a.location = l;
                taken |= ((1u << need) - 1) << l;
                break;
            }
        if (a.location < 0) return Error{a.name, "no free vertex attribute location", "use fewer attributes"};
    }
    attributesRead_ = taken;
    return {};
}

void GlslInterpreter::bindTexture(int unit, const Texture* texture) {
    if (unit < 0 || unit >= int(fs_.program.textureUnits.size())) return;
    for (Program* p : {&vs_.program, &fs_.program, &vsRecorded_, &fsRecorded_, &fsSpecial_.program, &fsUnfused_})
        p->textureUnits[size_t(unit)] = texture;
}

bool GlslInterpreter::bindAttributeLocation(const std::string& name, int location) {
    for (ReflectedVariable& a : attributes_)
        if (a.name == name) {
            if (a.locationDeclared) return true;  // layout(location) wins, as glBindAttribLocation in GL
            if (location < 0 || location + locationsOf(a) > kMaxVertexAttributes) return false;
            boundLocations_[name] = location;
            return assignAttributeLocations().ok();
        }
    return false;
}

int GlslInterpreter::attributeLocation(const std::string& name) const {
    // An array is named by its first element too, as glGetAttribLocation does.
    for (const ReflectedVariable& a : attributes_)
        if (a.name == name || a.name == name + "[0]") return a.location;
    return -1;
}

bool GlslInterpreter::hasUniform(const std::string& name) const {
    return uniformRegisters_.count(name) || uniformRegisters_.count(name + "[0]");
}

template <class T>
Status GlslInterpreter::setUniformValues(const std::string& name, const T* values, int count) {
    size_t first = uniforms_.size();
    for (size_t i = 0; i < uniforms_.size(); ++i)
        if (uniforms_[i].name == name || uniforms_[i].name == name + "[0]") first = i;
    if (first == uniforms_.size())
        return Error{name, "no active uniform of that name", "check the name against the shader's declarations"};
    const std::string array = baseName(uniforms_[first].name);
    int used = 0;
    for (size_t i = first; i < uniforms_.size() && used < count; ++i) {
        const ReflectedVariable& leaf = uniforms_[i];
        if (i > first && baseName(leaf.name) != array) break;  // values run on only into the same array
        int n = leaf.shape.components();
        auto range = uniformRegisters_.equal_range(leaf.name);
        for (int c = 0; c < n && used + c < count; ++c)
            for (auto it = range.first; it != range.second; ++it) {
                std::vector<ComponentLanes>& img = it->second.stage == kVertexStage ? vsImage_ : fsImage_;
                writeComponent(img[size_t(it->second.firstRegister + c)], leaf.shape.type, double(values[used + c]));
            }
        used += n;
        if (leaf.name == name && name == array) break;  // a plain (non-array) leaf
    }
    runPrologues();
    generation_ = ++gGenerations;
    return Status::success();
}

Status GlslInterpreter::setUniform(const std::string& n, const float* v, int c) { return setUniformValues(n, v, c); }
Status GlslInterpreter::setUniform(const std::string& n, const double* v, int c) { return setUniformValues(n, v, c); }
Status GlslInterpreter::setUniform(const std::string& n, const int32_t* v, int c) { return setUniformValues(n, v, c); }
Status GlslInterpreter::setUniform(const std::string& n, const uint32_t* v, int c) { return setUniformValues(n, v, c); }

// Each thread keeps its own register files (the model shades tiles on several
// threads), refreshed from the images when the uniforms changed.
ComponentLanes* GlslInterpreter::registersFor(int stage, bool recorded) {
    struct Cache {
        uint64_t generation = 0;
        int stage = -1;
        std::vector<ComponentLanes> regs;
    };
    thread_local Cache caches[4];
    thread_local int next = 0;
    // The recorded program (not hoisted, its moves not folded) may write what
    // the unrecorded one keeps from its prologue: the two get separate files.
    const int key = stage + (recorded ? 2 : 0);
    for (Cache& c : caches)
        if (c.generation == generation_ && c.stage == key) return c.regs.data();
    Cache& c = caches[next];
    next = (next + 1) % 4;
    c.generation = generation_;
    c.stage = key;
    if (stage == kFragmentStage && !recorded && fsSpecialized_) c.regs = fsSpecial_.image;
    else c.regs = stage == kVertexStage ? vsImage_ : fsImage_;
    return c.regs.data();
}

// Once per generation of uniforms, by whichever thread's batch comes first.
void GlslInterpreter::specializeFragments() {
    if (specializedGeneration_.load(std::memory_order_acquire) == generation_) return;
    std::lock_guard<std::mutex> lock(specializeMutex_);
    if (specializedGeneration_.load(std::memory_order_relaxed) == generation_) return;
    const std::array<const Texture*, 16> units = fs_.program.textureUnits;
    fsSpecialized_ = specializeProgram(fsUnfused_, fsImage_, fsKnown_, fsPersistent_, fsSpecial_);
    fsSpecial_.program.textureUnits = units;
    if (fsSpecialized_) prepareCode(fsSpecial_.program, fsSpecialCode_);
    specializedGeneration_.store(generation_, std::memory_order_release);
}

void GlslInterpreter::vertices(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out,
                               const RecordSink* sink) {
    ComponentLanes* regs = registersFor(kVertexStage, sink != nullptr);
    for (size_t base = 0; base < count; base += kLanes) {
        int n = int(std::min<size_t>(kLanes, count - base));
        for (const ReflectedVariable& a : attributes_) {
            int rows = a.shape.rows;
            const bool isDouble = a.shape.type == BasicType::Double;
            // A double column of 3 or 4 components takes two locations (shader_executor.h).
            const int locationsPerColumn = isDouble && rows > 2 ? 2 : 1;
            for (int col = 0; col < a.shape.columns; ++col)
                for (int r = 0; r < rows; ++r) {
                    ComponentLanes& reg = regs[a.firstRegister + col * rows + r];
                    const int location = a.location + col * locationsPerColumn + (isDouble ? r / 2 : 0);
                    if (location >= kMaxVertexAttributes) continue;
                    for (int l = 0; l < kLanes; ++l) {
                        const glm::vec4& v = in[base + size_t(std::min(l, n - 1))].attributes[size_t(location)];
                        if (a.shape.type == BasicType::Float) reg.f[l] = v[r];
                        else if (isDouble) std::memcpy(&reg.d[l], &v[(r % 2) * 2], 8);  // two slots, low word first
                        else std::memcpy(&reg.i[l], &v[r], 4);  // integer attributes hold their bits
                    }
                }
        }
        for (int l = 0; l < kLanes; ++l) {
            const ShaderVertexInput& v = in[base + size_t(std::min(l, n - 1))];
            if (vertexIdRegister_ >= 0) regs[vertexIdRegister_].i[l] = v.vertexId;
            if (instanceIdRegister_ >= 0) regs[instanceIdRegister_].i[l] = v.instanceId;
        }
        if (!(sink ? execute(vsRecorded_, vsRecordedCode_, regs, sink) : execute(vs_.program, vsCode_, regs, sink)))
            ++stoppedRuns_;
        for (int l = 0; l < n; ++l) {
            ShaderVertexOutput& o = out[base + size_t(l)];
            if (positionRegister_ >= 0)
                for (int c = 0; c < 4; ++c) o.position[c] = regs[positionRegister_ + c].f[l];
            if (pointSizeRegister_ >= 0) o.pointSize = regs[pointSizeRegister_].f[l];
            o.varyings.assign(size_t(layout_.floatCount), 0.0f);
            for (const VaryingCopy& v : varyingCopies_)
                if (v.vsRegister >= 0 && v.isDouble)
                    for (int c = 0; c < v.components; ++c)
                        std::memcpy(&o.varyings[size_t(v.slot + 2 * c)], &regs[v.vsRegister + c].d[l], 8);
                else if (v.vsRegister >= 0)
                    for (int c = 0; c < v.components; ++c) {
                        float& slot = o.varyings[size_t(v.slot + c)];
                        std::memcpy(&slot, &regs[v.vsRegister + c].i[l], 4);
                        if (v.clampToUnit) slot = slot > 0.0f ? (slot < 1.0f ? slot : 1.0f) : 0.0f;
                    }
        }
    }
}

void GlslInterpreter::fragments(const ShaderFragmentInput& in, ShaderFragmentOutput& out, const RecordSink* sink) {
    if (!sink) specializeFragments();
    ComponentLanes* regs = registersFor(kFragmentStage, sink != nullptr);
    for (const VaryingCopy& v : varyingCopies_)
        for (int c = 0; c < v.components; ++c) {
            if (!v.isDouble) {
                regs[v.fsRegister + c].f = in.varyings[v.slot + c];
                continue;
            }
            const FloatLanes &low = in.varyings[v.slot + 2 * c], &high = in.varyings[v.slot + 2 * c + 1];
            for (int l = 0; l < kLanes; ++l) {
                const float words[2] = {low[l], high[l]};
                std::memcpy(&regs[v.fsRegister + c].d[l], words, 8);
            }
        }
    if (fragCoordRegister_ >= 0) {
        // gl_FragCoord.xy is the pixel centre (GL 4.6 §15.2.2: no pixel_center_integer).
        regs[fragCoordRegister_].f = __builtin_convertvector(in.x, FloatLanes) + 0.5f;
        regs[fragCoordRegister_ + 1].f = __builtin_convertvector(in.y, FloatLanes) + 0.5f;
        regs[fragCoordRegister_ + 2].f = in.fragCoordZ;
        regs[fragCoordRegister_ + 3].f = in.fragCoordW;
    }
    if (frontFacingRegister_ >= 0) regs[frontFacingRegister_].u = UintLanes(in.frontFacing) & 1u;
    const bool ran = sink             ? execute(fsRecorded_, fsRecordedCode_, regs, sink)
                     : fsSpecialized_ ? execute(fsSpecial_.program, fsSpecialCode_, regs, sink)
                                      : execute(fs_.program, fsCode_, regs, sink);
    if (!ran) ++stoppedRuns_;
    for (const ReflectedVariable& o : outputs_) {
        if (o.location < 0 || o.location >= kMaxColorOutputs) continue;
        auto& color = out.color[size_t(o.location)];
        for (int c = 0; c < 4; ++c) {
            if (c < o.shape.rows) color[size_t(c)] = regs[o.firstRegister + c].f;
            else color[size_t(c)] = FloatLanes{} + (c == 3 ? 1.0f : 0.0f);
        }
    }
    out.discarded = regs[kDiscard].i;
    if (fragDepthRegister_ >= 0) out.fragDepth = regs[fragDepthRegister_].f;
}

void GlslInterpreter::runVertices(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out) {
    vertices(in, count, out, nullptr);
}
void GlslInterpreter::runFragments(const ShaderFragmentInput& in, ShaderFragmentOutput& out) {
    fragments(in, out, nullptr);
}
void GlslInterpreter::runVerticesRecorded(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out,
                                          int lane, ShaderRecord& record) {
    // The batch that holds vertex `lane` is run with the recording on.
    size_t base = size_t(lane) / kLanes * kLanes;
    if (base > 0) vertices(in, base, out, nullptr);
    RecordSink sink{lane % kLanes, &record};
    size_t n = std::min<size_t>(kLanes, count - base);
    vertices(in + base, n, out + base, &sink);
    if (base + n < count) vertices(in + base + n, count - base - n, out + base + n, nullptr);
}
void GlslInterpreter::runFragmentsRecorded(const ShaderFragmentInput& in, ShaderFragmentOutput& out, int lane,
                                           ShaderRecord& record) {
    RecordSink sink{lane, &record};
    fragments(in, out, &sink);
}

}  // namespace pl::shader
