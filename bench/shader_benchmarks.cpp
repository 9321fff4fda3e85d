// The GLSL interpreter against the C++ twin on lit.frag (and lit.vert), eight
// lanes a batch, in one run: compare BM_LitFragment/interpreter with
// BM_LitFragment/twin (items_per_second = fragments per second; the ratio is
// the interpreter's cost in twin frames). Same uniforms, same varyings: 3
// lights, Blinn-Phong, checker on, as the course's scenes.
//   build/bench/pipelens_shader_benchmarks
#include <benchmark/benchmark.h>

#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "data_paths.h"
#include "model/stage1_vertex.h"
#include "model/stage6_fragment.h"
#include "shader/lit_program.h"

namespace {

using namespace pl;
using namespace pl::shader;

constexpr int kBatches = 256;  // distinct inputs, cycled, so branch history is not one batch's

struct Inputs {
    FrameUniforms frame;
    MeshUniforms mesh;
    std::vector<VaryingLanes> varyings;
    Inputs() {
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(-1.0f, 1.0f), p(0.0f, 1.0f);
        frame.eyeWorld = {0.5f, 0.3f, 4.0f};
        frame.ambient = {0.02f, 0.02f, 0.03f};
        frame.lightCount = 3;
        for (int i = 0; i < 3; ++i) {
            frame.lightPositionWorld[size_t(i)] = {2.0f * u(rng), 2.0f * u(rng), 3.0f};
            frame.lightPhi[size_t(i)] = glm::vec3(30.0f, 25.0f, 20.0f);
        }
        frame.brdf = Brdf::BlinnPhong;
        mesh.material.checkerCount = 4.0f;
        varyings.resize(kBatches);
        for (VaryingLanes& v : varyings)
            for (int l = 0; l < kLanes; ++l) {
                for (int k = 0; k < 3; ++k) v[size_t(k)][l] = u(rng);
                v[3][l] = 0.1f * u(rng);
                v[4][l] = 0.1f * u(rng);
                v[5][l] = 1.0f;
                for (int k = 6; k < 10; ++k) v[size_t(k)][l] = p(rng);
                for (int k = 10; k < 12; ++k) v[size_t(k)][l] = p(rng);
            }
    }
};

const Inputs& inputs() {
    static Inputs in;
    return in;
}

void BM_LitFragmentTwin(benchmark::State& state) {
    const Inputs& in = inputs();
    RenderSettings settings;
    size_t i = 0;
    for (auto _ : state) {
        Vec3<FloatLanes> radiance;
        runFragmentShaderLanes(in.varyings[i++ % kBatches], in.frame, in.mesh.material, settings, radiance);
        benchmark::DoNotOptimize(radiance);
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * kLanes);
}

void BM_LitFragmentInterpreter(benchmark::State& state) {
    const Inputs& in = inputs();
    auto made = makeLitInterpreter(shaderDir(), RenderSettings{});
    if (!made) {
        state.SkipWithError(made.error().message().c_str());
        return;
    }
    GlslInterpreter& lit = **made;
    setLitUniforms(lit, in.frame, in.mesh);
    ShaderFragmentInput fin;
    fin.covered = IntLanes{} - 1;
    fin.frontFacing = IntLanes{} - 1;
    ShaderFragmentOutput out;
    size_t i = 0;
    for (auto _ : state) {
        fin.varyings = in.varyings[i++ % kBatches].data();
        lit.runFragments(fin, out);
        benchmark::DoNotOptimize(out.color[0][0]);
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * kLanes);
    state.counters["instructions"] = double(lit.fragmentProgram().code.size());
    state.counters["registers"] = double(lit.fragmentProgram().registerCount);
}

void BM_LitVertexTwin(benchmark::State& state) {
    const Inputs& in = inputs();
    RenderSettings settings;
    VertexInput v{{0.1f, 0.2f, 0.3f}, {0.0f, 0.0f, 1.0f}, {1, 1, 1, 1}, {0.5f, 0.5f}};
    for (auto _ : state) {
        for (int l = 0; l < kLanes; ++l) {
            VertexOutput o = runVertexShader(v, in.frame, in.mesh, settings);
            benchmark::DoNotOptimize(o);
        }
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * kLanes);
}

void BM_LitVertexInterpreter(benchmark::State& state) {
    const Inputs& in = inputs();
    auto made = makeLitInterpreter(shaderDir(), RenderSettings{});
    if (!made) {
        state.SkipWithError(made.error().message().c_str());
        return;
    }
    GlslInterpreter& lit = **made;
    setLitUniforms(lit, in.frame, in.mesh);
    std::vector<ShaderVertexInput> vin(kLanes);
    for (ShaderVertexInput& v : vin) {
        v.attributes[0] = {0.1f, 0.2f, 0.3f, 1.0f};
        v.attributes[1] = {0.0f, 0.0f, 1.0f, 1.0f};
        v.attributes[2] = {1, 1, 1, 1};
        v.attributes[3] = {0.5f, 0.5f, 0.0f, 1.0f};
    }
    std::vector<ShaderVertexOutput> out(kLanes);
    for (auto _ : state) {
        lit.runVertices(vin.data(), vin.size(), out.data());
        benchmark::DoNotOptimize(out[0].position);
    }
    state.SetItemsProcessed(int64_t(state.iterations()) * kLanes);
}

}  // namespace

BENCHMARK(BM_LitFragmentTwin);
BENCHMARK(BM_LitFragmentInterpreter);
BENCHMARK(BM_LitVertexTwin);
BENCHMARK(BM_LitVertexInterpreter);
BENCHMARK_MAIN();
