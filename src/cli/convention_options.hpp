// --order --frame --radians --reflection --shear-tolerance --gimbal-tolerance, shared by
// every command that reports decompositions.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "text/transform_json.hpp"

namespace shrt {

struct ConventionArgs {
    std::vector<std::string> orders{"xyz"};
    std::string frame = "extrinsic";
    bool radians = false;
    std::string reflection = "auto";
    double shear_tolerance = 1e-6;
    double gimbal_tolerance = 1e-7;
};

// Options for the rotation convention of angles read or written.
void add_angle_options(CLI::App& app, ConventionArgs& args);
// --reflection and --shear-tolerance, for commands that decompose without reporting angles.
void add_decomposition_options(CLI::App& app, ConventionArgs& args);
// add_angle_options plus add_decomposition_options and --gimbal-tolerance.
void add_convention_options(CLI::App& app, ConventionArgs& args);

// Valid after CLI11 has checked the values.
Convention resolve_convention(const ConventionArgs& args);

// --precision N: significant digits of text output (1 to 17).
void add_precision_option(CLI::App& app, int& digits);

// CLI11 check: a comma list of numbers whose count is one of `counts`.
CLI::Validator number_list(std::vector<size_t> counts);
std::vector<double> parse_number_list(const std::string& text);

}  // namespace shrt
