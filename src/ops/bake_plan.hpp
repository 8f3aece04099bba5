// Which node transforms `shrt bake` can write into vertex data, and what each node and
// mesh becomes. Transforms are pushed down the hierarchy as parent × child: a node that is
// cleared hands its accumulated transform E = pushed · local to its children and its mesh.
// A node whose transform must stay keeps it:
// - kept (its local transform exactly as it was): animated nodes, whose channels write TRS
//   in the parent's frame. Their parent must therefore not push anything into them;
// - absorbed (its world transform as it was, written as pushed · local): the parent of an
//   animated node, skin joints and skinned mesh nodes (skinning uses the joints' world
//   matrices and ignores the mesh node's), cameras, lights, GPU instancing (instances are
//   placed in the node's frame), other node extensions, non-affine transforms.
// Their subtrees are still baked relative to them.
// Under --keep, a cleared node keeps its translation (and rotation) as TRS members and hands
// on the rest, B of E = K·B (ops/bake_keep.hpp), to its mesh and children.
// With a node selection, only the selected subtrees are baked: the top of each is treated
// as a scene root (the transforms above it stay on their nodes), nodes outside it are left
// alone.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/node_graph.hpp"
#include "gltf/node_table.hpp"
#include "math/types.hpp"
#include "ops/bake_keep.hpp"

namespace shrt {

enum class BakeRole { outside, cleared, kept, absorbed };

struct NodeBake {
    BakeRole role = BakeRole::outside;   // outside: not in a baked scene, left alone
    bool rewrite_local = false;          // its transform members must be rewritten
    // Indices in BakePlan::matrices, -1 for none: its local transform after baking
    // (none: identity), and the transform written into its mesh (none: the mesh stays).
    // Indices, not matrices: a plan of 100,000 nodes would otherwise be 26 MB of mostly
    // identity, and its pages are the better part of planning's time.
    int32_t local = -1;
    int32_t mesh = -1;
    int32_t trs = -1;  // a cleared node's kept translation and rotation (BakePlan::trs), -1 for none
    std::vector<std::string> reasons;    // why the transform stays (kept, absorbed)
};

struct BakePlan {
    std::vector<NodeBake> nodes;
    std::vector<mat4> matrices;
    std::vector<KeptTrs> trs;
    std::vector<std::string> errors;  // with JSON paths; bake refuses the file then

    mat4 local_of(const NodeBake& b) const { return b.local < 0 ? mat4(1.0) : matrices[static_cast<size_t>(b.local)]; }
    const mat4* mesh_of(const NodeBake& b) const { return b.mesh < 0 ? nullptr : &matrices[static_cast<size_t>(b.mesh)]; }
};

// What is baked: the nodes of these scenes (indices), of them only those `selected` (by
// node index; empty: all of them), and what the nodes keep.
struct BakeScope {
    std::vector<int> scenes;
    std::vector<bool> selected;
    BakeKeep keep = BakeKeep::none;
};

// `doc` gives the scenes, animations and skins (its nodes, if any, are not read), `table`
// and `graph` the nodes (node_table_from_json or scan_node_table).
BakePlan plan_bake(const nlohmann::ordered_json& doc, const NodeTable& table, const NodeGraph& graph,
                   const BakeScope& scope);

}  // namespace shrt
