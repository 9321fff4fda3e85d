// The Line by line view (issue 14, item 2) as data: the pick recorded on the
// interpreter (gui/line_record.h) and laid out by line (gui/line_view.h).
// tests/data/shaders/loop_nan.* has every value driven by gl_FragCoord, so the
// rows are checked against numbers worked out by hand from its source; the
// course's pair against β = φ / (4π |Y − X|²) and against GL's probe.
#include <gtest/gtest.h>

#include <cmath>

#include "gui/line_record.h"
#include "gui/line_view.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"
#include "scene/procedural.h"
#include "shared_gl_engine.h"

namespace pl::gui {
namespace {

const std::string kShaders = std::string(PIPELENS_TEST_DATA) + "/shaders/";

// A quad over the whole 64×64 viewport (loop_nan.vert passes positions as clip
// coordinates): triangles (0, 1, 2) below the diagonal, (0, 2, 3) above it.
Scene quadScene() {
    auto scene = loadScene("triangle");
    EXPECT_TRUE(scene.ok());
    scene->meshes = {makeTriangles({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}, {0, 1, 2, 0, 2, 3})};
    return std::move(*scene);
}

RenderSettings small(int w, int h) {
    RenderSettings s;
    s.width = w;
    s.height = h;
    return s;
}

std::optional<ShaderPairFiles> loopNanPair() {
    auto pair = readShaderPair(kShaders + "loop_nan.vert", kShaders + "loop_nan.frag");
    EXPECT_TRUE(pair.ok()) << pair.error().message();
    return *pair;
}

// The row whose source line contains `text` (the first such).
const LineRow* rowWith(const LineView& view, const std::string& text) {
    for (const LineSection& s : view.sections)
        for (const LineRow& r : s.rows)
            if (r.text.find(text) != std::string::npos) return &r;
    return nullptr;
}

// The values of `name` assigned on the row holding `text`, in execution order.
std::vector<std::vector<double>> valuesAt(const LineView& view, const std::string& text, const std::string& name) {
    std::vector<std::vector<double>> out;
    const LineRow* row = rowWith(view, text);
    EXPECT_NE(row, nullptr) << text;
    if (row)
        for (const LineValue& v : row->values)
            if (v.name == name) out.push_back(v.values);
    return out;
}

const LineLoop* loopAt(const LineView& view, const std::string& statement) {
    const LineRow* row = rowWith(view, statement);
    if (!row || row->loop < 0) return nullptr;
    return &view.loops[size_t(row->loop)];
}

using V = std::vector<std::vector<double>>;

// At pixel (20, 30): gl_FragCoord = (20.5, 30.5, z, 1/w). By hand from loop_nan.frag:
//   x = 20.5; term = 20.5·(i+1) = 20.5, 41, 61.5; sum = 20.5, 61.5, 123;
//   grid += (2a + b)·30.5: (a, b) = (0,0) 0, (0,1) 30.5, (1,0) 91.5, (1,1) 183;
//   root = sqrt(123 − 1000) = NaN, so shade = 0.25; 20.5 ≥ 8: no discard;
//   fragColor = (fract(123/64), 0.25, fract(183/256), 1) = (0.921875, 0.25, 0.71484375, 1).
// gl_Position = (x, y, 0.5, 1): z_window = 0.5·0.5 + 0.5 = 0.75 (§13.8, depth range [0, 1]), 1/w = 1.
TEST(LineView, LoopNanShaderAgainstAHandComputation) {
    const Scene scene = quadScene();
    LineShaderCache cache;
    const LineRecord rec = recordLineAt(scene, small(64, 64), 20, 30, loopNanPair(), cache);
    ASSERT_TRUE(rec.error.empty()) << rec.error;
    EXPECT_FALSE(rec.litPair);
    ASSERT_EQ(rec.fragments.size(), 1u);
    const RecordedFragment& f = rec.fragments[0];
    EXPECT_EQ(f.fragCoordZ, 0.75f);
    EXPECT_EQ(f.fragCoordW, 1.0f);
    EXPECT_FALSE(f.discarded);
    EXPECT_EQ(f.color, glm::vec4(0.921875f, 0.25f, 0.71484375f, 1.0f));

    LineViewInputs in;
    in.record = &rec;
    LineView view = buildLineView(in);
    ASSERT_TRUE(view.haveRecord);
    ASSERT_EQ(view.sections.size(), 1u);
    EXPECT_EQ(view.sections[0].name, "loop_nan.frag");  // the tab shows the file name
    EXPECT_NE(view.glNote.find("no per-line values"), std::string::npos) << "a user's pair: GL reports none";
    bool sawFragCoord = false;
    for (const auto& [label, value] : view.header)
        if (label == "gl_FragCoord") sawFragCoord = value == "(20.5, 30.5, 0.75, 1)";
    EXPECT_TRUE(sawFragCoord);

    EXPECT_EQ(valuesAt(view, "float x = gl_FragCoord.x", "x"), (V{{20.5}}));
    // Three loops: i (3 iterations), a (2), b (2 in each a).
    ASSERT_EQ(view.loops.size(), 3u);
    const LineLoop* loopI = loopAt(view, "for (int i");
    const LineLoop* loopA = loopAt(view, "for (int a");
    const LineLoop* loopB = loopAt(view, "for (int b");
    ASSERT_TRUE(loopI && loopA && loopB);
    EXPECT_EQ(loopI->iterations, 3);
    EXPECT_EQ(loopA->iterations, 2);
    EXPECT_EQ(loopB->iterations, 2);
    // Iteration 0 of every loop is shown first.
    EXPECT_EQ(valuesAt(view, "float term", "term"), (V{{20.5}}));
    EXPECT_EQ(valuesAt(view, "sum += term", "sum"), (V{{20.5}}));
    EXPECT_EQ(valuesAt(view, "grid += float", "grid"), (V{{0.0}}));

    // Other iterations, chosen per loop.
    const LoopSite siteI = loopI->site, siteA = loopA->site, siteB = loopB->site;
    in.state.iterations[siteI] = 2;
    in.state.iterations[siteA] = 1;
    in.state.iterations[siteB] = 0;
    view = buildLineView(in);
    EXPECT_EQ(valuesAt(view, "float term", "term"), (V{{61.5}}));
    EXPECT_EQ(valuesAt(view, "sum += term", "sum"), (V{{123.0}}));
    EXPECT_EQ(valuesAt(view, "grid += float", "grid"), (V{{91.5}}));
    in.state.iterations[siteB] = 1;
    view = buildLineView(in);
    EXPECT_EQ(valuesAt(view, "grid += float", "grid"), (V{{183.0}}));
    in.state.iterations[siteA] = 0;
    view = buildLineView(in);
    EXPECT_EQ(valuesAt(view, "grid += float", "grid"), (V{{30.5}}));
    in.state.iterations[siteI] = 7;  // more than ran: the last is shown
    view = buildLineView(in);
    EXPECT_EQ(loopAt(view, "for (int i")->shown, 2);

    // The NaN, marked where it first appears, and what follows from it.
    const LineRow* rootRow = rowWith(view, "float root = sqrt");
    ASSERT_NE(rootRow, nullptr);
    ASSERT_EQ(rootRow->values.size(), 1u);
    EXPECT_TRUE(std::isnan(rootRow->values[0].values[0]));
    EXPECT_TRUE(rootRow->values[0].nonFinite);
    EXPECT_TRUE(rootRow->values[0].firstNonFinite);
    EXPECT_EQ(rootRow->values[0].text, "NaN");
    ASSERT_TRUE(view.firstNonFiniteStep.has_value());
    EXPECT_EQ(*view.firstNonFiniteStep, rootRow->values[0].step);
    EXPECT_EQ(valuesAt(view, "float shade", "shade"), (V{{0.25}}));
    EXPECT_FALSE(view.discardStep.has_value());
    EXPECT_TRUE(rowWith(view, "discard;")->values.empty());
    EXPECT_EQ(valuesAt(view, "fragColor = vec4", "fragColor"), (V{{0.921875, 0.25, 0.71484375, 1.0}}));

    // The vertex shader on the triangle's corners: above the diagonal (20.5 < 30.5),
    // so triangle (0, 2, 3), whose positions come back as (x, y, 0.5, 1).
    in.state = LineViewState{};
    in.state.vertexStage = true;
    const glm::vec2 corners[] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    ASSERT_EQ(f.vertices, (std::array<uint32_t, 3>{0, 2, 3}));
    for (int c = 0; c < 3; ++c) {
        in.state.corner = c;
        view = buildLineView(in);
        ASSERT_TRUE(view.haveRecord);
        const glm::vec2 p = corners[f.vertices[size_t(c)]];
        EXPECT_EQ(valuesAt(view, "vec4 posClip = vec4", "posClip"), (V{{p.x, p.y, 0.5, 1.0}})) << "corner " << c;
        EXPECT_EQ(valuesAt(view, "gl_Position = posClip", "gl_Position"), (V{{p.x, p.y, 0.5, 1.0}}));
    }
}

// At pixel (3, 30), gl_FragCoord.x = 3.5 < 8: the fragment is discarded at the
// discard statement, which the view marks; its sum is 3.5·6 = 21, root NaN.
TEST(LineView, DiscardMarkedAtItsLine) {
    const Scene scene = quadScene();
    LineShaderCache cache;
    const LineRecord rec = recordLineAt(scene, small(64, 64), 3, 30, loopNanPair(), cache);
    ASSERT_TRUE(rec.error.empty()) << rec.error;
    ASSERT_EQ(rec.fragments.size(), 1u);
    EXPECT_TRUE(rec.fragments[0].discarded);
    LineViewInputs in;
    in.record = &rec;
    in.state.iterations[{0, 10}] = 2;  // loop i is on line 10 of loop_nan.frag
    const LineView view = buildLineView(in);
    EXPECT_EQ(valuesAt(view, "sum += term", "sum"), (V{{21.0}}));
    const LineRow* row = rowWith(view, "discard;");
    ASSERT_NE(row, nullptr);
    EXPECT_EQ(row->line, 24);
    ASSERT_EQ(row->values.size(), 1u);
    EXPECT_TRUE(row->values[0].discard);
    ASSERT_TRUE(view.discardStep.has_value());
    EXPECT_EQ(*view.discardStep, row->values[0].step);
    bool saidDiscarded = false;
    for (const auto& [label, value] : view.header) saidDiscarded |= label == "output 0" && value.rfind("discarded", 0) == 0;
    EXPECT_TRUE(saidDiscarded);
}

// The step cursor walks the statements as executed: forward from none is the
// first, back and forward move by one, the ends hold, and a step into a loop
// shows that statement's iteration.
TEST(LineView, SteppingForwardAndBack) {
    const Scene scene = quadScene();
    LineShaderCache cache;
    const LineRecord rec = recordLineAt(scene, small(64, 64), 20, 30, loopNanPair(), cache);
    ASSERT_EQ(rec.fragments.size(), 1u);
    const shader::ShaderRecord& run = rec.fragments[0].record;
    ASSERT_GT(run.values.size(), 10u);
    LineViewInputs in;
    in.record = &rec;
    LineViewState& s = in.state;
    stepLineView(s, run, -1);  // back from none: the last statement
    EXPECT_EQ(s.cursor, int(run.values.size()) - 1);
    s.cursor = -1;
    stepLineView(s, run, +1);
    EXPECT_EQ(s.cursor, 0);
    LineView view = buildLineView(in);
    EXPECT_TRUE(rowWith(view, "float x = gl_FragCoord.x")->current);
    EXPECT_NE(view.cursorText.find("x = 20.5"), std::string::npos) << view.cursorText;
    stepLineView(s, run, -1);
    EXPECT_EQ(s.cursor, 0) << "the first statement holds";
    // Forward to the third assignment of term: iteration 2 of loop i.
    int terms = 0;
    while (s.cursor + 1 < int(run.values.size())) {
        stepLineView(s, run, +1);
        if (run.values[size_t(s.cursor)].name == "term" && ++terms == 3) break;
    }
    ASSERT_EQ(terms, 3);
    view = buildLineView(in);
    EXPECT_TRUE(rowWith(view, "float term")->current);
    EXPECT_EQ(loopAt(view, "for (int i")->shown, 2);
    EXPECT_EQ(valuesAt(view, "float term", "term"), (V{{61.5}}));
    const int atTerm = s.cursor;
    stepLineView(s, run, +1);  // sum += term in the same iteration
    view = buildLineView(in);
    EXPECT_EQ(s.cursor, atTerm + 1);
    EXPECT_TRUE(rowWith(view, "sum += term")->current);
    EXPECT_FALSE(rowWith(view, "float term")->current);
    EXPECT_EQ(valuesAt(view, "sum += term", "sum"), (V{{123.0}}));
    stepLineView(s, run, -1);
    EXPECT_EQ(s.cursor, atTerm);
    for (size_t k = 0; k < run.values.size() + 3; ++k) stepLineView(s, run, +1);
    EXPECT_EQ(s.cursor, int(run.values.size()) - 1) << "the last statement holds";
    view = buildLineView(in);
    EXPECT_TRUE(rowWith(view, "fragColor = vec4")->current);
}

// The course's pair (lit_program, the twin bit for bit): β per light in the
// rows equals φ / (4π |Y − X|²) at the fragment, X from the model's trace of
// the same pixel, Y and φ = colour · intensity from the scene; GL's probe
// value stands beside it and agrees to float rounding.
TEST(LineView, LitPairBetaPerLightIsTheEquationAndGlsProbe) {
    auto loaded = loadScene("sphere");
    ASSERT_TRUE(loaded.ok());
    const Scene scene = *loaded;
    const RenderSettings settings = small(160, 120);
    const int px = 80, py = 60;
    LineShaderCache cache;
    const LineRecord rec = recordLineAt(scene, settings, px, py, std::nullopt, cache);
    ASSERT_TRUE(rec.error.empty()) << rec.error;
    EXPECT_TRUE(rec.litPair);
    auto twin = renderModelPixel(scene, settings, px, py);
    ASSERT_TRUE(twin.ok());
    ASSERT_EQ(rec.fragments.size(), twin->trace.fragments.size());
    GlEngine* gl = testing_support::sharedGl();
    std::optional<RenderResult> glResult;
    if (gl) {
        auto r = gl->render(scene, settings, TraceRequest::pixel(px, py));
        ASSERT_TRUE(r.ok()) << r.error().message();
        glResult = std::move(*r);
    }
    ASSERT_GE(scene.lights.size(), 2u);
    int checked = 0;
    for (size_t k = 0; k < rec.fragments.size(); ++k) {
        const FragmentRecord& t = twin->trace.fragments[k];
        if (t.shading.lightCount == 0) continue;  // a loser the twin did not light
        const glm::dvec3 X(t.shading.positionWorld);
        LineViewInputs in;
        in.record = &rec;
        in.state.fragment = int(k);
        if (glResult) in.glTrace = &glResult->trace;
        LineView view = buildLineView(in);
        const LineLoop* lights = loopAt(view, "for (int i = 0; i < lightCount");
        ASSERT_NE(lights, nullptr);
        EXPECT_EQ(lights->iterations, int(scene.lights.size()));
        EXPECT_NE(lights->where.find("shading.glsl:"), std::string::npos);
        const LoopSite lightLoop = lights->site;
        for (size_t i = 0; i < scene.lights.size(); ++i) {
            in.state.iterations[lightLoop] = int(i);
            view = buildLineView(in);
            const Light& light = scene.lights[i];
            const glm::dvec3 d = glm::dvec3(light.positionWorld) - X;
            const glm::dvec3 phi = glm::dvec3(light.color) * double(light.intensity);
            const glm::dvec3 beta = phi / (4.0 * M_PI * glm::dot(d, d));
            const LineRow* row = rowWith(view, "vec3 b = directional ? lightPhi[i] : beta(");
            ASSERT_NE(row, nullptr);
            const LineValue* b = nullptr;
            for (const LineValue& v : row->values)
                if (v.name == "b") b = &v;
            ASSERT_NE(b, nullptr) << "light " << i;
            ASSERT_EQ(b->loopIterations, std::vector<int>{int(i)});
            ASSERT_EQ(b->values.size(), 3u);
            for (int c = 0; c < 3; ++c) EXPECT_NEAR(b->values[size_t(c)], beta[c], 1e-5 * beta[c]) << "light " << i;
            if (glResult) {
                ASSERT_TRUE(b->haveGl) << "GL's probe reports β";
                EXPECT_NE(b->glLabel.find("β"), std::string::npos);
                for (int c = 0; c < 3; ++c) EXPECT_NEAR(b->glValues[size_t(c)], beta[c], 1e-4 * beta[c]);
            }
            ++checked;
        }
        if (glResult) {
            EXPECT_NE(view.glNote.find("probe"), std::string::npos);
            const LineRow* n = rowWith(view, "vec3 n = safeNormalize(normal, ");
            ASSERT_NE(n, nullptr);
            ASSERT_FALSE(n->values.empty());
            EXPECT_TRUE(n->values.back().haveGl);
        }
    }
    EXPECT_GE(checked, int(scene.lights.size())) << "the front fragment at least";

    // The vertex stage: lit.vert's gl_Position on each corner of the first
    // fragment's triangle = clipFromView · viewFromWorld · worldFromObject · p
    // (in double, from the trace's matrices and the mesh), and GL's transform
    // feedback value beside it.
    const RecordedFragment& f = rec.fragments[0];
    const Mesh& mesh = scene.meshes[f.mesh];
    const glm::dmat4 clipFromObject = glm::dmat4(twin->trace.clipFromView) * glm::dmat4(twin->trace.viewFromWorld) *
                                      glm::dmat4(mesh.worldFromObject);
    for (int c = 0; c < 3; ++c) {
        LineViewInputs in;
        in.record = &rec;
        in.state.vertexStage = true;
        in.state.corner = c;
        if (glResult) in.glTrace = &glResult->trace;
        const LineView view = buildLineView(in);
        const LineRow* row = rowWith(view, "gl_Position = clipFromView");
        ASSERT_NE(row, nullptr);
        ASSERT_EQ(row->values.size(), 1u);
        const LineValue& v = row->values[0];
        ASSERT_EQ(v.name, "gl_Position");
        const glm::dvec4 posClip = clipFromObject * glm::dvec4(glm::dvec3(mesh.posObject[f.vertices[size_t(c)]]), 1.0);
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(v.values[size_t(k)], posClip[k], 1e-5 * (1.0 + std::abs(posClip[k])));
        if (glResult) {
            ASSERT_TRUE(v.haveGl);
            for (int k = 0; k < 4; ++k) EXPECT_NEAR(v.glValues[size_t(k)], posClip[k], 1e-5 * (1.0 + std::abs(posClip[k])));
        }
    }
}

}  // namespace
}  // namespace pl::gui
