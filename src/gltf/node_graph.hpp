// The node hierarchy, checked before anything walks it: glTF requires a forest (§5.25), so
// a cycle or a node with two parents is reported, never followed.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf/node_table.hpp"

namespace shrt {

struct NodeGraph {
    std::vector<int> parent;      // -1 for roots; may loop among nodes with in_cycle set
    std::vector<int> order;       // parents before children, nodes in cycles left out: walk this
    std::vector<bool> in_cycle;
    std::vector<std::string> problems;  // "nodes[4]: child 2 already has parent 1", ...
};

// Reads nodes[].children (index checks included) and checks that scenes list roots;
// never loops, whatever the input.
NodeGraph build_node_graph(const NodeTable& table);

// What the graph reads of a node.
struct NodeLinks {
    bool is_object = false;
    IndexList children;  // a range of the table's items
    friend bool operator==(const NodeLinks&, const NodeLinks&) = default;
};
// The same from each node's links, for a table that does not keep its nodes' records: the
// scenes and the lists' entries are `table`'s, its `nodes` are not read.
NodeGraph build_node_graph(const std::vector<NodeLinks>& nodes, const NodeTable& table);
NodeGraph build_node_graph(const nlohmann::ordered_json& doc);

// Number of nodes: the size of `nodes`, 0 if absent.
size_t node_count(const nlohmann::ordered_json& doc);

}  // namespace shrt
