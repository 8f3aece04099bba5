// What `rewrite --to trs` makes of one node's matrix, whichever way the document is held
// (a tree in rewrite_nodes, text in rewrite_nodes_in_text), so that both decide and word
// their messages alike.
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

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

// "shear xy=0.5 xz=0 yz=0", as the messages about a kept or dropped shear say it.
std::string shear_text(const Shear& h);

}  // namespace shrt
