// Freeing what a command is done with, off the critical path. A parsed 100,000-node
// document is millions of small blocks: freeing it one by one took a third of a rewrite
// of such a file (perf: json destroy, malloc_consolidate, unlink_chunk). Handed to
// free_later, it is freed on a background thread while the next file is read, and what
// is still waiting when the process ends is left to the operating system, which takes
// the whole address space back at once.
#pragma once

#include <memory>
#include <type_traits>
#include <utility>

namespace shrt {

// At most two objects wait; a third is freed at once by the caller, so memory stays
// bounded however many files a call has.
void free_later(std::shared_ptr<void> object);

template <class T>
void free_later_value(T&& value) {
    free_later(std::make_shared<std::decay_t<T>>(std::forward<T>(value)));
}

// Frees everything handed over and returns when it is done.
void free_all_now();

}  // namespace shrt
