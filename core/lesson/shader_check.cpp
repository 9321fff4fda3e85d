// Shader checks: the learner's pair against the lesson's reference pair on the
// model engine's GLSL interpreter (shader_check.h).
#include "lesson/shader_check.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "model/model_engine.h"

namespace pl {

FrameMatch matchFrames(const Frame& student, const Frame& reference, int tolerance) {
    FrameMatch m;
    m.tolerance = tolerance;
    if (student.width != reference.width || student.height != reference.height) return m;
    const int w = student.width, h = student.height;
    // Reading order: the picture's top row first (window row h − 1), left to right.
    for (int imageY = 0; imageY < h; ++imageY) {
        const int y = h - 1 - imageY;
        for (int x = 0; x < w; ++x) {
            const size_t i = size_t(y) * size_t(w) + size_t(x);
            const bool a = student.coverage[i] != 0, b = reference.coverage[i] != 0;
            if (!a && !b) continue;
            int delta = 0;
            if (a && b)
                for (int c = 0; c < 4; ++c)
                    delta = std::max(delta, std::abs(int(student.rgba8[i * 4 + size_t(c)]) - int(reference.rgba8[i * 4 + size_t(c)])));
            if (a && b) m.maxDelta = std::max(m.maxDelta, delta);
            const bool differs = a != b || delta > tolerance;
            if (!differs) continue;
            ++m.pixelsDiffering;
            if (a != b) ++m.coverageDiffers;
            if (m.first) continue;
            PixelDifference d;
            d.imageX = x;
            d.imageY = imageY;
            d.windowX = x;
            d.windowY = y;
            d.studentCovered = a;
            d.referenceCovered = b;
            d.delta = delta;
            for (int c = 0; c < 4; ++c) {
                d.student[size_t(c)] = student.rgba8[i * 4 + size_t(c)];
                d.reference[size_t(c)] = reference.rgba8[i * 4 + size_t(c)];
            }
            m.first = d;
        }
    }
    m.match = m.pixelsDiffering == 0;
    return m;
}

namespace {
std::string rgba(const std::array<uint8_t, 4>& c, bool covered) {
    if (!covered) return "not covered";
    char buf[48];
    std::snprintf(buf, sizeof buf, "(%d %d %d %d)", c[0], c[1], c[2], c[3]);
    return buf;
}
}  // namespace

std::string describeMatch(const FrameMatch& m) {
    std::ostringstream s;
    if (m.match) {
        s << "matches the reference (same coverage, max |Δ| " << m.maxDelta << "/255, tolerance " << m.tolerance << ")";
        return s.str();
    }
    s << "differs from the reference at " << m.pixelsDiffering << " pixel(s)";
    if (m.coverageDiffers) s << " (" << m.coverageDiffers << " covered by one only)";
    s << ", max |Δ| " << m.maxDelta << "/255 (tolerance " << m.tolerance << ")";
    if (m.first) {
        const PixelDifference& d = *m.first;
        s << "; first in reading order at image (" << d.imageX << ", " << d.imageY << ") = window (" << d.windowX << ", "
          << d.windowY << "): yours " << rgba(d.student, d.studentCovered) << ", reference "
          << rgba(d.reference, d.referenceCovered);
    }
    return s.str();
}

bool isShaderCheck(const LessonTask& task) { return task.reference.has_value(); }

Status taskState(const Lesson& lesson, size_t index, Scene& scene, RenderSettings& settings) {
    if (index >= lesson.tasks.size()) return Error{"tasks[" + std::to_string(index) + "]", "no such task", ""};
    scene = lesson.scene;
    settings = lesson.settings;
    if (Status s = applyTaskSet(lesson, scene, settings, lesson.tasks[index].set); !s)
        return Error{lesson.lessonFile + ": tasks[" + std::to_string(index) + "].set", s.error->message(), ""};
    return {};
}

Expected<ShaderCheckOutcome> runShaderTaskCheck(const Lesson& lesson, size_t index, const ShaderPairFiles& student) {
    Scene scene;
    RenderSettings settings;
    if (Status s = taskState(lesson, index, scene, settings); !s) return *s.error;
    const LessonTask& task = lesson.tasks[index];
    const std::string where = lesson.lessonFile + ": tasks[" + std::to_string(index) + "].check";
    if (!task.reference) return Error{where, "is not a shader check", "give it a reference pair"};
    if (Status s = validateSettings(settings); !s) return *s.error;
    auto yours = makeSceneInterpreter(student);
    if (!yours) return Error{"your shader", yours.error().message(), "fix the line it names"};
    auto reference = makeSceneInterpreter(*task.reference);
    if (!reference) return Error{where + ".reference", reference.error().message(), ""};
    auto studentFrame = drawSceneWithInterpreter(scene, settings, **yours);
    if (!studentFrame) return Error{"your shader", studentFrame.error().message(), ""};
    auto referenceFrame = drawSceneWithInterpreter(scene, settings, **reference);
    if (!referenceFrame) return Error{where + ".reference", referenceFrame.error().message(), ""};

    ShaderCheckOutcome out;
    out.model = matchFrames(*studentFrame, *referenceFrame, task.check.value("tolerance", kDefaultShaderCheckTolerance));
    out.passed = out.model.match;
    out.studentPieces = {std::filesystem::path(student.fragmentName).filename().string()};
    out.referencePieces = {std::filesystem::path(task.reference->fragmentName).filename().string()};
    if (out.model.first) {
        // Both pairs again with that pixel recorded: what each fragment shader did there.
        const PixelDifference& d = *out.model.first;
        (void)drawSceneWithInterpreter(scene, settings, **yours, d.windowX, d.windowY, &out.studentStory);
        (void)drawSceneWithInterpreter(scene, settings, **reference, d.windowX, d.windowY, &out.referenceStory);
    }
    out.detail = "model (GLSL interpreter): " + describeMatch(out.model);
    return out;
}

std::vector<std::string> describeStory(const std::vector<RecordedFragment>& story, const std::vector<std::string>& pieces) {
    std::vector<std::string> lines;
    if (story.empty()) lines.push_back("  no fragment reached the pixel");
    for (size_t k = 0; k < story.size(); ++k) {
        const RecordedFragment& f = story[k];
        char head[200];
        std::snprintf(head, sizeof head, "  fragment %zu (mesh %zu, z %.6f)%s: output (%.5g, %.5g, %.5g, %.5g)", k, f.mesh,
                      double(f.fragCoordZ), f.failedEarlyDepth ? " failed the depth test" : f.discarded ? " discarded" : "",
                      double(f.color.r), double(f.color.g), double(f.color.b), double(f.color.a));
        lines.push_back(head);
        // Each variable's last value, in the order the shader first assigned it.
        std::vector<std::string> order;
        std::map<std::string, const shader::ShaderValueRecord*> last;
        for (const shader::ShaderValueRecord& v : f.record.values) {
            if (!last.count(v.name)) order.push_back(v.name);
            last[v.name] = &v;
        }
        for (const std::string& name : order) {
            const shader::ShaderValueRecord& v = *last[name];
            std::ostringstream s;
            s.precision(5);
            s << "    " << v.name << " = ";
            if (v.values.size() == 1) s << v.values[0];
            else {
                s << "(";
                for (size_t i = 0; i < v.values.size() && i < 16; ++i) s << (i ? ", " : "") << v.values[i];
                s << (v.values.size() > 16 ? ", …)" : ")");
            }
            const std::string file = v.piece >= 0 && size_t(v.piece) < pieces.size() ? pieces[size_t(v.piece)] : "?";
            s << "   (" << file << ":" << v.line << ")";
            lines.push_back(s.str());
        }
    }
    return lines;
}

}  // namespace pl
