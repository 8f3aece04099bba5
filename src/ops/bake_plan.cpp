#include "ops/bake_plan.hpp"

#include <cmath>

#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "math/compose.hpp"
#include "math/transform_flags.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// Reasons a node's world transform must stay, from the node itself.
std::vector<std::string> own_reasons(const NodeRecord& node, bool joint) {
    std::vector<std::string> out;
    if (joint) out.push_back("skin joint");
    if (node.has_skin) out.push_back("skinned mesh");
    if (node.has_camera) out.push_back("camera");
    for (const std::string& key : node.extensions) {
        if (key == "KHR_lights_punctual")
            out.push_back("light");
        else if (key == "EXT_mesh_gpu_instancing")
            out.push_back("GPU instancing");
        else
            out.push_back("extension " + key);
    }
    return out;
}

}  // namespace

BakePlan plan_bake(const json& doc, const NodeTable& table, const NodeGraph& graph, const BakeScope& scope) {
    BakePlan plan;
    const std::vector<NodeRecord>& nodes = table.nodes;
    const size_t count = nodes.size();
    plan.nodes.resize(count);
    if (!graph.problems.empty()) {
        plan.errors = graph.problems;
        return plan;
    }
    static const json no_nodes = json::array();

    std::vector<bool> scene_root(count, false);
    const json* scene_list = doc.contains("scenes") && doc["scenes"].is_array() ? &doc["scenes"] : nullptr;
    for (int s : scope.scenes) {
        if (!scene_list || s < 0 || static_cast<size_t>(s) >= scene_list->size() || !(*scene_list)[s].is_object()) {
            plan.errors.push_back("scenes[" + std::to_string(s) + "]: does not exist");
            continue;
        }
        const json& scene = (*scene_list)[s];
        const json& list = scene.contains("nodes") && scene["nodes"].is_array() ? scene["nodes"] : no_nodes;
        for (size_t k = 0; k < list.size(); ++k) {
            if (!list[k].is_number_unsigned() || list[k].get<uint64_t>() >= count) {
                plan.errors.push_back("scenes[" + std::to_string(s) + "].nodes[" + std::to_string(k) +
                                      "]: not a node index");
                continue;
            }
            scene_root[list[k].get<size_t>()] = true;
        }
    }

    const std::set<int> animated = animated_nodes(doc);
    const std::set<int> joints = joint_nodes(doc);
    // Each node's local transform; a cleared node's becomes its accumulated pushed · local
    // once it is walked, which is what its children take (parents are walked first).
    std::vector<mat4> local(count, mat4(1.0));
    std::vector<bool> has_transform(count, false);
    // What the walk below asks of each node, read here in node order: the walk goes in
    // tree order, where each record (352 bytes) is a cache miss.
    std::vector<bool> has_mesh(count, false);
    // Whether the node's own members are already what --keep leaves: TRS with no scale
    // (and no rotation); such a node that is handed nothing stays as it is, bytes and all.
    std::vector<bool> kept_as_is(count, false);
    std::vector<std::vector<std::string>> reasons(count);  // own_reasons, empty for most
    for (size_t i = 0; i < count; ++i) {
        const NodeRecord& node = nodes[i];
        std::string error;
        std::optional<NodeTransform> t = node.is_object ? read_node_transform(node, error) : std::nullopt;
        if (!t) {
            plan.errors.push_back("nodes[" + std::to_string(i) + "]" + (node.is_object ? "." + error : ": not an object"));
            continue;
        }
        has_transform[i] = t->has_matrix || t->has_trs;
        local[i] = t->matrix;
        has_mesh[i] = node.mesh.shape != IndexMember::Shape::absent;
        kept_as_is[i] = !t->has_matrix && t->scale == vec3(1.0) &&
                        (scope.keep == BakeKeep::translation_rotation || t->rotation == quat(1, 0, 0, 0));
        reasons[i] = own_reasons(node, joints.count(static_cast<int>(i)) > 0);
    }
    if (!plan.errors.empty()) return plan;
    auto stored = [&plan](const mat4& m) {
        if (m == mat4(1.0)) return -1;
        plan.matrices.push_back(m);
        return static_cast<int32_t>(plan.matrices.size() - 1);
    };

    // The parent of an animated node cannot push its transform into the node's TRS.
    std::vector<int> animated_child(count, -1);
    for (int a : animated)
        if (a >= 0 && static_cast<size_t>(a) < count && graph.parent[a] >= 0) animated_child[graph.parent[a]] = a;

    // Where the bake starts: the roots of the baked scenes, or with a selection the top of
    // each selected subtree in them (a selected node under one that is not).
    std::vector<bool> in_scenes(count, false), bake_root(count, false);
    const bool all = scope.selected.empty();
    for (int i : graph.order) {
        const int p = graph.parent[i];
        in_scenes[i] = scene_root[i] || (p >= 0 && in_scenes[p]);
        bake_root[i] = in_scenes[i] && (all ? scene_root[i] : scope.selected[i] && (p < 0 || !scope.selected[p]));
    }

    for (int i : graph.order) {
        const int p = graph.parent[i];
        const bool in_bake = bake_root[i] || (p >= 0 && plan.nodes[p].role != BakeRole::outside);
        if (!in_bake) continue;
        NodeBake& b = plan.nodes[i];
        // What the parent hands down: its accumulated transform if it was cleared.
        const bool pushed = !bake_root[i] && p >= 0 && plan.nodes[p].role == BakeRole::cleared;
        const mat4 e = pushed ? local[p] * local[i] : local[i];

        if (animated.count(i)) {
            b.role = BakeRole::kept;
            b.reasons.push_back("animated");
            b.local = stored(local[i]);
        } else {
            b.reasons = std::move(reasons[i]);
            if (animated_child[i] >= 0)
                b.reasons.push_back("parent of animated " +
                                    node_label(animated_child[i], nodes[animated_child[i]].name));
            // Every local transform is finite (read_node_transform), but their product may
            // not be: such a node can neither keep what was pushed into it nor hand it on.
            if (!is_finite(e)) {
                plan.errors.push_back("nodes[" + std::to_string(i) +
                                      "]: its transform times those above it overflows (not finite), which cannot be baked");
                continue;
            }
            if (!is_affine(e)) b.reasons.push_back("non-affine transform");
            if (!b.reasons.empty()) {
                b.role = BakeRole::absorbed;
                b.local = stored(e);
                b.rewrite_local = e != local[i];
            } else if (scope.keep != BakeKeep::none && e == local[i] && kept_as_is[i]) {
                b.role = BakeRole::cleared;  // keeps its members, hands on nothing
                local[i] = mat4(1.0);
            } else {
                b.role = BakeRole::cleared;
                const KeepSplit split = split_for_keep(e, scope.keep);
                b.rewrite_local = has_transform[i] || split.keeps;
                if (split.keeps) {
                    b.trs = static_cast<int32_t>(plan.trs.size());
                    plan.trs.push_back(split.kept);
                }
                if (has_mesh[i]) b.mesh = stored(split.baked);
                local[i] = split.baked;
            }
        }
    }
    return plan;
}

}  // namespace shrt
