// -j, --jobs: files processed on several threads, their results handed on in input order,
// shared by every command that takes several files.
#pragma once

#include <cstddef>
#include <functional>

#include <CLI/CLI.hpp>

namespace shrt {

// -j, --jobs N (N >= 1; unset leaves `jobs` 0, which means one per core).
void add_jobs_option(CLI::App& app, unsigned& jobs, const std::string& what);

// work(i) for every i in [0, n) on up to `jobs` threads (0: one per core), and done(i) on
// the calling thread in order of i, each as soon as work(i) and every done before it have
// finished, so that results can be written while later files are still being read.
// work(i) must touch only what belongs to file i.
void run_in_order(size_t n, unsigned jobs, const std::function<void(size_t)>& work,
                  const std::function<void(size_t)>& done);

}  // namespace shrt
