#include "report/bake_report.hpp"

#include "text/join.hpp"

namespace shrt {

using json = nlohmann::ordered_json;

json bake_file_json(const std::string& file, const std::string& output, const BakeResult& r) {
    json out;
    out["file"] = file;
    out["output"] = output;
    out["ok"] = r.ok;
    out["scenes"] = r.scenes;
    out["nodes_cleared"] = r.nodes_cleared;
    out["nodes_reduced"] = r.nodes_reduced;
    out["meshes_baked"] = r.meshes_baked;
    out["meshes_added"] = r.meshes_added;
    out["primitives_reversed"] = r.primitives_reversed;
    out["accessors_promoted"] = r.accessors_promoted;
    out["primitives_decompressed"] = r.primitives_decompressed;
    json kept = json::array();
    for (const KeptTransform& k : r.kept) kept.push_back({{"node", k.node}, {"reasons", k.reasons}});
    out["kept"] = std::move(kept);
    out["warnings"] = r.warnings;
    out["errors"] = r.errors;
    return out;
}

std::string kept_transform_text(const KeptTransform& kept) {
    std::string text = kept.label + " keeps its transform: ";
    text += join(kept.reasons);
    return text;
}

std::vector<std::string> kept_transform_notes(const std::vector<KeptTransform>& kept) {
    std::vector<std::string> notes;
    for (const KeptTransform& k : kept) notes.push_back(kept_transform_text(k));
    return notes;
}

}  // namespace shrt
