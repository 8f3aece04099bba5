#include "text/matrix_text.hpp"

#include <cmath>

#include "text/number_text.hpp"

namespace shrt {
namespace {

// Built with append: GCC 12 warns falsely (-Wrestrict) on "'" + std::string(...) at -O3.
std::string quoted(std::string_view token, std::string_view before, std::string_view after) {
    std::string s(before);
    s += '\'';
    s += token;
    s += '\'';
    s += after;
    return s;
}

// Reads tokens into finite numbers; an error names the first bad token.
bool read_numbers(std::span<const std::string_view> tokens, std::vector<double>& out, std::string& error) {
    for (std::string_view token : tokens) {
        std::optional<double> v = parse_double(token);
        if (!v) {
            error = token.empty() ? "empty number in list" : quoted(token, "", " is not a number");
            return false;
        }
        if (!std::isfinite(*v)) {
            error = quoted(token, "non-finite number ", "");
            return false;
        }
        out.push_back(*v);
    }
    return true;
}

}  // namespace

std::optional<Layout> parse_layout(std::string_view name) {
    if (name == "column-major") return Layout::column_major;
    if (name == "row-major") return Layout::row_major;
    return std::nullopt;
}

MatrixParse matrix_from_numbers(std::span<const double> v, Layout layout) {
    size_t n = v.size();
    int rows = n == 16 ? 4 : 3;
    int cols = n == 9 ? 3 : 4;
    if (n != 9 && n != 12 && n != 16)
        return {std::nullopt, "expected 16, 12 or 9 numbers, got " + std::to_string(n)};
    mat4 m(1.0);
    for (int c = 0; c < cols; ++c)
        for (int r = 0; r < rows; ++r)
            m[c][r] = layout == Layout::column_major ? v[c * rows + r] : v[r * cols + c];
    return {m, {}};
}

MatrixParse parse_matrix(std::string_view text, Layout layout) {
    std::vector<std::string_view> tokens = split_number_list(text);
    std::vector<double> numbers;
    std::string error;
    if (!read_numbers(tokens, numbers, error)) return {std::nullopt, error};
    return matrix_from_numbers(numbers, layout);
}

MatrixParse parse_matrix(std::span<const std::string> args, Layout layout) {
    std::vector<std::string_view> tokens;
    for (const std::string& arg : args)
        for (std::string_view t : split_number_list(arg)) tokens.push_back(t);
    std::vector<double> numbers;
    std::string error;
    if (!read_numbers(tokens, numbers, error)) return {std::nullopt, error};
    return matrix_from_numbers(numbers, layout);
}

std::string format_matrix(const mat4& m, Layout layout) {
    std::string out;
    for (int i = 0; i < 16; ++i) {
        int major = i / 4, minor = i % 4;
        double v = layout == Layout::column_major ? m[major][minor] : m[minor][major];
        if (i) out += ' ';
        out += format_shortest(v);
    }
    return out;
}

}  // namespace shrt
