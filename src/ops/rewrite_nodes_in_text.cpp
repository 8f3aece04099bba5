#include "ops/rewrite_nodes_in_text.hpp"

#include <algorithm>
#include <set>

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "ops/node_rewrite.hpp"
#include "ops/node_text_edit.hpp"
#include "text/json_parse.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

std::optional<json> parsed(std::string_view value) {
    if (std::optional<json> quick = parse_json_quickly(value)) return quick;
    json slow = json::parse(value, nullptr, false);
    if (slow.is_discarded()) return std::nullopt;
    return slow;
}

// --shear split's new nodes after the last node (the text up to it kept from `at` on),
// each after the separator the nodes have (",\n    " in an indented file) and laid out as
// the last node is.
void append_children(PieceText& out, size_t& at, std::string_view text, const NodeSpans& spans,
                     const std::vector<json>& children) {
    const size_t n = spans.nodes.size();
    const TextSpan last = spans.nodes[n - 1];
    std::string separator = ",";
    if (n >= 2) {
        separator = slice(text, spans.nodes[n - 2].end, last.begin);
    } else {
        separator += slice(text, spans.top_level_member("nodes")->value.begin + 1, last.begin);
    }
    const int indent = slice(text, last.begin, last.end).find('\n') != std::string_view::npos ? 2 : -1;
    const std::string_view base = indent < 0 ? std::string_view() : line_indent(text, last.begin);
    out.view(slice(text, at, last.end));
    at = last.end;
    for (const json& child : children) {
        out.append(separator);
        out.append(value_text(child, indent, base));
    }
}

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
                ShearSplit parts = split_shear(t->matrix);
                json child = json::object();
                if (node.name) child["name"] = *node.name + ".shear";
                for (auto m = parts.inner.begin(); m != parts.inner.end(); ++m) child[m.key()] = m.value();
                json payload = json::object();  // the members move_payload reads, parsed
                for (const char* key : {"mesh", "camera", "skin", "weights", "children", "extensions"}) {
                    if (std::string_view value = member_value(text, where, key); !value.empty()) {
                        std::optional<json> v = parsed(value);
                        if (!v) return std::nullopt;  // cannot happen for scanned text
                        payload[key] = std::move(*v);
                    }
                }
                move_payload(payload, child);
                for (const char* key : {"mesh", "camera", "skin", "weights", "children"})
                    if (child.contains(key)) edit.moved.emplace_back(key);
                if (child.contains("extensions"))
                    edit.extensions = payload.contains("extensions") ? payload["extensions"] : json(nullptr);
                edit.transform_changed = true;
                for (auto m = parts.outer.begin(); m != parts.outer.end(); ++m)
                    edit.transform.push_back({m.key(), m.value(), {}});
                edit.child = n + children.size();
                children.push_back(std::move(child));
                ++result.changed;
                ++result.added;
            }
        }
        if (options.extras) {
            std::optional<json> extras;
            if (std::string_view value = member_value(text, where, "extras"); !value.empty()) {
                extras = parsed(value);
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
    if (!children.empty()) append_children(out.text, at, text, spans, children);
    out.text.view(text.substr(at));
    return out;
}

}  // namespace shrt
