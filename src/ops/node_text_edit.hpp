// A node of a glTF document's JSON text rewritten where it stands: the members an edit
// replaces or removes changed, every other byte of the node kept (rewrite_nodes_in_text,
// bake_in_text).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/scan_node_table.hpp"
#include "math/types.hpp"

namespace shrt {

// What one node becomes: new transform members in place of the old ones, and a new value
// for "extras".
struct NewMember {
    std::string key;
    nlohmann::ordered_json value;
    std::string_view as_written;  // when not empty, written instead of `value` (a kept matrix)
};
struct NodeEdit {
    bool transform_changed = false;
    std::vector<NewMember> transform;
    std::optional<nlohmann::ordered_json> extras;
    // --shear split: members moved to the new child, "extensions" as it is left (null:
    // removed), and the child's index as the node's one child.
    std::vector<std::string> moved;
    std::optional<nlohmann::ordered_json> extensions;
    std::optional<size_t> child;
    // Members whose value is replaced where it stands, by this JSON text (bake's "mesh");
    // one the node lacks is not added.
    std::vector<std::pair<std::string_view, std::string>> values;
};

// Where a node and its members are in the text: a node of NodeSpans, read again by
// scan_node.
struct NodeText {
    TextSpan node;
    std::span<const MemberSpan> members;
};

// Appends `node` of `text` with `edit` made. The new transform members go where the first
// old one was (at the end if it had none), "extras" in its place (at the end if new), every
// other member as written; see the definition for how the node's layout is followed.
// `indent`: dump_json's, for a node that was {}.
void append_node(std::string& out, std::string_view text, const NodeText& node, const NodeEdit& edit, int indent);

// The white space that starts the line `at` is on (empty when no line start is near).
std::string_view line_indent(std::string_view text, size_t at);

// A value as dump_json writes it with `indent`, its lines after the first indented by
// `base`, as it would be in the whole document.
std::string value_text(const nlohmann::ordered_json& value, int indent, std::string_view base);

// The value of the node's member `key`, as written; empty when it has none.
std::string_view member_value(std::string_view text, const NodeText& node, std::string_view key);

std::string_view slice(std::string_view text, size_t begin, size_t end);

// A member's value as written, parsed (nullopt: not JSON).
std::optional<nlohmann::ordered_json> parsed_value(std::string_view value);

// --shear split of the node at `node` (its name `name`, its matrix `m`), as
// split_sheared_node splits a tree's (ops/node_rewrite): `edit` is given the outer
// transform, the members that move and the new child's index `child`; returns the child,
// which takes the members move_payload moves, read from the text. `children`, when not
// null, stands for the node's children instead of those its text lists (an empty array:
// none). nullopt when a member's value does not parse, which scanned text cannot give.
std::optional<nlohmann::ordered_json> split_node_in_text(std::string_view text, const NodeText& node,
                                                          const std::optional<std::string>& name, const mat4& m,
                                                          size_t child, NodeEdit& edit,
                                                          const nlohmann::ordered_json* children = nullptr);

// The text that appends `nodes` after the last node of `spans` (to go at its end): each
// after the separator the nodes have (",\n    " in an indented file), across lines where
// the nodes are one a line. `spans` must have a node.
std::string appended_nodes(std::string_view text, const NodeSpans& spans, const std::vector<nlohmann::ordered_json>& nodes);

}  // namespace shrt
