#include "ops/bake_notes.hpp"

#include "gltf/node_queries.hpp"

namespace shrt::bake {

std::string decompressed_note(const std::set<std::pair<size_t, size_t>>& primitives) {
    constexpr size_t kNamed = 8;
    std::string text;
    size_t k = 0;
    for (const auto& [mesh, primitive] : primitives) {
        if (k++ == kNamed) break;
        text += (text.empty() ? "" : ", ") + ("meshes[" + std::to_string(mesh) + "].primitives[" +
                                               std::to_string(primitive) + "]");
    }
    if (primitives.size() > kNamed) text += " and " + std::to_string(primitives.size() - kNamed) + " more";
    return text + ": compressed data decoded; the baked data is written as plain accessors";
}

void note_kept_transforms(const BakePlan& plan, const NodeTable& table, BakeResult& r) {
    for (size_t i = 0; i < plan.nodes.size(); ++i) {
        const NodeBake& b = plan.nodes[i];
        r.nodes_cleared += b.role == BakeRole::cleared && b.rewrite_local && b.trs < 0;
        r.nodes_reduced += b.role == BakeRole::cleared && b.trs >= 0;
        if ((b.role == BakeRole::kept || b.role == BakeRole::absorbed) && b.local >= 0)
            r.kept.push_back({static_cast<int>(i), node_label(static_cast<int>(i), table.nodes[i].name),
                              b.reasons});
    }
}

}  // namespace shrt::bake
