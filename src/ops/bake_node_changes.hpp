// What a bake changes in each node (NodeChanges), from the plan, and those changes written
// into a document tree's nodes.
#pragma once

#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "ops/bake_plan.hpp"
#include "ops/bake_transforms.hpp"

namespace shrt::bake {

// What changes in each node, `new_mesh` its copy of the mesh it draws, told to
// options.node_changes_known.
void node_changes_known(const BakePlan& plan, const std::vector<std::optional<size_t>>& new_mesh,
                        const BakeOptions& options, NodeChanges& changes);

// The transform members a matrix or trs change writes (as with_transform takes them).
nlohmann::ordered_json new_transform(const NodeChanges& changes, const NodeChange& change);

// `changes` written into `nodes` (doc.json's "nodes").
void apply_node_changes(nlohmann::ordered_json& nodes, const NodeChanges& changes);

}  // namespace shrt::bake
