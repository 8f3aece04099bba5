// Matrices written as text: 16 numbers (or 9, or 12) separated by spaces or commas.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <span>
#include <vector>

#include "math/types.hpp"

namespace shrt {

enum class Layout { column_major, row_major };

std::optional<Layout> parse_layout(std::string_view name);

struct MatrixParse {
    std::optional<mat4> matrix;
    std::string error;  // set when matrix is empty
};

// 16 numbers: a 4×4; 12: a 3×4 without bottom row (column-major: four columns of three,
// the last one the translation; row-major: three rows of four); 9: a 3×3, no translation.
MatrixParse matrix_from_numbers(std::span<const double> numbers, Layout layout);

// Parses every token of `text` (split_number_list) as a finite number, then as a matrix.
MatrixParse parse_matrix(std::string_view text, Layout layout);

// Same, for tokens already split (command-line arguments, each possibly a comma list).
MatrixParse parse_matrix(std::span<const std::string> args, Layout layout);

// The 16 elements in the given layout, shortest round-trip form, separated by spaces.
std::string format_matrix(const mat4& m, Layout layout);

}  // namespace shrt
