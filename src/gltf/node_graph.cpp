#include "gltf/node_graph.hpp"

namespace shrt {

size_t node_count(const nlohmann::ordered_json& doc) {
    auto it = doc.find("nodes");
    return it != doc.end() && it->is_array() ? it->size() : 0;
}

namespace {

// A scene lists root nodes only (glTF §5.28).
void check_scene_roots(const nlohmann::ordered_json& doc, NodeGraph& g) {
    auto scenes = doc.find("scenes");
    if (scenes == doc.end() || !scenes->is_array()) return;
    for (size_t s = 0; s < scenes->size(); ++s) {
        const auto& scene = (*scenes)[s];
        if (!scene.is_object() || !scene.contains("nodes")) continue;
        const auto& roots = scene["nodes"];
        const std::string where = "scenes[" + std::to_string(s) + "].nodes";
        if (!roots.is_array()) {
            g.problems.push_back(where + ": not an array");
            continue;
        }
        for (size_t k = 0; k < roots.size(); ++k) {
            const auto& r = roots[k];
            if (!r.is_number_integer() || r.get<int64_t>() < 0 || r.get<int64_t>() >= static_cast<int64_t>(g.parent.size())) {
                g.problems.push_back(where + "[" + std::to_string(k) + "]: " + r.dump() + " is not a node index");
                continue;
            }
            int node = static_cast<int>(r.get<int64_t>());
            if (g.parent[node] >= 0)
                g.problems.push_back(where + "[" + std::to_string(k) + "]: node " + std::to_string(node) +
                                     " is not a root (its parent is " + std::to_string(g.parent[node]) + ")");
        }
    }
}

}  // namespace

NodeGraph build_node_graph(const nlohmann::ordered_json& doc) {
    const size_t n = node_count(doc);
    NodeGraph g;
    g.parent.assign(n, -1);
    g.in_cycle.assign(n, false);
    std::vector<std::vector<int>> children(n);
    for (size_t i = 0; i < n; ++i) {
        const auto& node = doc["nodes"][i];
        // Built only for a message: most nodes never need it.
        auto where = [i] { return "nodes[" + std::to_string(i) + "]"; };
        if (!node.is_object()) {
            g.problems.push_back(where() + ": not an object");
            continue;
        }
        auto list = node.find("children");
        if (list == node.end()) continue;
        if (!list->is_array()) {
            g.problems.push_back(where() + ".children: not an array");
            continue;
        }
        for (size_t k = 0; k < list->size(); ++k) {
            const auto& c = (*list)[k];
            if (!c.is_number_integer() || c.get<int64_t>() < 0 || c.get<int64_t>() >= static_cast<int64_t>(n)) {
                g.problems.push_back(where() + ".children[" + std::to_string(k) + "]: " + c.dump() +
                                     " is not a node index");
                continue;
            }
            int child = static_cast<int>(c.get<int64_t>());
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
            children[i].push_back(child);
        }
    }
    // With at most one parent each, the nodes not reachable from a root are exactly those
    // on a cycle or below one.
    std::vector<bool> reached(n, false);
    for (size_t i = 0; i < n; ++i) {
        if (g.parent[i] >= 0 || g.in_cycle[i]) continue;
        g.order.push_back(static_cast<int>(i));
        reached[i] = true;
        for (size_t at = g.order.size() - 1; at < g.order.size(); ++at)
            for (int c : children[g.order[at]]) {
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
    check_scene_roots(doc, g);
    return g;
}

}  // namespace shrt
