#include "ops/flatten_nodes.hpp"

#include <set>

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "ops/bake_transforms.hpp"
#include "ops/flatten_plan.hpp"
#include "ops/node_rewrite.hpp"
#include "ops/prune_nodes.hpp"
#include "text/join.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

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
        note += join(k.reasons);
        r.notes.push_back(note);
    }
    r.notes.insert(r.notes.end(), b.notes.begin(), b.notes.end());
    for (std::string& e : b.errors) refuse_flatten(r, std::move(e));
    r.meshes_baked = b.meshes_baked;
}

}  // namespace

FlattenResult flatten_nodes(Document& doc, const FlattenOptions& o) {
    FlattenResult r;
    json& j = doc.json;
    const std::optional<FlattenPlan> plan = plan_flatten(node_table_from_json(j), j, o, r);
    if (!plan || plan->world.empty() || (plan->moving.empty() && !o.prune)) return r;

    // Every world matrix stays: a moved node takes its world as its local transform, and a
    // node that stays keeps its parent, whose world is as it was. Every moved node leaves
    // its parent before any is split: a split node's new child takes the children that
    // stay only.
    json& nodes = j["nodes"];
    std::set<int> parents;
    for (size_t i : plan->moving) parents.insert(plan->graph.parent[i]);
    for (int p : parents) detach_moving(nodes[p], plan->moves);
    add_to_scenes(j, *plan);
    std::vector<size_t> sheared;
    for (size_t i : plan->moving) {
        const WorldTransform t = world_transform(node_label(static_cast<int>(i), nodes[i]), *plan->world[i], o, r);
        if (t.form == WorldForm::split) {
            split_sheared_node(nodes, i, *plan->world[i]);
            ++r.nodes_split;
        } else if (t.form != WorldForm::none) {
            nodes[i] = with_transform(std::move(nodes[i]), t.members);
        }
        if (t.form == WorldForm::bake) sheared.push_back(i);
        ++r.nodes_moved;
    }
    if (!r.ok) return r;
    if (!sheared.empty()) bake_sheared(doc, sheared, o, r);
    if (!r.ok || !o.prune) return r;

    // Only what was flattened is pruned: the selection, in the scenes.
    std::vector<bool> candidates(node_count(j), false);
    for (int i : plan->graph.order)
        candidates[i] = !plan->scenes[plan->top[i]].empty() && (plan->selected.empty() || plan->selected[i]);
    std::string why_not;
    r.nodes_pruned = prune_empty_nodes(j, candidates, why_not);
    if (!why_not.empty()) r.warnings.push_back("--prune: nothing pruned: " + why_not);
    return r;
}

}  // namespace shrt
