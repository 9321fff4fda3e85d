// What the fragment inspector shows for a picked pixel, as plain rows: the
// panel draws them, --dump-inspector writes them, tests read them. Every number
// is copied from a trace (no pipeline math here); each row says where it came
// from (`key`: the field's path in `pipelens inspect --json`) and what kind of
// value it is (uniform, varying, built-in, computed in the shader, result).
#pragma once
#include <array>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine.h"
#include "scene/scene.h"
#include "trace/trace.h"

namespace pl::gui {

struct InspectorRow {
    std::string section;  // "fragment", "barycentrics", "varyings", "material", "shading", "light 0", "result"
    std::string label;    // "β", "n·l", "uv (noperspective)"
    std::string role;     // "uniform", "varying", "built-in", "shader", "result", "gl", "test"
    std::string key;      // path in the inspect JSON's fragment, e.g. "shading.lights[0].beta"; "" if none
    std::vector<double> values;
    std::string text;     // a written-out equation or a word ("passed")
    bool marked = false;  // the qualifier the frame was drawn with
};

struct InspectorFragment {
    int order = 0;            // k-th fragment to reach the pixel
    uint32_t traceIndex = 0;  // index into the model trace's fragments
    uint32_t primitive = 0, mesh = 0, triangle = 0;
    std::string depthTest;    // "passed", "failed", "disabled"
    std::vector<InspectorRow> rows;
};

struct InspectorView {
    int windowX = -1, windowY = -1;  // GL window pixel
    bool havePixel = false;
    std::array<int, 4> modelColor{}, glColor{};
    bool haveGl = false;
    std::vector<InspectorFragment> fragments;
    std::vector<std::string> notes;
};

struct InspectorInputs {
    const Scene* scene = nullptr;
    const RenderResult* model = nullptr;
    const RenderResult* gl = nullptr;            // may be null
    const Trace* underQualifier[3] = {nullptr, nullptr, nullptr};  // smooth, noperspective, flat pixel traces
    int windowX = -1, windowY = -1;
};

InspectorView buildInspectorView(const InspectorInputs& in);
nlohmann::json inspectorViewJson(const InspectorView& view, int imageX, int imageY);

// Formatting shared by the panels: "(0.123, 0.456, 0.789)".
std::string formatValues(const std::vector<double>& v, int precision = 4);
// One number at fixed precision; one that rounds to zero is "0.000", never "-0.000".
std::string formatNumber(double v, int precision);

}  // namespace pl::gui
