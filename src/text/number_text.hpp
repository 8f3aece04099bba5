// Locale-independent reading and writing of numbers (std::from_chars / std::to_chars).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace shrt {

// Parses a whole token as a double: decimal or scientific, optional leading '+'.
// "inf" and "nan" parse (as non-finite values); anything else not fully consumed fails.
std::optional<double> parse_double(std::string_view token);

// Shortest text that reads back as the same double; -0 is written as 0, any NaN as nan.
std::string format_shortest(double value);

// At most `digits` significant digits (like %g); -0 is written as 0, any NaN as nan.
std::string format_significant(double value, int digits);

// The same, appended to `out` without a string of their own: reports write millions.
void append_shortest(std::string& out, double value);
void append_significant(std::string& out, double value, int digits);
void append_integer(std::string& out, int64_t value);
void append_unsigned(std::string& out, uint64_t value);

// Values to `digits` significant digits, separated by single spaces: "1 0.5 -2".
std::string join_significant(std::initializer_list<double> values, int digits);

// Tokens separated by spaces, tabs or commas (empty tokens between commas are kept, so
// "1,,2" is an error for the caller rather than silently two numbers).
std::vector<std::string_view> split_number_list(std::string_view text);

}  // namespace shrt
