#include "gui/export.h"

#include <filesystem>
#include <fstream>
#include <ostream>

#include "util/png.h"

namespace pl::gui {

namespace {

nlohmann::json v3(const glm::vec3& v) { return nlohmann::json{v.x, v.y, v.z}; }

// One record of each kind, as the frame trace JSON lists them.
nlohmann::json vertexJson(const VertexRecord& v) {
    return {{"mesh", v.mesh}, {"index", v.index}, {"object", v3(v.posObject)},
            {"clip", {v.posClip.x, v.posClip.y, v.posClip.z, v.posClip.w}}, {"ndc", v3(v.posNdc)},
            {"window", v3(v.posWindow)}};
}
nlohmann::json primitiveJson(const PrimitiveRecord& p) {
    return {{"mesh", p.mesh}, {"triangle", p.triangle}, {"vertices", p.vertexRecords},
            {"fan", {p.fanIndex, p.fanCount}}, {"fate", primitiveFateName(p.fate)},
            {"front_facing", p.frontFacing}, {"fragments", p.fragmentCount}};
}
nlohmann::json fragmentJson(const FragmentSummary& f) {
    return {{"pixel", {f.x, f.y}}, {"primitive", f.primitive}, {"depth24", f.depth24},
            {"rgba8", f.rgba8}, {"depth_test", depthResultName(f.depthTest)}, {"shaded", f.shaded}};
}

// Writes JSON values as dump(2) writes them `depth` levels down a document,
// through one nlohmann serializer (json::dump's own) kept for the whole file:
// json::dump makes a new one, with its buffers, for every call, and per record
// that cost more than the whole tree's text (bench/gui_benchmarks BM_ManyRecords).
class IndentedWriter {
public:
    explicit IndentedWriter(std::ostream& out) : out_(out), serializer_(nlohmann::detail::output_adapter<char, std::string>(text_), ' ') {}
    void write(const nlohmann::json& j, int depth) {
        text_.clear();
        serializer_.dump(j, true, false, 2, unsigned(2 * depth));
        out_.write(text_.data(), std::streamsize(text_.size()));
    }

private:
    std::ostream& out_;
    std::string text_;
    nlohmann::detail::serializer<nlohmann::json> serializer_;
};

// The member `key` of the document, an array of n elements made one at a time
// by each(i) and written at once (never all held).
template <class Each>
void writeArrayMember(IndentedWriter& w, std::ostream& out, const char* key, size_t n, Each&& each) {
    out << "  \"" << key << "\": [";
    if (n == 0) {
        out << "]";
        return;
    }
    out << "\n";
    for (size_t i = 0; i < n; ++i) {
        out << "    ";
        w.write(each(i), 2);
        out << (i + 1 < n ? ",\n" : "\n");
    }
    out << "  ]";
}

}  // namespace

nlohmann::json frameTraceJson(const Trace& trace) {
    nlohmann::json j;
    j["engine"] = trace.engine;
    j["size"] = {trace.width, trace.height};
    j["granularity"] = trace.request.wantsFrame() ? "frame" : "pixel";
    j["vertices"] = nlohmann::json::array();
    // Records made on demand (Trace::recordSource) are made here, one at a time.
    for (size_t i = 0; i < trace.vertexCount(); ++i) j["vertices"].push_back(vertexJson(trace.vertex(i)));
    j["primitives"] = nlohmann::json::array();
    for (size_t i = 0; i < trace.primitiveCount(); ++i) j["primitives"].push_back(primitiveJson(trace.primitive(i)));
    j["fragments"] = nlohmann::json::array();
    for (const FragmentSummary& f : trace.frameFragments) j["fragments"].push_back(fragmentJson(f));
    j["notes"] = trace.notes;
    return j;
}

// The same text as writeJsonFile(path, frameTraceJson(trace)), written record by
// record: the whole tree of a 1M-triangle frame held 3.4 GB at its peak
// (bench/gui_benchmarks BM_ManyRecords; the time is the same either way, most
// of it nlohmann's). Members in the tree's order (nlohmann's objects sort keys).
Status writeFrameTraceJson(const std::string& path, const Trace& trace) {
    std::ofstream f(path);
    if (!f) return Error{path, "could not open the file for writing", "check the folder exists and is writable"};
    IndentedWriter w(f);
    f << "{\n  \"engine\": " << nlohmann::json(trace.engine).dump() << ",\n";
    writeArrayMember(w, f, "fragments", trace.frameFragments.size(),
                     [&](size_t i) { return fragmentJson(trace.frameFragments[i]); });
    f << ",\n  \"granularity\": " << nlohmann::json(trace.request.wantsFrame() ? "frame" : "pixel").dump() << ",\n";
    f << "  \"notes\": ";
    w.write(nlohmann::json(trace.notes), 1);
    f << ",\n";
    writeArrayMember(w, f, "primitives", trace.primitiveCount(), [&](size_t i) { return primitiveJson(trace.primitive(i)); });
    f << ",\n  \"size\": ";
    w.write(nlohmann::json{trace.width, trace.height}, 1);
    f << ",\n";
    writeArrayMember(w, f, "vertices", trace.vertexCount(), [&](size_t i) { return vertexJson(trace.vertex(i)); });
    f << "\n}\n";
    f.flush();
    if (!f) return Error{path, "could not write the file", "check the disk has room"};
    return Status::success();
}

Status writeJsonFile(const std::string& path, const nlohmann::json& j) {
    std::ofstream f(path);
    if (!f) return Error{path, "could not open the file for writing", "check the folder exists and is writable"};
    f << j.dump(2) << "\n";
    f.flush();
    if (!f) return Error{path, "could not write the file", "check the disk has room"};
    return Status::success();
}

Status writeFramePng(const std::string& path, const Frame& frame) {
    return writePngBottomUp(path, frame.width, frame.height, frame.rgba8);
}

std::string exportPrefix(const std::string& label) {
    std::string name = "pipelens-" + label;
    for (char& c : name)
        if (c == '/' || c == '\\' || c == ' ') c = '_';
    std::error_code noFolder;
    const std::filesystem::path folder = std::filesystem::current_path(noFolder);
    return noFolder ? name : (folder / name).string();
}

}  // namespace pl::gui
