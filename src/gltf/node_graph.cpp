#include "gltf/node_graph.hpp"

namespace shrt {

size_t node_count(const nlohmann::ordered_json& doc) {
    auto it = doc.find("nodes");
    return it != doc.end() && it->is_array() ? it->size() : 0;
}

namespace {

// A scene lists root nodes only (glTF §5.28).
void check_scene_roots(const NodeTable& table, NodeGraph& g) {
    for (size_t s = 0; s < table.scenes.size(); ++s) {
        const IndexList& roots = table.scenes[s];
        if (roots.shape == IndexList::Shape::absent) continue;
        const std::string where = "scenes[" + std::to_string(s) + "].nodes";
        if (roots.shape == IndexList::Shape::not_array) {
            g.problems.push_back(where + ": not an array");
            continue;
        }
        for (size_t at = roots.begin; at < roots.end; ++at) {
            const size_t k = at - roots.begin;
            const int64_t r = table.items[at];
            if (r < 0 || r >= static_cast<int64_t>(g.parent.size())) {
                g.problems.push_back(where + "[" + std::to_string(k) + "]: " + table.item_text(at) + " is not a node index");
                continue;
            }
            int node = static_cast<int>(r);
            if (g.parent[node] >= 0)
                g.problems.push_back(where + "[" + std::to_string(k) + "]: node " + std::to_string(node) +
                                     " is not a root (its parent is " + std::to_string(g.parent[node]) + ")");
        }
    }
}

// `node(i)` gives node i's NodeRecord or NodeLinks (is_object, children).
template <class Node>
NodeGraph graph_of(size_t n, Node&& node_at, const NodeTable& table) {
    NodeGraph g;
    g.parent.assign(n, -1);
    g.in_cycle.assign(n, false);
    // Children as a flat list per parent (first_child/next_sibling): no vector per node.
    std::vector<int> first_child(n, -1), last_child(n, -1), next_sibling(n, -1);
    for (size_t i = 0; i < n; ++i) {
        const auto& node = node_at(i);
        // Built only for a message: most nodes never need it.
        auto where = [i] { return "nodes[" + std::to_string(i) + "]"; };
        if (!node.is_object) {
            g.problems.push_back(where() + ": not an object");
            continue;
        }
        const IndexList& list = node.children;
        if (list.shape == IndexList::Shape::absent) continue;
        if (list.shape == IndexList::Shape::not_array) {
            g.problems.push_back(where() + ".children: not an array");
            continue;
        }
        for (size_t at = list.begin; at < list.end; ++at) {
            const size_t k = at - list.begin;
            const int64_t c = table.items[at];
            if (c < 0 || c >= static_cast<int64_t>(n)) {
                g.problems.push_back(where() + ".children[" + std::to_string(k) + "]: " + table.item_text(at) +
                                     " is not a node index");
                continue;
            }
            int child = static_cast<int>(c);
            if (g.parent[child] >= 0) {
                g.problems.push_back(where() + ": child " + std::to_string(child) + " already has parent " +
                                     std::to_string(g.parent[child]));
                continue;
            }
            if (child == static_cast<int>(i)) {
                g.problems.push_back(where() + ": is its own child");
                g.in_cycle[i] = true;
                continue;
            }
            g.parent[child] = static_cast<int>(i);
            (last_child[i] >= 0 ? next_sibling[last_child[i]] : first_child[i]) = child;
            last_child[i] = child;
        }
    }
    // With at most one parent each, the nodes not reachable from a root are exactly those
    // on a cycle or below one.
    std::vector<bool> reached(n, false);
    g.order.reserve(n);
    for (size_t i = 0; i < n; ++i) {
        if (g.parent[i] >= 0 || g.in_cycle[i]) continue;
        g.order.push_back(static_cast<int>(i));
        reached[i] = true;
        for (size_t at = g.order.size() - 1; at < g.order.size(); ++at)
            for (int c = first_child[g.order[at]]; c >= 0; c = next_sibling[c]) {
                if (!reached[c]) {
                    reached[c] = true;
                    g.order.push_back(c);
                }
            }
    }
    for (size_t i = 0; i < n; ++i) {
        if (reached[i]) continue;
        if (!g.in_cycle[i]) g.problems.push_back("nodes[" + std::to_string(i) + "]: in a cycle, or below one");
        g.in_cycle[i] = true;
    }
    check_scene_roots(table, g);
    return g;
}

}  // namespace

NodeGraph build_node_graph(const nlohmann::ordered_json& doc) { return build_node_graph(node_table_from_json(doc)); }

NodeGraph build_node_graph(const NodeTable& table) {
    return graph_of(table.nodes.size(), [&](size_t i) -> const NodeRecord& { return table.nodes[i]; }, table);
}

NodeGraph build_node_graph(const std::vector<NodeLinks>& nodes, const NodeTable& table) {
    return graph_of(nodes.size(), [&](size_t i) -> const NodeLinks& { return nodes[i]; }, table);
}

}  // namespace shrt
