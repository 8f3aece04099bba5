// What a bake's result says of its nodes and primitives beyond the counts of its data:
// nodes cleared, transforms kept with their reasons, compressed primitives decoded.
#pragma once

#include <set>
#include <string>
#include <utility>

#include "gltf/node_table.hpp"
#include "ops/bake_plan.hpp"
#include "ops/bake_transforms.hpp"

namespace shrt::bake {

// "meshes[0].primitives[1], meshes[2].primitives[0]: ...", the first few named.
std::string decompressed_note(const std::set<std::pair<size_t, size_t>>& primitives);

// r.nodes_cleared, r.nodes_reduced and r.kept, from the plan.
void note_kept_transforms(const BakePlan& plan, const NodeTable& table, BakeResult& r);

}  // namespace shrt::bake
