#include "text/json_text.hpp"

#include <algorithm>
#include <cmath>

#include "text/json_writer.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

bool is_container(const json& v) { return v.is_object() || v.is_array(); }

struct Style {
    int indent;
    JsonZero zero;
};

void write(std::string& out, const json& v, const Style& style, int depth);

void newline(std::string& out, int indent, int depth) {
    out += '\n';
    out.append(static_cast<size_t>(indent * depth), ' ');
}

void write_scalar(std::string& out, const json& v, const Style& style) {
    switch (v.type()) {
        case json::value_t::number_float: {
            double d = v.get<double>();
            if (d == 0.0 && std::signbit(d) && style.zero == JsonZero::keep_sign)
                out += "-0.0";
            else
                if (std::isfinite(d))
                    append_shortest(out, d);
                else
                    out += "null";
            break;
        }
        case json::value_t::number_integer: out += std::to_string(v.get<int64_t>()); break;
        case json::value_t::number_unsigned: out += std::to_string(v.get<uint64_t>()); break;
        case json::value_t::string: append_json_string(out, v.get_ref<const std::string&>()); break;
        default: out += v.dump(); break;  // booleans, null
    }
}

void write_array(std::string& out, const json& v, const Style& style, int depth) {
    const int indent = style.indent;
    bool flat = indent < 0 || std::none_of(v.begin(), v.end(), is_container);
    out += '[';
    bool first = true;
    for (const json& item : v) {
        if (!first) out += flat && indent >= 0 ? ", " : ",";
        if (!flat) newline(out, indent, depth + 1);
        write(out, item, style, depth + 1);
        first = false;
    }
    if (!flat && !v.empty()) newline(out, indent, depth);
    out += ']';
}

const JsonReplacement* replacement(const JsonReplacements* replaced, const std::string& key) {
    if (!replaced) return nullptr;
    for (const JsonReplacement& r : *replaced)
        if (r.key == key) return &r;
    return nullptr;
}

// `cuts`, when given, gets where each member given as text goes instead of that text.
void write_object(std::string& out, const json& v, const Style& style, int depth,
                  const JsonReplacements* replaced = nullptr, std::vector<JsonPieces::Cut>* cuts = nullptr) {
    const int indent = style.indent;
    out += '{';
    bool first = true;
    auto key = [&](const std::string& name) {
        if (!first) out += ',';
        if (indent >= 0) newline(out, indent, depth + 1);
        append_json_string(out, name);
        out += indent >= 0 ? ": " : ":";
        first = false;
    };
    auto member = [&](const std::string& name, const JsonReplacement* instead, const json* value) {
        if (instead && instead->text) {
            key(name);
            if (cuts)
                cuts->push_back({out.size(), *instead->text});
            else
                out += *instead->text;
        } else if (value) {
            key(name);
            write(out, *value, style, depth + 1);
        }
    };
    for (auto it = v.begin(); it != v.end(); ++it) {
        const JsonReplacement* instead = replacement(replaced, it.key());
        member(it.key(), instead, instead ? instead->value : &it.value());
    }
    if (replaced)
        for (const JsonReplacement& r : *replaced)
            if (!v.contains(r.key)) member(r.key, &r, r.value);
    if (indent >= 0 && !first) newline(out, indent, depth);
    out += '}';
}

void write(std::string& out, const json& v, const Style& style, int depth) {
    if (v.is_object())
        write_object(out, v, style, depth);
    else if (v.is_array())
        write_array(out, v, style, depth);
    else
        write_scalar(out, v, style);
}

}  // namespace

std::string dump_json(const json& value, int indent, JsonZero zero) {
    std::string out;
    write(out, value, Style{indent, zero}, 0);
    return out;
}

std::string dump_json(const json& object, const JsonReplacements& replaced, int indent, JsonZero zero) {
    std::string out;
    write_object(out, object, Style{indent, zero}, 0, &replaced);
    return out;
}

JsonPieces dump_json_pieces(const json& object, const JsonReplacements& replaced, int indent, JsonZero zero) {
    JsonPieces out;
    write_object(out.text, object, Style{indent, zero}, 0, &replaced, &out.cuts);
    return out;
}

std::vector<std::string_view> JsonPieces::pieces() const {
    std::vector<std::string_view> out;
    size_t at = 0;
    auto add = [&out](std::string_view piece) {
        if (!piece.empty()) out.push_back(piece);
    };
    for (const Cut& c : cuts) {
        add(std::string_view(text).substr(at, c.at - at));
        add(c.given);
        at = c.at;
    }
    add(std::string_view(text).substr(at));
    return out;
}

size_t JsonPieces::size() const {
    size_t n = text.size();
    for (const Cut& c : cuts) n += c.given.size();
    return n;
}

}  // namespace shrt
