#include "ops/rewrite_nodes_in_text.hpp"

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "ops/trs_from_matrix.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

bool is_transform_key(std::string_view key) {
    return key == "matrix" || key == "translation" || key == "rotation" || key == "scale";
}

std::string_view slice(std::string_view text, size_t begin, size_t end) { return text.substr(begin, end - begin); }

// Node `i`'s text with its transform members replaced by `transform`'s, placed where the
// first of them was (as with_transform places them in a tree). Members are joined by the
// node's first separator (",\n      " in an indented file, "," in a one-line one), or for a
// node of one member by a comma and the white space before that member.
void append_node(std::string& out, std::string_view text, const NodeSpans& spans, size_t i, const json& transform,
                 int indent) {
    const TextSpan node = spans.nodes[i];
    const MemberSpan* first = spans.members.data() + spans.first_member[i];
    const MemberSpan* last = spans.members.data() + spans.first_member[i + 1];
    // A node with a matrix has members. With one, a comma and the white space before it.
    std::string separator = last - first > 1 ? std::string(slice(text, first[0].member.end, first[1].member.begin))
                                             : "," + std::string(slice(text, node.begin + 1, first->member.begin));
    out += slice(text, node.begin, first->member.begin);
    bool placed = false, any = false;
    auto separate = [&] {
        if (any) out += separator;
        any = true;
    };
    for (const MemberSpan* m = first; m != last; ++m) {
        if (!is_transform_key(m->key)) {
            separate();
            out += slice(text, m->member.begin, m->member.end);
            continue;
        }
        if (placed) continue;
        placed = true;
        // `"matrix"` then what stood between the key and its value (": " or ":").
        std::string_view colon = slice(text, m->member.begin + m->key.size() + 2, m->value.begin);
        for (auto t = transform.begin(); t != transform.end(); ++t) {
            separate();
            out += '"';
            out += t.key();
            out += '"';
            out += colon;
            out += dump_json(t.value(), indent, JsonZero::keep_sign);
        }
    }
    out += slice(text, (last - 1)->member.end, node.end);
}

}  // namespace

bool rewrites_in_text(const RewriteOptions& options) {
    return options.to == RewriteTarget::trs && options.shear != ShearPolicy::split && !options.extras;
}

std::optional<TextRewrite> rewrite_nodes_in_text(std::string_view text, const NodeTable& table, const NodeSpans& spans,
                                                 const RewriteOptions& options, int indent) {
    if (!rewrites_in_text(options) || !spans.plain || spans.nodes.size() != table.nodes.size()) return std::nullopt;
    TextRewrite out;
    RewriteResult& result = out.result;
    const size_t n = table.nodes.size();
    if (n > 0) {
        NodeGraph graph = build_node_graph(table);
        for (const std::string& p : graph.problems) result.errors.push_back("node-graph: " + p);
        if (!graph.problems.empty()) {
            result.ok = false;
            return out;
        }
    }
    // One pass: the text up to each node rewritten, then the node (all dropped if an error
    // turns up, as nothing is written then).
    out.text.reserve(text.size() + text.size() / 8);
    size_t at = 0;
    for (size_t i = 0; i < n; ++i) {
        const NodeRecord& node = table.nodes[i];
        std::optional<NodeTransform> t = rewritable_transform(node, i, result);
        if (!t) continue;
        if (!t->has_matrix) continue;
        const std::string label = node_label(static_cast<int>(i), node.name, LabelStyle::array);
        TrsFromMatrix trs = trs_from_matrix(*t, label, options, result);
        if (trs.outcome != TrsOutcome::replace || !result.ok) continue;
        out.text += slice(text, at, spans.nodes[i].begin);
        append_node(out.text, text, spans, i, trs.members, indent);
        at = spans.nodes[i].end;
    }
    if (!result.ok) {
        out.text = std::string();
        return out;
    }
    out.text += text.substr(at);
    return out;
}

}  // namespace shrt
