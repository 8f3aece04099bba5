// shrt rewrite's change to a document: node matrices to TRS (sheared ones kept, split into
// TRS nodes, dropped or refused), or TRS to matrices; optionally the decomposition in
// node.extras.shrt. Only the nodes that must change are touched.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/node_graph.hpp"
#include "gltf/node_selector.hpp"

#include "math/transform_record.hpp"

namespace shrt {

enum class RewriteTarget { trs, matrix };
enum class ShearPolicy { keep, split, drop, error };

struct RewriteOptions {
    RewriteTarget to = RewriteTarget::trs;
    ShearPolicy shear = ShearPolicy::keep;
    bool extras = false;
    Convention convention;
    std::optional<NodeSelector> nodes;  // --nodes: only these nodes' subtrees; else every node
};

struct RewriteResult {
    bool ok = true;                     // false: refused (ShearPolicy::error, bad node); write nothing
    std::vector<std::string> errors;    // with JSON paths
    std::vector<std::string> warnings;  // kept shear, dropped shear with its error, animated nodes, ...
    size_t changed = 0;                 // nodes rewritten
    size_t added = 0;                   // nodes appended by --shear split
    bool nothing_selected = false;      // --nodes matched no node (a usage error)
};

// --nodes: which nodes rewrite may change (node i when selected[i]; every node for an
// empty vector), from `matched` (each node that the selector names). A selector that names
// no node is an error in `result`.
std::vector<bool> rewrite_selection(const RewriteOptions& options, const NodeGraph& graph,
                                    const std::vector<bool>& matched, RewriteResult& result);

RewriteResult rewrite_nodes(nlohmann::ordered_json& doc, const RewriteOptions& options);

}  // namespace shrt
