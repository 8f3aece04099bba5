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
// read or is not OBJ text (io/obj_text_check.hpp: UTF-16, a NUL byte; the lines of chunks
// before the one holding it were handed on).
bool scan_lines(const ByteSource& source, const std::function<void(std::string_view, uint64_t)>& line,
                const std::function<void(uint64_t)>& overlong, std::string& error,
                size_t max_length = kMaxLineLength);

}  // namespace shrt
