// What `rewrite` makes of one node, whichever way the document is held (a tree in
// rewrite_nodes, text in rewrite_nodes_in_text), so that both decide and word their
// messages alike: --to trs for a matrix, --to matrix for TRS, --extras.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "gltf/node_graph.hpp"
#include "gltf/node_transform.hpp"
#include "ops/rewrite_nodes.hpp"

namespace shrt {

enum class TrsOutcome {
    replace,  // write `members` in place of the transform members
    keep,     // sheared, kept as a matrix (a warning says so)
    refuse,   // sheared under --shear error (an error says so)
    invalid,  // not affine (an error says so): nothing more to do with the node
    split,    // sheared under --shear split: the caller splits the node or says why not
};

struct TrsFromMatrix {
    TrsOutcome outcome = TrsOutcome::keep;
    Decomposition decomposition;
    nlohmann::ordered_json members;  // for replace: trs_members of the decomposition
};

// The node graph's problems as rewrite's errors ("node-graph: ..."); true when it has none.
bool graph_is_sound(const NodeGraph& graph, RewriteResult& result);

// Node `index`'s transform (a tree's node or a NodeRecord), or nullopt with the error in
// `result` ("nodes[3].matrix: expected 16 numbers, got 12").
template <class Node>
std::optional<NodeTransform> rewritable_transform(const Node& node, size_t index, RewriteResult& result) {
    std::string why;
    std::optional<NodeTransform> t = read_node_transform(node, why);
    if (!t) {
        result.errors.push_back("nodes[" + std::to_string(index) + "]." + why);
        result.ok = false;
    }
    return t;
}

// For a node with a matrix (t.has_matrix). Warnings and errors go to `result` (errors
// also clear result.ok); result.changed counts a replacement.
TrsFromMatrix trs_from_matrix(const NodeTransform& t, const std::string& label, const RewriteOptions& options,
                              RewriteResult& result);

enum class MatrixOutcome {
    none,         // nothing to change
    drop_trs,     // matrix and TRS both: the TRS members go, the matrix stays
    replace,      // write `matrix` in place of the TRS members
    keep,         // kept as TRS (animated, or a zero scale): a warning says so
};

struct MatrixFromTrs {
    MatrixOutcome outcome = MatrixOutcome::none;
    nlohmann::ordered_json matrix;  // for replace
};

// --to matrix for a node (`animated`: an animation moves it in translation, rotation or
// scale). Warnings go to `result`; result.changed counts a change.
MatrixFromTrs matrix_from_trs(const NodeTransform& t, bool animated, const std::string& label, const Convention& c,
                              RewriteResult& result);

// --extras: `extras` (the node's, null when it has none) with the decomposition recorded
// in its member "shrt", or nullopt, with a warning in `warnings`, when it is not an object.
std::optional<nlohmann::ordered_json> extras_with_decomposition(const nlohmann::ordered_json* extras,
                                                                const TransformReport& report, const Convention& c,
                                                                std::vector<std::string>& warnings,
                                                                const std::string& label);

// --shear split: what the new child takes of its node, everything the node draws or
// carries (mesh, camera, skin, weights, children, and the KHR_lights_punctual and
// EXT_mesh_gpu_instancing extensions), moved from `from` to `to`.
void move_payload(nlohmann::ordered_json& from, nlohmann::ordered_json& to);

// --shear split on the tree: T·A = T·R(U)·S(Σ) · R(Vᵀ) (split_shear): nodes[index] is given
// T·R(U)·S(Σ) in place of its transform, and a new child appended to `nodes` (named
// "NAME.shear") is given R(Vᵀ) and everything the node carried (move_payload), so that every
// world matrix is unchanged. Returns the child's index.
size_t split_sheared_node(nlohmann::ordered_json& nodes, size_t index, const mat4& m);

// "shear xy=0.5 xz=0 yz=0", as the messages about a kept or dropped shear say it.
std::string shear_text(const Shear& h);

}  // namespace shrt
