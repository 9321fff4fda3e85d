#include "gui/export.h"

#include <fstream>

#include "util/png.h"

namespace pl::gui {

nlohmann::json frameTraceJson(const Trace& trace) {
    auto v3 = [](const glm::vec3& v) { return nlohmann::json{v.x, v.y, v.z}; };
    nlohmann::json j;
    j["engine"] = trace.engine;
    j["size"] = {trace.width, trace.height};
    j["granularity"] = trace.request.wantsFrame() ? "frame" : "pixel";
    j["vertices"] = nlohmann::json::array();
    // Records made on demand (Trace::recordSource) are made here, one at a time.
    for (size_t i = 0; i < trace.vertexCount(); ++i) {
        const VertexRecord v = trace.vertex(i);
        j["vertices"].push_back({{"mesh", v.mesh}, {"index", v.index}, {"object", v3(v.posObject)},
                                 {"clip", {v.posClip.x, v.posClip.y, v.posClip.z, v.posClip.w}},
                                 {"ndc", v3(v.posNdc)}, {"window", v3(v.posWindow)}});
    }
    j["primitives"] = nlohmann::json::array();
    for (size_t i = 0; i < trace.primitiveCount(); ++i) {
        const PrimitiveRecord p = trace.primitive(i);
        j["primitives"].push_back({{"mesh", p.mesh}, {"triangle", p.triangle}, {"vertices", p.vertexRecords},
                                   {"fan", {p.fanIndex, p.fanCount}}, {"fate", primitiveFateName(p.fate)},
                                   {"front_facing", p.frontFacing}, {"fragments", p.fragmentCount}});
    }
    j["fragments"] = nlohmann::json::array();
    for (const FragmentSummary& f : trace.frameFragments)
        j["fragments"].push_back({{"pixel", {f.x, f.y}}, {"primitive", f.primitive}, {"depth24", f.depth24},
                                  {"rgba8", f.rgba8}, {"depth_test", depthResultName(f.depthTest)}, {"shaded", f.shaded}});
    j["notes"] = trace.notes;
    return j;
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

}  // namespace pl::gui
