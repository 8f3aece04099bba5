#include "io/obj_text_check.hpp"

#include <algorithm>

#include "io/asset_kind.hpp"

namespace shrt {

std::optional<ObjTextRefusal> refuse_non_obj_text(std::string_view bytes, bool file_start) {
    if (file_start) {
        if (std::string_view bom = utf16_byte_order_mark(bytes); !bom.empty())
            return ObjTextRefusal{0, "UTF-16 text (byte-order mark " + std::string(bom) + "); OBJ must be ASCII or UTF-8"};
    }
    const size_t nul = bytes.find('\0');
    if (nul == std::string_view::npos) return std::nullopt;
    const auto before = bytes.substr(0, nul);
    const uint64_t line = 1 + static_cast<uint64_t>(std::count(before.begin(), before.end(), '\n'));
    return ObjTextRefusal{line, "NUL byte: binary data, not OBJ text"};
}

size_t utf8_byte_order_mark_length(std::string_view file_start) {
    return file_start.substr(0, 3) == "\xEF\xBB\xBF" ? 3 : 0;
}

}  // namespace shrt
