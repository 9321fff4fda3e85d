// drawWithShaders' generic path against llvmpipe: hand-written C++ executors
// (this file) and the same shaders in GLSL (drawn by GlRawDrawer), on random
// triangles many of which cross clip planes. Asserted: the same coverage, equal
// 24-bit depth, colour within 1/255 (the maximum seen is printed).
//
// The shaders keep their arithmetic exact where they can (products by powers of
// two, sums of two values) so that a difference would come from the fixed stages,
// not from the order llvmpipe evaluates an expression in.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <random>

#include "gl/gl_raw_draw.h"
#include "model/shader_draw.h"

using namespace pl;

namespace {

// A ShaderExecutor made of two functions: one vertex at a time, eight fragments at a time.
class TestShader final : public ShaderExecutor {
public:
    using VertexFn = std::function<void(const ShaderVertexInput&, ShaderVertexOutput&)>;
    using FragmentFn = std::function<void(const ShaderFragmentInput&, ShaderFragmentOutput&)>;
    TestShader(VaryingLayout layout, VertexFn vertex, FragmentFn fragment, bool discards = false,
               bool writesDepth = false)
        : layout_(std::move(layout)), vertex_(std::move(vertex)), fragment_(std::move(fragment)),
          discards_(discards), writesDepth_(writesDepth) {}
    const VaryingLayout& varyingLayout() const override { return layout_; }
    uint32_t attributesRead() const override { return 3u; }
    uint32_t colorOutputsWritten() const override { return 1u; }
    bool writesFragDepth() const override { return writesDepth_; }
    bool usesDiscard() const override { return discards_; }
    void runVertices(const ShaderVertexInput* in, size_t count, ShaderVertexOutput* out) override {
        for (size_t i = 0; i < count; ++i) {
            out[i].varyings.assign(size_t(layout_.floatCount), 0.0f);
            vertex_(in[i], out[i]);
        }
    }
    void runFragments(const ShaderFragmentInput& in, ShaderFragmentOutput& out) override { fragment_(in, out); }

private:
    VaryingLayout layout_;
    VertexFn vertex_;
    FragmentFn fragment_;
    bool discards_, writesDepth_;
};

VaryingLayout layoutOf(const std::vector<VaryingSlot>& slots) {
    VaryingLayout layout;
    layout.slots = slots;
    for (const VaryingSlot& s : slots) layout.floatCount = std::max(layout.floatCount, s.offset + s.components);
    return layout;
}

float bitsAsFloat(int32_t i) {
    float f;
    std::memcpy(&f, &i, 4);
    return f;
}
IntLanes floatLanesAsInt(FloatLanes f) {
    IntLanes i;
    std::memcpy(&i, &f, sizeof i);
    return i;
}

// Random triangles in clip space: w in [0.4, 2], x, y, z up to ±1.5 w (so about
// half cross a plane), and random colours (attribute 1).
RawTriangles randomTriangles(uint32_t seed, int count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), coord(-1.5f, 1.5f), w(0.4f, 2.0f);
    RawTriangles t;
    for (int i = 0; i < 3 * count; ++i) {
        const float wi = w(rng);
        t.posClip.push_back({coord(rng) * wi, coord(rng) * wi, coord(rng) * wi, wi});
        t.color.push_back({unit(rng), unit(rng), unit(rng), unit(rng)});
    }
    return t;
}

struct Agreement {
    size_t covered = 0;
    int maxDelta = 0;
};

// Draw with both engines and compare; returns what was seen.
Agreement drawBoth(TestShader& shader, const std::string& vs, const std::string& fs, const RawTriangles& tris,
                   int width, int height, ProvokingVertex provoking = ProvokingVertex::Last, bool frontFaceCcw = true,
                   CullMode cull = CullMode::None) {
    Agreement a;
    static std::unique_ptr<GlRawDrawer> drawer = [] {
        auto made = GlRawDrawer::createHeadless();
        return made ? std::move(*made) : nullptr;
    }();
    if (!drawer) return a;
    RawDrawOptions options;
    options.width = width;
    options.height = height;
    options.target = RawTarget::Rgba8;
    options.depthTest = true;
    options.provoking = provoking;
    options.frontFaceCcw = frontFaceCcw;
    options.cull = cull;
    options.vertexShader = vs;
    options.fragmentShader = fs;
    Expected<RawImage> gl = drawer->draw(tris, options);
    EXPECT_TRUE(gl.ok()) << (gl.ok() ? "" : gl.error().message());
    if (!gl.ok()) return a;

    ShaderDrawCall call;
    for (size_t i = 0; i < tris.posClip.size(); ++i) {
        ShaderVertexInput in;
        in.attributes[0] = tris.posClip[i];
        in.attributes[1] = tris.color[i];
        in.vertexId = int32_t(i);
        call.vertices.push_back(in);
    }
    RenderSettings settings;
    settings.provoking = provoking;
    settings.cull = cull;
    ShaderDrawState state;
    state.frontFaceCcw = frontFaceCcw;
    Frame frame;
    frame.resize(width, height);  // colour (0, 0, 0, 0), depth 1: as GL's clear
    drawWithShaders(call, shader, state, settings, frame);

    size_t coverageDiff = 0, depthDiff = 0, colourOver = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const size_t p = size_t(y) * width + x;
            const bool glCovered = gl->fragmentCount(x, y) > 0;
            if (glCovered != (frame.coverage[p] != 0)) {
                if (++coverageDiff <= 5) ADD_FAILURE() << "coverage differs at (" << x << ", " << y << "): gl " << glCovered;
                continue;
            }
            if (gl->depth24[p] != frame.depth24[p] && ++depthDiff <= 5)
                ADD_FAILURE() << "depth24 at (" << x << ", " << y << "): gl " << gl->depth24[p] << ", model "
                              << frame.depth24[p];
            a.covered += glCovered;
            for (int c = 0; c < 4; ++c) {
                const int d = std::abs(int(gl->texel8(x, y)[c]) - int(frame.rgba8[p * 4 + c]));
                a.maxDelta = std::max(a.maxDelta, d);
                if (d > 1 && ++colourOver <= 5)
                    ADD_FAILURE() << "channel " << c << " at (" << x << ", " << y << "): gl " << int(gl->texel8(x, y)[c])
                                  << ", model " << int(frame.rgba8[p * 4 + c]);
            }
        }
    EXPECT_EQ(coverageDiff, 0u);
    EXPECT_EQ(depthDiff, 0u);
    EXPECT_EQ(colourOver, 0u);
    return a;
}

#define SKIP_WITHOUT_GL()                                                              \
    do {                                                                               \
        static const bool haveGl = bool(GlRawDrawer::createHeadless());                \
        if (!haveGl) GTEST_SKIP() << "no OpenGL context (OSMesa) on this machine";     \
    } while (0)

// 1, 2 and 4-component varyings with each qualifier, a flat int, gl_FrontFacing.
const char* kQualifiersVs = R"(layout(location = 0) in vec4 inPosClip;
layout(location = 1) in vec4 inColor;
smooth out float s1;
noperspective out vec2 n2;
flat out vec4 f4;
smooth out vec4 s4;
flat out int fi;
noperspective out float n1;
smooth out vec2 s2;
flat out float f1;
void main() {
    s1 = inColor.x; n2 = inColor.yz; f4 = inColor; s4 = inColor.wzyx; fi = int(inColor.w * 1000.0);
    n1 = inColor.w; s2 = inColor.zx; f1 = inColor.y;
    gl_Position = inPosClip;
}
)";
const char* kQualifiersFs = R"(smooth in float s1;
noperspective in vec2 n2;
flat in vec4 f4;
smooth in vec4 s4;
flat in int fi;
noperspective in float n1;
smooth in vec2 s2;
flat in float f1;
layout(location = 0) out vec4 fragColor;
void main() {
    fragColor = vec4(s1 * 0.5 + s4.y * 0.5,
                     n2.x * 0.5 + n2.y * 0.5,
                     f4.z * 0.5 + float(fi % 256) / 512.0,
                     gl_FrontFacing ? s2.x * 0.5 + s2.y * 0.25 : n1 * 0.5 + f1 * 0.25);
}
)";

TestShader qualifiersShader() {
    // The fragment shader's declaration order: s1, n2, f4, s4, fi, n1, s2, f1.
    VaryingLayout layout = layoutOf({{"s1", 0, 1, Qualifier::Smooth, false},
                                     {"n2", 1, 2, Qualifier::NoPerspective, false},
                                     {"f4", 3, 4, Qualifier::Flat, false},
                                     {"s4", 7, 4, Qualifier::Smooth, false},
                                     {"fi", 11, 1, Qualifier::Flat, true},
                                     {"n1", 12, 1, Qualifier::NoPerspective, false},
                                     {"s2", 13, 2, Qualifier::Smooth, false},
                                     {"f1", 15, 1, Qualifier::Flat, false}});
    return TestShader(
        layout,
        [](const ShaderVertexInput& in, ShaderVertexOutput& out) {
            const glm::vec4 c = in.attributes[1];
            float* v = out.varyings.data();
            v[0] = c.x;
            v[1] = c.y, v[2] = c.z;
            v[3] = c.x, v[4] = c.y, v[5] = c.z, v[6] = c.w;
            v[7] = c.w, v[8] = c.z, v[9] = c.y, v[10] = c.x;
            v[11] = bitsAsFloat(int32_t(c.w * 1000.0f));
            v[12] = c.w;
            v[13] = c.z, v[14] = c.x;
            v[15] = c.y;
            out.position = in.attributes[0];
        },
        [](const ShaderFragmentInput& in, ShaderFragmentOutput& out) {
            const FloatLanes* v = in.varyings;
            const IntLanes fi = floatLanesAsInt(v[11]);
            const FloatLanes half = splat<FloatLanes>(0.5f), quarter = splat<FloatLanes>(0.25f);
            out.color[0][0] = v[0] * half + v[8] * half;
            out.color[0][1] = v[1] * half + v[2] * half;
            out.color[0][2] = v[5] * half + __builtin_convertvector(fi % 256, FloatLanes) / 512.0f;
            out.color[0][3] = in.frontFacing ? v[13] * half + v[14] * quarter : v[12] * half + v[15] * quarter;
        });
}

TEST(ShaderDrawGl, EveryQualifierAndComponentCount) {
    SKIP_WITHOUT_GL();
    TestShader shader = qualifiersShader();
    int maxDelta = 0;
    size_t covered = 0;
    for (uint32_t seed = 1; seed <= 6; ++seed) {
        const ProvokingVertex provoking = seed % 2 ? ProvokingVertex::Last : ProvokingVertex::First;
        const bool ccw = seed % 3 != 0;
        const CullMode cull = seed == 4 ? CullMode::Back : seed == 5 ? CullMode::Front : CullMode::None;
        SCOPED_TRACE("seed " + std::to_string(seed));
        Agreement a = drawBoth(shader, kQualifiersVs, kQualifiersFs, randomTriangles(seed, 24), 101, 75, provoking,
                               ccw, cull);
        maxDelta = std::max(maxDelta, a.maxDelta);
        covered += a.covered;
    }
    std::printf("qualifiers: %zu covered pixels, max |delta| %d/255\n", covered, maxDelta);
    EXPECT_GT(covered, 5000u);
}

// Discard by a pattern of window coordinates.
const char* kPassVs = R"(layout(location = 0) in vec4 inPosClip;
layout(location = 1) in vec4 inColor;
smooth out vec4 color;
void main() { color = inColor; gl_Position = inPosClip; }
)";

VaryingLayout colorLayout() { return layoutOf({{"color", 0, 4, Qualifier::Smooth, false}}); }
void passVertex(const ShaderVertexInput& in, ShaderVertexOutput& out) {
    for (int c = 0; c < 4; ++c) out.varyings[size_t(c)] = in.attributes[1][c];
    out.position = in.attributes[0];
}

TEST(ShaderDrawGl, DiscardByPattern) {
    SKIP_WITHOUT_GL();
    const char* fs = R"(smooth in vec4 color;
layout(location = 0) out vec4 fragColor;
void main() {
    if (((int(gl_FragCoord.x) ^ int(gl_FragCoord.y)) & 3) == 1) discard;
    fragColor = color;
}
)";
    TestShader shader(
        colorLayout(), passVertex,
        [](const ShaderFragmentInput& in, ShaderFragmentOutput& out) {
            out.discarded = ((in.x ^ in.y) & 3) == 1;
            for (int c = 0; c < 4; ++c) out.color[0][c] = in.varyings[c];
        },
        /*discards=*/true);
    int maxDelta = 0;
    size_t covered = 0;
    for (uint32_t seed = 11; seed <= 14; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        Agreement a = drawBoth(shader, kPassVs, fs, randomTriangles(seed, 24), 96, 70);
        maxDelta = std::max(maxDelta, a.maxDelta);
        covered += a.covered;
    }
    std::printf("discard: %zu covered pixels, max |delta| %d/255\n", covered, maxDelta);
    EXPECT_GT(covered, 3000u);
}

// gl_FragDepth from the window position, below 0 and above 1 in parts of the
// frame (clamped), exact in float; the late depth test decides by it.
TEST(ShaderDrawGl, WritesFragDepth) {
    SKIP_WITHOUT_GL();
    // The colour is flat here: a value copied, not interpolated, so that the
    // depth each engine computes from it is the same to the bit.
    const char* vs = R"(layout(location = 0) in vec4 inPosClip;
layout(location = 1) in vec4 inColor;
flat out vec4 color;
void main() { color = inColor; gl_Position = inPosClip; }
)";
    const char* fs = R"(flat in vec4 color;
layout(location = 0) out vec4 fragColor;
void main() {
    gl_FragDepth = (gl_FragCoord.x - 8.0) / 32.0 + gl_FragCoord.y / 8192.0 - color.x * 0.25;
    fragColor = color;
}
)";
    TestShader shader(
        layoutOf({{"color", 0, 4, Qualifier::Flat, false}}), passVertex,
        [](const ShaderFragmentInput& in, ShaderFragmentOutput& out) {
            const FloatLanes x = __builtin_convertvector(in.x, FloatLanes) + 0.5f;
            const FloatLanes y = __builtin_convertvector(in.y, FloatLanes) + 0.5f;
            out.fragDepth = (x - 8.0f) / 32.0f + y / 8192.0f - in.varyings[0] * 0.25f;
            for (int c = 0; c < 4; ++c) out.color[0][c] = in.varyings[c];
        },
        false, /*writesDepth=*/true);
    int maxDelta = 0;
    size_t covered = 0;
    for (uint32_t seed = 21; seed <= 24; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        Agreement a = drawBoth(shader, vs, fs, randomTriangles(seed, 24), 64, 48);
        maxDelta = std::max(maxDelta, a.maxDelta);
        covered += a.covered;
    }
    std::printf("gl_FragDepth: %zu covered pixels, max |delta| %d/255\n", covered, maxDelta);
    EXPECT_GT(covered, 1000u);
}

// Differences inside a 2×2 quad: dFdxFine = right − left on each row,
// dFdyFine = upper − lower in each column (GL window y, up).
TEST(ShaderDrawGl, QuadDifferences) {
    SKIP_WITHOUT_GL();
    const char* fs = R"(smooth in vec4 color;
layout(location = 0) out vec4 fragColor;
void main() {
    fragColor = vec4(dFdxFine(color.x) * 8.0 + 0.5, dFdyFine(color.y) * 8.0 + 0.5, color.z, 1.0);
}
)";
    TestShader shader(colorLayout(), passVertex, [](const ShaderFragmentInput& in, ShaderFragmentOutput& out) {
        const FloatLanes& cx = in.varyings[0];
        const FloatLanes& cy = in.varyings[1];
        FloatLanes dx, dy;
        for (int lane = 0; lane < kLanes; ++lane) {
            const int quad = lane & ~3, corner = lane & 3;
            const int left = quad + (corner & 2), lower = quad + (corner & 1);
            dx[lane] = cx[left + 1] - cx[left];
            dy[lane] = cy[lower + 2] - cy[lower];
        }
        out.color[0][0] = dx * 8.0f + 0.5f;
        out.color[0][1] = dy * 8.0f + 0.5f;
        out.color[0][2] = in.varyings[2];
        out.color[0][3] = splat<FloatLanes>(1.0f);
    });
    int maxDelta = 0;
    size_t covered = 0;
    for (uint32_t seed = 31; seed <= 34; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        Agreement a = drawBoth(shader, kPassVs, fs, randomTriangles(seed, 16), 80, 61);
        maxDelta = std::max(maxDelta, a.maxDelta);
        covered += a.covered;
    }
    std::printf("quad differences: %zu covered pixels, max |delta| %d/255\n", covered, maxDelta);
    EXPECT_GT(covered, 2000u);
}

}  // namespace
