// --translate --rotate --quaternion --scale --shear --matrix --layout: one transform given
// on the command line, composed as M = T·R·H·S (CONVENTIONS §2). Used by compose and
// apply; apply also takes --preset, a named transform.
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
    std::string preset;  // empty: none
};

void add_transform_options(CLI::App& app, TransformArgs& args);
// --preset z-up-to-y-up|y-up-to-z-up, excluding the options of add_transform_options
// (call after it).
void add_preset_option(CLI::App& app, TransformArgs& args);

// The rotation of a preset, exactly: z-up-to-y-up is −90° about x (z becomes y, y
// becomes −z), y-up-to-z-up +90° about x.
mat3 preset_rotation(const std::string& name);

// The composed matrix, or an error message (for a usage error) in `error`: a zero
// quaternion, --rotate with more than one --order.
std::optional<mat4> transform_from_args(const TransformArgs& args, const Convention& convention, std::string& error);

}  // namespace shrt
