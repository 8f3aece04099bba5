#include "text/json_text.hpp"

#include <algorithm>
#include <cmath>

#include "parallel/run_in_order.hpp"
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
        case json::value_t::number_integer: append_integer(out, v.get<int64_t>()); break;
        case json::value_t::number_unsigned: append_unsigned(out, v.get<uint64_t>()); break;
        case json::value_t::string: append_json_string(out, v.get_ref<const std::string&>()); break;
        case json::value_t::boolean: out += v.get<bool>() ? "true" : "false"; break;
        case json::value_t::null: out += "null"; break;
        default: out += v.dump(); break;  // binary, discarded: never in a parsed document
    }
}

// Arrays of plain values stay on one line.
bool is_flat(const json& array, const Style& style) {
    return style.indent < 0 || std::none_of(array.begin(), array.end(), is_container);
}

// Elements [from, to) of `array` as write_array writes them, each but the array's first
// after its separator.
void write_elements(std::string& out, const json& array, size_t from, size_t to, bool flat, const Style& style,
                    int depth) {
    const json::array_t& items = array.get_ref<const json::array_t&>();
    for (size_t i = from; i < to; ++i) {
        if (i > 0) out += flat && style.indent >= 0 ? ", " : ",";
        if (!flat) newline(out, style.indent, depth + 1);
        write(out, items[i], style, depth + 1);
    }
}

void write_array_end(std::string& out, const json& array, bool flat, const Style& style, int depth) {
    if (!flat && !array.empty()) newline(out, style.indent, depth);
    out += ']';
}

void write_array(std::string& out, const json& v, const Style& style, int depth) {
    const bool flat = is_flat(v, style);
    out += '[';
    write_elements(out, v, 0, v.size(), flat, style, depth);
    write_array_end(out, v, flat, style, depth);
}

// Elements [from, to) of a member's array, written apart from the rest (dump_json_pieces).
struct Part {
    const json* array;
    size_t from, to;
    bool flat;
    int depth;  // the array's
};
// An array of this many elements or more is written in parts of this many: a part of a
// bake's accessors is some 300 KB of text, enough to be worth a thread's turn.
constexpr size_t kPartElements = 2048;

// A member's value; a long array as parts of it, each where it goes among `cuts`.
void write_member_value(std::string& out, const json& v, const Style& style, int depth,
                        std::vector<JsonPieces::Cut>* cuts, std::vector<Part>* parts) {
    if (!parts || !cuts || !v.is_array() || v.size() < 2 * kPartElements) return write(out, v, style, depth);
    const bool flat = is_flat(v, style);
    out += '[';
    for (size_t from = 0; from < v.size(); from += kPartElements) {
        cuts->push_back({out.size(), {}, parts->size()});
        parts->push_back({&v, from, std::min(v.size(), from + kPartElements), flat, depth});
    }
    write_array_end(out, v, flat, style, depth);
}

const JsonReplacement* replacement(const JsonReplacements* replaced, const std::string& key) {
    if (!replaced) return nullptr;
    for (const JsonReplacement& r : *replaced)
        if (r.key == key) return &r;
    return nullptr;
}

// `cuts`, when given, gets where each member given as text goes instead of that text, and
// `parts`, when given too, the parts of long arrays.
void write_object(std::string& out, const json& v, const Style& style, int depth,
                  const JsonReplacements* replaced = nullptr, std::vector<JsonPieces::Cut>* cuts = nullptr,
                  std::vector<Part>* parts = nullptr) {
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
            write_member_value(out, *value, style, depth + 1, cuts, parts);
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

JsonPieces dump_json_pieces(const json& object, const JsonReplacements& replaced, int indent, JsonZero zero,
                            unsigned threads) {
    JsonPieces out;
    const Style style{indent, zero};
    std::vector<Part> parts;
    write_object(out.text, object, style, 0, &replaced, &out.cuts, threads > 1 ? &parts : nullptr);
    out.parts.resize(parts.size());
    run_in_order(
        parts.size(), threads,
        [&](size_t k) {  // into a string of the thread's own: neighbours in out.parts share cache lines
            std::string part;
            write_elements(part, *parts[k].array, parts[k].from, parts[k].to, parts[k].flat, style, parts[k].depth);
            out.parts[k] = std::move(part);
        },
        [](size_t) {});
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
        add(c.part == kNoPart ? c.given : std::string_view(parts[c.part]));
        at = c.at;
    }
    add(std::string_view(text).substr(at));
    return out;
}

size_t JsonPieces::size() const {
    size_t n = text.size();
    for (const Cut& c : cuts) n += c.part == kNoPart ? c.given.size() : parts[c.part].size();
    return n;
}

}  // namespace shrt
