// Parameters: the inputs of the shading equation and the pipeline's state —
// lights, ambient, material, camera, BRDF, qualifiers, method settings. A change
// is returned to the caller, which re-renders both engines and keeps the pick.
#include "gui/panels/panels.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

#ifdef PIPELENS_HAVE_LESSON
#include "lesson/lesson.h"
#endif

namespace pl::gui {

namespace {
// Drag speed per pixel of mouse movement: 0.5% of the value (so a 100-pixel drag
// changes it by about half: intensity 300 moves 1.5 a pixel), at least a
// thousandth of the range; Ctrl held: ten times finer. (ImGui adds Shift ×10, Alt ÷100.)
float dragSpeed(float value, float range) {
    float speed = std::max(range / 1000.0f, std::abs(value) * 0.005f);
    if (ImGui::GetIO().KeyCtrl) speed *= 0.1f;
    return speed;
}

// Right-click on a widget: "reset" puts its value back as loaded (the lesson's or
// the file's), one parameter at a time; the lesson parameters above have a button.
// `id` names the popup (a widget of three fields is a group, which has no ID of its own).
template <class T>
bool resetMenu(const char* id, T& value, const T* loaded) {
    if (!loaded) return false;
    bool reset = false;
    if (ImGui::BeginPopupContextItem(id)) {
        if (ImGui::MenuItem("reset to the value as loaded", nullptr, false, !(value == *loaded))) {
            value = *loaded;
            reset = true;
        }
        ImGui::EndPopup();
    }
    return reset;
}

template <class E>
bool enumCombo(const char* label, E& value, std::initializer_list<E> options, const char* (*name)(E)) {
    bool changed = false;
    if (ImGui::BeginCombo(label, name(value))) {
        for (E o : options)
            if (ImGui::Selectable(name(o), o == value)) {
                changed = o != value;
                value = o;
            }
        ImGui::EndCombo();
    }
    return changed;
}
}  // namespace

bool drawParametersPanel(const ParameterInputs& in) {
    if (!in.scene || !in.settings) return false;
    Scene& scene = *in.scene;
    RenderSettings& s = *in.settings;
    bool changed = false;
    // Widgets take what the widest label leaves (labels sit to their right).
    float labelW = ImGui::CalcTextSize("checker squares / uv").x;
#ifdef PIPELENS_HAVE_LESSON
    if (in.lesson)
        for (const LessonParameter& p : in.lesson->parameters) labelW = std::max(labelW, ImGui::CalcTextSize(p.label.c_str()).x);
#endif
    const float availW = ImGui::GetContentRegionAvail().x;
    // A narrow panel (large type): each label on its own line, its widget at full width below.
    const bool labelsAbove = availW - labelW < availW * 0.5f;
    auto label = [labelsAbove](const std::string& text) {
        if (!labelsAbove) return text;
        ImGui::TextUnformatted(text.c_str());
        ImGui::SetNextItemWidth(-FLT_MIN);
        return "##" + text;
    };
    ImGui::PushItemWidth(labelsAbove ? -FLT_MIN : availW - labelW - 2 * ImGui::GetStyle().ItemInnerSpacing.x);

#ifdef PIPELENS_HAVE_LESSON
    if (in.lesson && !in.lesson->parameters.empty() && ImGui::CollapsingHeader("lesson parameters", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (const LessonParameter& p : in.lesson->parameters) {
            ImGui::TextDisabled("%s", p.path.c_str());
            // The widget starts from the scene's own value (core's parameterValue);
            // a change goes through the lesson's range check (applyLessonParameter).
            ImGui::PushID(p.path.c_str());
            const nlohmann::json current = parameterValue(scene, s, p.path);
            nlohmann::json v;
            bool edited = false;
            if (p.kind == "float") {
                float f = current.is_number() ? current.get<float>() : float(p.min);
                if (sliderFloatFine(label(p.label).c_str(), &f, float(p.min), float(p.max))) { v = f; edited = true; }
            } else if (p.kind == "int") {
                int i = current.is_number() ? current.get<int>() : int(p.min);
                if (ImGui::SliderInt(label(p.label).c_str(), &i, int(p.min), int(p.max))) { v = i; edited = true; }
            } else if (p.kind == "vec3" || p.kind == "color") {
                float f[3] = {0, 0, 0};
                if (current.is_array() && current.size() == 3)
                    for (int c = 0; c < 3; ++c) f[c] = current[size_t(c)].get<float>();
                bool e = p.kind == "color" ? ImGui::ColorEdit3(label(p.label).c_str(), f, ImGuiColorEditFlags_Float)
                                           : ImGui::SliderFloat3(label(p.label).c_str(), f, float(p.min), float(p.max));
                if (e) { v = {f[0], f[1], f[2]}; edited = true; }
            } else if (p.kind == "choice") {
                std::string cur = current.is_string() ? current.get<std::string>() : std::string();
                if (ImGui::BeginCombo(label(p.label).c_str(), cur.c_str())) {
                    for (const std::string& c : p.choices)
                        if (ImGui::Selectable(c.c_str(), c == cur)) { v = c; edited = c != cur; }
                    ImGui::EndCombo();
                }
            }
            // Reset: back to the value the lesson was loaded with.
            if (in.loadedScene && in.loadedSettings) {
                const nlohmann::json loaded = parameterValue(*in.loadedScene, *in.loadedSettings, p.path);
                ImGui::BeginDisabled(loaded == current);
                if (ImGui::SmallButton("reset")) {
                    v = loaded;
                    edited = true;
                }
                ImGui::EndDisabled();
            }
            if (edited) {
                Status st = applyLessonParameter(*in.lesson, scene, s, p.path, v);
                if (!st && in.message) *in.message = st.error->message();
                else if (st) changed = true;
            }
            ImGui::PopID();
        }
    }
#endif

    if (ImGui::CollapsingHeader("lights", ImGuiTreeNodeFlags_DefaultOpen)) {
        for (size_t i = 0; i < scene.lights.size(); ++i) {
            Light& l = scene.lights[i];
            const Light* loadedLight = in.loadedScene && i < in.loadedScene->lights.size() ? &in.loadedScene->lights[i] : nullptr;
            ImGui::PushID(int(i));
            ImGui::Text("light %zu %s (uniforms)", i, l.name.c_str());
            // What kind of light and how its intensity is read (scene.h, docs/lights.md).
            const char* unit = l.unit == Light::Unit::Candela ? "candela: φ = 4π · I · colour"
                               : l.unit == Light::Unit::Lux   ? "lux: E = I · colour"
                                                              : "φ = colour · intensity";
            textAtSpacesf("%s; %s", lightTypeName(l.type), unit);
            if (l.type != Light::Type::Point)
                textAtSpacesf("direction (%.3g, %.3g, %.3g)", l.directionWorld.x, l.directionWorld.y,
                                   l.directionWorld.z);
            if (l.type == Light::Type::Spot)
                textAtSpacesf("cone: full inside %.1f°, none beyond %.1f°", l.innerConeAngle * 57.29578f,
                                   l.outerConeAngle * 57.29578f);
            if (l.range > 0.0f) textAtSpacesf("range %.3g: β · clamp(1 − (d/range)⁴, 0, 1)", l.range);
            const float extent = std::max({std::abs(l.positionWorld.x), std::abs(l.positionWorld.y), std::abs(l.positionWorld.z)});
            if (l.type != Light::Type::Directional)  // from infinitely far: no position
                changed |= ImGui::DragFloat3(label("position Y").c_str(), &l.positionWorld.x, dragSpeed(extent, 1.0f));
            if (l.type != Light::Type::Directional)
                changed |= resetMenu("reset position", l.positionWorld, loadedLight ? &loadedLight->positionWorld : nullptr);
            changed |= ImGui::ColorEdit3(label("colour").c_str(), &l.color.x);
            changed |= resetMenu("reset colour", l.color, loadedLight ? &loadedLight->color : nullptr);
            // No upper bound: a glTF's default rig is ~10⁶ (lesson 11's fill light 4000), and a drag
            // from above a bound snapped the value down to it at the first pixel.
            changed |= ImGui::DragFloat(label("intensity").c_str(), &l.intensity, dragSpeed(l.intensity, 1000.0f), 0.0f, FLT_MAX);
            changed |= resetMenu("reset intensity", l.intensity, loadedLight ? &loadedLight->intensity : nullptr);
            ImGui::PopID();
        }
        changed |= ImGui::ColorEdit3(label("ambient A").c_str(), &scene.ambient.x, ImGuiColorEditFlags_Float);
        changed |= resetMenu("reset ambient", scene.ambient, in.loadedScene ? &in.loadedScene->ambient : nullptr);
    }
    if (!scene.meshes.empty() && ImGui::CollapsingHeader("material", ImGuiTreeNodeFlags_DefaultOpen)) {
        static int meshIndex = 0;
        if (meshIndex >= int(scene.meshes.size())) meshIndex = 0;
        if (scene.meshes.size() > 1) ImGui::SliderInt(label("mesh").c_str(), &meshIndex, 0, int(scene.meshes.size()) - 1);
        Material& m = scene.meshes[size_t(meshIndex)].material;
        const Material* lm = in.loadedScene && size_t(meshIndex) < in.loadedScene->meshes.size()
                                 ? &in.loadedScene->meshes[size_t(meshIndex)].material
                                 : nullptr;
        changed |= ImGui::ColorEdit3(label("C_d diffuse").c_str(), &m.Cd.x, ImGuiColorEditFlags_Float);
        changed |= resetMenu("reset Cd", m.Cd, lm ? &lm->Cd : nullptr);
        changed |= ImGui::ColorEdit3(label("C_s specular").c_str(), &m.Cs.x, ImGuiColorEditFlags_Float);
        changed |= resetMenu("reset Cs", m.Cs, lm ? &lm->Cs : nullptr);
        changed |= sliderFloatFine(label("ρ albedo").c_str(), &m.rho, 0.0f, 1.0f);
        changed |= resetMenu("reset rho", m.rho, lm ? &lm->rho : nullptr);
        changed |= sliderFloatFine(label("α shininess").c_str(), &m.alpha, 1.0f, 256.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
        changed |= resetMenu("reset alpha", m.alpha, lm ? &lm->alpha : nullptr);
        changed |= sliderFloatFine(label("checker squares / uv").c_str(), &m.checkerCount, 0.0f, 32.0f);
        changed |= resetMenu("reset checker", m.checkerCount, lm ? &lm->checkerCount : nullptr);
    }
    if (ImGui::CollapsingHeader("camera", ImGuiTreeNodeFlags_DefaultOpen)) {
        Camera& c = scene.camera;
        const float distance = glm::length(c.eyeWorld - c.targetWorld);
        const Camera* lc = in.loadedScene ? &in.loadedScene->camera : nullptr;
        changed |= ImGui::DragFloat3(label("eye").c_str(), &c.eyeWorld.x, dragSpeed(distance, 1.0f));
        changed |= resetMenu("reset eye", c.eyeWorld, lc ? &lc->eyeWorld : nullptr);
        changed |= ImGui::DragFloat3(label("target").c_str(), &c.targetWorld.x, dragSpeed(distance, 1.0f));
        changed |= resetMenu("reset target", c.targetWorld, lc ? &lc->targetWorld : nullptr);
        float fov = glm::degrees(c.fovYRadians);
        if (sliderFloatFine(label("fov y (°)").c_str(), &fov, 10.0f, 120.0f)) { c.fovYRadians = glm::radians(fov); changed = true; }
        changed |= resetMenu("reset fov", c.fovYRadians, lc ? &lc->fovYRadians : nullptr);
        // near below far, far above near, neither with a fixed cap (the Fox's near is 75.5: a cap
        // of 10 snapped it to 10 at the first pixel of a drag).
        changed |= ImGui::DragFloat(label("near").c_str(), &c.zNear, dragSpeed(c.zNear, 0.01f), 0.0001f,
                                    std::max(0.0001f, c.zFar * 0.999f));
        changed |= resetMenu("reset near", c.zNear, lc ? &lc->zNear : nullptr);
        changed |= ImGui::DragFloat(label("far").c_str(), &c.zFar, dragSpeed(c.zFar, 10.0f), c.zNear * 1.001f, FLT_MAX);
        changed |= resetMenu("reset far", c.zFar, lc ? &lc->zFar : nullptr);
    }
    if (ImGui::CollapsingHeader("shading and interpolation", ImGuiTreeNodeFlags_DefaultOpen)) {
        const RenderSettings* ls = in.loadedSettings;
        changed |= enumCombo(label("BRDF").c_str(), s.brdf, {Brdf::Lambert, Brdf::Phong, Brdf::BlinnPhong, Brdf::BlinnPhongNotes}, &brdfName);
        changed |= resetMenu("reset brdf", s.brdf, ls ? &ls->brdf : nullptr);
        changed |= enumCombo(label("shading rate").c_str(), s.shadingRate, {ShadingRate::PerFragment, ShadingRate::PerVertex}, &shadingRateName);
        changed |= resetMenu("reset rate", s.shadingRate, ls ? &ls->shadingRate : nullptr);
        // fragColor.rgb = exposure · L_o, the colour's last step (RenderSettings::exposure).
        changed |= sliderFloatFine(label("exposure").c_str(), &s.exposure, kMinExposure, kMaxExposure, "%.4g",
                                      ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
        changed |= resetMenu("reset exposure", s.exposure, ls ? &ls->exposure : nullptr);
        Qualifier all = s.qualifiers[0];
        if (enumCombo(label("all qualifiers").c_str(), all, {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat}, &qualifierName)) {
            s.setAllQualifiers(all);
            changed = true;
        }
        for (int vi = 0; vi < kVaryingCount; ++vi) {
            ImGui::PushID(vi);
            changed |= enumCombo(label(varyingName(Varying(vi))).c_str(), s.qualifiers[size_t(vi)],
                                 {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat}, &qualifierName);
            changed |= resetMenu("reset qualifier", s.qualifiers[size_t(vi)], ls ? &ls->qualifiers[size_t(vi)] : nullptr);
            ImGui::PopID();
        }
    }
    if (ImGui::CollapsingHeader("pipeline state and method")) {
        changed |= enumCombo(label("cull").c_str(), s.cull, {CullMode::None, CullMode::Back, CullMode::Front}, &cullModeName);
        bool first = s.provoking == ProvokingVertex::First;
        if (ImGui::Checkbox("first vertex provokes (GL: last)", &first)) {
            s.provoking = first ? ProvokingVertex::First : ProvokingVertex::Last;
            changed = true;
        }
        changed |= ImGui::Checkbox("depth test", &s.depthTest);
        // Stage 7's last step: rgb encoded to sRGB (GL_FRAMEBUFFER_SRGB); on for glTF files.
        changed |= ImGui::Checkbox("sRGB output", &s.srgbOutput);
        changed |= sliderFloatFine(label("depth range near").c_str(), &s.depthRangeNear, 0.0f, 1.0f);
        changed |= sliderFloatFine(label("depth range far").c_str(), &s.depthRangeFar, 0.0f, 1.0f);
        changed |= ImGui::SliderInt(label("threads (0 = all)").c_str(), &s.threads, 0, 8);
    }
    ImGui::PopItemWidth();
    return changed;
}

}  // namespace pl::gui
