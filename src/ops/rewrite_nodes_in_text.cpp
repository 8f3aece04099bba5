#include "ops/rewrite_nodes_in_text.hpp"

#include <algorithm>
#include <set>

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "ops/node_rewrite.hpp"
#include "ops/node_text_edit.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// False when the node's transform members are already of the target's form, or absent:
// without --extras nothing of it would be written. An unreadable node is read again, for
// its error.
bool may_change(NodeOutline::Transform t, RewriteTarget to) {
    using T = NodeOutline::Transform;
    return t == T::none || t == T::unreadable || t == T::matrix_and_trs ||
           t == (to == RewriteTarget::trs ? T::matrix : T::trs);
}

}  // namespace

std::optional<TextRewrite> rewrite_nodes_in_text(std::string_view text, const NodeTable& table,
                                                 const NodeOutline& outline, const NodeSpans& spans,
                                                 const json& members, const RewriteOptions& options, int indent) {
    if (!spans.plain || outline.size() != spans.nodes.size()) return std::nullopt;
    if (options.nodes && outline.matched.size() != outline.size()) return std::nullopt;  // not outlined with it
    TextRewrite out;
    RewriteResult& result = out.result;
    const size_t n = outline.size();
    const NodeGraph graph = n > 0 ? build_node_graph(outline.links, table) : NodeGraph{};
    if (n > 0 && !graph_is_sound(graph, result)) return out;
    const std::vector<bool> selected = rewrite_selection(options, graph, outline.matched, result);
    if (result.nothing_selected) return out;
    const std::set<int> animated = animated_nodes(members);
    const std::set<int> joints = joint_nodes(members);
    const Convention& c = options.convention;
    std::vector<json> children;  // --shear split's new nodes, appended to the nodes in order

    // One pass: the text up to each node rewritten, then the node (all dropped if an error
    // turns up, as nothing is written then).
    size_t at = 0;
    std::string new_text;  // a node's, before it goes into the pieces
    NodeRecord node;
    std::vector<MemberSpan> node_members;
    for (size_t i = 0; i < n; ++i) {
        if (!selected.empty() && !selected[i]) continue;
        if (!options.extras && !may_change(outline.transform[i], options.to)) continue;
        // Read again from its text, as the scan read it (but for its children, which the
        // graph has), with where its members are.
        if (!scan_node(text, spans.nodes[i], node, node_members)) return std::nullopt;
        const NodeText where{spans.nodes[i], node_members};
        std::optional<NodeTransform> t = rewritable_transform(node, i, result);
        if (!t) continue;
        const bool changes = options.to == RewriteTarget::trs ? t->has_matrix : t->has_trs;
        if (!changes && !options.extras) continue;
        const std::string label = node_label(static_cast<int>(i), node.name);
        NodeEdit edit;
        if (options.to == RewriteTarget::matrix) {
            MatrixFromTrs m = matrix_from_trs(*t, animated.count(static_cast<int>(i)) > 0, label, c, result);
            if (m.outcome == MatrixOutcome::drop_trs)
                edit.transform.push_back({"matrix", json(), member_value(text, where, "matrix")});
            else if (m.outcome == MatrixOutcome::replace)
                edit.transform.push_back({"matrix", std::move(m.matrix), {}});
            edit.transform_changed = m.outcome == MatrixOutcome::drop_trs || m.outcome == MatrixOutcome::replace;
        } else if (t->has_matrix) {
            TrsFromMatrix trs = trs_from_matrix(*t, label, options, result);
            if (trs.outcome == TrsOutcome::invalid) continue;
            const bool fixed = joints.count(static_cast<int>(i)) || animated.count(static_cast<int>(i));
            if (trs.outcome == TrsOutcome::replace) {
                edit.transform_changed = true;
                for (auto m = trs.members.begin(); m != trs.members.end(); ++m)
                    edit.transform.push_back({m.key(), m.value(), {}});
            } else if (trs.outcome == TrsOutcome::split && fixed) {
                result.warnings.push_back(label + ": " + shear_text(trs.decomposition.shear) + " kept as matrix: " +
                                          (joints.count(static_cast<int>(i)) ? "a skin joint" : "animated") +
                                          " cannot be split without moving it");
            } else if (trs.outcome == TrsOutcome::split) {
                // As rewrite_nodes splits it: the node keeps T·R(U)·S(Σ), a new child gets R(Vᵀ)
                // and everything the node carried.
                std::optional<json> child = split_node_in_text(text, where, node.name, t->matrix, n + children.size(), edit);
                if (!child) return std::nullopt;  // cannot happen for scanned text
                children.push_back(std::move(*child));
                ++result.changed;
                ++result.added;
            }
        }
        if (options.extras) {
            std::optional<json> extras;
            if (std::string_view value = member_value(text, where, "extras"); !value.empty()) {
                extras = parsed_value(value);
                if (!extras) return std::nullopt;  // cannot happen for scanned text: the tree path decides
            }
            edit.extras = extras_with_decomposition(extras ? &*extras : nullptr, report_transform(t->matrix, c), c,
                                                    result.warnings, label);
        }
        if ((!edit.transform_changed && !edit.extras) || !result.ok) continue;
        out.text.view(slice(text, at, spans.nodes[i].begin));
        new_text.clear();
        append_node(new_text, text, where, edit, indent);
        out.text.append(new_text);
        at = spans.nodes[i].end;
    }
    if (!result.ok) {
        out.text.clear();
        return out;
    }
    if (!children.empty()) {
        const size_t last = spans.nodes.back().end;
        out.text.view(slice(text, at, last));
        out.text.append(appended_nodes(text, spans, children));
        at = last;
    }
    out.text.view(text.substr(at));
    return out;
}

}  // namespace shrt
