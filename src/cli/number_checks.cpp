#include "cli/number_checks.hpp"

#include <charconv>
#include <cmath>

#include "text/number_text.hpp"

namespace shrt {

CLI::Validator integer_check(long long lo, long long hi, std::string wanted) {
    const bool range_named = wanted.empty();
    if (range_named) wanted = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
    return CLI::Validator(
        [lo, hi, wanted, range_named](std::string& value) -> std::string {
            long long v = 0;
            const char* end = value.data() + value.size();
            const auto [at, ec] = std::from_chars(value.data(), end, v);
            const bool integer = !value.empty() && at == end && (ec == std::errc{} || ec == std::errc::result_out_of_range);
            if (!range_named && integer && value[0] != '-' && (ec == std::errc::result_out_of_range || v > hi))
                return "must be at most " + std::to_string(hi) + ", got " + value;
            if (!integer || ec != std::errc{} || v < lo || v > hi) return "must be " + wanted + ", got " + value;
            return {};
        },
        "");
}

const CLI::Validator non_negative_number(
    [](std::string& value) -> std::string {
        std::optional<double> v = parse_double(value);
        return v && *v >= 0.0 && std::isfinite(*v) ? std::string{} : "must be a number 0 or more, got " + value;
    },
    "");

}  // namespace shrt
