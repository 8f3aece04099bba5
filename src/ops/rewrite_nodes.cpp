#include "ops/rewrite_nodes.hpp"

#include <algorithm>

#include <cmath>
#include <set>

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "math/compose.hpp"
#include "math/decompose.hpp"
#include "math/quaternion.hpp"
#include "ops/node_rewrite.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

void record_extras(json& node, const TransformReport& r, const Convention& c, std::vector<std::string>& warnings,
                   const std::string& label) {
    auto extras = node.find("extras");
    if (std::optional<json> e = extras_with_decomposition(extras == node.end() ? nullptr : &*extras, r, c, warnings, label))
        node["extras"] = std::move(*e);
}

}  // namespace

std::vector<bool> rewrite_selection(const RewriteOptions& options, const NodeGraph& graph,
                                    const std::vector<bool>& matched, RewriteResult& result) {
    if (!options.nodes) return {};
    if (std::find(matched.begin(), matched.end(), true) == matched.end()) {
        result.errors.push_back(no_match_message(*options.nodes));
        result.ok = false;
        result.nothing_selected = true;
        return {};
    }
    return selected_subtrees(graph, matched);
}

RewriteResult rewrite_nodes(json& doc, const RewriteOptions& opt) {
    RewriteResult result;
    const size_t n = node_count(doc);
    if (n == 0) {
        rewrite_selection(opt, NodeGraph{}, {}, result);  // --nodes names no node of none
        return result;
    }
    const NodeGraph graph = build_node_graph(doc);
    if (!graph_is_sound(graph, result)) return result;
    const std::set<int> animated = animated_nodes(doc);
    const std::set<int> joints = joint_nodes(doc);
    const Convention& c = opt.convention;
    json& nodes = doc["nodes"];
    std::vector<bool> matched;
    if (opt.nodes)
        for (size_t i = 0; i < n; ++i) {
            const json& name = nodes[i].is_object() ? nodes[i].value("name", json()) : json();
            matched.push_back(opt.nodes->matches(i, name.is_string() ? std::optional<std::string>(name.get<std::string>())
                                                                      : std::nullopt));
        }
    const std::vector<bool> selected = rewrite_selection(opt, graph, matched, result);
    if (result.nothing_selected) return result;

    for (size_t i = 0; i < n; ++i) {
        if (!selected.empty() && !selected[i]) continue;
        json& node = nodes[i];
        const int index = static_cast<int>(i);
        const std::string label = node_label(index, node);
        std::optional<NodeTransform> t = rewritable_transform(node, i, result);
        if (!t) continue;
        // Only matrices, TRS turned into matrices, and --extras need the decomposition.
        const bool changes = opt.to == RewriteTarget::trs ? t->has_matrix : t->has_trs;
        if (!changes && !opt.extras) continue;
        // The full report (Euler angles and all) only for --extras.
        std::optional<TransformReport> report;
        auto full_report = [&]() -> const TransformReport& {
            if (!report) report = report_transform(t->matrix, c);
            return *report;
        };

        if (opt.to == RewriteTarget::matrix) {
            MatrixFromTrs m = matrix_from_trs(*t, animated.count(index) > 0, label, c, result);
            if (m.outcome == MatrixOutcome::drop_trs)
                node = with_transform(node, json{{"matrix", node["matrix"]}});
            else if (m.outcome == MatrixOutcome::replace)
                node = with_transform(node, json{{"matrix", std::move(m.matrix)}});
        } else if (t->has_matrix) {
            TrsFromMatrix trs = trs_from_matrix(*t, label, opt, result);
            if (trs.outcome == TrsOutcome::invalid) continue;
            if (trs.outcome == TrsOutcome::replace) {
                node = with_transform(node, trs.members);
            } else if (trs.outcome == TrsOutcome::split && (joints.count(index) || animated.count(index))) {
                result.warnings.push_back(label + ": " + shear_text(trs.decomposition.shear) + " kept as matrix: " +
                                          (joints.count(index) ? "a skin joint" : "animated") +
                                          " cannot be split without moving it");
            } else if (trs.outcome == TrsOutcome::split) {
                split_sheared_node(nodes, i, t->matrix);  // invalidates `node`
                if (opt.extras) record_extras(nodes[i], full_report(), c, result.warnings, label);
                ++result.changed;
                ++result.added;
                continue;
            }
        }
        if (opt.extras) record_extras(node, full_report(), c, result.warnings, label);
    }
    return result;
}

}  // namespace shrt
