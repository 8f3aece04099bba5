// Output that appears whole or not at all: written to a temporary file in the target's
// folder, flushed to disk, then renamed over the target (CLI.md, Output).
#pragma once

#include <string>
#include <string_view>

namespace shrt {

// "-" writes to standard output instead, and a target that exists and is not a regular
// file (a device, a FIFO) is written to directly. False, with `error` set, on any failure;
// the temporary file is removed and the target left as it was.
bool write_file_atomically(const std::string& target, std::string_view bytes, std::string& error);

// True when both paths name the same existing file (after links).
bool same_file(const std::string& a, const std::string& b);

}  // namespace shrt
