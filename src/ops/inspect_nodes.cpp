#include "ops/inspect_nodes.hpp"

#include <algorithm>
#include <cmath>

#include "gltf/node_queries.hpp"
#include "math/quaternion.hpp"

namespace shrt {
namespace {

// The node's TRS as written, reported without a round trip through a matrix: a node
// scaled (1, −1, −1) stays that, not "rotated 180° about x".
void report_authored_trs(const NodeTransform& t, const Convention& c, TransformReport& out) {
    Decomposition d;
    d.translation = t.translation;
    d.quaternion = canonical_sign(glm::normalize(t.rotation));
    d.rotation = matrix_from_quaternion(d.quaternion);
    d.scale = t.scale;
    d.determinant = t.scale.x * t.scale.y * t.scale.z;
    d.reflection = d.determinant < 0.0;
    double smax = std::max({std::fabs(t.scale.x), std::fabs(t.scale.y), std::fabs(t.scale.z)});
    for (int k = 0; k < 3; ++k) d.singular = d.singular || std::fabs(t.scale[k]) <= kZeroScaleRatio * smax;
    report_parts(d, 0.0, c, out);
}

// Nodes of one scene: its roots and everything below them.
std::vector<bool> scene_members(const NodeTable& table, int scene, const NodeGraph& g) {
    std::vector<bool> in(g.parent.size(), false);
    const IndexList& roots = table.scenes[scene];
    for (size_t at = roots.begin; at < roots.end; ++at)
        if (table.items[at] >= 0 && table.items[at] < static_cast<int64_t>(in.size())) in[table.items[at]] = true;
    for (int i : g.order)  // parents come first
        if (g.parent[i] >= 0 && in[g.parent[i]]) in[i] = true;
    return in;
}

}  // namespace

void NodeSummary::count(const NodeEntry& e, const Convention& c) {
    ++nodes;
    if (e.source == TransformSource::matrix) ++with_matrix;
    if (has_shear(e.local.decomposition.shear, c.tolerances.shear)) ++with_shear;
    if (e.local.decomposition.reflection) ++mirrored;
}

void NodeSummary::add(const NodeSummary& o) {
    nodes += o.nodes, with_matrix += o.with_matrix, with_shear += o.with_shear, mirrored += o.mirrored;
}

InspectResult::InspectResult(NodeTable table, const InspectOptions& opt)
    : table_(std::move(table)), convention_(opt.convention), graph_(build_node_graph(table_)) {
    const size_t n = table_.nodes.size();
    for (std::string& p : graph_.problems) errors.push_back("node-graph: " + p);
    std::vector<std::optional<mat4>> local(opt.world ? n : 0);
    std::vector<bool> readable(n, false), both(n, false);
    for (size_t i = 0; i < n; ++i) {
        const NodeRecord& node = table_.nodes[i];
        if (!node.is_object) continue;
        std::string why;
        std::optional<NodeTransform> t = read_node_transform(node, why);
        if (!t) {
            errors.push_back("nodes[" + std::to_string(i) + "]." + why);
            continue;
        }
        readable[i] = true;
        both[i] = t->has_matrix && t->has_trs;
        if (opt.world) local[i] = t->matrix;
    }
    if (opt.world) world_ = world_matrices(graph_, local);
    std::vector<bool> members = opt.scene ? scene_members(table_, *opt.scene, graph_) : std::vector<bool>(n, true);
    for (size_t i = 0; i < n; ++i) {
        if (!members[i] || !readable[i]) continue;
        reported_.push_back(static_cast<int>(i));
        if (both[i]) matrix_and_trs.push_back(static_cast<int>(i));
    }
}

void InspectResult::entry(size_t k, NodeEntry& e) const {
    const int i = reported_[k];
    const NodeRecord& node = table_.nodes[i];
    std::string unused;
    const NodeTransform t = *read_node_transform(node, unused);  // read before, without error
    e.index = i;
    e.name = node.name ? std::optional<std::string_view>(*node.name) : std::nullopt;
    e.parent = graph_.parent[i];
    e.source = t.source;
    e.matrix_and_trs = t.has_matrix && t.has_trs;
    if (t.source == TransformSource::trs)
        report_authored_trs(t, convention_, e.local);
    else
        report_transform(t.matrix, convention_, e.local);
    e.has_world = !world_.empty() && world_[i].has_value();
    if (e.has_world) report_transform(*world_[i], convention_, e.world);
}

std::optional<InspectResult> inspect_nodes(NodeTable table, const InspectOptions& opt, std::string& error) {
    if (opt.scene) {
        size_t scenes = table.scenes.size();
        if (*opt.scene < 0 || static_cast<size_t>(*opt.scene) >= scenes) {
            error = "--scene " + std::to_string(*opt.scene) + ": the file has " + std::to_string(scenes) + " scene" +
                    (scenes == 1 ? "" : "s");
            return std::nullopt;
        }
    }
    return InspectResult(std::move(table), opt);
}

}  // namespace shrt
