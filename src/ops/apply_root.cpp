#include "ops/apply_root.hpp"

#include <map>
#include <set>

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "math/transform_flags.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// Indices written as the JSON parser reads them (unsigned), so that operations run after
// this one in the same process see the same types as in a file.
json as_index(int i) { return static_cast<uint64_t>(i); }
json index_array(const std::vector<int>& list) {
    json out = json::array();
    for (int i : list) out.push_back(as_index(i));
    return out;
}


// A JSON pointer to the node or into it: "/nodes/3", "/nodes/3/translation".
bool points_at(const std::string& s, const std::string& prefix) {
    return s.compare(0, prefix.size(), prefix) == 0 && (s.size() == prefix.size() || s[prefix.size()] == '/');
}

bool has_pointer_to(const json& value, const std::string& prefix) {
    if (value.is_string()) return points_at(value.get_ref<const std::string&>(), prefix);
    if (value.is_structured())
        for (const json& item : value)
            if (has_pointer_to(item, prefix)) return true;
    return false;
}

bool animation_targets(const json& doc, int index) {
    auto anims = doc.find("animations");
    if (anims == doc.end() || !anims->is_array()) return false;
    for (const json& a : *anims) {
        if (!a.is_object() || !a.contains("channels") || !a["channels"].is_array()) continue;
        for (const json& c : a["channels"])
            if (c.is_object() && c.contains("target") && c["target"].is_object() && c["target"].contains("node") &&
                c["target"]["node"] == index)
                return true;
    }
    return false;
}

bool in_lod_list(const json& nodes, int index) {
    for (const json& node : nodes) {
        if (!node.is_object() || !node.contains("extensions") || !node["extensions"].is_object()) continue;
        const json& ext = node["extensions"];
        if (!ext.contains("MSFT_lod") || !ext["MSFT_lod"].is_object() || !ext["MSFT_lod"].contains("ids")) continue;
        const json& ids = ext["MSFT_lod"]["ids"];
        if (ids.is_array())
            for (const json& id : ids)
                if (id == index) return true;
    }
    return false;
}

std::string list_nodes(const std::vector<int>& nodes) {
    constexpr size_t kListed = 10;
    std::string s;
    for (size_t i = 0; i < nodes.size() && i < kListed; ++i)
        s += (i ? ", nodes[" : "nodes[") + std::to_string(nodes[i]) + "]";
    if (nodes.size() > kListed) s += ", ...";
    return s;
}

// Nodes reachable from no scene root.
std::vector<int> outside_scenes(const NodeGraph& graph, const std::set<int>& roots) {
    std::vector<int> out;
    for (size_t i = 0; i < graph.parent.size(); ++i) {
        int top = static_cast<int>(i);
        while (graph.parent[top] >= 0) top = graph.parent[top];  // a forest: the graph was checked
        if (!roots.count(top)) out.push_back(static_cast<int>(i));
    }
    return out;
}

}  // namespace

std::string free_identity_root(const json& doc, int index) {
    const json& node = doc["nodes"][static_cast<size_t>(index)];
    for (const char* key : {"mesh", "camera", "skin", "weights", "extensions"})
        if (node.contains(key)) return std::string("has ") + key;
    std::string why;
    std::optional<NodeTransform> t = read_node_transform(node, why);
    if (!t) return why;
    if (t->matrix != mat4(1.0)) return "has a transform";
    if (animation_targets(doc, index)) return "is animated";
    if (joint_nodes(doc).count(index)) return "is a skin joint or skeleton";
    if (in_lod_list(doc["nodes"], index)) return "is in an MSFT_lod list";
    if (has_pointer_to(doc, "/nodes/" + std::to_string(index))) return "is named by a JSON pointer";
    return "";
}

ApplyRootResult apply_root(json& doc, const mat4& m, const ApplyRootOptions& options) {
    ApplyRootResult result;
    NodeGraph graph = build_node_graph(doc);
    for (const std::string& p : graph.problems) result.errors.push_back("node-graph: " + p);
    auto scenes = doc.find("scenes");
    if (scenes != doc.end() && !scenes->is_array()) result.errors.push_back("scenes: not an array");
    if (!result.errors.empty()) {
        result.ok = false;
        return result;
    }
    if (scenes == doc.end() || scenes->empty()) {
        result.warnings.push_back("no scenes: nothing to apply the transform to; the document is written unchanged");
        return result;
    }

    // Scenes that list the same roots share one carrier; a root in two different lists
    // could not have one parent for both.
    std::map<std::vector<int>, size_t> group_of;  // root list → first scene with it
    std::map<int, size_t> scene_of_root;
    std::set<int> all_roots;
    std::vector<std::vector<int>> roots(scenes->size());
    for (size_t s = 0; s < scenes->size(); ++s) {
        const json& scene = (*scenes)[s];
        const std::string where = "scenes[" + std::to_string(s) + "]";
        if (!scene.is_object()) {
            result.errors.push_back(where + ": not an object");
            continue;
        }
        if (!scene.contains("nodes")) continue;
        std::set<int> seen;
        for (const json& r : scene["nodes"]) {  // indices checked by the node graph
            int node = static_cast<int>(r.get<int64_t>());
            if (!seen.insert(node).second)
                result.errors.push_back(where + ".nodes: lists node " + std::to_string(node) + " twice");
            roots[s].push_back(node);
        }
        auto [group, first] = group_of.emplace(roots[s], s);
        for (int node : roots[s]) {
            all_roots.insert(node);
            auto [at, fresh] = scene_of_root.emplace(node, group->second);
            if (!fresh && at->second != group->second)
                result.errors.push_back(where + ": shares root node " + std::to_string(node) + " with scenes[" +
                                        std::to_string(at->second) +
                                        "] but not all its roots; one new root cannot be the parent of it in both");
        }
    }
    if (!result.errors.empty()) {
        result.ok = false;
        return result;
    }

    const Decomposition d = decompose(m, options.reflection);
    if (!d.affine) {
        result.errors.push_back("the transform is not affine (bottom row " +
                                join_significant({d.bottom_row.x, d.bottom_row.y, d.bottom_row.z, d.bottom_row.w}, 17) +
                                "): a glTF node cannot carry it");
        result.ok = false;
        return result;
    }
    // The transforms of the nodes that carry M, outermost first: TRS, or two TRS for a
    // shear (glTF requires node matrices to be TRS, so a sheared matrix would be invalid).
    std::vector<json> levels;
    if (has_shear(d.shear, options.shear_tolerance) || error_without_shear(m, d) > options.shear_tolerance) {
        ShearSplit split = split_shear(m);
        levels = {split.outer, split.inner};
        result.split = true;
    } else {
        levels = {trs_members(d.translation, d.quaternion, d.scale)};
    }

    std::vector<int> outside = outside_scenes(graph, all_roots);
    std::map<std::vector<int>, int> carrier_of;
    result.carriers.assign(scenes->size(), -1);
    for (size_t s = 0; s < scenes->size(); ++s) {
        const std::vector<int>& scene_roots = roots[s];
        if (scene_roots.empty()) continue;
        int carrier;
        if (auto done = carrier_of.find(scene_roots); done != carrier_of.end()) {
            carrier = done->second;
        } else {
            const bool reuse = scene_roots.size() == 1 && free_identity_root(doc, scene_roots[0]).empty();
            const size_t fresh = levels.size() - (reuse ? 1 : 0);
            const int base = static_cast<int>(node_count(doc));
            for (size_t k = 0; k < fresh; ++k) {
                json node = levels[k];
                if (k + 1 < fresh)
                    node["children"] = json::array({as_index(base + static_cast<int>(k) + 1)});
                else
                    node["children"] = index_array(reuse ? std::vector<int>{scene_roots[0]} : scene_roots);
                doc["nodes"].push_back(std::move(node));
            }
            if (reuse) {
                json& node = doc["nodes"][static_cast<size_t>(scene_roots[0])];
                node = with_transform(node, levels.back());
                ++result.reused;
            }
            result.added += fresh;
            carrier = fresh > 0 ? base : scene_roots[0];
            carrier_of[scene_roots] = carrier;
        }
        if (scene_roots != std::vector<int>{carrier}) (*scenes)[s]["nodes"] = json::array({as_index(carrier)});
        result.carriers[s] = carrier;
    }
    if (outside.size() == 1)
        result.warnings.push_back(list_nodes(outside) + " is in no scene; left as it was");
    else if (!outside.empty())
        result.warnings.push_back(std::to_string(outside.size()) + " nodes are in no scene (" + list_nodes(outside) +
                                  "); left as they were");
    return result;
}

}  // namespace shrt
