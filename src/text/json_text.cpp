#include "text/json_text.hpp"

#include <algorithm>
#include <cmath>

#include "text/number_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

bool is_container(const json& v) { return v.is_object() || v.is_array(); }

// Most keys and strings need no escaping; those are copied as they are, the rest go
// through nlohmann's escaper. Bytes that are not UTF-8 (in a file name, or quoted from an
// OBJ line in a message) become U+FFFD: the output stays valid JSON.
void write_string(std::string& out, const std::string& s) {
    bool plain = std::none_of(s.begin(), s.end(), [](char c) {
        auto u = static_cast<unsigned char>(c);
        return u < 0x20 || u == '"' || u == '\\' || u >= 0x80;
    });
    if (!plain) {
        out += json(s).dump(-1, ' ', false, json::error_handler_t::replace);
        return;
    }
    out += '"';
    out += s;
    out += '"';
}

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
                out += std::isfinite(d) ? format_shortest(d) : "null";
            break;
        }
        case json::value_t::number_integer: out += std::to_string(v.get<int64_t>()); break;
        case json::value_t::number_unsigned: out += std::to_string(v.get<uint64_t>()); break;
        case json::value_t::string: write_string(out, v.get_ref<const std::string&>()); break;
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

void write_object(std::string& out, const json& v, const Style& style, int depth) {
    const int indent = style.indent;
    out += '{';
    bool first = true;
    for (auto it = v.begin(); it != v.end(); ++it) {
        if (!first) out += ',';
        if (indent >= 0) newline(out, indent, depth + 1);
        write_string(out, it.key());
        out += indent >= 0 ? ": " : ":";
        write(out, it.value(), style, depth + 1);
        first = false;
    }
    if (indent >= 0 && !v.empty()) newline(out, indent, depth);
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

}  // namespace shrt
