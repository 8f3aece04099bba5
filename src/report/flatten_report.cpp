#include "report/flatten_report.hpp"

#include "text/join.hpp"

namespace shrt {

using json = nlohmann::ordered_json;

json flatten_file_json(const std::string& file, const std::string& output, const FlattenResult& r) {
    json out;
    out["file"] = file;
    out["output"] = output;
    out["ok"] = r.ok;
    out["nodes_moved"] = r.nodes_moved;
    out["nodes_split"] = r.nodes_split;
    out["nodes_pruned"] = r.nodes_pruned;
    out["meshes_baked"] = r.meshes_baked;
    json staying = json::array();
    for (const StayingNode& s : r.staying) staying.push_back({{"node", s.node}, {"reasons", s.reasons}});
    out["staying"] = std::move(staying);
    out["warnings"] = r.warnings;
    out["errors"] = r.errors;
    return out;
}

std::vector<std::string> flatten_notes(const FlattenResult& r) {
    std::vector<std::string> notes;
    for (const StayingNode& s : r.staying) {
        std::string text = s.label + " stays where it is: ";
        text += join(s.reasons);
        notes.push_back(std::move(text));
    }
    notes.insert(notes.end(), r.notes.begin(), r.notes.end());
    return notes;
}

}  // namespace shrt
