#include "gui/line_view.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <tuple>

namespace pl::gui {

namespace {

using shader::ShaderRecord;
using shader::ShaderValueRecord;

std::vector<std::string> splitLines(const std::string& text) {
    std::vector<std::string> lines;
    std::string line;
    for (char c : text) {
        if (c == '\n') {
            lines.push_back(line);
            line.clear();
        } else if (c == '\t') {
            line += "    ";
        } else if (c != '\r') {
            line += c;
        }
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

LoopSite siteOf(const ShaderValueRecord& v, size_t depth) {
    const int piece = depth < v.loopPieces.size() ? v.loopPieces[depth] : v.piece;
    const int line = depth < v.loopLines.size() ? v.loopLines[depth] : 0;
    return {piece, line};
}

bool anyNonFinite(const std::vector<double>& values) {
    for (double x : values)
        if (!std::isfinite(x)) return true;
    return false;
}

template <int N, class T>
std::vector<double> vals(const glm::vec<N, T>& v) {
    std::vector<double> out;
    for (int i = 0; i < N; ++i) out.push_back(double(v[i]));
    return out;
}

std::string pieceName(const std::vector<LineSource>& pieces, int piece) {
    return piece >= 0 && size_t(piece) < pieces.size() ? pieces[size_t(piece)].name : "<piece " + std::to_string(piece) + ">";
}

// What the tab shows of a piece: its file name. A lesson's pair is named by its
// absolute path, which a narrow panel would break mid-word; the stage and the
// lesson are already on screen.
std::string shownName(const std::vector<LineSource>& pieces, int piece) {
    const std::string name = pieceName(pieces, piece);
    const size_t slash = name.find_last_of('/');
    return slash == std::string::npos ? name : name.substr(slash + 1);
}

// Where GL's probe (shaders/probe.glsl) reports a value of the course's pair:
// its hooks take the variables by name — PROBE_SURFACE(X, n, v, albedo) in
// lit.frag's main, PROBE_LIGHT(i, Y, phi, l, dist, b, …) in shading.glsl's
// light loop, PROBE_END(fragColor) — each after its last assignment, so the
// GL value belongs beside that assignment.
struct GlValue {
    std::string label;
    std::vector<double> values;
};
std::optional<GlValue> glProbeValue(const ShaderValueRecord& v, const std::string& piece, const FragmentRecord& g,
                                    const Trace& gl) {
    const ShadingRecord& s = g.shading;
    if (piece == "shaders/lit.frag") {
        if (v.name == "n") return GlValue{"n", vals(s.normal)};
        if (v.name == "v") return GlValue{"v", vals(s.view)};
        if (v.name == "albedo") return GlValue{"albedo C_d", vals(s.albedo)};
        if (v.name == "radiance") return GlValue{"L_o", vals(glm::vec3(s.color))};
        if (v.name == "fragColor") return GlValue{"L_o (output)", vals(s.color)};
        return std::nullopt;
    }
    if (piece != "shaders/shading.glsl" || v.loopIterations.size() != 1) return std::nullopt;
    const int i = v.loopIterations[0];
    if (i < 0 || uint32_t(i) >= s.lightCount || s.lightBegin + uint32_t(i) >= gl.lightTerms.size()) return std::nullopt;
    const LightTermRecord& t = gl.lightTerms[s.lightBegin + uint32_t(i)];
    const std::string light = " (light " + std::to_string(i) + ")";
    if (v.name == "l") return GlValue{"l" + light, vals(t.l)};
    if (v.name == "dist") return GlValue{"|Y − X|" + light, {double(t.distance)}};
    if (v.name == "b") return GlValue{"β" + light, vals(t.beta)};
    if (v.name == "nDotL") return GlValue{"n·l" + light, {double(t.nDotL)}};
    if (v.name == "h") return GlValue{"h" + light, vals(t.h)};
    if (v.name == "r") return GlValue{"r" + light, vals(t.r)};
    if (v.name == "cosine") return GlValue{"specular cosine" + light, {double(t.specularCosine)}};
    if (v.name == "diffuse") return GlValue{"diffuse" + light, vals(t.diffuse)};
    if (v.name == "specular") return GlValue{"specular" + light, vals(t.specular)};
    return std::nullopt;
}

// lit.vert's outputs GL's transform feedback captures (trace.vertices).
std::optional<GlValue> glVertexValue(const ShaderValueRecord& v, const std::string& piece, const VertexRecord& g) {
    if (piece != "shaders/lit.vert") return std::nullopt;
    if (v.name == "posWorld") return GlValue{"posWorld", vals(g.posWorld)};
    if (v.name == "gl_Position") return GlValue{"gl_Position", vals(g.posClip)};
    return std::nullopt;
}

// For each record: is it the last assignment of its name in its piece and
// loop iterations (the value a probe hook after it sees)?
std::vector<bool> lastInScope(const ShaderRecord& r) {
    std::vector<bool> last(r.values.size(), false);
    std::set<std::tuple<std::string, int, std::vector<int>>> seen;
    for (size_t k = r.values.size(); k-- > 0;) {
        const ShaderValueRecord& v = r.values[k];
        last[k] = seen.insert({v.name, v.piece, v.loopIterations}).second;
    }
    return last;
}

std::string fmtNumber(double x) {
    if (std::isnan(x)) return "NaN";
    if (std::isinf(x)) return x > 0 ? "+Inf" : "-Inf";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
}

}  // namespace

std::string formatRecordValues(const std::vector<double>& values, const std::string& type) {
    const bool isBool = type.rfind("bool", 0) == 0 || type.rfind("bvec", 0) == 0;
    std::string s;
    for (size_t i = 0; i < values.size(); ++i) {
        if (i) s += ", ";
        s += isBool ? (values[i] != 0 ? "true" : "false") : fmtNumber(values[i]);
    }
    return values.size() == 1 ? s : "(" + s + ")";
}

const ShaderRecord* selectedRecord(const LineRecord& record, const LineViewState& state) {
    if (state.fragment < 0 || size_t(state.fragment) >= record.fragments.size()) return nullptr;
    if (!state.vertexStage) return &record.fragments[size_t(state.fragment)].record;
    if (size_t(state.fragment) >= record.vertexRecords.size() || state.corner < 0 || state.corner > 2) return nullptr;
    return &record.vertexRecords[size_t(state.fragment)][size_t(state.corner)];
}

void setLineViewCursor(LineViewState& state, const ShaderRecord& record, int step) {
    if (record.values.empty()) {
        state.cursor = -1;
        return;
    }
    state.cursor = std::clamp(step, 0, int(record.values.size()) - 1);
    const ShaderValueRecord& v = record.values[size_t(state.cursor)];
    for (size_t d = 0; d < v.loopIterations.size(); ++d) state.iterations[siteOf(v, d)] = v.loopIterations[d];
}

void stepLineView(LineViewState& state, const ShaderRecord& record, int delta) {
    if (record.values.empty()) return;
    int next = state.cursor < 0 ? (delta >= 0 ? delta - 1 : int(record.values.size()) + delta) : state.cursor + delta;
    setLineViewCursor(state, record, next);
}

LineView buildLineView(const LineViewInputs& in) {
    LineView view;
    if (!in.record) return view;
    const LineRecord& rec = *in.record;
    view.fragmentCount = int(rec.fragments.size());
    if (!rec.error.empty()) view.notes.push_back(rec.error);
    const ShaderRecord* record = selectedRecord(rec, in.state);
    if (!record) {
        if (rec.error.empty())
            view.notes.push_back(rec.fragments.empty() ? "no fragment reaches the picked pixel"
                                                       : "no such fragment or vertex at the pick");
        return view;
    }
    view.haveRecord = true;
    const std::vector<LineSource>& pieces = in.state.vertexStage ? rec.vertexPieces : rec.fragmentPieces;
    const RecordedFragment& f = rec.fragments[size_t(in.state.fragment)];

    // The GL side at the same pick: the k-th fragment there, if it is of the same mesh.
    const FragmentRecord* glFragment = nullptr;
    std::optional<VertexRecord> glVertexRecord;  // (glVertex points at it)
    const VertexRecord* glVertex = nullptr;
    if (in.glTrace && rec.litPair) {
        const Trace& gl = *in.glTrace;
        if (!in.state.vertexStage) {
            // Paired by source triangle (GL runs no shader for a fragment that
            // fails its early depth test, so the k-th need not be the k-th).
            std::array<uint32_t, 3> mine = f.vertices;
            std::sort(mine.begin(), mine.end());
            for (const FragmentRecord* g : gl.fragmentsAt(rec.x, rec.y)) {
                if (g->primitive >= gl.primitiveCount()) continue;
                const PrimitiveRecord p = gl.primitive(g->primitive);
                if (p.mesh != f.mesh) continue;
                std::array<uint32_t, 3> theirs{};
                bool known = true;
                for (int j = 0; j < 3; ++j) {
                    const uint32_t r = p.vertexRecords[size_t(j)];
                    known = known && r < gl.vertexCount();
                    if (known) theirs[size_t(j)] = gl.vertex(r).index;
                }
                std::sort(theirs.begin(), theirs.end());
                if (known && theirs == mine) {
                    glFragment = g;
                    break;
                }
            }
        } else if (f.mesh < gl.meshVertexBase.size()) {
            const uint32_t vertex = f.vertices[size_t(in.state.corner)];
            const size_t end = f.mesh + 1 < gl.meshVertexBase.size() ? gl.meshVertexBase[f.mesh + 1] : gl.vertexCount();
            for (size_t i = gl.meshVertexBase[f.mesh]; i < end && i < gl.vertexCount(); ++i)
                if (VertexRecord v = gl.vertex(i); v.index == vertex) {
                    glVertexRecord = v;
                    glVertex = &*glVertexRecord;
                    break;
                }
        }
    }
    if (!rec.litPair)
        view.glNote = "GL reports no per-line values for this shader pair: the probe that reads values back from GL "
                      "is built into the course's shaders only. GL's picture of the pair is in the scene view.";
    else if (!in.state.vertexStage)
        view.glNote = glFragment ? "GL: the probe's values (shaders/probe.glsl) stand beside the model's where it "
                                   "reports one: n, v, albedo, the light loop's l, dist, b (β), nDotL, h, r, cosine, "
                                   "diffuse, specular, and the output. GL reports no other per-line values."
                                 : "GL: no probe record of this fragment yet (it follows the model's).";
    else
        view.glNote = glVertex ? "GL: transform feedback's posWorld and gl_Position stand beside the model's; GL "
                                 "reports no other per-line values of the vertex shader."
                               : "GL: no transform feedback record of this vertex yet.";

    // The header: which invocation, its built-in inputs and its output.
    if (!in.state.vertexStage) {
        view.header.push_back({"fragment", std::to_string(in.state.fragment + 1) + " of " +
                                               std::to_string(rec.fragments.size()) + " at pixel (" +
                                               std::to_string(rec.x) + ", " + std::to_string(rec.y) + "), mesh " +
                                               std::to_string(f.mesh)});
        view.header.push_back({"gl_FragCoord", formatRecordValues({f.x + 0.5, f.y + 0.5, double(f.fragCoordZ),
                                                                   double(f.fragCoordW)}, "vec4")});
        view.header.push_back({"gl_FrontFacing", f.frontFacing ? "true" : "false"});
        std::string output = formatRecordValues(vals(f.color), "vec4");
        if (f.discarded) output = "discarded (" + output + " not written)";
        else if (f.failedEarlyDepth) output += " (failed the early depth test: ran as a helper, not written)";
        view.header.push_back({"output 0", output});
        if (glFragment) view.header.push_back({"GL: output 0", formatRecordValues(vals(glFragment->shading.color), "vec4")});
    } else {
        view.header.push_back({"vertex", std::to_string(f.vertices[size_t(in.state.corner)]) + " of mesh " +
                                             std::to_string(f.mesh) + " (corner " + std::to_string(in.state.corner) +
                                             " of the triangle of fragment " + std::to_string(in.state.fragment + 1) + ")"});
        if (glVertex) view.header.push_back({"GL: gl_Position", formatRecordValues(vals(glVertex->posClip), "vec4")});
    }

    // Loops, outermost first: how many iterations ran inside the outer loops'
    // shown iterations, and which one is shown.
    std::map<LoopSite, int> shown, count, countOnItsLine;
    std::vector<LoopSite> order;
    size_t maxDepth = 0;
    for (const ShaderValueRecord& v : record->values) maxDepth = std::max(maxDepth, v.loopIterations.size());
    auto matches = [&](const ShaderValueRecord& v, size_t depth) {
        for (size_t d = 0; d < depth && d < v.loopIterations.size(); ++d) {
            auto s = shown.find(siteOf(v, d));
            if (s == shown.end() || s->second != v.loopIterations[d]) return false;
        }
        return true;
    };
    for (size_t depth = 0; depth < maxDepth; ++depth) {
        std::vector<LoopSite> here;
        for (const ShaderValueRecord& v : record->values) {
            if (v.loopIterations.size() <= depth) continue;
            const LoopSite site = siteOf(v, depth);
            if (shown.count(site)) continue;  // placed at a shallower depth already
            if (!count.count(site)) {
                count[site] = 0;
                here.push_back(site);
            }
            // The loop statement's own line (its `++i`) is recorded after the
            // counter moved on: the last one names an iteration that never ran.
            if (!matches(v, depth)) continue;
            const bool ownLine = LoopSite{v.piece, v.line} == site;
            int& n = ownLine ? countOnItsLine[site] : count[site];
            n = std::max(n, v.loopIterations[depth] + 1);
        }
        for (const LoopSite& site : here) {
            if (count[site] == 0) count[site] = countOnItsLine[site];  // a loop written on one line
            auto want = in.state.iterations.find(site);
            const int asked = want == in.state.iterations.end() ? 0 : want->second;
            shown[site] = std::clamp(asked, 0, std::max(0, count[site] - 1));
            order.push_back(site);
        }
    }
    std::map<LoopSite, int> loopIndex;
    for (const LoopSite& site : order) {
        loopIndex[site] = int(view.loops.size());
        view.loops.push_back({site, count[site], shown[site], shownName(pieces, site.first) + ":" + std::to_string(site.second)});
    }

    // Values by line, the first NaN/Inf and the discard.
    view.stepCount = record->values.size();
    view.cursor = record->values.empty() ? -1 : std::min(in.state.cursor, int(record->values.size()) - 1);
    const std::vector<bool> last = lastInScope(*record);
    std::map<std::pair<int, int>, std::vector<LineValue>> byLine;
    std::set<std::pair<int, int>> executed;
    std::vector<int> recordedPieces;  // in the order they first ran (lit.frag before shading.glsl)
    for (size_t k = 0; k < record->values.size(); ++k) {
        const ShaderValueRecord& v = record->values[k];
        const bool nonFinite = anyNonFinite(v.values);
        if (nonFinite && !view.firstNonFiniteStep) view.firstNonFiniteStep = k;
        const bool discard = v.name == shader::kDiscardRecordName;
        if (discard && !view.discardStep) view.discardStep = k;
        executed.insert({v.piece, v.line});
        if (std::find(recordedPieces.begin(), recordedPieces.end(), v.piece) == recordedPieces.end())
            recordedPieces.push_back(v.piece);
        if (!matches(v, v.loopIterations.size())) continue;
        LineValue lv;
        lv.step = k;
        lv.name = v.name;
        lv.type = v.type;
        lv.values = v.values;
        lv.text = discard ? "discard" : formatRecordValues(v.values, v.type);
        lv.nonFinite = nonFinite;
        lv.firstNonFinite = view.firstNonFiniteStep == k;
        lv.discard = discard;
        lv.loopIterations = v.loopIterations;
        std::optional<GlValue> g;
        if (last[k] && glFragment) g = glProbeValue(v, pieceName(pieces, v.piece), *glFragment, *in.glTrace);
        if (last[k] && glVertex) g = glVertexValue(v, pieceName(pieces, v.piece), *glVertex);
        if (g) {
            lv.haveGl = true;
            lv.glLabel = g->label;
            lv.glValues = g->values;
            lv.glText = formatRecordValues(g->values, v.type);
        }
        byLine[{v.piece, v.line}].push_back(std::move(lv));
    }
    if (view.cursor >= 0) {
        const ShaderValueRecord& v = record->values[size_t(view.cursor)];
        view.cursorText = "step " + std::to_string(view.cursor + 1) + " of " + std::to_string(view.stepCount) + ": " +
                          (v.name == shader::kDiscardRecordName ? std::string("discard")
                                                                : v.name + " = " + formatRecordValues(v.values, v.type)) +
                          " at " + shownName(pieces, v.piece) + ":" + std::to_string(v.line);
    }
    if (view.firstNonFiniteStep) {
        const ShaderValueRecord& v = record->values[*view.firstNonFiniteStep];
        view.notes.push_back("first NaN/Inf: " + v.name + " at " + shownName(pieces, v.piece) + ":" +
                             std::to_string(v.line) + " (step " + std::to_string(*view.firstNonFiniteStep + 1) + ")");
    }
    if (view.discardStep) {
        const ShaderValueRecord& v = record->values[*view.discardStep];
        view.notes.push_back("discard at " + shownName(pieces, v.piece) + ":" + std::to_string(v.line) + " (step " +
                             std::to_string(*view.discardStep + 1) + ")");
    }

    // Each piece that ran: every line of its source, with what was assigned there.
    for (int p : recordedPieces) {
        LineSection section;
        section.name = shownName(pieces, p);
        const std::vector<std::string> lines =
            p >= 0 && size_t(p) < pieces.size() ? splitLines(pieces[size_t(p)].text) : std::vector<std::string>{};
        for (size_t i = 0; i < lines.size(); ++i) {
            LineRow row;
            row.piece = p;
            row.line = int(i) + 1;
            row.text = lines[i];
            row.executed = executed.count({p, row.line}) > 0;
            auto values = byLine.find({p, row.line});
            if (values != byLine.end()) row.values = std::move(values->second);
            auto loop = loopIndex.find({p, row.line});
            if (loop != loopIndex.end()) row.loop = loop->second;
            if (view.cursor >= 0) {
                const ShaderValueRecord& c = record->values[size_t(view.cursor)];
                row.current = c.piece == p && c.line == row.line;
            }
            section.rows.push_back(std::move(row));
        }
        view.sections.push_back(std::move(section));
    }
    return view;
}

}  // namespace pl::gui
