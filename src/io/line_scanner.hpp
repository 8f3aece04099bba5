// A text file line by line, read a MiB at a time, holding no more than one line: big OBJ
// files are read with flat memory.
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>

#include "io/byte_source.hpp"

namespace shrt {

// Lines longer than this are not held in memory.
inline constexpr size_t kMaxLineLength = 16 << 20;

// line(text, number) for each line, without its '\n', numbered from 1; a last line without
// '\n' counts. A line longer than `max_length` is not held: overlong(number) instead.
// A UTF-8 byte-order mark is skipped. False, with `error` set, when the source cannot be
// read, holds a NUL byte (binary data, or UTF-16 without a byte-order mark; lines before it
// were handed on) or starts with a UTF-16 byte-order mark.
bool scan_lines(const ByteSource& source, const std::function<void(std::string_view, uint64_t)>& line,
                const std::function<void(uint64_t)>& overlong, std::string& error,
                size_t max_length = kMaxLineLength);

}  // namespace shrt
