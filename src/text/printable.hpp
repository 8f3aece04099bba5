// Text from an asset (node names, OBJ group names) made safe to show on a terminal. A name
// may hold control characters: printed raw, an escape sequence in it would move the
// cursor, recolour or retitle the terminal showing a table or a message (as ls -b and
// ripgrep guard against). Machine formats (JSON, CSV) keep names as they are.
#pragma once

#include <string>
#include <string_view>

namespace shrt {

// `text` with C0 controls, DEL and C1 controls (U+0080..U+009F) written as \u001b-style
// escapes, and bytes that are not UTF-8 as \xff; everything else, backslashes and quotes
// included, as it is.
std::string printable(std::string_view text);

}  // namespace shrt
