// Work on several threads, its results handed on in input order: the files of a command
// that takes several, the parts of one large report, the accessors of one bake.
#pragma once

#include <cstddef>
#include <functional>

namespace shrt {

// The threads `jobs` means: itself, or one per core for 0.
unsigned job_count(unsigned jobs);

// work(i) for every i in [0, n) on up to `jobs` threads (0: one per core), and done(i) on
// the calling thread in order of i, each as soon as work(i) and every done before it have
// finished, so that results can be written while later ones are still being made.
// work(i) must touch only what belongs to i. No work starts more than `ahead` places past
// the first i not yet done (0: no limit), which bounds the results held at once.
// If work(i) throws, done() is called for every i before it, no work past i is begun, the
// threads are joined and the exception is thrown again here; the same when done(i) throws.
void run_in_order(size_t n, unsigned jobs, const std::function<void(size_t)>& work,
                  const std::function<void(size_t)>& done, size_t ahead = 0);

}  // namespace shrt
