// Bytes an OBJ reader must refuse rather than misread: UTF-16 (told by its byte-order mark)
// and binary data (a NUL byte; also UTF-16 without a mark). A reader that went on would find
// no statement in them and report an empty file, or copy it untransformed. Every command
// that reads OBJ (inspect, lint, apply) asks here, so that all give one verdict on a file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace shrt {

struct ObjTextRefusal {
    uint64_t line = 0;  // of the bytes checked, from 1; 0 when it is the file as a whole
    std::string message;
};

// The first reason `bytes` are not OBJ text, or nothing. `file_start`: they begin the file,
// where a byte-order mark would be.
std::optional<ObjTextRefusal> refuse_non_obj_text(std::string_view bytes, bool file_start);

// 3 when a file's first bytes are a UTF-8 byte-order mark, else 0: readers skip it, since it
// is not part of the first statement (read as one, a first `v` line would not be a vertex).
size_t utf8_byte_order_mark_length(std::string_view file_start);

}  // namespace shrt
