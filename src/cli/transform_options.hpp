// --translate --rotate --quaternion --scale --shear --matrix --layout: one transform given
// on the command line, composed as M = T·R·H·S (CONVENTIONS §2). Used by compose and apply.
#pragma once

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/convention_options.hpp"
#include "math/types.hpp"

namespace shrt {

struct TransformArgs {
    std::string translate, rotate, quaternion, scale, shear, matrix;
    std::string layout = "column-major";
};

void add_transform_options(CLI::App& app, TransformArgs& args);

// The composed matrix, or an error message (for a usage error) in `error`.
std::optional<mat4> transform_from_args(const TransformArgs& args, const Convention& convention, std::string& error);

}  // namespace shrt
