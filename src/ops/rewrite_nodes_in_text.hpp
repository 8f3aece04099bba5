// rewrite_nodes on the document's JSON text instead of a tree: each node rewritten has its
// transform members (with --extras its "extras", with --shear split what moves to its new
// child) replaced where they stand, new nodes go after the last one, and every other byte
// of the text is kept, so that a rewrite changes only the lines it must. The warnings,
// errors and counts are rewrite_nodes' own, word for word (ops/node_rewrite).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "gltf/node_table.hpp"
#include "gltf/scan_node_table.hpp"
#include "ops/node_outline.hpp"
#include "ops/rewrite_nodes.hpp"
#include "text/piece_text.hpp"

namespace shrt {

struct TextRewrite {
    RewriteResult result;
    // The rewritten text, when result.ok: views of the input between the nodes rewritten,
    // and their new text. The input must outlive it.
    PieceText text;
};

// `table`, `outline` and `spans` are scan_node_table's of `text`, scanned with `outline`
// as its visitor (made with options.nodes, so that it records which nodes the selector
// names; nullopt if it was not): each node that may change is read again from its span as it is
// rewritten, and no node's record is held. `members` holds the document's
// "animations" and "skins" (parse_top_level_members), which say which nodes must not
// change. New members follow their node's layout (a node that was {}: dump_json's with
// `indent`, -1 for one line). nullopt also for a text that is not plain (NodeSpans::plain).
std::optional<TextRewrite> rewrite_nodes_in_text(std::string_view text, const NodeTable& table,
                                                 const NodeOutline& outline, const NodeSpans& spans,
                                                 const nlohmann::ordered_json& members, const RewriteOptions& options,
                                                 int indent);

}  // namespace shrt
