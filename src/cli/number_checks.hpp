// Checks of numeric options whose refusal says in one plain line what was wanted
// ("--jobs: must be a positive integer, got 0"): CLI11's own PositiveNumber,
// NonNegativeNumber and Range print the limits of a double in full, 300 digits of them.
#pragma once

#include <CLI/CLI.hpp>

namespace shrt {

// A whole number from `lo` to `hi`, in decimal digits. The refusal says "must be an integer
// from LO to HI"; or, given `wanted` (for a limit that is only the type's, "a positive
// integer"), "must be WANTED", and "must be at most HI" for a number above it.
CLI::Validator integer_check(long long lo, long long hi, std::string wanted = {});

// A finite number of 0 or more (a tolerance).
extern const CLI::Validator non_negative_number;

}  // namespace shrt
