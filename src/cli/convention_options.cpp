#include "cli/convention_options.hpp"

#include <algorithm>
#include <cmath>

#include "cli/number_checks.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

const CLI::Validator sequence_check(
    [](std::string& value) -> std::string {
        return parse_sequence(value) ? std::string{}
                                     : "'" + value + "' is not a sequence (xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz)";
    },
    "SEQ");

}  // namespace

CLI::Validator number_list(std::vector<size_t> counts) {
    std::string counts_text;
    for (size_t i = 0; i < counts.size(); ++i)
        counts_text += (i == 0 ? "" : i + 1 == counts.size() ? " or " : ", ") + std::to_string(counts[i]);
    return CLI::Validator(
        [counts, counts_text](std::string& value) -> std::string {
            std::vector<std::string_view> tokens = split_number_list(value);
            for (std::string_view t : tokens) {
                std::optional<double> v = parse_double(t);
                if (!v) return t.empty() ? "empty number in '" + value + "'" : "'" + std::string(t) + "' is not a number";
                if (!std::isfinite(*v)) return "non-finite number '" + std::string(t) + "'";
            }
            for (size_t c : counts)
                if (tokens.size() == c) return {};
            return "expected " + counts_text + " numbers, got " + std::to_string(tokens.size());
        },
        "LIST");
}

std::vector<double> parse_number_list(const std::string& text) {
    std::vector<double> out;
    for (std::string_view t : split_number_list(text)) out.push_back(parse_double(t).value_or(NAN));
    return out;
}

void add_angle_options(CLI::App& app, ConventionArgs& args) {
    app.add_option("--order", args.orders, "Euler sequence(s), comma-separated: xyz xzy yxz yzx zxy zyx xyx xzx yxy yzy zxz zyz")
        ->delimiter(',')
        ->expected(1)  // one list per --order, so positional numbers after it stay positional
        ->allow_extra_args(false)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
        ->check(sequence_check)
        ->capture_default_str();
    app.add_option("--frame", args.frame, "extrinsic (fixed parent axes) or intrinsic (rotating axes)")
        ->check(CLI::IsMember({"extrinsic", "intrinsic"}))
        ->capture_default_str();
    app.add_flag("--radians", args.radians, "angles in and out in radians (default: degrees)");
}

void add_decomposition_options(CLI::App& app, ConventionArgs& args) {
    app.add_option("--reflection", args.reflection, "scale axis that carries a mirror: auto, x, y, z or all")
        ->check(CLI::IsMember({"auto", "x", "y", "z", "all"}))
        ->capture_default_str();
    app.add_option("--shear-tolerance", args.shear_tolerance, "shear at or below this counts as none")
        ->check(non_negative_number)
        ->type_name("EPS")
        ->capture_default_str();
}

void add_convention_options(CLI::App& app, ConventionArgs& args) {
    add_angle_options(app, args);
    add_decomposition_options(app, args);
    app.add_option("--gimbal-tolerance", args.gimbal_tolerance,
                   "distance to gimbal lock (radians) within which the third angle is 0")
        ->check(non_negative_number)
        ->type_name("EPS")
        ->capture_default_str();
}

void add_precision_option(CLI::App& app, int& digits) {
    app.add_option("--precision", digits, "significant digits of text output")
        ->check(integer_check(1, 17))
        ->type_name("N")
        ->capture_default_str();
}

Convention resolve_convention(const ConventionArgs& args) {
    Convention c;
    c.orders.clear();
    for (const std::string& name : args.orders) {
        Sequence seq = *parse_sequence(name);
        if (std::find(c.orders.begin(), c.orders.end(), seq) == c.orders.end()) c.orders.push_back(seq);
    }
    c.frame = args.frame == "intrinsic" ? Frame::intrinsic : Frame::extrinsic;
    c.unit = args.radians ? AngleUnit::radians : AngleUnit::degrees;
    c.reflection = *parse_reflection_policy(args.reflection);
    c.gimbal_tolerance = args.gimbal_tolerance;
    c.tolerances.shear = args.shear_tolerance;
    return c;
}

}  // namespace shrt
