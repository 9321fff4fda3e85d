// Parameters: the inputs of the shading equation and the pipeline's state —
// lights, ambient, material, camera, BRDF, qualifiers, method settings. A change
// is returned to the caller, which re-renders both engines and keeps the pick.
#include "gui/panels/panels.h"

#ifdef PIPELENS_HAVE_LESSON
#include "lesson/lesson.h"
#endif

namespace pl::gui {

namespace {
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
    ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.55f);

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
                if (ImGui::SliderFloat(p.label.c_str(), &f, float(p.min), float(p.max))) { v = f; edited = true; }
            } else if (p.kind == "int") {
                int i = current.is_number() ? current.get<int>() : int(p.min);
                if (ImGui::SliderInt(p.label.c_str(), &i, int(p.min), int(p.max))) { v = i; edited = true; }
            } else if (p.kind == "vec3" || p.kind == "color") {
                float f[3] = {0, 0, 0};
                if (current.is_array() && current.size() == 3)
                    for (int c = 0; c < 3; ++c) f[c] = current[size_t(c)].get<float>();
                bool e = p.kind == "color" ? ImGui::ColorEdit3(p.label.c_str(), f, ImGuiColorEditFlags_Float)
                                           : ImGui::SliderFloat3(p.label.c_str(), f, float(p.min), float(p.max));
                if (e) { v = {f[0], f[1], f[2]}; edited = true; }
            } else if (p.kind == "choice") {
                std::string cur = current.is_string() ? current.get<std::string>() : std::string();
                if (ImGui::BeginCombo(p.label.c_str(), cur.c_str())) {
                    for (const std::string& c : p.choices)
                        if (ImGui::Selectable(c.c_str(), c == cur)) { v = c; edited = c != cur; }
                    ImGui::EndCombo();
                }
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
            PointLight& l = scene.lights[i];
            ImGui::PushID(int(i));
            ImGui::Text("light %zu %s (uniforms)", i, l.name.c_str());
            changed |= ImGui::DragFloat3("position Y", &l.positionWorld.x, 0.05f);
            changed |= ImGui::ColorEdit3("colour", &l.color.x);
            changed |= ImGui::DragFloat("intensity", &l.intensity, 0.1f, 0.0f, 1000.0f);
            ImGui::PopID();
        }
        changed |= ImGui::ColorEdit3("ambient A", &scene.ambient.x, ImGuiColorEditFlags_Float);
    }
    if (!scene.meshes.empty() && ImGui::CollapsingHeader("material", ImGuiTreeNodeFlags_DefaultOpen)) {
        static int meshIndex = 0;
        if (meshIndex >= int(scene.meshes.size())) meshIndex = 0;
        if (scene.meshes.size() > 1) ImGui::SliderInt("mesh", &meshIndex, 0, int(scene.meshes.size()) - 1);
        Material& m = scene.meshes[size_t(meshIndex)].material;
        changed |= ImGui::ColorEdit3("C_d diffuse", &m.Cd.x, ImGuiColorEditFlags_Float);
        changed |= ImGui::ColorEdit3("C_s specular", &m.Cs.x, ImGuiColorEditFlags_Float);
        changed |= ImGui::SliderFloat("ρ albedo", &m.rho, 0.0f, 1.0f);
        changed |= ImGui::SliderFloat("α shininess", &m.alpha, 1.0f, 256.0f, "%.1f", ImGuiSliderFlags_Logarithmic);
        changed |= ImGui::SliderFloat("checker squares / uv", &m.checkerCount, 0.0f, 32.0f);
    }
    if (ImGui::CollapsingHeader("camera", ImGuiTreeNodeFlags_DefaultOpen)) {
        Camera& c = scene.camera;
        changed |= ImGui::DragFloat3("eye", &c.eyeWorld.x, 0.05f);
        changed |= ImGui::DragFloat3("target", &c.targetWorld.x, 0.05f);
        float fov = glm::degrees(c.fovYRadians);
        if (ImGui::SliderFloat("fov y (°)", &fov, 10.0f, 120.0f)) { c.fovYRadians = glm::radians(fov); changed = true; }
        changed |= ImGui::DragFloat("near", &c.zNear, 0.01f, 0.001f, 10.0f);
        changed |= ImGui::DragFloat("far", &c.zFar, 1.0f, 1.0f, 10000.0f);
    }
    if (ImGui::CollapsingHeader("shading and interpolation", ImGuiTreeNodeFlags_DefaultOpen)) {
        changed |= enumCombo("BRDF", s.brdf, {Brdf::Lambert, Brdf::Phong, Brdf::BlinnPhong, Brdf::BlinnPhongNotes}, &brdfName);
        changed |= enumCombo("shading rate", s.shadingRate, {ShadingRate::PerFragment, ShadingRate::PerVertex}, &shadingRateName);
        Qualifier all = s.qualifiers[0];
        if (enumCombo("all qualifiers", all, {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat}, &qualifierName)) {
            s.setAllQualifiers(all);
            changed = true;
        }
        for (int vi = 0; vi < kVaryingCount; ++vi) {
            ImGui::PushID(vi);
            changed |= enumCombo(varyingName(Varying(vi)), s.qualifiers[size_t(vi)],
                                 {Qualifier::Smooth, Qualifier::NoPerspective, Qualifier::Flat}, &qualifierName);
            ImGui::PopID();
        }
    }
    if (ImGui::CollapsingHeader("pipeline state and method")) {
        changed |= enumCombo("cull", s.cull, {CullMode::None, CullMode::Back, CullMode::Front}, &cullModeName);
        bool first = s.provoking == ProvokingVertex::First;
        if (ImGui::Checkbox("provoking vertex: first (GL default: last)", &first)) {
            s.provoking = first ? ProvokingVertex::First : ProvokingVertex::Last;
            changed = true;
        }
        changed |= ImGui::Checkbox("depth test", &s.depthTest);
        changed |= ImGui::SliderFloat("depth range near", &s.depthRangeNear, 0.0f, 1.0f);
        changed |= ImGui::SliderFloat("depth range far", &s.depthRangeFar, 0.0f, 1.0f);
        changed |= ImGui::SliderInt("model threads (0 = all)", &s.threads, 0, 8);
    }
    ImGui::PopItemWidth();
    return changed;
}

}  // namespace pl::gui
