// -o OUT or --in-place, for the commands that write files (rewrite, apply): the usage
// rules they share, and the glTF writer's choice of format.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <CLI/CLI.hpp>

#include "gltf/document.hpp"

namespace shrt {

struct OutputArgs {
    std::string output;  // "-" is standard output
    bool in_place = false;
};

void add_output_options(CLI::App& app, OutputArgs& args);

// Runs `one(input, output)` for every input, writing to -o or, with --in-place, over the
// input itself, and returns the highest status. Usage errors are printed and give 2:
// neither or both of -o and --in-place, -o with several inputs or naming the input
// itself (nothing is run then), --in-place on standard input (the other inputs still run).
int for_each_output(const std::vector<std::string>& files, const OutputArgs& args, std::string_view command,
                    const std::function<int(const std::string& input, const std::string& output)>& one);

// Saves a glTF document as --output-format says ("gltf", "glb"), else as the output's
// extension says, else in the input's format; prints what failed. Returns the status:
// 0, 3 (a resource of the input cannot be read) or 4 (an output cannot be written).
int save_as_requested(const Document& doc, const std::string& input, const std::string& output,
                      const std::string& output_format);

}  // namespace shrt
