// One line of a Wavefront OBJ file as its words: the keyword ("v", "f", "o", ...) and its
// arguments, the comment and a trailing '\r' left out.
#pragma once

#include <string_view>
#include <vector>

namespace shrt {

// Fills `words` (cleared first, so that one vector serves every line); empty for a blank
// or comment line.
void obj_statement(std::string_view line, std::vector<std::string_view>& words);

}  // namespace shrt
