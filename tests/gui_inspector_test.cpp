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
