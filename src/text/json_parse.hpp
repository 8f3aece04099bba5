// JSON text into an nlohmann::ordered_json, several times faster than
// nlohmann::ordered_json::parse (whose lexer copies every character into a token and
// converts every number with strtod), for the common form of glTF JSON. It declines
// whatever it is not sure to read exactly as nlohmann does — invalid text, duplicate
// keys, numbers out of range — and the caller then uses nlohmann, whose result or message
// stands (tests/unit/json_parse_test.cpp compares the two on damaged texts).
#pragma once

#include <optional>
#include <string_view>

#include <nlohmann/json.hpp>

namespace shrt {

// Arrays and objects nested deeper than this are declined.
constexpr int kQuickParseMaxDepth = 512;

// The value of `text` (any JSON value, surrounded by optional white space), or nullopt.
std::optional<nlohmann::ordered_json> parse_json_quickly(std::string_view text);

}  // namespace shrt
