// What flatten decides, whichever way the document is held (a tree in flatten_nodes, the
// nodes' text in flatten_document): which nodes move to their scenes' roots, their world
// matrices, which nodes stay and why, and what each moved node's world becomes under
// --shear. Made from the node table, so that both paths decide and word alike.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/node_graph.hpp"
#include "gltf/node_table.hpp"
#include "math/types.hpp"
#include "ops/flatten_nodes.hpp"

namespace shrt {

struct FlattenPlan {
    NodeGraph graph;
    std::vector<size_t> moving;               // the nodes made scene roots, ascending
    std::vector<bool> moves;                  // by node
    std::vector<std::optional<mat4>> world;   // by node
    std::vector<int> top;                     // by node: its root
    std::vector<std::vector<size_t>> scenes;  // by node: the scenes that list it (roots only)
    std::vector<bool> selected;               // --nodes' subtrees; empty: every node
};

// Records `error` and that nothing is to be written.
void refuse_flatten(FlattenResult& r, std::string error);

// `doc` holds the document's "scenes", "animations" and "skins" (its "nodes" are `table`'s).
// nullopt when the document is refused (r.errors says why, r.ok is false) or the selector
// matches no node (r.nothing_selected); r.staying gets the nodes that carry something and
// stay.
std::optional<FlattenPlan> plan_flatten(const NodeTable& table, const nlohmann::ordered_json& doc,
                                        const FlattenOptions& o, FlattenResult& r);

// Each moved node added to the "nodes" of the scenes that list its root.
void add_to_scenes(nlohmann::ordered_json& doc, const FlattenPlan& plan);

// A moved node's world as its new local transform: TRS members, a kept matrix, a split
// (rewrite's two nodes, made by the caller), a matrix for --shear bake to bake, or none
// (refused: r says why).
enum class WorldForm { trs, matrix, split, bake, none };
struct WorldTransform {
    WorldForm form = WorldForm::none;
    nlohmann::ordered_json members;  // trs, matrix, bake: the transform members to write
};
WorldTransform world_transform(const std::string& label, const mat4& world, const FlattenOptions& o,
                               FlattenResult& r);

}  // namespace shrt
