#include "ops/flatten_plan.hpp"

#include <algorithm>
#include <set>

#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "math/compose.hpp"
#include "ops/node_rewrite.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

bool carries_something(const NodeRecord& node) {
    return node.mesh.shape != IndexMember::Shape::absent || node.has_camera || !node.extensions.empty();
}

// Each node's scenes: those that list it as a root.
std::vector<std::vector<size_t>> scenes_of_roots(const NodeTable& table, size_t count) {
    std::vector<std::vector<size_t>> out(count);
    for (size_t s = 0; s < table.scenes.size(); ++s) {
        const IndexList& roots = table.scenes[s];
        if (roots.shape != IndexList::Shape::items) continue;
        for (uint32_t k = roots.begin; k < roots.end; ++k) {
            const int64_t root = table.items[k];
            if (root < 0 || static_cast<uint64_t>(root) >= count) continue;
            std::vector<size_t>& list = out[static_cast<size_t>(root)];
            if (list.empty() || list.back() != s) list.push_back(s);
        }
    }
    return out;
}

}  // namespace

void refuse_flatten(FlattenResult& r, std::string error) {
    r.errors.push_back(std::move(error));
    r.ok = false;
}

std::optional<FlattenPlan> plan_flatten(const NodeTable& table, const json& doc, const FlattenOptions& o,
                                        FlattenResult& r) {
    FlattenPlan plan;
    const size_t count = table.nodes.size();
    if (count) plan.graph = build_node_graph(table);
    for (const std::string& p : plan.graph.problems) refuse_flatten(r, "node-graph: " + p);
    if (!r.ok) return std::nullopt;

    if (o.nodes) {
        std::vector<bool> matched(count);
        for (size_t i = 0; i < count; ++i) matched[i] = o.nodes->matches(i, table.nodes[i].name);
        if (std::find(matched.begin(), matched.end(), true) == matched.end()) {
            r.nothing_selected = true;
            refuse_flatten(r, no_match_message(*o.nodes));
            return std::nullopt;
        }
        plan.selected = selected_subtrees(plan.graph, matched);
    }

    std::vector<std::optional<mat4>> local(count);
    for (size_t i = 0; i < count; ++i) {
        std::string why;
        const NodeRecord& node = table.nodes[i];
        std::optional<NodeTransform> t = node.is_object ? read_node_transform(node, why) : std::nullopt;
        if (!t) {
            refuse_flatten(r, "nodes[" + std::to_string(i) + "]" + (node.is_object ? "." + why : ": not an object"));
            continue;
        }
        local[i] = t->matrix;
    }
    if (!r.ok) return std::nullopt;
    plan.world = world_matrices(plan.graph, local);
    plan.scenes = scenes_of_roots(table, count);
    // Any path: a node whose morph weights are animated cannot give its mesh to a split child.
    const std::set<int> animated = animation_target_nodes(doc);
    const std::set<int> joints = joint_nodes(doc);

    // Walked parents first: each node's root, and the animated node it is below, if any.
    plan.top.assign(count, -1);
    plan.moves.assign(count, false);
    std::vector<int> animated_above(count, -1);
    for (int i : plan.graph.order) {
        const int p = plan.graph.parent[i];
        plan.top[i] = p < 0 ? i : plan.top[p];
        if (p >= 0) animated_above[i] = animated.count(p) ? p : animated_above[p];
        if (p < 0 || plan.scenes[plan.top[i]].empty() || (!plan.selected.empty() && !plan.selected[i])) continue;
        const NodeRecord& node = table.nodes[i];
        if (!carries_something(node)) continue;
        std::vector<std::string> reasons;
        if (animated.count(i)) reasons.push_back("animated");
        if (animated_above[i] >= 0)
            reasons.push_back("below animated " + node_label(animated_above[i], table.nodes[animated_above[i]].name));
        if (joints.count(i)) reasons.push_back("skin joint");
        if (node.has_skin) reasons.push_back("skinned mesh");
        if (!is_affine(*plan.world[i])) reasons.push_back("non-affine transform");
        if (reasons.empty())
            plan.moving.push_back(static_cast<size_t>(i));
        else
            r.staying.push_back({i, node_label(i, node.name), std::move(reasons)});
    }
    std::sort(plan.moving.begin(), plan.moving.end());
    for (size_t i : plan.moving) plan.moves[i] = true;
    std::sort(r.staying.begin(), r.staying.end(), [](const StayingNode& a, const StayingNode& b) { return a.node < b.node; });
    return plan;
}

void add_to_scenes(json& doc, const FlattenPlan& plan) {
    for (size_t i : plan.moving)
        for (size_t s : plan.scenes[plan.top[i]]) doc["scenes"][s]["nodes"].push_back(i);
}

WorldTransform world_transform(const std::string& label, const mat4& world, const FlattenOptions& o,
                               FlattenResult& r) {
    RewriteOptions rewrite;
    rewrite.convention = o.convention;
    rewrite.shear = o.shear == FlattenShear::keep    ? ShearPolicy::keep
                    : o.shear == FlattenShear::error ? ShearPolicy::error
                                                     : ShearPolicy::split;
    RewriteResult said;
    NodeTransform t;
    t.has_matrix = true;
    t.matrix = world;
    TrsFromMatrix trs = trs_from_matrix(t, label, rewrite, said);
    r.warnings.insert(r.warnings.end(), said.warnings.begin(), said.warnings.end());
    for (std::string& e : said.errors) refuse_flatten(r, std::move(e));
    WorldTransform out;
    switch (trs.outcome) {
        case TrsOutcome::replace:
            out.form = WorldForm::trs;
            out.members = std::move(trs.members);
            break;
        case TrsOutcome::keep:
            out.form = WorldForm::matrix;
            out.members = json{{"matrix", matrix_json(world)}};
            break;
        case TrsOutcome::split:
            out.form = o.shear == FlattenShear::split ? WorldForm::split : WorldForm::bake;
            if (out.form == WorldForm::bake) out.members = json{{"matrix", matrix_json(world)}};
            break;
        case TrsOutcome::refuse:
        case TrsOutcome::invalid: break;  // said so
    }
    return out;
}

}  // namespace shrt
