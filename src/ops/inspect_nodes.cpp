#include "ops/inspect_nodes.hpp"

#include <algorithm>
#include <cmath>

#include "gltf/node_queries.hpp"
#include "math/quaternion.hpp"

namespace shrt {
namespace {

constexpr size_t kReleaseAtLeast = size_t{1} << 20;  // bytes of text given back at once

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

InspectResult::InspectResult(NodeTable table, const InspectOptions& opt) : convention_(opt.convention) {
    NodeOutline outline(opt.world);
    for (const NodeRecord& r : table.nodes) outline.visit(r, {});
    check(table, outline, opt);
    records_ = std::move(table.nodes);
}

InspectResult::InspectResult(LoadedNodes loaded, NodeOutline outline, const InspectOptions& opt)
    : convention_(opt.convention), text_(std::move(loaded.text)) {
    check(loaded.table, outline, opt);
    spans_ = std::move(outline.spans);
}

void InspectResult::check(const NodeTable& table, NodeOutline& outline, const InspectOptions& opt) {
    const size_t n = outline.size();
    NodeGraph graph = build_node_graph(outline.links, table);
    for (std::string& p : graph.problems) errors.push_back("node-graph: " + p);
    for (auto& [i, why] : outline.errors) errors.push_back("nodes[" + std::to_string(i) + "]." + why);
    if (opt.world) world_ = world_matrices(graph, outline.local);
    std::vector<bool> members = opt.scene ? scene_members(table, *opt.scene, graph) : std::vector<bool>(n, true);
    for (size_t i = 0; i < n; ++i) {
        const NodeOutline::Transform t = outline.transform[i];
        if (!members[i] || t == NodeOutline::Transform::none || t == NodeOutline::Transform::unreadable) continue;
        reported_.push_back(static_cast<int>(i));
        if (t == NodeOutline::Transform::matrix_and_trs) matrix_and_trs.push_back(static_cast<int>(i));
    }
    parent_ = std::move(graph.parent);
}

const NodeRecord& InspectResult::record(int i, NodeRecord& scratch) const {
    if (!records_.empty()) return records_[i];
    const TextSpan& at = spans_[i];
    // It was read before; if it reads differently now, the file changed as it was read.
    if (!scan_node(text_.text.substr(at.begin, at.end - at.begin), scratch)) scratch = NodeRecord{};
    return scratch;
}

void InspectResult::done_before(size_t k) const {
    if (spans_.empty()) return;
    const size_t end = k < reported_.size() ? spans_[reported_[k]].begin : text_.text.size();
    if (end < released_ + kReleaseAtLeast) return;
    text_.release(released_, end);
    released_ = end;
}

void InspectResult::again_from(size_t k) const {
    if (!spans_.empty() && k < reported_.size()) released_ = std::min(released_, spans_[reported_[k]].begin);
}

void InspectResult::entry(size_t k, NodeEntry& e, Transforms transforms) const {
    const int i = reported_[k];
    const NodeRecord& node = record(i, e.record);
    std::string unused;
    // Read before without error (only a file changed as it was read reads otherwise now).
    const NodeTransform t = read_node_transform(node, unused).value_or(NodeTransform{});
    e.index = i;
    e.name = node.name ? std::optional<std::string_view>(*node.name) : std::nullopt;
    e.parent = parent_[i];
    e.source = t.source;
    e.matrix_and_trs = t.has_matrix && t.has_trs;
    if (transforms != Transforms::world) {
        if (t.source == TransformSource::trs)
            report_authored_trs(t, convention_, e.local);
        else
            report_transform(t.matrix, convention_, e.local);
    }
    e.has_world = !world_.empty() && world_[i].has_value();
    if (e.has_world && transforms != Transforms::local) report_transform(*world_[i], convention_, e.world);
}

namespace {

// The message for a --scene the table does not have.
bool has_scene(const NodeTable& table, const InspectOptions& opt, std::string& error) {
    if (!opt.scene) return true;
    const size_t scenes = table.scenes.size();
    if (*opt.scene >= 0 && static_cast<size_t>(*opt.scene) < scenes) return true;
    error = "--scene " + std::to_string(*opt.scene) + ": the file has " + std::to_string(scenes) + " scene" +
            (scenes == 1 ? "" : "s");
    return false;
}

}  // namespace

std::optional<InspectResult> inspect_nodes(NodeTable table, const InspectOptions& opt, std::string& error) {
    if (!has_scene(table, opt, error)) return std::nullopt;
    return InspectResult(std::move(table), opt);
}

std::optional<InspectResult> inspect_gltf(const std::shared_ptr<const ByteSource>& source, std::string_view name,
                                          const LoadOptions& load, ScanOptions scan, const InspectOptions& options,
                                          std::optional<ContainerFormat>& format, std::string& error) {
    NodeOutline outline(options.world);
    scan.visitor = &outline;
    std::optional<LoadedNodes> loaded = load_node_table(source, name, load, error, scan);
    if (!loaded) return std::nullopt;
    format = loaded->format;
    if (!loaded->visited) return inspect_nodes(std::move(loaded->table), options, error);
    if (!has_scene(loaded->table, options, error)) return std::nullopt;
    return InspectResult(std::move(*loaded), std::move(outline), options);
}

}  // namespace shrt
