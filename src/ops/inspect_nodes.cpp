#include "ops/inspect_nodes.hpp"

#include <algorithm>
#include <cmath>

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "math/quaternion.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// The node's TRS as written, reported without a round trip through a matrix: a node
// scaled (1, −1, −1) stays that, not "rotated 180° about x".
TransformReport report_authored_trs(const NodeTransform& t, const Convention& c) {
    Decomposition d;
    d.translation = t.translation;
    d.quaternion = canonical_sign(glm::normalize(t.rotation));
    d.rotation = matrix_from_quaternion(d.quaternion);
    d.scale = t.scale;
    d.determinant = t.scale.x * t.scale.y * t.scale.z;
    d.reflection = d.determinant < 0.0;
    double smax = std::max({std::fabs(t.scale.x), std::fabs(t.scale.y), std::fabs(t.scale.z)});
    for (int k = 0; k < 3; ++k) d.singular = d.singular || std::fabs(t.scale[k]) <= kZeroScaleRatio * smax;
    return report_parts(d, 0.0, c);
}

// Nodes of one scene: its roots and everything below them.
std::vector<bool> scene_members(const json& doc, int scene, const NodeGraph& g) {
    std::vector<bool> in(g.parent.size(), false);
    const json& roots = doc["scenes"][scene].value("nodes", json::array());
    if (roots.is_array())
        for (const json& r : roots)
            if (r.is_number_integer() && r.get<int64_t>() >= 0 && r.get<int64_t>() < static_cast<int64_t>(in.size()))
                in[r.get<int64_t>()] = true;
    for (int i : g.order)  // parents come first
        if (g.parent[i] >= 0 && in[g.parent[i]]) in[i] = true;
    return in;
}

}  // namespace

std::optional<InspectResult> inspect_nodes(const Document& doc, const InspectOptions& opt, std::string& error) {
    const json& j = doc.json;
    const size_t n = node_count(j);
    if (opt.scene) {
        size_t scenes = j.contains("scenes") && j["scenes"].is_array() ? j["scenes"].size() : 0;
        if (*opt.scene < 0 || static_cast<size_t>(*opt.scene) >= scenes) {
            error = "--scene " + std::to_string(*opt.scene) + ": the file has " + std::to_string(scenes) + " scene" +
                    (scenes == 1 ? "" : "s");
            return std::nullopt;
        }
    }
    InspectResult result;
    NodeGraph graph = build_node_graph(j);
    for (std::string& p : graph.problems) result.errors.push_back("node-graph: " + p);

    std::vector<std::optional<NodeTransform>> local(n);
    for (size_t i = 0; i < n; ++i) {
        const json& node = j["nodes"][i];
        std::string why;
        if (node.is_object()) local[i] = read_node_transform(node, why);
        if (!local[i] && node.is_object()) result.errors.push_back("nodes[" + std::to_string(i) + "]." + why);
    }

    std::vector<std::optional<mat4>> matrices(n);
    for (size_t i = 0; i < n; ++i)
        if (local[i]) matrices[i] = local[i]->matrix;
    const std::vector<std::optional<mat4>> world = opt.world ? world_matrices(graph, matrices)
                                                             : std::vector<std::optional<mat4>>(n);

    result.nodes.reserve(n);
    std::vector<bool> members = opt.scene ? scene_members(j, *opt.scene, graph) : std::vector<bool>(n, true);
    for (size_t i = 0; i < n; ++i) {
        if (!members[i] || !local[i]) continue;
        const json& node = j["nodes"][i];
        const NodeTransform& t = *local[i];
        NodeEntry e;
        e.index = static_cast<int>(i);
        auto name = node.find("name");
        if (name != node.end() && name->is_string()) e.name = name->get<std::string>();
        e.parent = graph.parent[i];
        e.source = t.source;
        e.matrix_and_trs = t.has_matrix && t.has_trs;
        e.local = t.source == TransformSource::trs ? report_authored_trs(t, opt.convention)
                                                   : report_transform(t.matrix, opt.convention);
        if (world[i]) e.world = report_transform(*world[i], opt.convention);

        ++result.summary.nodes;
        if (t.has_matrix) ++result.summary.with_matrix;
        if (has_shear(e.local.decomposition.shear, opt.convention.tolerances.shear)) ++result.summary.with_shear;
        if (e.local.decomposition.reflection) ++result.summary.mirrored;
        result.nodes.push_back(std::move(e));
    }
    return result;
}

}  // namespace shrt
