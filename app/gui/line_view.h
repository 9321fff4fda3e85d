// The "Line by line" tab as plain data (issue 14, item 2): a shader's source
// with each line's recorded values beside it, for one fragment at the pick or
// one vertex of its triangle. A pure function of the source text, the
// interpreter's ShaderRecord and what the user selected (which iteration of
// each loop, where the step cursor is); the panel draws it, tests read it.
// Every value is copied from the record (or from the GL probe's trace): no
// shader math here.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "model/scene_shaders.h"
#include "shader/shader_record.h"
#include "trace/trace.h"

namespace pl::gui {

// One source piece as the interpreter compiled it (its name, its text); a
// record's `piece` indexes these.
struct LineSource {
    std::string name, text;
};

// What the session recorded at the pick with the pair being drawn, on the
// interpreter (Session::lineRecord): every fragment at the pixel, and for each
// the vertex shader run on its triangle's three vertices.
struct LineRecord {
    int x = -1, y = -1;               // the pick, GL window coordinates
    bool litPair = true;              // the course's lit.vert + lit.frag (the GL probe lines up with it)
    std::vector<LineSource> fragmentPieces, vertexPieces;
    std::vector<RecordedFragment> fragments;                       // in draw order
    std::vector<std::array<shader::ShaderRecord, 3>> vertexRecords;  // per fragment, its triangle's corners
    std::string error;                // why there is no record (a compile error, …)
};

// A loop is named by where its statement is.
using LoopSite = std::pair<int, int>;  // (piece, line)

// What the user chose; the panel keeps it between frames.
struct LineViewState {
    int fragment = 0;         // which of the pick's fragments
    bool vertexStage = false; // the vertex shader of that fragment's triangle instead
    int corner = 0;           // which of its three vertices (0 = the first, the provoking one by default)
    int cursor = -1;          // the step: an index into the record's values; −1: none
    std::map<LoopSite, int> iterations;  // the iteration shown for each loop (absent: 0)
    bool ranOnly = false;     // list only the lines that ran
    int recordX = -1, recordY = -1;  // the pick the choices above were made for (a new pick resets them)
    int scrolledTo = -1;      // the panel: the cursor whose line it last scrolled to
};

struct LineValue {
    size_t step = 0;                 // index into ShaderRecord::values (execution order)
    std::string name, type;
    std::vector<double> values;      // every component as recorded
    std::string text;                // the values written out: "(0.25, 1, nan)"
    bool nonFinite = false;          // a component is NaN or ±Inf
    bool firstNonFinite = false;     // the first such value of the run
    bool discard = false;            // `discard` executed here
    std::vector<int> loopIterations;
    // GL's probe value of the same quantity, when GL reports one (the course's pair).
    bool haveGl = false;
    std::string glLabel;             // the probe's field: "β (light 0)"
    std::vector<double> glValues;
    std::string glText;
};

struct LineRow {
    int piece = 0, line = 0;         // 1-based line in its piece
    std::string text;                // the source line, tabs as spaces
    std::vector<LineValue> values;   // assigned on this line in the iterations shown, in execution order
    bool executed = false;           // any record on this line in any iteration
    bool current = false;            // the step cursor's statement is on this line
    int loop = -1;                   // a loop statement: its index in LineView::loops
};

struct LineLoop {
    LoopSite site;
    int iterations = 0;  // how many ran (inside the outer loops' shown iterations)
    int shown = 0;       // the iteration shown (clamped to what ran)
    std::string where;   // "shaders/shading.glsl:97"
};

struct LineSection {
    std::string name;  // the piece's name: "shaders/lit.frag", "toon.frag"
    std::vector<LineRow> rows;
};

struct LineView {
    bool haveRecord = false;
    std::vector<std::pair<std::string, std::string>> header;  // label, value: output, gl_FragCoord, gl_FrontFacing, …
    std::vector<LineSection> sections;  // pieces with a recorded value, in the order they first ran
    std::vector<LineLoop> loops;
    size_t stepCount = 0;               // records in the run
    int cursor = -1;                    // clamped
    std::string cursorText;             // "step 3 of 40: b = (…) at shading.glsl:102"
    std::optional<size_t> firstNonFiniteStep;
    std::optional<size_t> discardStep;
    std::string glNote;                 // what GL reports beside the model's values
    std::vector<std::string> notes;
    int fragmentCount = 0;
};

struct LineViewInputs {
    const LineRecord* record = nullptr;
    const Trace* glTrace = nullptr;  // the GL engine's pixel trace at the same pick (probe), may be null
    LineViewState state;
};

LineView buildLineView(const LineViewInputs& in);

// The record the state looks at (fragment or vertex), null if none.
const shader::ShaderRecord* selectedRecord(const LineRecord& record, const LineViewState& state);

// Move the step cursor by `delta` statements (clamped to the run; from −1 a
// step forward goes to the first), and show the loop iterations that
// statement ran in.
void stepLineView(LineViewState& state, const shader::ShaderRecord& record, int delta);
// Put the cursor on step `step` (clamped), with its iterations shown.
void setLineViewCursor(LineViewState& state, const shader::ShaderRecord& record, int step);

// "(0.25, 1, nan)" for a record's values by its type (ints and bools exactly).
std::string formatRecordValues(const std::vector<double>& values, const std::string& type);

}  // namespace pl::gui
