// The Shader tab (issue 14): the current pair's vertex and fragment sources in
// two editors — line numbers in a gutter, each engine's error lines marked and
// their messages below — compiled on both engines as you type (debounced, the
// last good program kept: gui/shader_editor.h, gui/session_shaders.cpp). Also
// the pair's own uniforms in the Parameters tab (the interpreter's reflection)
// and, with a user pair, the pick's plain facts in the fragment tab.
#include <imgui.h>

#include <algorithm>
#include <cfloat>
#include <cstdio>

#include "gui/panels/panels.h"
#include "gui/shader_editor.h"
#include "lesson/lesson.h"

namespace pl::gui {

namespace {
// std::string as ImGui's text buffer (imgui_stdlib's callback, which Debian's libimgui lacks).
int resizeString(ImGuiInputTextCallbackData* data) {
    if (data->EventFlag == ImGuiInputTextFlags_CallbackResize) {
        auto* text = static_cast<std::string*>(data->UserData);
        text->resize(size_t(data->BufTextLen));
        data->Buf = text->data();
    }
    return 0;
}

// The editor's text and the line its caret is on (CallbackAlways, each frame while active).
struct EditorBuffer {
    std::string* text;
    int caretLine = -1;
};
int editorCallback(ImGuiInputTextCallbackData* data) {
    auto* buffer = static_cast<EditorBuffer*>(data->UserData);
    if (data->EventFlag == ImGuiInputTextFlags_CallbackResize) {
        buffer->text->resize(size_t(data->BufTextLen));
        data->Buf = buffer->text->data();
    } else if (data->EventFlag == ImGuiInputTextFlags_CallbackAlways) {
        buffer->caretLine = int(std::count(data->Buf, data->Buf + data->CursorPos, '\n'));
    }
    return 0;
}

bool inputString(const char* label, std::string& text, float width) {
    ImGui::SetNextItemWidth(width);
    return ImGui::InputText(label, text.data(), text.capacity() + 1, ImGuiInputTextFlags_CallbackResize, resizeString,
                            &text);
}

// One editor: a gutter of line numbers (an error line's number in red, the line
// washed red) beside a multiline input as tall as its text, in a scrolling
// child, so gutter and text scroll together. Returns true when the text changed.
bool codeEditor(const char* id, std::string& text, const std::vector<ShaderErrorLine>& errors, float height,
                int& lastCaretLine, const PanelStyle& style) {
    const ImGuiStyle& st = ImGui::GetStyle();
    const float lineH = ImGui::GetFontSize();
    const int lines = 1 + int(std::count(text.begin(), text.end(), '\n'));
    const float gutterW = ImGui::CalcTextSize("0000").x + st.ItemSpacing.x;
    bool changed = false;
    ImGui::BeginChild(id, ImVec2(0, height), true);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    ImGui::SetCursorScreenPos(ImVec2(origin.x + gutterW, origin.y));
    const float textH = float(lines + 1) * lineH + 2 * st.FramePadding.y;
    const float textW = std::max(ImGui::GetContentRegionAvail().x, 10.0f);
    EditorBuffer buffer{&text};
    changed = ImGui::InputTextMultiline("##text", text.data(), text.capacity() + 1, ImVec2(textW, textH),
                                        ImGuiInputTextFlags_CallbackResize | ImGuiInputTextFlags_CallbackAlways |
                                            ImGuiInputTextFlags_AllowTabInput,
                                        editorCallback, &buffer);
    // The text never scrolls inside itself (it is as tall as its lines); this
    // child does: when the caret moves to another line, keep that line in view.
    if (ImGui::IsItemActive() && buffer.caretLine >= 0 && buffer.caretLine != lastCaretLine) {
        const float caretY = st.FramePadding.y + float(buffer.caretLine) * lineH;
        const float viewH = ImGui::GetWindowHeight() - 2 * st.WindowPadding.y;
        if (caretY < ImGui::GetScrollY()) ImGui::SetScrollY(caretY);
        else if (caretY + lineH > ImGui::GetScrollY() + viewH) ImGui::SetScrollY(caretY + lineH - viewH);
    }
    if (ImGui::IsItemActive()) lastCaretLine = buffer.caretLine;
    ImDrawList* draw = ImGui::GetWindowDrawList();
    const ImVec4 red = style.highContrast ? ImVec4(1, 0.35f, 0.35f, 1) : ImVec4(1, 0.4f, 0.4f, 1);
    const float top = ImGui::GetWindowPos().y, bottom = top + ImGui::GetWindowHeight();
    for (int i = 0; i < lines; ++i) {
        const float y = origin.y + st.FramePadding.y + float(i) * lineH;
        if (y + lineH < top || y > bottom) continue;  // only the visible lines
        bool bad = false;
        for (const ShaderErrorLine& e : errors) bad |= e.line == i + 1;
        char number[16];
        std::snprintf(number, sizeof number, "%4d", i + 1);
        ImVec4 colour = bad ? red : ImGui::GetStyle().Colors[ImGuiCol_TextDisabled];
        draw->AddText(ImVec2(origin.x, y), ImGui::GetColorU32(colour), number);
        if (bad)
            draw->AddRectFilled(ImVec2(origin.x + gutterW, y), ImVec2(origin.x + gutterW + textW, y + lineH),
                                ImGui::GetColorU32(ImVec4(1, 0.2f, 0.2f, 0.25f)));
    }
    ImGui::EndChild();
    return changed;
}

void errorList(const std::vector<ShaderErrorLine>& errors, const PanelStyle& style) {
    const ImVec4 red = style.highContrast ? ImVec4(1, 0.35f, 0.35f, 1) : ImVec4(1, 0.45f, 0.45f, 1);
    for (const ShaderErrorLine& e : errors) textAtSpaces(e.text, &red);
}
}  // namespace

void ShaderEditor::drawTab(Session& session, const PanelStyle& style) {
    const auto now = std::chrono::steady_clock::now();
    const ShaderPairStatus& status = session.shaderStatus();
    const bool compiling = pending_ || status.serial != session.shaderPairSerial();
    const bool ours = session.shaderPair().has_value();
    // The state in one line: what draws, and whether the newest text is in it.
    if (!ours) textAtSpaces("The course's lit shaders draw the scene. Below: a standalone starter pair; edit it and "
                            "both engines draw yours.");
    else if (compiling) textAtSpaces("compiling on both engines…");
    else if (!status.modelError.empty() || !status.glError.empty())
        textAtSpaces(status.active ? "errors: the views keep the last pair that compiled."
                                   : "errors: the views keep the lit shaders.");
    else textAtSpaces("compiled on both engines: the views show this pair.");

    std::vector<ShaderErrorLine> vsErrors, fsErrors;
    if (ours && !compiling) {
        for (auto [message, engine] : {std::pair{&status.modelError, "model (glslang)"}, std::pair{&status.glError, "GL (Mesa)"}}) {
            for (ShaderErrorLine& e : errorLinesOf(*message, vertexName, engine)) vsErrors.push_back(std::move(e));
            for (ShaderErrorLine& e : errorLinesOf(*message, fragmentName, engine)) fsErrors.push_back(std::move(e));
        }
    }
    const float line = ImGui::GetTextLineHeightWithSpacing();
    const float avail = ImGui::GetContentRegionAvail().y;
    const float editorH = std::max(6 * line, (avail - 9 * line) * 0.5f);
    ImGui::PushID(textsGeneration_);
    ImGui::TextUnformatted(vertexName.empty() ? "vertex shader" : vertexName.c_str());
    if (codeEditor("vertex", vertexText, vsErrors, editorH, vertexCaretLine_, style)) edited(now);
    errorList(vsErrors, style);
    ImGui::TextUnformatted(fragmentName.empty() ? "fragment shader" : fragmentName.c_str());
    if (codeEditor("fragment", fragmentText, fsErrors, editorH, fragmentCaretLine_, style)) edited(now);
    errorList(fsErrors, style);
    ImGui::PopID();
    // A message that names neither file (a link error, an engine's other complaint): shown whole.
    if (ours && !compiling && vsErrors.empty() && fsErrors.empty()) {
        const ImVec4 red(1, 0.45f, 0.45f, 1);
        if (!status.modelError.empty()) textAtSpaces("model: " + status.modelError, &red);
        if (!status.glError.empty()) textAtSpaces("GL: " + status.glError, &red);
    }

    // Files: two path fields, save / load (read through core's fence), reset.
    const float fieldW = std::max(80.0f, ImGui::GetContentRegionAvail().x * 0.5f - ImGui::GetStyle().ItemSpacing.x);
    inputString("##vpath", vertexPath, fieldW);
    sameLineIfFits(fieldW);
    inputString("##fpath", fragmentPath, fieldW);
    auto report = [&](Status s) {
        if (!s) message_ = s.error->message();
    };
    if (ImGui::Button("save pair")) report(save());
    sameLineIfFits(buttonWidth("load pair"));
    if (ImGui::Button("load pair")) report(load(session));
    const Lesson* lesson = session.lesson();
    const char* resetLabel = lesson && lesson->shaders ? "reset to the lesson's pair" : "reset to the lit shaders";
    sameLineIfFits(buttonWidth(resetLabel));
    if (ImGui::Button(resetLabel)) reset(session);
    if (!message_.empty()) textAtSpaces(message_);
}

void ShaderEditor::drawUniforms(Session& session, const PanelStyle&) {
    if (!session.drawsUserPair()) return;
    ImGui::Separator();
    ImGui::TextUnformatted("Your shader's uniforms");
    bool changed = false;
    const float w = std::max(60.0f, ImGui::GetContentRegionAvail().x * 0.55f);
    for (const ShaderUniformInfo& u : session.shaderUniforms()) {
        if (u.documented || u.columns != 1 || u.components > 4) continue;
        UserUniformValue& v = valueOf(u);
        const std::string label = u.name + "##u";
        ImGui::SetNextItemWidth(w);
        if (v.integer) {
            const ImGuiDataType type = ImGuiDataType_S32;
            changed |= ImGui::DragScalarN(label.c_str(), type, v.i.data(), v.components, 0.05f);
        } else if ((v.components == 3 || v.components == 4) && nameSaysColour(u.name)) {
            changed |= v.components == 3 ? ImGui::ColorEdit3(label.c_str(), v.f.data(), ImGuiColorEditFlags_Float)
                                         : ImGui::ColorEdit4(label.c_str(), v.f.data(), ImGuiColorEditFlags_Float);
        } else {
            changed |= ImGui::DragScalarN(label.c_str(), ImGuiDataType_Float, v.f.data(), v.components, 0.01f,
                                          nullptr, nullptr, "%.3f");
        }
    }
    // The program's own: set from the scene every frame (docs/shader-uniforms.md), so not editable here.
    std::string documented;
    for (const ShaderUniformInfo& u : session.shaderUniforms())
        if (u.documented && u.name.find('[') == std::string::npos) documented += (documented.empty() ? "" : ", ") + u.name;
        else if (u.documented && u.name.find("[0]") != std::string::npos)
            documented += (documented.empty() ? "" : ", ") + u.name.substr(0, u.name.find('[')) + "[]";
    if (!documented.empty()) ImGui::TextDisabled("set from the scene (read-only): %s", documented.c_str());
    for (const ShaderUniformInfo& u : session.shaderUniforms())
        if (!u.documented && u.columns != 1) ImGui::TextDisabled("%s: a matrix, left at 0", u.name.c_str());
    if (changed) sendUniforms(session);
}

void ShaderEditor::drawPickWithUserPair(const Session& session, const std::optional<Pick>& pick, const PanelStyle&) {
    textAtSpaces("Your shader pair draws the scene: the model runs it on its GLSL interpreter, so there is no "
                 "record of the course's shading equation here. What both engines give at the pick:");
    if (!pick) {
        textAtSpaces("Click a pixel in the scene view.");
        return;
    }
    ImGui::Text("pixel (%d, %d) in GL window coordinates", pick->x, pick->y);
    auto facts = [&](const char* engine, const Frame& f) {
        if (pick->x < 0 || pick->y < 0 || pick->x >= f.width || pick->y >= f.height) return;
        const size_t p = size_t(pick->y) * size_t(f.width) + size_t(pick->x);
        const uint8_t* c = f.pixel(pick->x, pick->y);
        ImGui::Text("%s: %s, depth24 %u, colour (%d %d %d %d)", engine, f.coverage[p] ? "covered" : "not covered",
                    f.depth24[p], c[0], c[1], c[2], c[3]);
    };
    facts("model", session.model().frame);
    if (session.gl()) facts("GL", session.gl()->frame);
    const auto& fragments = session.pickedShaderFragments();
    ImGui::Text("fragment shader runs at the pick (model): %zu", fragments.size());
    for (size_t k = 0; k < fragments.size(); ++k) {
        const PickedShaderFragment& f = fragments[k];
        char text[256];
        std::snprintf(text, sizeof text, "%zu. mesh %zu, gl_FragCoord.z %.7g, %s%s%s, output (%.4g %.4g %.4g %.4g)",
                      k + 1, f.mesh, double(f.fragCoordZ), f.frontFacing ? "front" : "back",
                      f.failedEarlyDepth ? ", failed the early depth test" : "", f.discarded ? ", discarded" : "",
                      double(f.color[0]), double(f.color[1]), double(f.color[2]), double(f.color[3]));
        textAtSpaces(text);
    }
}

}  // namespace pl::gui
