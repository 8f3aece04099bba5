// Make/Ninja depfiles: "OUTPUT: INPUT...", one rule a line, file names escaped as Make
// reads them (GNU Make manual §4.3; Ninja's depfile parser reads the same).
#pragma once

#include <string>
#include <vector>

namespace shrt {

struct DepRule {
    std::string output;
    std::vector<std::string> inputs;
};

// A space becomes "\ ", '#' "\#", '$' "$$", and backslashes before a space or '#' are
// doubled; a newline cannot be written and makes the file name fail (false).
bool escape_make_path(const std::string& path, std::string& out);

// The depfile text; false (with the offending name in `error`) for an unwritable name.
bool make_depfile(const std::vector<DepRule>& rules, std::string& text, std::string& error);

}  // namespace shrt
