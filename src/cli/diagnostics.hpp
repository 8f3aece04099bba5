// One line per problem on standard error: "shrt: error: FILE: what went wrong".
#pragma once

#include <string_view>

namespace shrt {

void print_error(std::string_view where, std::string_view message);
void print_warning(std::string_view where, std::string_view message);
// What an operation decided that the user should know, not a problem ("shrt: note: ...").
void print_note(std::string_view where, std::string_view message);

}  // namespace shrt
