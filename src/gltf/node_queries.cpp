#include "gltf/node_queries.hpp"

#include <cstdint>

#include "text/printable.hpp"

namespace shrt {

using json = nlohmann::ordered_json;

std::set<int> animated_nodes(const json& doc) {
    std::set<int> out;
    auto anims = doc.find("animations");
    if (anims == doc.end() || !anims->is_array()) return out;
    for (const json& a : *anims) {
        if (!a.is_object() || !a.contains("channels") || !a["channels"].is_array()) continue;
        for (const json& c : a["channels"]) {
            if (!c.is_object() || !c.contains("target") || !c["target"].is_object()) continue;
            const json& t = c["target"];
            if (t.contains("node") && t["node"].is_number_integer() && !(t.contains("path") && t["path"] == "weights"))
                out.insert(static_cast<int>(t["node"].get<int64_t>()));
        }
    }
    return out;
}

std::set<int> animation_target_nodes(const json& doc) {
    std::set<int> out;
    auto anims = doc.find("animations");
    if (anims == doc.end() || !anims->is_array()) return out;
    for (const json& a : *anims) {
        auto channels = a.is_object() ? a.find("channels") : a.end();
        if (channels == a.end() || !channels->is_array()) continue;
        for (const json& c : *channels) {
            auto target = c.is_object() ? c.find("target") : c.end();
            if (target == c.end() || !target->is_object()) continue;
            auto node = target->find("node");
            if (node != target->end() && node->is_number_integer() && node->get<int64_t>() >= 0 &&
                node->get<int64_t>() <= INT32_MAX)
                out.insert(static_cast<int>(node->get<int64_t>()));
            auto extensions = target->find("extensions");
            if (extensions == target->end() || !extensions->is_object()) continue;
            auto by_pointer = extensions->find("KHR_animation_pointer");
            if (by_pointer == extensions->end() || !by_pointer->is_object()) continue;
            auto pointer = by_pointer->find("pointer");
            if (pointer == by_pointer->end() || !pointer->is_string()) continue;
            const std::string& text = pointer->get_ref<const std::string&>();
            static const std::string prefix = "/nodes/";
            if (text.compare(0, prefix.size(), prefix) != 0) continue;
            size_t at = prefix.size(), end = at;
            while (end < text.size() && end - at < 9 && text[end] >= '0' && text[end] <= '9') ++end;
            if (end > at && (end == text.size() || text[end] == '/')) out.insert(std::stoi(text.substr(at, end - at)));
        }
    }
    return out;
}

std::set<int> joint_nodes(const json& doc) {
    std::set<int> out;
    auto skins = doc.find("skins");
    if (skins == doc.end() || !skins->is_array()) return out;
    for (const json& s : *skins) {
        if (!s.is_object()) continue;
        if (s.contains("joints") && s["joints"].is_array())
            for (const json& j : s["joints"])
                if (j.is_number_integer()) out.insert(static_cast<int>(j.get<int64_t>()));
        if (s.contains("skeleton") && s["skeleton"].is_number_integer())
            out.insert(static_cast<int>(s["skeleton"].get<int64_t>()));
    }
    return out;
}

std::string node_label(int index, const json& node) {
    auto name = node.is_object() ? node.find("name") : node.end();
    if (name == node.end() || !name->is_string()) return node_label(index, std::nullopt);
    return node_label(index, std::optional<std::string>(name->get<std::string>()));
}

std::string node_label(int index, const std::optional<std::string>& name) {
    std::string label = "nodes[" + std::to_string(index) + "]";
    if (name) label += " \"" + printable(*name) + "\"";
    return label;
}

std::vector<std::optional<mat4>> world_matrices(const NodeGraph& graph, const std::vector<std::optional<mat4>>& local) {
    std::vector<std::optional<mat4>> world(local.size());
    for (int i : graph.order) {
        if (!local[i]) continue;
        int p = graph.parent[i];
        if (p >= 0 && !world[p]) continue;
        world[i] = p >= 0 ? *world[p] * *local[i] : *local[i];
    }
    return world;
}

}  // namespace shrt
