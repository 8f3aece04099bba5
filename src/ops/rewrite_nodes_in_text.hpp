// rewrite_nodes on the document's JSON text instead of a tree, for every option set but
// `--to trs --shear split` (which adds nodes): each node rewritten has its transform
// members (and with --extras its "extras") replaced where they stand, and every other byte
// of the text is kept, so that a rewrite changes only the lines it must. The warnings,
// errors and counts are rewrite_nodes' own, word for word (ops/node_rewrite).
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

// `table` and `spans` are scan_node_table's of `text`; `members` holds the document's
// "animations" (parse_top_level_members), which --to matrix reads. New members are
// written in the layout dump_json gives with `indent` (-1: one line), after the key and
// separator layout of the member they replace. nullopt: options this path does not
// support, or a text that is not plain (NodeSpans::plain).
std::optional<TextRewrite> rewrite_nodes_in_text(std::string_view text, const NodeTable& table, const NodeSpans& spans,
                                                 const nlohmann::ordered_json& members, const RewriteOptions& options,
                                                 int indent);

}  // namespace shrt
