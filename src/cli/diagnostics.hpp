// One line per problem on standard error: "shrt: error: FILE: what went wrong".
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shrt {

void print_error(std::string_view where, std::string_view message);
void print_warning(std::string_view where, std::string_view message);
// What an operation decided that the user should know, not a problem ("shrt: note: ...").
void print_note(std::string_view where, std::string_view message);

// What an operation said about one input: its notes and warnings (none with `quiet`),
// then its errors.
void print_outcome(std::string_view where, const std::vector<std::string>& notes,
                   const std::vector<std::string>& warnings, const std::vector<std::string>& errors, bool quiet);

}  // namespace shrt
