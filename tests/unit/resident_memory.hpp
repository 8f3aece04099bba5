// How much of a mapping is in this process's memory, for tests of what gives pages back.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

// Pages are given back (madvise) and counted (/proc/self/smaps) on Linux only: a test of
// that starts with this.
#if defined(__linux__) && !defined(SHRT_PORTABLE_IO)
#define SHRT_SKIP_WITHOUT_RESIDENT_MEMORY() (void)0
#else
#define SHRT_SKIP_WITHOUT_RESIDENT_MEMORY() GTEST_SKIP() << "pages are given back and counted on Linux only"
#endif

namespace shrt::test {

// Resident kB of the mapping that holds `at`, from /proc/self/smaps. When none does (or
// smaps cannot be read, or says nothing of it), the test fails here and -1 is returned:
// left to the callers, -1 would pass every "less than" they check.
inline long resident_kb(const void* at) {
    std::ifstream smaps("/proc/self/smaps");
    if (!smaps) {
        ADD_FAILURE() << "cannot read /proc/self/smaps";
        return -1;
    }
    const auto address = reinterpret_cast<uintptr_t>(at);
    bool inside = false;
    for (std::string line; std::getline(smaps, line);) {
        unsigned long from = 0, to = 0;
        // A mapping's first line: "from-to perms offset dev inode path"; then "Key: value" lines.
        if (std::sscanf(line.c_str(), "%lx-%lx ", &from, &to) == 2 && line.find(':') > line.find(' '))
            inside = from <= address && address < to;
        else if (inside && line.rfind("Rss:", 0) == 0)
            return std::stol(line.substr(4));
    }
    ADD_FAILURE() << "no mapping in /proc/self/smaps holds " << at << ", or it has no Rss line";
    return -1;
}

}  // namespace shrt::test
