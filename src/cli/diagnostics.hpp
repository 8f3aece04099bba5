// One line per problem on standard error: "shrt: error: FILE: what went wrong".
#pragma once

#include <string_view>

namespace shrt {

void print_error(std::string_view where, std::string_view message);
void print_warning(std::string_view where, std::string_view message);

}  // namespace shrt
