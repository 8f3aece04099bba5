// -j, --jobs: work on several threads, its results handed on in input order: files for
// every command that takes several, and the parts of one large report.
#pragma once

#include <cstddef>
#include <functional>

#include <CLI/CLI.hpp>

namespace shrt {

// -j, --jobs N (N >= 1; unset leaves `jobs` 0, which means one per core).
void add_jobs_option(CLI::App& app, unsigned& jobs, const std::string& what);

// The threads -j N means: N, or one per core for 0.
unsigned job_count(unsigned jobs);

// work(i) for every i in [0, n) on up to `jobs` threads (0: one per core), and done(i) on
// the calling thread in order of i, each as soon as work(i) and every done before it have
// finished, so that results can be written while later ones are still being made.
// work(i) must touch only what belongs to i. No work starts more than `ahead` places past
// the first i not yet done (0: no limit), which bounds the results held at once.
void run_in_order(size_t n, unsigned jobs, const std::function<void(size_t)>& work,
                  const std::function<void(size_t)>& done, size_t ahead = 0);

}  // namespace shrt
