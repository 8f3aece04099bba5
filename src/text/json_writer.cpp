#include "text/json_writer.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <mutex>

#include <nlohmann/json.hpp>

#include "text/number_text.hpp"

namespace shrt {

namespace {
// Bytes a JSON string cannot hold as they are (control characters, quote, backslash), and
// those past ASCII, which must be checked to be UTF-8: a table, as every key of a large
// document goes through here.
constexpr std::array<bool, 256> kNotPlain = [] {
    std::array<bool, 256> t{};
    for (int c = 0; c < 256; ++c) t[static_cast<size_t>(c)] = c < 0x20 || c == '"' || c == '\\' || c >= 0x80;
    return t;
}();
}  // namespace

void append_json_string(std::string& out, std::string_view text) {
    bool plain = std::none_of(text.begin(), text.end(),
                              [](char c) { return kNotPlain[static_cast<unsigned char>(c)]; });
    if (!plain) {
        // nlohmann's escaper; bytes that are not UTF-8 (in a file name, or quoted from an
        // OBJ line in a message) become U+FFFD, so the output stays valid JSON. One at a
        // time: its serializer reads std::localeconv(), which is not safe on two threads
        // at once, and documents are written on several (text/json_text.hpp).
        static std::mutex one_at_a_time;
        const std::lock_guard<std::mutex> lock(one_at_a_time);
        out += nlohmann::ordered_json(std::string(text)).dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
        return;
    }
    out += '"';
    out += text;
    out += '"';
}

JsonWriter::JsonWriter(std::string& out, int indent) : out_(out), indent_(indent), breaks_(",\n") { stack_.reserve(8); }

JsonWriter::JsonWriter(std::string& out, int indent, size_t depth, size_t written) : JsonWriter(out, indent) {
    // Only the innermost level is read before this writer closes it, which it never does.
    stack_.assign(depth, Level{true, false, 1});
    if (depth > 0) stack_.back() = Level{false, false, written};
}

// "," when `comma`, then with indentation a line break and the indentation of `depth`,
// in one append from breaks_ (",\n" and spaces, grown to the deepest level yet): a report
// of 100,000 nodes writes 2.5 million of these. Its length stays unknown to the compiler,
// which otherwise inlines the copy of a bounded length as `rep movsq`, slower for these
// few bytes than a call to memcpy.
void JsonWriter::separator(bool comma, size_t depth) {
    if (indent_ < 0) {
        if (comma) out_ += ',';
        return;
    }
    const size_t n = 2 + static_cast<size_t>(indent_) * depth;
    if (breaks_.size() < n) breaks_.resize(n, ' ');
    out_.append(breaks_.data() + (comma ? 0 : 1), comma ? n : n - 1);
}

void JsonWriter::newline(size_t depth) { separator(false, depth); }

// ", " in a flat array (with indentation), else "," and a line break; nothing at the top
// level or after key().
void JsonWriter::before_value() {
    if (stack_.empty() || stack_.back().object) return;
    Level& top = stack_.back();
    const bool comma = top.count++ > 0;
    if (!top.flat && indent_ >= 0)
        separator(comma, stack_.size());
    else if (comma)
        out_.append(", ", top.flat && indent_ >= 0 ? 2 : 1);
}

JsonWriter& JsonWriter::key(std::string_view name) {
    Level& top = stack_.back();
    separator(top.count++ > 0, stack_.size());
    // Appended piece by piece: a key put together on the stack first is read back by the
    // append before its bytes are stored, a stall each time.
    if (std::any_of(name.begin(), name.end(), [](char c) { return kNotPlain[static_cast<unsigned char>(c)]; })) {
        append_json_string(out_, name);
    } else {
        out_ += '"';
        out_ += name;
        out_ += '"';
    }
    out_.append(": ", indent_ >= 0 ? 2 : 1);
    return *this;
}

void JsonWriter::value(double number) {
    before_value();
    if (std::isfinite(number))
        append_shortest(out_, number);
    else
        out_ += "null";
}

void JsonWriter::value(int64_t number) {
    before_value();
    append_integer(out_, number);
}

void JsonWriter::value(std::string_view text) {
    before_value();
    append_json_string(out_, text);
}

void JsonWriter::null() {
    before_value();
    out_ += "null";
}

void JsonWriter::raw(std::string_view json_text) {
    before_value();
    out_ += json_text;
}

void JsonWriter::members(std::string_view json_text, size_t count) {
    if (count == 0) return;
    Level& top = stack_.back();
    separator(top.count > 0, stack_.size());
    top.count += count;
    out_ += json_text;
}

void JsonWriter::begin_object() {
    before_value();
    out_ += '{';
    stack_.push_back({true, false, 0});
}

void JsonWriter::begin_array(bool flat) {
    before_value();
    out_ += '[';
    stack_.push_back({false, flat || indent_ < 0, 0});
}

void JsonWriter::close(char bracket) {
    Level top = stack_.back();
    stack_.pop_back();
    if (!top.flat && top.count > 0 && indent_ >= 0) newline(stack_.size());
    out_ += bracket;
}

void JsonWriter::end_object() { close('}'); }

void JsonWriter::end_array() { close(']'); }

}  // namespace shrt
