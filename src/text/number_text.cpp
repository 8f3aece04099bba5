#include "text/number_text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace shrt {

namespace {
// from_chars reports overflow and underflow alike, as result_out_of_range.
bool underflows(std::string_view unsigned_token) {
    size_t e = unsigned_token.find_first_of("eE");
    if (e != std::string_view::npos) return e + 1 < unsigned_token.size() && unsigned_token[e + 1] == '-';
    std::string_view integer_part = unsigned_token.substr(0, unsigned_token.find('.'));
    return integer_part.find_first_not_of('0') == std::string_view::npos;
}
}  // namespace

std::optional<double> parse_double(std::string_view token) {
    if (!token.empty() && token.front() == '+') {
        token.remove_prefix(1);
        if (!token.empty() && token.front() == '-') return std::nullopt;  // "+-1"
    }
    if (token.empty()) return std::nullopt;
    double value = 0.0;
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (end != token.data() + token.size()) return std::nullopt;
    if (ec == std::errc::result_out_of_range) {
        bool negative = token.front() == '-';
        double magnitude = underflows(negative ? token.substr(1) : token) ? 0.0 : HUGE_VAL;
        return negative ? -magnitude : magnitude;
    }
    if (ec != std::errc()) return std::nullopt;
    return value;
}

namespace {
void append_text(std::string& out, double value, std::optional<int> digits) {
    if (value == 0.0) {  // also -0
        out += '0';
        return;
    }
    if (std::isnan(value)) {  // the sign of a NaN means nothing; to_chars would write "-nan"
        out += "nan";
        return;
    }
    char buf[64];
    auto res = digits ? std::to_chars(buf, buf + sizeof buf, value, std::chars_format::general, *digits)
                      : std::to_chars(buf, buf + sizeof buf, value);
    out.append(buf, res.ptr);
}
}  // namespace

void append_shortest(std::string& out, double value) { append_text(out, value, std::nullopt); }

void append_significant(std::string& out, double value, int digits) { append_text(out, value, digits); }

namespace {
template <class Integer>
void append_decimal(std::string& out, Integer value) {
    char buf[24];
    out.append(buf, std::to_chars(buf, buf + sizeof buf, value).ptr);
}
}  // namespace

void append_integer(std::string& out, int64_t value) { append_decimal(out, value); }

void append_unsigned(std::string& out, uint64_t value) { append_decimal(out, value); }

std::string format_shortest(double value) {
    std::string s;
    append_shortest(s, value);
    return s;
}

std::string format_significant(double value, int digits) {
    std::string s;
    append_significant(s, value, digits);
    return s;
}

std::string join_significant(std::initializer_list<double> values, int digits) {
    std::string s;
    for (double v : values) {
        if (!s.empty()) s += ' ';
        append_significant(s, v, digits);
    }
    return s;
}

std::vector<std::string_view> split_number_list(std::string_view text) {
    // Commas separate fields; whitespace separates tokens within a field. A field with no
    // token (",," or a trailing comma) yields an empty token for the caller to reject.
    auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
    std::vector<std::string_view> tokens;
    bool has_comma = text.find(',') != std::string_view::npos;
    size_t start = 0;
    for (;;) {
        size_t end = std::min(text.find(',', start), text.size());
        std::string_view field = text.substr(start, end - start);
        size_t before = tokens.size();
        for (size_t i = 0; i < field.size();) {
            while (i < field.size() && is_space(field[i])) ++i;
            size_t j = i;
            while (j < field.size() && !is_space(field[j])) ++j;
            if (j > i) tokens.push_back(field.substr(i, j - i));
            i = j;
        }
        if (has_comma && tokens.size() == before) tokens.push_back(field.substr(0, 0));
        if (end == text.size()) break;
        start = end + 1;
    }
    return tokens;
}

}  // namespace shrt
