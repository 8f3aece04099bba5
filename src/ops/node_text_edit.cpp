#include "ops/node_text_edit.hpp"

#include <algorithm>

#include "ops/node_rewrite.hpp"
#include "text/json_parse.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

bool is_transform_key(std::string_view key) {
    return key == "matrix" || key == "translation" || key == "rotation" || key == "scale";
}

bool contains(const std::vector<std::string>& keys, std::string_view key) {
    return std::find(keys.begin(), keys.end(), key) != keys.end();
}

const std::string* replaced_value(const NodeEdit& edit, std::string_view key) {
    for (const auto& [name, value] : edit.values)
        if (name == key) return &value;
    return nullptr;
}

// Not find_first_of: libstdc++'s calls memchr on the set for every character, which was
// the better part of a 100,000-node bake's node edits.
bool has_white_space(std::string_view text) {
    return std::any_of(text.begin(), text.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; });
}

}  // namespace

std::string_view slice(std::string_view text, size_t begin, size_t end) { return text.substr(begin, end - begin); }

std::optional<json> parsed_value(std::string_view value) {
    if (std::optional<json> quick = parse_json_quickly(value)) return quick;
    json slow = json::parse(value, nullptr, false);
    if (slow.is_discarded()) return std::nullopt;
    return slow;
}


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

// The node's text with `edit` made: the new transform members where the first old one was
// (at the end if it had none, as with_transform places them in a tree), "extras" in its
// place (at the end if new), every other member as written. Members are joined by the
// node's first separator (",\n      " in an indented file, "," in a one-line one), or for a
// node of one member by a comma and the white space before it. New values follow the
// node's layout: arrays spaced ([1, 2, 3]) where the member replaced was, objects across
// lines where the node is; a node that was {} takes dump_json's with `indent`.
void append_node(std::string& out, std::string_view text, const NodeText& at, const NodeEdit& edit, int indent) {
    const TextSpan node = at.node;
    const MemberSpan* first = at.members.data();
    const MemberSpan* last = first + at.members.size();
    // Views of the text, or of `made` for what the text does not hold: copied, the layout
    // cost a few allocations a node, 100,000 times in a bake of as many nodes.
    std::string_view separator, prefix, suffix, base, colon;
    std::string made[4];
    int array_indent = indent, object_indent = indent;
    if (first == last) {  // {}: laid out as dump_json would, one level inside the node's line
        const std::string outer(indent < 0 ? std::string_view() : line_indent(text, node.begin));
        base = made[0] = indent < 0 ? "" : outer + std::string(indent, ' ');
        separator = made[1] = indent < 0 ? "," : ",\n" + made[0];
        prefix = made[2] = indent < 0 ? "{" : "{\n" + made[0];
        suffix = made[3] = indent < 0 ? "}" : "\n" + outer + "}";
        colon = indent < 0 ? ":" : ": ";
    } else {
        if (last - first > 1) {
            separator = slice(text, first[0].member.end, first[1].member.begin);
        } else {
            made[1] = "," + std::string(slice(text, node.begin + 1, first->member.begin));
            separator = made[1];
        }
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

    // The members go straight after the prefix; a node left with none is written {}.
    const size_t start = out.size();
    out += prefix;
    bool any = false;
    auto member = [&](std::string_view key, std::string_view sep, std::string_view value) {
        if (any) out += separator;
        any = true;
        out += '"';
        out += key;
        out += '"';
        out += sep;
        out += value;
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
        } else if (const std::string* value = replaced_value(edit, m->key)) {
            member(m->key, colon_of(*m), *value);
        } else if (edit.extensions && m->key == "extensions") {
            if (!edit.extensions->is_null())
                member("extensions", colon_of(*m), value_text(*edit.extensions, object_indent, base));
        } else {
            if (any) out += separator;
            any = true;
            out += slice(text, m->member.begin, m->member.end);
        }
    }
    if (edit.transform_changed && !placed) transform(colon);
    if (edit.child) member("children", colon, "[" + std::to_string(*edit.child) + "]");
    if (edit.extras && !extras_placed) member("extras", colon, value_text(*edit.extras, object_indent, base));
    if (!any) {
        out.resize(start);
        out += "{}";
        return;
    }
    out += suffix;
}

std::string_view member_value(std::string_view text, const NodeText& node, std::string_view key) {
    for (const MemberSpan& m : node.members)
        if (m.key == key) return slice(text, m.value.begin, m.value.end);
    return {};
}

std::optional<json> split_node_in_text(std::string_view text, const NodeText& node, const std::optional<std::string>& name,
                                       const mat4& m, size_t child_index, NodeEdit& edit, const json* children) {
    ShearSplit parts = split_shear(m);
    json child = json::object();
    if (name) child["name"] = *name + ".shear";
    for (auto it = parts.inner.begin(); it != parts.inner.end(); ++it) child[it.key()] = std::move(it.value());
    json payload = json::object();  // the members move_payload reads, parsed
    for (const char* key : {"mesh", "camera", "skin", "weights", "children", "extensions"}) {
        if (children && key == std::string_view("children")) {
            if (!children->empty()) payload[key] = *children;
        } else if (std::string_view value = member_value(text, node, key); !value.empty()) {
            std::optional<json> v = parsed_value(value);
            if (!v) return std::nullopt;
            payload[key] = std::move(*v);
        }
    }
    move_payload(payload, child);
    for (const char* key : {"mesh", "camera", "skin", "weights", "children"})
        if (child.contains(key)) edit.moved.emplace_back(key);
    // As move_payload leaves it: what did not move, or no member (also for one that was {}).
    const bool had_extensions = !member_value(text, node, "extensions").empty();
    if (child.contains("extensions") || (had_extensions && !payload.contains("extensions")))
        edit.extensions = payload.contains("extensions") ? payload["extensions"] : json(nullptr);
    edit.transform_changed = true;
    for (auto it = parts.outer.begin(); it != parts.outer.end(); ++it)
        edit.transform.push_back({it.key(), std::move(it.value()), {}});
    edit.child = child_index;
    return child;
}

std::string appended_nodes(std::string_view text, const NodeSpans& spans, const std::vector<json>& nodes) {
    const size_t n = spans.nodes.size();
    const TextSpan last = spans.nodes[n - 1];
    std::string separator = ",";
    if (n >= 2) {
        separator = slice(text, spans.nodes[n - 2].end, last.begin);
    } else {
        separator += slice(text, spans.top_level_member("nodes")->value.begin + 1, last.begin);
    }
    // Laid out across lines where the nodes are one a line (the last may be a one-line {}).
    const int indent = separator.find('\n') != std::string::npos ? 2 : -1;
    const std::string_view base = indent < 0 ? std::string_view() : line_indent(text, last.begin);
    std::string out;
    for (const json& node : nodes) {
        out += separator;
        out += value_text(node, indent, base);
    }
    return out;
}

}  // namespace shrt
