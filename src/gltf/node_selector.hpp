// --nodes SELECTOR: the nodes an operation is limited to, as comma-separated node indices
// and name globs ("3,Arm*,?and"), each meaning the nodes it matches and their subtrees.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "gltf/node_graph.hpp"

namespace shrt {

struct NodeSelector {
    std::string text;  // as given, for messages
    std::vector<size_t> indices;
    std::vector<std::string> globs;
    bool matches(size_t index, const std::optional<std::string>& name) const;
};

// An item of digits only is an index, any other a glob; empty items are refused, e.g.
// "empty item in 'Arm,,3'".
std::optional<NodeSelector> parse_node_selector(std::string_view text, std::string& error);

// What a command says of a selector that matches no node (a usage error, exit 2):
// "--nodes: 'Arm*' matches no node".
std::string no_match_message(const NodeSelector& selector);

// `*` any run of characters, `?` one character (a UTF-8 code point); the rest as it is.
bool glob_match(std::string_view pattern, std::string_view name);

// The nodes in the subtrees of the `matched` ones (by index), walking the graph's order;
// nodes in a cycle are never selected.
std::vector<bool> selected_subtrees(const NodeGraph& graph, const std::vector<bool>& matched);

}  // namespace shrt
