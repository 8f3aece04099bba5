#include "ops/bake_node_changes.hpp"

#include "gltf/node_transform.hpp"

namespace shrt::bake {

void node_changes_known(const BakePlan& plan, const std::vector<std::optional<size_t>>& new_mesh,
                        const BakeOptions& options, NodeChanges& changes) {
    for (size_t i = 0; i < plan.nodes.size(); ++i) {
        const NodeBake& b = plan.nodes[i];
        NodeChange change{i, new_mesh[i], NodeChange::Transform::same, 0};
        if (b.role == BakeRole::cleared && b.trs >= 0) {
            change.transform = NodeChange::Transform::trs;
            change.value = changes.trs.size();
            changes.trs.push_back(plan.trs[static_cast<size_t>(b.trs)]);
        } else if ((b.role == BakeRole::cleared && b.rewrite_local) ||
                   (b.role == BakeRole::absorbed && b.rewrite_local && b.local < 0)) {
            change.transform = NodeChange::Transform::cleared;
        } else if (b.role == BakeRole::absorbed && b.rewrite_local) {
            change.transform = NodeChange::Transform::matrix;
            change.value = changes.matrices.size();
            changes.matrices.push_back(plan.local_of(b));
        }
        if (change.mesh || change.transform != NodeChange::Transform::same) changes.nodes.push_back(change);
    }
    if (options.node_changes_known) options.node_changes_known(changes);
}

nlohmann::ordered_json new_transform(const NodeChanges& changes, const NodeChange& change) {
    using json = nlohmann::ordered_json;
    if (change.transform == NodeChange::Transform::matrix)
        return json{{"matrix", matrix_json(changes.matrices[change.value])}};
    const KeptTrs& kept = changes.trs[change.value];
    return trs_members(kept.translation, kept.rotation, vec3(1.0));
}

void apply_node_changes(nlohmann::ordered_json& nodes, const NodeChanges& changes) {
    using json = nlohmann::ordered_json;
    for (const NodeChange& c : changes.nodes) {
        json& node = nodes[c.node];
        if (c.mesh) node["mesh"] = *c.mesh;
        if (c.transform == NodeChange::Transform::cleared)
            clear_transform(node);
        else if (c.transform != NodeChange::Transform::same)
            node = with_transform(std::move(node), new_transform(changes, c));
    }
}

}  // namespace shrt::bake
