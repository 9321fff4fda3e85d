// The Shader tab's state (issue 14): the vertex and fragment sources being
// edited, handed to the session (both engines) ~150 ms after the last
// keystroke; the errors each engine reported, by line; save/load of a pair;
// and the values of the pair's own uniforms for the Parameters tab. No engine
// runs here: the session compiles on its worker and keeps the last good pair.
#pragma once
#include <chrono>
#include <map>
#include <string>
#include <vector>

#include "gui/panels/panels.h"
#include "gui/session.h"
#include "shader_pair.h"

namespace pl::gui {

// How long after the last keystroke an edit is compiled (typing is not
// compiled letter by letter; a pause of a sixth of a second is).
constexpr double kShaderDebounceMs = 150.0;

// One line an engine's message names: "NAME:LINE..." in a compile log (both
// engines report file:line; Mesa's log is #line-mapped by core/gl).
struct ShaderErrorLine {
    int line = 0;             // 1-based
    std::string text;         // the message's line, engine named
};
// The lines of `message` (one engine's log, lines prefixed `engine`) that name
// `fileName`, in order.
std::vector<ShaderErrorLine> errorLinesOf(const std::string& message, const std::string& fileName,
                                          const std::string& engine);

// Whether a vec3/vec4 uniform's name says it is a colour (the Parameters tab
// gives it a colour picker): color, colour, albedo, tint, Cd, Cs, …
bool nameSaysColour(const std::string& name);

class ShaderEditor {
public:
    // Each frame, before drawing: follow the session's pair (a lesson opened
    // with its own, or the course's: the starter), send a debounced edit.
    void update(Session& session, std::chrono::steady_clock::time_point now);
    // The Shader tab; the Parameters tab's "shader uniforms" section; the
    // fragment tab's plain view of the pick when a user pair is drawn.
    void drawTab(Session& session, const PanelStyle& style);
    void drawUniforms(Session& session, const PanelStyle& style);
    static void drawPickWithUserPair(const Session& session, const std::optional<Pick>& pick, const PanelStyle& style);

    // The texts and their names (what error messages name).
    std::string vertexText, fragmentText, vertexName, fragmentName;
    // A keystroke: the debounce starts again.
    void edited(std::chrono::steady_clock::time_point now);
    // Save / load the two editors to / from the path fields; back to the
    // lesson's pair (or the starter). Errors go to message().
    Status save();
    Status load(Session& session);
    void reset(Session& session);
    // What a reflected slider does: the pair's uniform `name` takes `values`
    // (as many as it has components) on both engines. False: no such editable uniform.
    bool setUniformValue(Session& session, const std::string& name, const std::vector<float>& values);
    const std::string& message() const { return message_; }
    bool pending() const { return pending_; }
    // How long until a pending edit is due (the window sleeps that long at most).
    double secondsUntilDue(std::chrono::steady_clock::time_point now) const;
    std::string vertexPath = "my.vert", fragmentPath = "my.frag";

    // Replace both texts (a load, a lesson's pair): the editors start afresh
    // (a new widget id, so ImGui drops an active edit's copy of the old text).
    void setTexts(const ShaderPairFiles& pair);

private:
    void applyNow(Session& session);
    void sendUniforms(Session& session);
    UserUniformValue& valueOf(const ShaderUniformInfo& u);
    ShaderPairFiles startingPair(const Session& session, std::string& why) const;
    int textsGeneration_ = 0;
    int vertexCaretLine_ = -1, fragmentCaretLine_ = -1;  // where each editor last kept its caret in view
    uint64_t followedSerial_ = ~uint64_t(0);   // the session's pair serial the texts follow
    uint64_t uniformsForStatus_ = ~uint64_t(0);
    bool pending_ = false;
    std::chrono::steady_clock::time_point lastEdit_;
    std::string message_;
    // The user's values, by name and type (kept across recompiles while both match).
    std::map<std::string, UserUniformValue> values_;
};

}  // namespace pl::gui
