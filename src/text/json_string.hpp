// The pieces of a JSON string literal as nlohmann's parser reads them (RFC 8259 §7,
// RFC 3629), shared by the quick parsers (text/json_parse, gltf/scan_node_table) so that
// they accept exactly the strings it accepts.
#pragma once

#include <cstddef>
#include <string>

namespace shrt {

// The length of the UTF-8 sequence at `p` (before `end`), or 0 when it is not one: an
// overlong form, a surrogate, past U+10FFFF, cut short.
size_t utf8_sequence_length(const char* p, const char* end);

// Decodes the escape that follows a backslash (`p` just past it) into UTF-8 on `out` and
// moves `p` past it: \" \\ \/ \b \f \n \r \t and \uXXXX, a surrogate pair as one code
// point. False for anything else, a lone surrogate among them.
bool append_json_escape(const char*& p, const char* end, std::string& out);

}  // namespace shrt
