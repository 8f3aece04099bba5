// -o/--output, --in-place and --output-format, for the commands that write a glTF file
// (rewrite, bake): the checks of the pair, and writing one result.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "gltf/document.hpp"

namespace shrt {

struct OutputArgs {
    std::string output;         // "-" is standard output
    bool in_place = false;
    std::string output_format;  // empty: by -o's extension, else the input's format
};

void add_output_options(CLI::App& app, OutputArgs& args);

// Exactly one of -o and --in-place, -o with one input only, not naming the input itself.
// Prints the problem and returns exit_usage, else exit_ok.
int check_output_args(const OutputArgs& args, const std::vector<std::string>& files, const std::string& command);

// Where the result for `input` goes: -o's target, or the input itself with --in-place.
const std::string& output_for(const OutputArgs& args, const std::string& input);

// Saves `doc` for `input` (format by --output-format, else -o's extension, else the
// input's); prints any error and returns the exit status.
int write_output(const Document& doc, const std::string& input, const OutputArgs& args);

}  // namespace shrt
