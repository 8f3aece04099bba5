#include "cli/diagnostics.hpp"

#include <cstdio>
#include <iostream>
#include <string>

namespace shrt {
namespace {
void print(std::string_view level, std::string_view where, std::string_view message) {
    std::string line = "shrt: ";
    line += level;
    line += ": ";
    if (!where.empty()) {
        line += where;
        line += ": ";
    }
    line += message;
    line += '\n';
    std::cout.flush();  // keep reports and diagnostics in order on a terminal
    std::fwrite(line.data(), 1, line.size(), stderr);
}
}  // namespace

void print_error(std::string_view where, std::string_view message) { print("error", where, message); }

void print_warning(std::string_view where, std::string_view message) { print("warning", where, message); }

void print_note(std::string_view where, std::string_view message) { print("note", where, message); }

void print_outcome(std::string_view where, const std::vector<std::string>& notes,
                   const std::vector<std::string>& warnings, const std::vector<std::string>& errors, bool quiet) {
    if (!quiet) {
        for (const std::string& n : notes) print_note(where, n);
        for (const std::string& w : warnings) print_warning(where, w);
    }
    for (const std::string& e : errors) print_error(where, e);
}

}  // namespace shrt
