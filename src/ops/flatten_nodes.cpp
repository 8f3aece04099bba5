#include "ops/flatten_nodes.hpp"

#include <algorithm>

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "math/compose.hpp"
#include "ops/bake_transforms.hpp"
#include "ops/node_rewrite.hpp"
#include "ops/prune_nodes.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

bool carries_something(const json& node) {
    auto extensions = node.find("extensions");
    return node.contains("mesh") || node.contains("camera") ||
           (extensions != node.end() && extensions->is_object() && !extensions->empty());
}

void refuse(FlattenResult& r, std::string error) {
    r.errors.push_back(std::move(error));
    r.ok = false;
}

// Each node's scenes: those that list its root.
std::vector<std::vector<size_t>> scenes_of_roots(const json& doc, size_t count) {
    std::vector<std::vector<size_t>> out(count);
    auto scenes = doc.find("scenes");
    if (scenes == doc.end() || !scenes->is_array()) return out;
    for (size_t s = 0; s < scenes->size(); ++s) {
        const json& scene = (*scenes)[s];
        auto roots = scene.is_object() ? scene.find("nodes") : scene.end();
        if (roots == scene.end() || !roots->is_array()) continue;
        for (const json& root : *roots)
            if (root.is_number_unsigned() && root.get<uint64_t>() < count) {
                std::vector<size_t>& list = out[root.get<size_t>()];
                if (list.empty() || list.back() != s) list.push_back(s);
            }
    }
    return out;
}

// The parent's children without those that move, rebuilt once however many move.
void detach_moving(json& parent, const std::vector<bool>& moves) {
    json kept = json::array();
    for (json& child : parent["children"])
        if (!(child.is_number_unsigned() && child.get<uint64_t>() < moves.size() && moves[child.get<size_t>()]))
            kept.push_back(std::move(child));
    if (kept.empty())
        parent.erase("children");
    else
        parent["children"] = std::move(kept);
}

// The node's new transform, its world matrix `w`: TRS, or by the shear policy. Returns
// false when the node is to be baked (--shear bake), with the matrix written for now.
bool write_world(json& nodes, size_t i, const mat4& w, const FlattenOptions& o, FlattenResult& r) {
    RewriteOptions rewrite;
    rewrite.convention = o.convention;
    rewrite.shear = o.shear == FlattenShear::keep    ? ShearPolicy::keep
                    : o.shear == FlattenShear::error ? ShearPolicy::error
                                                     : ShearPolicy::split;
    RewriteResult said;
    NodeTransform t;
    t.has_matrix = true;
    t.matrix = w;
    const std::string label = node_label(static_cast<int>(i), nodes[i]);
    const TrsFromMatrix trs = trs_from_matrix(t, label, rewrite, said);
    r.warnings.insert(r.warnings.end(), said.warnings.begin(), said.warnings.end());
    for (std::string& e : said.errors) refuse(r, std::move(e));
    bool baked = false;
    switch (trs.outcome) {
        case TrsOutcome::replace: nodes[i] = with_transform(std::move(nodes[i]), trs.members); break;
        case TrsOutcome::keep: nodes[i] = with_transform(std::move(nodes[i]), json{{"matrix", matrix_json(w)}}); break;
        case TrsOutcome::split:
            if (o.shear == FlattenShear::split) {
                split_sheared_node(nodes, i, w);
                ++r.nodes_split;
            } else {
                nodes[i] = with_transform(std::move(nodes[i]), json{{"matrix", matrix_json(w)}});
                baked = true;
            }
            break;
        case TrsOutcome::refuse:
        case TrsOutcome::invalid: break;  // said so
    }
    return !baked;
}

// --shear bake: the sheared nodes, roots now, baked with --keep translation,rotation, so
// that each keeps T·R and its shear and scale go into its mesh (copied if shared).
void bake_sheared(Document& doc, const std::vector<size_t>& sheared, const FlattenOptions& o, FlattenResult& r) {
    BakeOptions bake;
    bake.keep = BakeKeep::translation_rotation;
    bake.jobs = o.jobs;
    NodeSelector only;
    only.indices = sheared;
    only.text = "sheared nodes";
    bake.nodes = only;
    BakeResult b = bake_transforms(doc, bake);
    r.warnings.insert(r.warnings.end(), b.warnings.begin(), b.warnings.end());
    for (const KeptTransform& k : b.kept) {
        std::string note = k.label + " keeps its transform under --shear bake: ";
        for (size_t i = 0; i < k.reasons.size(); ++i) note += (i ? ", " : "") + k.reasons[i];
        r.notes.push_back(note);
    }
    r.notes.insert(r.notes.end(), b.notes.begin(), b.notes.end());
    for (std::string& e : b.errors) refuse(r, std::move(e));
    r.meshes_baked = b.meshes_baked;
}

}  // namespace

FlattenResult flatten_nodes(Document& doc, const FlattenOptions& o) {
    FlattenResult r;
    json& j = doc.json;
    const size_t count = node_count(j);
    const NodeGraph graph = count ? build_node_graph(j) : NodeGraph{};
    for (const std::string& p : graph.problems) refuse(r, "node-graph: " + p);
    if (!r.ok) return r;

    std::vector<bool> selected;
    if (o.nodes) {
        std::vector<bool> matched(count);
        for (size_t i = 0; i < count; ++i) {
            const json& name = j["nodes"][i].is_object() ? j["nodes"][i].value("name", json()) : json();
            matched[i] = o.nodes->matches(i, name.is_string() ? std::optional<std::string>(name.get<std::string>())
                                                              : std::nullopt);
        }
        if (std::find(matched.begin(), matched.end(), true) == matched.end()) {
            r.nothing_selected = true;
            refuse(r, no_match_message(*o.nodes));
            return r;
        }
        selected = selected_subtrees(graph, matched);
    }
    if (count == 0) return r;

    json& nodes = j["nodes"];
    std::vector<std::optional<mat4>> local(count);
    for (size_t i = 0; i < count; ++i) {
        std::string why;
        std::optional<NodeTransform> t = nodes[i].is_object() ? read_node_transform(nodes[i], why) : std::nullopt;
        if (!t) {
            refuse(r, "nodes[" + std::to_string(i) + "]" + (nodes[i].is_object() ? "." + why : ": not an object"));
            continue;
        }
        local[i] = t->matrix;
    }
    if (!r.ok) return r;
    const std::vector<std::optional<mat4>> world = world_matrices(graph, local);
    const std::vector<std::vector<size_t>> root_scenes = scenes_of_roots(j, count);
    // Any path: a node whose morph weights are animated cannot give its mesh to a split child.
    const std::set<int> animated = animation_target_nodes(j);
    const std::set<int> joints = joint_nodes(j);

    // Walked parents first: each node's root, and the animated node it is below, if any.
    std::vector<int> top(count, -1), animated_above(count, -1);
    std::vector<size_t> moving;
    for (int i : graph.order) {
        const int p = graph.parent[i];
        top[i] = p < 0 ? i : top[p];
        if (p >= 0) animated_above[i] = animated.count(p) ? p : animated_above[p];
        if (p < 0 || root_scenes[top[i]].empty() || (!selected.empty() && !selected[i])) continue;
        const json& node = nodes[i];
        if (!carries_something(node)) continue;
        std::vector<std::string> reasons;
        if (animated.count(i)) reasons.push_back("animated");
        if (animated_above[i] >= 0)
            reasons.push_back("below animated " + node_label(animated_above[i], nodes[animated_above[i]]));
        if (joints.count(i)) reasons.push_back("skin joint");
        if (node.contains("skin")) reasons.push_back("skinned mesh");
        if (!is_affine(*world[i])) reasons.push_back("non-affine transform");
        if (reasons.empty())
            moving.push_back(static_cast<size_t>(i));
        else
            r.staying.push_back({i, node_label(i, node), std::move(reasons)});
    }
    std::sort(moving.begin(), moving.end());
    std::sort(r.staying.begin(), r.staying.end(), [](const StayingNode& a, const StayingNode& b) { return a.node < b.node; });

    // Every world matrix stays: a moved node takes its world as its local transform, and a
    // node that stays keeps its parent, whose world is as it was.
    if (moving.empty() && !o.prune) return r;
    std::vector<size_t> sheared;
    // Every moved node leaves its parent before any is split: a split node's new child takes
    // the children that stay only.
    std::vector<bool> moves(count, false);
    std::set<int> parents;
    for (size_t i : moving) moves[i] = true, parents.insert(graph.parent[i]);
    for (int p : parents) detach_moving(nodes[p], moves);
    for (size_t i : moving)
        for (size_t s : root_scenes[top[i]]) j["scenes"][s]["nodes"].push_back(i);
    for (size_t i : moving) {
        if (!write_world(nodes, i, *world[i], o, r)) sheared.push_back(i);
        ++r.nodes_moved;
    }
    if (!r.ok) return r;
    if (!sheared.empty()) bake_sheared(doc, sheared, o, r);
    if (!r.ok || !o.prune) return r;

    // Only what was flattened is pruned: the selection, in the scenes.
    std::vector<bool> candidates(node_count(j), false);
    for (int i : graph.order)
        candidates[i] = !root_scenes[top[i]].empty() && (selected.empty() || selected[i]);
    std::string why_not;
    r.nodes_pruned = prune_empty_nodes(j, candidates, why_not);
    if (!why_not.empty()) r.warnings.push_back("--prune: nothing pruned: " + why_not);
    return r;
}

}  // namespace shrt
