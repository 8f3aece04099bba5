#include "ops/prune_nodes.hpp"

#include <cstdint>
#include <set>

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// Extensions of glTF's registry known to name no node by index or pointer.
bool names_no_node(const std::string& extension) {
    static const std::set<std::string> known = {
        "KHR_lights_punctual", "KHR_materials_anisotropy", "KHR_materials_clearcoat",
        "KHR_materials_dispersion", "KHR_materials_emissive_strength", "KHR_materials_ior",
        "KHR_materials_iridescence", "KHR_materials_pbrSpecularGlossiness", "KHR_materials_sheen",
        "KHR_materials_specular", "KHR_materials_transmission", "KHR_materials_unlit",
        "KHR_materials_variants", "KHR_materials_volume", "KHR_mesh_quantization", "KHR_texture_basisu",
        "KHR_texture_transform", "KHR_xmp_json_ld", "EXT_mesh_gpu_instancing", "EXT_texture_webp",
        "EXT_texture_avif", "EXT_meshopt_compression", "KHR_meshopt_compression", "KHR_draco_mesh_compression"};
    return known.count(extension) > 0;
}

bool carries_nothing(const json& node) {
    if (!node.is_object()) return false;
    auto extensions = node.find("extensions");
    return !node.contains("mesh") && !node.contains("camera") && !node.contains("skin") &&
           (extensions == node.end() || (extensions->is_object() && extensions->empty()));
}

// An index member as renumbered; one that names no surviving node is left as it is.
void renumber(json& index, const std::vector<int64_t>& new_index) {
    if (index.is_number_unsigned() && index.get<uint64_t>() < new_index.size() && new_index[index.get<size_t>()] >= 0)
        index = static_cast<uint64_t>(new_index[index.get<size_t>()]);
}

// The array's indices renumbered, those of removed nodes left out.
void renumber_list(json& list, const std::vector<int64_t>& new_index) {
    if (!list.is_array()) return;
    json kept = json::array();
    for (json& item : list) {
        if (item.is_number_unsigned() && item.get<uint64_t>() < new_index.size() && new_index[item.get<size_t>()] < 0)
            continue;
        renumber(item, new_index);
        kept.push_back(std::move(item));
    }
    list = std::move(kept);
}

template <typename F>
void for_each_in(json& doc, const char* array, F f) {
    auto it = doc.find(array);
    if (it != doc.end() && it->is_array())
        for (json& item : *it)
            if (item.is_object()) f(item);
}

}  // namespace

size_t prune_empty_nodes(json& doc, const std::vector<bool>& candidates, std::string& why_not) {
    for (const char* member : {"extensionsUsed", "extensionsRequired"}) {
        auto used = doc.find(member);
        if (used == doc.end() || !used->is_array()) continue;
        for (const json& name : *used)
            if (!name.is_string() || !names_no_node(name.get<std::string>())) {
                why_not = "extension " + (name.is_string() ? name.get<std::string>() : name.dump()) + " may name nodes";
                return 0;
            }
    }
    const size_t count = node_count(doc);
    if (count == 0) return 0;
    json& nodes = doc["nodes"];
    const NodeGraph graph = build_node_graph(doc);
    if (!graph.problems.empty()) return 0;  // the caller has refused such a file already
    std::set<int> named = joint_nodes(doc);  // and skeleton roots
    for_each_in(doc, "animations", [&](json& animation) {  // any path, weights too
        for_each_in(animation, "channels", [&](json& channel) {
            auto target = channel.find("target");
            if (target == channel.end() || !target->is_object()) return;
            auto node = target->find("node");
            if (node != target->end() && node->is_number_unsigned() && node->get<uint64_t>() < count)
                named.insert(static_cast<int>(node->get<uint64_t>()));
        });
    });

    // Children before parents: a node goes when it carries nothing and its children went.
    std::vector<bool> removed(count, false);
    std::vector<size_t> kept_children(count, 0);
    for (size_t i = 0; i < count; ++i)
        if (nodes[i].is_object() && nodes[i].contains("children") && nodes[i]["children"].is_array())
            kept_children[i] = nodes[i]["children"].size();
    for (auto it = graph.order.rbegin(); it != graph.order.rend(); ++it) {
        const int i = *it;
        if (static_cast<size_t>(i) >= candidates.size() || !candidates[i] || kept_children[i] > 0 || named.count(i) ||
            !carries_nothing(nodes[i]))
            continue;
        removed[i] = true;
        if (graph.parent[i] >= 0) --kept_children[graph.parent[i]];
    }
    std::vector<int64_t> new_index(count, -1);
    int64_t next = 0;
    for (size_t i = 0; i < count; ++i)
        if (!removed[i]) new_index[i] = next++;
    const size_t pruned = count - static_cast<size_t>(next);
    if (pruned == 0) return 0;

    json survivors = json::array();
    for (size_t i = 0; i < count; ++i)
        if (!removed[i]) survivors.push_back(std::move(nodes[i]));
    nodes = std::move(survivors);
    for (json& node : nodes)
        if (node.is_object() && node.contains("children")) {
            renumber_list(node["children"], new_index);
            if (node["children"].empty()) node.erase("children");
        }
    // glTF wants at least one item in a scene's nodes and in the document's: an emptied
    // list goes.
    for_each_in(doc, "scenes", [&](json& scene) {
        if (!scene.contains("nodes")) return;
        renumber_list(scene["nodes"], new_index);
        if (scene["nodes"].empty()) scene.erase("nodes");
    });
    if (nodes.empty()) doc.erase("nodes");
    for_each_in(doc, "skins", [&](json& skin) {
        if (skin.contains("joints")) renumber_list(skin["joints"], new_index);
        if (skin.contains("skeleton")) renumber(skin["skeleton"], new_index);
    });
    for_each_in(doc, "animations", [&](json& animation) {
        for_each_in(animation, "channels", [&](json& channel) {
            auto target = channel.find("target");
            if (target == channel.end() || !target->is_object()) return;
            auto node = target->find("node");
            if (node != target->end()) renumber(*node, new_index);
        });
    });
    return pruned;
}

}  // namespace shrt
