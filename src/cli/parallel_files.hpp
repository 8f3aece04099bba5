// -j, --jobs: how many threads work on a command's files (parallel/run_in_order.hpp runs them).
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "parallel/run_in_order.hpp"

namespace shrt {

// -j, --jobs N (N >= 1; unset leaves `jobs` 0, which means one per core).
void add_jobs_option(CLI::App& app, unsigned& jobs, const std::string& what);

}  // namespace shrt
