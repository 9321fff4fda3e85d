// The fragment inspector's rows: every number is the trace's, each row names
// the trace field it shows, and the frame's own qualifier is the marked one.
#include <gtest/gtest.h>

#include "gui/inspector_view.h"
#include "model/model_engine.h"
#include "scene/builtin_scenes.h"

namespace pl::gui {
namespace {

const InspectorRow* findRow(const InspectorFragment& f, const std::string& key) {
    for (const InspectorRow& r : f.rows)
        if (r.key == key) return &r;
    return nullptr;
}

TEST(GuiInspector, RowsAreTheTracesNumbers) {
    auto scene = makeBuiltinScene("sphere");
    ASSERT_TRUE(scene.has_value());
    RenderSettings s;
    s.width = 160;
    s.height = 120;
    const int x = 95, y = 70;  // on the lit side of the sphere
    auto model = renderModel(*scene, s, TraceRequest::pixel(x, y));
    ASSERT_TRUE(model.ok());
    RenderSettings linear = s;
    linear.setAllQualifiers(Qualifier::NoPerspective);
    auto alt = renderModel(*scene, linear, TraceRequest::pixel(x, y));
    ASSERT_TRUE(alt.ok());

    InspectorInputs in;
    in.scene = &*scene;
    in.model = &*model;
    in.underQualifier[1] = &alt->trace;
    in.windowX = x;
    in.windowY = y;
    InspectorView view = buildInspectorView(in);
    ASSERT_TRUE(view.havePixel);
    auto fragments = model->trace.fragmentsAt(x, y);
    ASSERT_FALSE(fragments.empty());
    ASSERT_EQ(view.fragments.size(), fragments.size());
    const FragmentRecord& f = *fragments[0];
    const InspectorFragment& v = view.fragments[0];

    const InspectorRow* beta = findRow(v, "shading.lights[0].beta");
    ASSERT_NE(beta, nullptr);
    const LightTermRecord& l0 = model->trace.lightTerms[f.shading.lightBegin];
    EXPECT_EQ(beta->values, (std::vector<double>{l0.beta.x, l0.beta.y, l0.beta.z}));
    EXPECT_EQ(beta->role, "shader");
    const InspectorRow* phi = findRow(v, "shading.lights[0].phi");
    ASSERT_NE(phi, nullptr);
    EXPECT_EQ(phi->role, "uniform");
    EXPECT_EQ(findRow(v, "shading.lights[0].n_dot_l")->values, std::vector<double>{l0.nDotL});
    EXPECT_EQ(findRow(v, "shading.color")->values,
              (std::vector<double>{f.shading.color.r, f.shading.color.g, f.shading.color.b, f.shading.color.a}));
    EXPECT_EQ(findRow(v, "barycentric.screen")->values,
              (std::vector<double>{f.baryScreen.x, f.baryScreen.y, f.baryScreen.z}));
    EXPECT_EQ(findRow(v, "window")->values, (std::vector<double>{f.fragCoord.x, f.fragCoord.y, f.fragCoord.z}));

    // uv: drawn smooth (marked, the trace's value); noperspective from the re-run.
    const InspectorRow* uv = findRow(v, "varyings.uv.value");
    ASSERT_NE(uv, nullptr);
    EXPECT_TRUE(uv->marked);
    EXPECT_EQ(uv->role, "varying");
    const int o = kVaryingOffset[int(Varying::Uv)];
    EXPECT_EQ(uv->values, (std::vector<double>{f.varyings[o], f.varyings[o + 1]}));
    const InspectorRow* uvLinear = findRow(v, "under.noperspective.varyings.uv.value");
    ASSERT_NE(uvLinear, nullptr);
    EXPECT_FALSE(uvLinear->marked);
    const FragmentRecord& g = *alt->trace.fragmentsAt(x, y)[0];
    EXPECT_EQ(uvLinear->values, (std::vector<double>{g.varyings[o], g.varyings[o + 1]}));

    // The dump carries the same rows.
    nlohmann::json j = inspectorViewJson(view, x, s.height - 1 - y);
    EXPECT_EQ(j["window_pixel"], (nlohmann::json{x, y}));
    bool found = false;
    for (const auto& r : j["fragments"][0]["rows"])
        if (r.value("key", "") == "shading.lights[0].beta") {
            found = true;
            EXPECT_EQ(r["values"][0].get<double>(), double(l0.beta.x));
        }
    EXPECT_TRUE(found);
}

TEST(GuiInspector, EmptyPixelHasNoFragments) {
    auto scene = makeBuiltinScene("sphere");
    RenderSettings s;
    s.width = 160;
    s.height = 120;
    auto model = renderModel(*scene, s, TraceRequest::pixel(2, 2));
    ASSERT_TRUE(model.ok());
    InspectorInputs in;
    in.scene = &*scene;
    in.model = &*model;
    in.windowX = 2;
    in.windowY = 2;
    InspectorView view = buildInspectorView(in);
    EXPECT_TRUE(view.havePixel);
    EXPECT_TRUE(view.fragments.empty());
}

}  // namespace
}  // namespace pl::gui

namespace pl::gui {
namespace {

// Issue 13: n·l = −0.0002 "clamped at 0" was multiplied in as −0.0002; L_o had no
// numbers; "−0.0000" showed. A light behind the surface (n·l ≤ 0) makes its
// terms 0 (shading.h: the BRDF is zero there), and the rows must say so; L_o's
// line lists every term; no value prints as −0.
TEST(GuiInspector, UnlitTermsAreZeroAndLoListsEveryTerm) {
    EXPECT_EQ(formatValues({-0.00001}), "0.0000");
    EXPECT_EQ(formatValues({-0.5}), "-0.5000");
    auto scene = makeBuiltinScene("sphere");
    ASSERT_TRUE(scene.has_value());
    RenderSettings s;
    s.width = 160;
    s.height = 120;
    int unlitSeen = 0, litSeen = 0;
    // Across the disc: on the rim facing away from a light, n·l ≤ 0 for it.
    for (int x = 40; x <= 120; x += 4) {
        auto model = renderModel(*scene, s, TraceRequest::pixel(x, 60));
        ASSERT_TRUE(model.ok());
        InspectorInputs in;
        in.scene = &*scene;
        in.model = &*model;
        in.windowX = x;
        in.windowY = 60;
        InspectorView view = buildInspectorView(in);
        for (size_t k = 0; k < view.fragments.size(); ++k) {
            const InspectorFragment& f = view.fragments[k];
            const FragmentRecord& rec = model->trace.fragments[f.traceIndex];
            const ShadingRecord& sh = rec.shading;
            const InspectorRow* lo = findRow(f, "shading.color");
            ASSERT_NE(lo, nullptr);
            EXPECT_NE(lo->text.find(formatValues({sh.ambient.x, sh.ambient.y, sh.ambient.z})), std::string::npos) << lo->text;
            for (uint32_t i = 0; i < sh.lightCount; ++i) {
                const LightTermRecord& l = model->trace.lightTerms[sh.lightBegin + i];
                const std::string key = "shading.lights[" + std::to_string(i) + "].";
                const InspectorRow* diffuse = findRow(f, key + "diffuse");
                ASSERT_NE(diffuse, nullptr);
                EXPECT_NE(lo->text.find(formatValues({l.diffuse.x, l.diffuse.y, l.diffuse.z})), std::string::npos);
                if (!(l.nDotL > 0.0f)) {
                    ++unlitSeen;
                    // What the shader used: nothing from this light.
                    EXPECT_EQ(l.diffuse, glm::vec3(0.0f));
                    EXPECT_NE(diffuse->text.find("0: not lit"), std::string::npos) << diffuse->text;
                    EXPECT_EQ(diffuse->text.find(formatValues({double(l.nDotL)})), std::string::npos) << diffuse->text;
                } else {
                    ++litSeen;
                }
            }
            for (const InspectorRow& r : f.rows) EXPECT_EQ(r.text.find("-0.0000"), std::string::npos) << r.label << ": " << r.text;
        }
    }
    EXPECT_GT(unlitSeen, 0);
    EXPECT_GT(litSeen, 0);
}

// A textured fragment's texture section holds its TextureRecord's numbers, one
// row per texel, with the JSON path of each.
TEST(GuiInspector, TextureSectionIsTheTextureRecord) {
    auto scene = makeBuiltinScene("textured-plane");
    ASSERT_TRUE(scene.has_value());
    RenderSettings s;
    const int x = 320, y = 250;  // on the runway
    auto model = renderModel(*scene, s, TraceRequest::pixel(x, y));
    ASSERT_TRUE(model.ok());
    InspectorInputs in;
    in.scene = &*scene;
    in.model = &*model;
    in.windowX = x;
    in.windowY = y;
    InspectorView view = buildInspectorView(in);
    ASSERT_EQ(view.fragments.size(), 1u);
    const TextureRecord& t = model->trace.fragmentsAt(x, y)[0]->texture;
    ASSERT_TRUE(t.sampled);
    size_t texelRows = 0;
    bool sawLambda = false, sawResult = false;
    for (const InspectorRow& r : view.fragments[0].rows) {
        if (r.section != "texture") continue;
        if (r.key == "lod.lambda") {
            sawLambda = true;
            ASSERT_EQ(r.values.size(), 1u);
            EXPECT_EQ(float(r.values[0]), t.lambda);
        }
        if (r.key == "texture.result") {
            sawResult = true;
            for (int c = 0; c < 4; ++c) EXPECT_EQ(float(r.values[size_t(c)]), t.result[c]);
        }
        if (r.key.rfind("texels[", 0) == 0) {
            const TexelRecord& texel = t.texels.at(texelRows++);
            EXPECT_EQ(float(r.values[0]), texel.value.r);
            EXPECT_NE(r.text.find("level " + std::to_string(texel.level)), std::string::npos);
        }
    }
    EXPECT_TRUE(sawLambda);
    EXPECT_TRUE(sawResult);
    EXPECT_EQ(texelRows, t.texels.size());
}

}  // namespace
}  // namespace pl::gui
