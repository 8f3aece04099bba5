// rewrite_nodes on the document's JSON text instead of a tree, for `--to trs` without
// `--shear split` or `--extras` (the common case, and a 100,000-node file's): each node
// rewritten has its transform members replaced where they stand, and every other byte of
// the text is kept, so that a rewrite changes only the lines it must. The warnings,
// errors and counts are rewrite_nodes' own, word for word (ops/trs_from_matrix).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "gltf/node_table.hpp"
#include "gltf/scan_node_table.hpp"
#include "ops/rewrite_nodes.hpp"

namespace shrt {

// True for the options this path supports.
bool rewrites_in_text(const RewriteOptions& options);

struct TextRewrite {
    RewriteResult result;
    std::string text;  // the rewritten text, when result.ok
};

// `table` and `spans` are scan_node_table's of `text`. New members are written in the
// layout dump_json gives with `indent` (-1: one line), after the key and separator
// layout of the member they replace. nullopt: options this path does not support, or a
// text that is not plain (NodeSpans::plain).
std::optional<TextRewrite> rewrite_nodes_in_text(std::string_view text, const NodeTable& table, const NodeSpans& spans,
                                                 const RewriteOptions& options, int indent);

}  // namespace shrt
