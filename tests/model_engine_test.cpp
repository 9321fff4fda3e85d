// The model engine as a whole: recording changes nothing in the image, the
// frame-wide summaries account for every fragment, and the output does not
// depend on the thread count (tiles are shaded in submission order).
#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "model/model_engine.h"
#include "scene/builtin_scenes.h"

using namespace pl;

namespace {
Scene scene(const char* id) {
    auto s = loadScene(id);
    EXPECT_TRUE(s.ok());
    return *s;
}
RenderSettings sized(int w, int h, int threads) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    s.threads = threads;
    return s;
}
}  // namespace

TEST(ModelEngine, ResultDoesNotDependOnThreadCount) {
    for (const char* id : {"sphere", "checker-plane", "cube"}) {
        Scene sc = scene(id);
        auto one = renderModel(sc, sized(400, 300, 1), TraceRequest::frame(200, 150));
        auto two = renderModel(sc, sized(400, 300, 2), TraceRequest::frame(200, 150));
        auto five = renderModel(sc, sized(400, 300, 5), TraceRequest::frame(200, 150));
        ASSERT_TRUE(one.ok() && two.ok() && five.ok());
        EXPECT_EQ(one->frame.rgba8, two->frame.rgba8) << id;
        EXPECT_EQ(one->frame.depth24, two->frame.depth24) << id;
        EXPECT_EQ(one->frame.rgba8, five->frame.rgba8) << id;
        ASSERT_EQ(one->trace.frameFragments.size(), two->trace.frameFragments.size());
        for (size_t i = 0; i < one->trace.frameFragments.size(); ++i) {
            const FragmentSummary& a = one->trace.frameFragments[i];
            const FragmentSummary& b = two->trace.frameFragments[i];
            ASSERT_TRUE(a.primitive == b.primitive && a.x == b.x && a.y == b.y && a.depth24 == b.depth24 &&
                        a.rgba8 == b.rgba8)
                << id << " fragment " << i;
        }
        ASSERT_EQ(one->trace.fragments.size(), two->trace.fragments.size());
        for (size_t i = 0; i < one->trace.fragments.size(); ++i)
            EXPECT_EQ(std::memcmp(&one->trace.fragments[i].varyings, &two->trace.fragments[i].varyings,
                                  sizeof(VaryingValues)), 0);
    }
}

// The worker threads are shared: a render that finds them busy (the front end
// and a study rendering at once) runs on its own thread, with the same result.
TEST(ModelEngine, RendersOnTwoThreadsAtOnceGiveTheSameFrames) {
    Scene sc = scene("sphere");
    auto alone = renderModel(sc, sized(320, 240, 2), TraceRequest::off());
    ASSERT_TRUE(alone.ok());
    std::vector<Frame> frames(8);
    std::thread other([&] {
        for (int i = 0; i < 4; ++i) frames[i] = renderModel(sc, sized(320, 240, 2), TraceRequest::off())->frame;
    });
    for (int i = 4; i < 8; ++i) frames[i] = renderModel(sc, sized(320, 240, 2), TraceRequest::off())->frame;
    other.join();
    for (const Frame& f : frames) {
        EXPECT_EQ(f.rgba8, alone->frame.rgba8);
        EXPECT_EQ(f.depth24, alone->frame.depth24);
    }
}

TEST(ModelEngine, RecordingDoesNotChangeTheImage) {
    Scene sc = scene("sphere");
    auto off = renderModel(sc, sized(320, 240, 2), TraceRequest::off());
    auto pixel = renderModel(sc, sized(320, 240, 2), TraceRequest::pixel(160, 120));
    auto frame = renderModel(sc, sized(320, 240, 2), TraceRequest::frame());
    EXPECT_EQ(off->frame.rgba8, pixel->frame.rgba8);
    EXPECT_EQ(off->frame.rgba8, frame->frame.rgba8);
    EXPECT_EQ(off->frame.depth24, frame->frame.depth24);
    EXPECT_TRUE(off->trace.fragments.empty() && off->trace.frameFragments.empty() && off->trace.vertexCount() == 0);
}

TEST(ModelEngine, FrameSummariesAccountForEveryFragment) {
    Scene sc = scene("sphere");
    RenderSettings s = sized(320, 240, 2);
    auto r = renderModel(sc, s, TraceRequest::frame());
    ASSERT_TRUE(r.ok());
    const Trace& t = r->trace;
    // Replaying the summaries in order with GL_LESS must give the depth buffer,
    // and the last passing fragment's colour must be the pixel's colour.
    PixelBuffer<uint32_t> depth(size_t(s.width) * s.height, 0xFFFFFFu);
    std::vector<std::array<uint8_t, 4>> color(depth.size(), {0, 0, 0, 255});
    uint64_t passed = 0;
    for (const FragmentSummary& f : t.frameFragments) {
        size_t p = size_t(f.y) * s.width + f.x;
        bool pass = f.depth24 < depth[p];
        ASSERT_EQ(pass, f.depthTest == DepthResult::Passed) << f.x << "," << f.y;
        if (pass) {
            depth[p] = f.depth24;
            color[p] = f.rgba8;
            ++passed;
        }
    }
    EXPECT_EQ(passed, t.counts.fragmentsPassedDepth);
    EXPECT_EQ(depth, r->frame.depth24);
    for (size_t p = 0; p < depth.size(); ++p) {
        if (r->frame.coverage[p]) {
            ASSERT_EQ(0, std::memcmp(color[p].data(), &r->frame.rgba8[p * 4], 4)) << p;
        }
    }
    // Per-primitive counts add up to the summaries.
    uint64_t sum = 0;
    for (size_t i_ = 0; i_ < t.primitiveCount(); ++i_) {
        const PrimitiveRecord prim = t.primitive(i_);
        sum += prim.fragmentCount;
    }
    EXPECT_EQ(sum, t.frameFragments.size());
    // A closed sphere seen from outside: about half its fragments lose the depth test.
    EXPECT_GT(t.frameFragments.size(), passed + passed / 2);
}

TEST(ModelEngine, PixelTraceHoldsEveryFragmentAtThePixelFrontToBack) {
    // The centre of the sphere's disc: a front face and a back face reach it.
    Scene sc = scene("sphere");
    RenderSettings s = sized(320, 240, 2);
    auto r = renderModel(sc, s, TraceRequest::pixel(160, 120));
    ASSERT_TRUE(r.ok());
    auto at = r->trace.fragmentsAt(160, 120);
    ASSERT_EQ(at.size(), 2u);
    int passed = 0;
    for (const FragmentRecord* f : at) passed += f->depthTest == DepthResult::Passed;
    EXPECT_GE(passed, 1);
    // The nearer one has the smaller depth and its colour is the pixel's.
    const FragmentRecord* nearer = at[0]->depth24 < at[1]->depth24 ? at[0] : at[1];
    EXPECT_EQ(nearer->depthTest, DepthResult::Passed);
    EXPECT_EQ(0, std::memcmp(nearer->rgba8.data(), r->frame.pixel(160, 120), 4));
    EXPECT_EQ(nearer->shading.lightCount, 2u);
}

// renderModelPixel (stages 4–7 at one pixel, for the GUI's what-ifs) against the
// whole frame's Pixel trace: the same records bit for bit, and the same colour at
// the pixel, on scenes with overlapping, clipped and culled triangles.
TEST(ModelEngine, PixelOnlyRunEqualsTheFramesPixelTrace) {
    int fragmentsCompared = 0, losers = 0;
    for (const char* id : {"sphere", "checker-plane", "cube", "sphere-10k"}) {
        Scene sc = scene(id);
        RenderSettings s = sized(320, 240, 2);
        for (auto [x, y] : {std::pair{160, 120}, {10, 5}, {200, 90}, {319, 239}, {0, 0}, {95, 170}}) {
            auto full = renderModel(sc, s, TraceRequest::pixel(x, y));
            auto only = renderModelPixel(sc, s, x, y);
            ASSERT_TRUE(full.ok() && only.ok()) << id;
            const Trace &a = full->trace, &b = only->trace;
            EXPECT_TRUE((b.vertexCount() == 0)) << id;  // no vertex records: not what it is for
            ASSERT_EQ(a.primitiveCount(), b.primitiveCount()) << id << " " << x << "," << y;
            for (size_t p = 0; p < a.primitiveCount(); ++p) {
                EXPECT_EQ(a.primitive(p).triangle, b.primitive(p).triangle);
                EXPECT_EQ(a.primitive(p).fragmentCount, b.primitive(p).fragmentCount);
            }
            ASSERT_EQ(a.fragments.size(), b.fragments.size()) << id << " " << x << "," << y;
            ASSERT_EQ(a.lightTerms.size(), b.lightTerms.size());
            for (size_t i = 0; i < a.fragments.size(); ++i) {
                const FragmentRecord &f = a.fragments[i], &g = b.fragments[i];
                EXPECT_EQ(f.primitive, g.primitive);
                EXPECT_EQ(f.depth24, g.depth24);
                EXPECT_EQ(f.depth24Before, g.depth24Before);
                EXPECT_EQ(f.depthTest, g.depthTest);
                EXPECT_EQ(f.rgba8, g.rgba8);
                EXPECT_EQ(0, std::memcmp(f.varyings.data(), g.varyings.data(), sizeof f.varyings));
                EXPECT_EQ(0, std::memcmp(&f.fragCoord, &g.fragCoord, sizeof f.fragCoord));
                EXPECT_EQ(0, std::memcmp(&f.baryPerspective, &g.baryPerspective, sizeof f.baryPerspective));
                ++fragmentsCompared;
                losers += f.depthTest == DepthResult::Failed;
            }
            EXPECT_EQ(0, std::memcmp(full->frame.pixel(x, y), only->frame.pixel(x, y), 4)) << id << " " << x << "," << y;
        }
    }
    // The comparison saw fragments, depth-test losers among them.
    EXPECT_GT(fragmentsCompared, 10);
    EXPECT_GT(losers, 0);
    EXPECT_FALSE(renderModelPixel(scene("sphere"), sized(64, 48, 1), 64, 0).ok());
}

TEST(ModelEngine, RejectsAbsurdSizes) {
    Scene sc = scene("triangle");
    EXPECT_FALSE(renderModel(sc, sized(0, 10, 1), TraceRequest::off()).ok());
    EXPECT_FALSE(renderModel(sc, sized(100000, 10, 1), TraceRequest::off()).ok());
}

// The frame's buffers come uninitialised and the tile jobs write the clear
// (issue 16): every pixel no fragment reached must still hold glClear's
// values — the clear colour, depth 2^24 − 1, no coverage — at a size that is
// no multiple of the tile, for one and two threads. A large frame drawn and
// freed first leaves drawn bytes in the memory the next frame may reuse.
TEST(ModelEngine, UncoveredPixelsHoldTheClear) {
    for (int threads : {1, 2}) {
        ASSERT_TRUE(renderModel(scene("checker-plane"), sized(1280, 720, threads), TraceRequest::off()).ok());
        Scene sc = scene("triangle");
        sc.clearColor = glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);  // unorm8 (255, 0, 0, 255)
        auto r = renderModel(sc, sized(333, 211, threads), TraceRequest::off());
        ASSERT_TRUE(r.ok());
        const Frame& f = r->frame;
        ASSERT_EQ(f.depth24.size(), size_t(333) * 211);
        size_t covered = 0;
        for (size_t p = 0; p < f.depth24.size(); ++p) {
            if (f.coverage[p] == 1) {
                ++covered;
                ASSERT_LT(f.depth24[p], 0xFFFFFFu) << p;
                continue;
            }
            ASSERT_EQ(f.coverage[p], 0) << p;
            ASSERT_EQ(f.depth24[p], 0xFFFFFFu) << p;
            const uint8_t red[4] = {255, 0, 0, 255};
            ASSERT_EQ(std::memcmp(&f.rgba8[4 * p], red, 4), 0) << p;
        }
        EXPECT_GT(covered, 1000u);
        EXPECT_LT(covered, f.depth24.size() / 2);
    }
}

// The engine keeps its stages' buffers from render to render (FrameScratch in
// model_engine.cpp): a frame must not depend on what the one before left in
// them. Each render below is drawn again after others that fill the buffers
// differently (more meshes and triangles, another size and tile grid, a frame
// trace's sinks, another thread count) and must come out the same, counts too.
TEST(ModelEngine, FramesDoNotDependOnTheRendersBeforeThem) {
    struct Case {
        const char* id;
        int w, h, threads;
        TraceRequest request;
    };
    const Case cases[] = {{"cube", 333, 211, 2, TraceRequest::off()},
                          {"sphere-10k", 640, 480, 5, TraceRequest::frame(320, 240)},
                          {"checker-plane", 200, 150, 1, TraceRequest::pixel(100, 75)},
                          {"sphere", 400, 300, 2, TraceRequest::frame(200, 150)}};
    std::vector<RenderResult> first;
    for (const Case& c : cases) {
        auto r = renderModel(scene(c.id), sized(c.w, c.h, c.threads), c.request);
        ASSERT_TRUE(r.ok()) << c.id;
        first.push_back(std::move(*r));
    }
    // In the other order, so each follows a different render than the first time.
    for (size_t k = std::size(cases); k-- > 0;) {
        const Case& c = cases[k];
        auto again = renderModel(scene(c.id), sized(c.w, c.h, c.threads), c.request);
        ASSERT_TRUE(again.ok()) << c.id;
        const RenderResult& a = first[k];
        EXPECT_EQ(a.frame.rgba8, again->frame.rgba8) << c.id;
        EXPECT_EQ(a.frame.depth24, again->frame.depth24) << c.id;
        EXPECT_EQ(a.frame.coverage, again->frame.coverage) << c.id;
        EXPECT_EQ(std::memcmp(&a.trace.counts, &again->trace.counts, sizeof(Trace::Counts)), 0) << c.id;
        EXPECT_EQ(a.trace.primitiveCount(), again->trace.primitiveCount()) << c.id;
        EXPECT_EQ(a.trace.fragments.size(), again->trace.fragments.size()) << c.id;
        ASSERT_EQ(a.trace.frameFragments.size(), again->trace.frameFragments.size()) << c.id;
        for (size_t i = 0; i < a.trace.frameFragments.size(); ++i) {
            const FragmentSummary& x = a.trace.frameFragments[i];
            const FragmentSummary& y = again->trace.frameFragments[i];
            ASSERT_TRUE(x.primitive == y.primitive && x.x == y.x && x.y == y.y && x.depth24 == y.depth24 &&
                        x.rgba8 == y.rgba8)
                << c.id << " fragment " << i;
        }
    }
}
