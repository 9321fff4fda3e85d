#include "gui/export.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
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

// The frame trace's own JSON writer: records go straight to text, in the
// format nlohmann's dump(2) gives their tree (the export before this one, and
// frameTraceJson's: the same bytes, tests/gui_export_test.cpp) — keys sorted,
// one value a line, two spaces an indent level, numbers as nlohmann prints them
// (a float's value as the shortest decimal that reads back to the same double:
// nlohmann's Grisu2 `to_chars`, used here, so it round-trips every float; NaN
// and ±Inf as null). Building a json value per record and serializing it cost
// ~45 s for a million-triangle frame (most of the export); the text is held one
// buffer at a time (kFlushBytes), so memory stays O(one record).
class TraceTextWriter {
public:
    explicit TraceTextWriter(std::ostream& out) : out_(out) { text_.reserve(kFlushBytes + 4096); }
    ~TraceTextWriter() { flush(); }

    void raw(const char* s) { text_ += s; }
    // A string as nlohmann escapes it (the engine's name, the notes: user text).
    // (Bytes that are not UTF-8 become U+FFFD rather than an exception.)
    void quoted(const std::string& s) { text_ += nlohmann::json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

    // One record, as an element of a top-level array member (its braces at 4 spaces).
    void vertex(const VertexRecord& v) {
        open();
        key("clip"), numbers({v.posClip.x, v.posClip.y, v.posClip.z, v.posClip.w}), next();
        key("index"), unsignedNumber(v.index), next();
        key("mesh"), unsignedNumber(v.mesh), next();
        key("ndc"), numbers({v.posNdc.x, v.posNdc.y, v.posNdc.z}), next();
        key("object"), numbers({v.posObject.x, v.posObject.y, v.posObject.z}), next();
        key("window"), numbers({v.posWindow.x, v.posWindow.y, v.posWindow.z});
        close();
    }
    void primitive(const PrimitiveRecord& p) {
        open();
        key("fan"), unsignedNumbers({p.fanIndex, p.fanCount}), next();
        key("fate"), string(primitiveFateName(p.fate)), next();
        key("fragments"), unsignedNumber(p.fragmentCount), next();
        key("front_facing"), boolean(p.frontFacing), next();
        key("mesh"), unsignedNumber(p.mesh), next();
        key("triangle"), unsignedNumber(p.triangle), next();
        key("vertices"), unsignedNumbers({p.vertexRecords[0], p.vertexRecords[1], p.vertexRecords[2]});
        close();
    }
    void fragment(const FragmentSummary& f) {
        open();
        key("depth24"), unsignedNumber(f.depth24), next();
        key("depth_test"), string(depthResultName(f.depthTest)), next();
        key("pixel"), unsignedNumbers({f.x, f.y}), next();
        key("primitive"), unsignedNumber(f.primitive), next();
        key("rgba8"), unsignedNumbers({f.rgba8[0], f.rgba8[1], f.rgba8[2], f.rgba8[3]}), next();
        key("shaded"), boolean(f.shaded);
        close();
    }

    void flushIfFull() {
        if (text_.size() >= kFlushBytes) flush();
    }
    void flush() {
        out_.write(text_.data(), std::streamsize(text_.size()));
        text_.clear();
    }

private:
    static constexpr size_t kFlushBytes = 1 << 20;
    void open() { text_ += "{\n"; }
    void close() { text_ += "\n    }"; }
    void next() { text_ += ",\n"; }
    void key(const char* name) {
        text_ += "      \"";
        text_ += name;
        text_ += "\": ";
    }
    void boolean(bool b) { text_ += b ? "true" : "false"; }
    // Fate and depth-test names: plain ASCII without quotes or backslashes.
    void string(const char* s) {
        text_ += '"';
        text_ += s;
        text_ += '"';
    }
    void unsignedNumber(uint64_t v) {
        char buf[24];
        const auto r = std::to_chars(buf, buf + sizeof buf, v);
        text_.append(buf, size_t(r.ptr - buf));
    }
    void floatNumber(float v) {
        const double d = v;  // as the json value holds it
        if (!std::isfinite(d)) {
            text_ += "null";
            return;
        }
        char buf[64];
        char* end = nlohmann::detail::to_chars(buf, buf + sizeof buf, d);
        text_.append(buf, size_t(end - buf));
    }
    // A member's array, one element a line (8 spaces), its bracket at 6.
    template <class T, class Write>
    void list(std::initializer_list<T> values, Write&& write) {
        text_ += "[\n";
        size_t i = 0;
        for (T v : values) {
            text_ += "        ";
            write(v);
            text_ += ++i < values.size() ? ",\n" : "\n";
        }
        text_ += "      ]";
    }
    void numbers(std::initializer_list<float> values) {
        list(values, [&](float v) { floatNumber(v); });
    }
    void unsignedNumbers(std::initializer_list<uint64_t> values) {
        list(values, [&](uint64_t v) { unsignedNumber(v); });
    }

    std::ostream& out_;
    std::string text_;
};

// The member `key` of the document, an array of n records written one at a time
// by each(i) (never all held).
template <class Each>
void writeArrayMember(TraceTextWriter& w, const char* key, size_t n, Each&& each) {
    w.raw("  \"");
    w.raw(key);
    w.raw("\": [");
    if (n == 0) {
        w.raw("]");
        return;
    }
    w.raw("\n");
    for (size_t i = 0; i < n; ++i) {
        w.raw("    ");
        each(i);
        w.raw(i + 1 < n ? ",\n" : "\n");
        w.flushIfFull();
    }
    w.raw("  ]");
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
// record by TraceTextWriter: the whole tree of a 1M-triangle frame held 3.4 GB at
// its peak, and a json value per record still took most of the time (bench/
// gui_benchmarks BM_ManyRecords). Members in the tree's order (nlohmann's objects
// sort keys).
Status writeFrameTraceJson(const std::string& path, const Trace& trace) {
    std::ofstream f(path, std::ios::binary);
    if (!f) return Error{path, "could not open the file for writing", "check the folder exists and is writable"};
    {
        TraceTextWriter w(f);
        w.raw("{\n  \"engine\": ");
        w.quoted(trace.engine);
        w.raw(",\n");
        writeArrayMember(w, "fragments", trace.frameFragments.size(),
                         [&](size_t i) { w.fragment(trace.frameFragments[i]); });
        w.raw(",\n  \"granularity\": ");
        w.raw(trace.request.wantsFrame() ? "\"frame\"" : "\"pixel\"");
        w.raw(",\n  \"notes\": ");
        if (trace.notes.empty()) w.raw("[]");
        for (size_t i = 0; i < trace.notes.size(); ++i) {
            w.raw(i == 0 ? "[\n    " : ",\n    ");
            w.quoted(trace.notes[i]);
        }
        if (!trace.notes.empty()) w.raw("\n  ]");
        w.raw(",\n");
        writeArrayMember(w, "primitives", trace.primitiveCount(), [&](size_t i) { w.primitive(trace.primitive(i)); });
        w.raw(",\n  \"size\": [\n    ");
        w.raw(std::to_string(trace.width).c_str());
        w.raw(",\n    ");
        w.raw(std::to_string(trace.height).c_str());
        w.raw("\n  ],\n");
        writeArrayMember(w, "vertices", trace.vertexCount(), [&](size_t i) { w.vertex(trace.vertex(i)); });
        w.raw("\n}\n");
    }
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

BackgroundExport::~BackgroundExport() {
    if (thread_.joinable()) thread_.join();
}

bool BackgroundExport::start(std::function<Status()> work) {
    if (running()) return false;
    if (thread_.joinable()) thread_.join();  // finished, its result not taken: replaced
    done_ = false;
    thread_ = std::thread([this, work = std::move(work)] {
        try {
            result_ = work();
        } catch (const std::exception& e) {  // bad_alloc on a huge frame: a message, not an abort
            result_ = Error{"export", e.what(), ""};
        }
        done_ = true;
    });
    return true;
}

std::optional<Status> BackgroundExport::takeResult() {
    if (!thread_.joinable() || !done_) return std::nullopt;
    thread_.join();
    return std::move(result_);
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
