#include "ops/rewrite_nodes_in_text.hpp"

#include <algorithm>
#include <set>

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "ops/node_rewrite.hpp"
#include "text/json_parse.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

bool is_transform_key(std::string_view key) {
    return key == "matrix" || key == "translation" || key == "rotation" || key == "scale";
}

std::string_view slice(std::string_view text, size_t begin, size_t end) { return text.substr(begin, end - begin); }

// What one node becomes: new transform members in place of the old ones, and a new value
// for "extras".
struct NewMember {
    std::string key;
    json value;
    std::string_view as_written;  // when not empty, written instead of `value` (a kept matrix)
};
struct NodeEdit {
    bool transform_changed = false;
    std::vector<NewMember> transform;
    std::optional<json> extras;
    // --shear split: members moved to the new child, "extensions" as it is left (null:
    // removed), and the child's index as the node's one child.
    std::vector<std::string> moved;
    std::optional<json> extensions;
    std::optional<size_t> child;
};

bool contains(const std::vector<std::string>& keys, std::string_view key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

bool has_white_space(std::string_view text) { return text.find_first_of(" \t\r\n") != std::string_view::npos; }

// The white space that starts the line `at` is on. Only the 4 KiB before `at` are looked
// at: a one-line document (a GLB's, megabytes long) has no line start to find, and
// searching the whole of it for every node would make a rewrite quadratic.
std::string_view line_indent(std::string_view text, size_t at) {
    constexpr size_t kLookBack = 4096;
    const size_t from = at > kLookBack ? at - kLookBack : 0;
    size_t start = at;
    while (start > from && text[start - 1] != '\n') --start;
    if (start > 0 && text[start - 1] != '\n') return {};  // no line start within reach
    size_t end = start;
    while (end < at && (text[end] == ' ' || text[end] == '\t')) ++end;
    return slice(text, start, end);
}

// A value as dump_json writes it with `indent`, its lines after the first indented by
// `base` (the indent of the line it starts on), as it would be in the whole document.
std::string value_text(const json& value, int indent, std::string_view base) {
    std::string dumped = dump_json(value, indent, JsonZero::keep_sign);
    if (indent < 0 || base.empty()) return dumped;
    std::string out;
    out.reserve(dumped.size() + dumped.size() / 4);
    for (char c : dumped) {
        out += c;
        if (c == '\n') out += base;
    }
    return out;
}

// Node `i`'s text with `edit` made: the new transform members where the first old one was
// (at the end if it had none, as with_transform places them in a tree), "extras" in its
// place (at the end if new), every other member as written. Members are joined by the
// node's first separator (",\n      " in an indented file, "," in a one-line one), or for a
// node of one member by a comma and the white space before it. New values follow the
// node's layout: arrays spaced ([1, 2, 3]) where the member replaced was, objects across
// lines where the node is; a node that was {} takes dump_json's with `indent`.
void append_node(std::string& out, std::string_view text, const NodeSpans& spans, size_t i, const NodeEdit& edit,
                 int indent) {
    const TextSpan node = spans.nodes[i];
    const MemberSpan* first = spans.members.data() + spans.first_member[i];
    const MemberSpan* last = spans.members.data() + spans.first_member[i + 1];
    std::string separator, prefix, suffix, base, colon;
    int array_indent = indent, object_indent = indent;
    if (first == last) {  // {}: laid out as dump_json would, one level inside the node's line
        const std::string outer(indent < 0 ? std::string_view() : line_indent(text, node.begin));
        base = indent < 0 ? "" : outer + std::string(indent, ' ');
        separator = indent < 0 ? "," : ",\n" + base;
        prefix = indent < 0 ? "{" : "{\n" + base;
        suffix = indent < 0 ? "}" : "\n" + outer + "}";
        colon = indent < 0 ? ":" : ": ";
    } else {
        separator = last - first > 1 ? std::string(slice(text, first[0].member.end, first[1].member.begin))
                                     : "," + std::string(slice(text, node.begin + 1, first->member.begin));
        prefix = slice(text, node.begin, first->member.begin);
        suffix = slice(text, (last - 1)->member.end, node.end);
        object_indent = slice(text, node.begin, node.end).find('\n') != std::string_view::npos ? 2 : -1;
        if ((edit.extras || edit.extensions) && object_indent >= 0)
            base = line_indent(text, first->member.begin);  // only used there
        array_indent = -1;
        for (const MemberSpan* m = first; m != last; ++m)
            if (is_transform_key(m->key)) {
                array_indent = has_white_space(slice(text, m->value.begin, m->value.end)) ? 2 : -1;
                break;
            }
    }
    auto colon_of = [&](const MemberSpan& m) { return slice(text, m.member.begin + m.key.size() + 2, m.value.begin); };
    if (first != last) colon = colon_of(*first);

    std::string body;
    bool any = false;
    auto member = [&](std::string_view key, std::string_view sep, std::string_view value) {
        if (any) body += separator;
        any = true;
        body += '"';
        body += key;
        body += '"';
        body += sep;
        body += value;
    };
    auto transform = [&](std::string_view sep) {
        for (const NewMember& t : edit.transform)
            member(t.key, sep, t.as_written.empty() ? dump_json(t.value, array_indent, JsonZero::keep_sign) : t.as_written);
    };
    bool placed = false, extras_placed = false;
    for (const MemberSpan* m = first; m != last; ++m) {
        if (edit.transform_changed && is_transform_key(m->key)) {
            if (!placed) transform(colon_of(*m));
            placed = true;
        } else if (edit.extras && m->key == "extras") {
            member("extras", colon_of(*m), value_text(*edit.extras, object_indent, base));
            extras_placed = true;
        } else if (contains(edit.moved, m->key)) {
            continue;
        } else if (edit.extensions && m->key == "extensions") {
            if (!edit.extensions->is_null())
                member("extensions", colon_of(*m), value_text(*edit.extensions, object_indent, base));
        } else {
            if (any) body += separator;
            any = true;
            body += slice(text, m->member.begin, m->member.end);
        }
    }
    if (edit.transform_changed && !placed) transform(colon);
    if (edit.child) member("children", colon, "[" + std::to_string(*edit.child) + "]");
    if (edit.extras && !extras_placed) member("extras", colon, value_text(*edit.extras, object_indent, base));
    if (!any) {
        out += "{}";
        return;
    }
    out += prefix;
    out += body;
    out += suffix;
}

// The value of node `i`'s member `key`, as written; empty when it has none.
std::string_view member_value(std::string_view text, const NodeSpans& spans, size_t i, std::string_view key) {
    for (uint32_t k = spans.first_member[i]; k < spans.first_member[i + 1]; ++k)
        if (spans.members[k].key == key) return slice(text, spans.members[k].value.begin, spans.members[k].value.end);
    return {};
}

std::optional<json> parsed(std::string_view value) {
    if (std::optional<json> quick = parse_json_quickly(value)) return quick;
    json slow = json::parse(value, nullptr, false);
    if (slow.is_discarded()) return std::nullopt;
    return slow;
}

// --shear split's new nodes after the last node (the text up to it copied from `at` on),
// each after the separator the nodes have (",\n    " in an indented file) and laid out as
// the last node is.
void append_children(std::string& out, size_t& at, std::string_view text, const NodeSpans& spans,
                     const std::vector<json>& children) {
    const size_t n = spans.nodes.size();
    const TextSpan last = spans.nodes[n - 1];
    std::string separator = ",";
    if (n >= 2) {
        separator = slice(text, spans.nodes[n - 2].end, last.begin);
    } else {
        for (const MemberSpan& m : spans.top_level)
            if (m.key == "nodes") separator += slice(text, m.value.begin + 1, last.begin);
    }
    const int indent = slice(text, last.begin, last.end).find('\n') != std::string_view::npos ? 2 : -1;
    const std::string_view base = indent < 0 ? std::string_view() : line_indent(text, last.begin);
    out += slice(text, at, last.end);
    at = last.end;
    for (const json& child : children) {
        out += separator;
        out += value_text(child, indent, base);
    }
}

}  // namespace

std::optional<TextRewrite> rewrite_nodes_in_text(std::string_view text, const NodeTable& table, const NodeSpans& spans,
                                                 const json& members, const RewriteOptions& options, int indent) {
    if (!spans.plain) return std::nullopt;
    TextRewrite out;
    RewriteResult& result = out.result;
    const size_t n = table.nodes.size();
    if (n > 0 && !graph_is_sound(build_node_graph(table), result)) return out;
    const std::set<int> animated = animated_nodes(members);
    const std::set<int> joints = joint_nodes(members);
    const Convention& c = options.convention;
    std::vector<json> children;  // --shear split's new nodes, appended to the nodes in order

    // One pass: the text up to each node rewritten, then the node (all dropped if an error
    // turns up, as nothing is written then).
    out.text.reserve(text.size() + text.size() / 8);
    size_t at = 0;
    for (size_t i = 0; i < n; ++i) {
        const NodeRecord& node = table.nodes[i];
        std::optional<NodeTransform> t = rewritable_transform(node, i, result);
        if (!t) continue;
        const bool changes = options.to == RewriteTarget::trs ? t->has_matrix : t->has_trs;
        if (!changes && !options.extras) continue;
        const std::string label = node_label(static_cast<int>(i), node.name, LabelStyle::array);
        NodeEdit edit;
        if (options.to == RewriteTarget::matrix) {
            MatrixFromTrs m = matrix_from_trs(*t, animated.count(static_cast<int>(i)) > 0, label, c, result);
            if (m.outcome == MatrixOutcome::drop_trs)
                edit.transform.push_back({"matrix", json(), member_value(text, spans, i, "matrix")});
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
                    if (std::string_view value = member_value(text, spans, i, key); !value.empty()) {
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
            if (std::string_view value = member_value(text, spans, i, "extras"); !value.empty()) {
                extras = parsed(value);
                if (!extras) return std::nullopt;  // cannot happen for scanned text: the tree path decides
            }
            edit.extras = extras_with_decomposition(extras ? &*extras : nullptr, report_transform(t->matrix, c), c,
                                                    result.warnings, label);
        }
        if ((!edit.transform_changed && !edit.extras) || !result.ok) continue;
        out.text += slice(text, at, spans.nodes[i].begin);
        append_node(out.text, text, spans, i, edit, indent);
        at = spans.nodes[i].end;
    }
    if (!result.ok) {
        out.text = std::string();
        return out;
    }
    if (!children.empty()) append_children(out.text, at, text, spans, children);
    out.text += text.substr(at);
    return out;
}

}  // namespace shrt
