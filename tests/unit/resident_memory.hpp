// How much of a mapping is in this process's memory, for tests of what gives pages back.
#pragma once

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

namespace shrt::test {

// Resident kB of the mapping that holds `at`, from /proc/self/smaps; -1 if none does.
inline long resident_kb(const void* at) {
    std::ifstream smaps("/proc/self/smaps");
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
    return -1;
}

}  // namespace shrt::test
