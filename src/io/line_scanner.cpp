#include "io/line_scanner.hpp"

#include <algorithm>
#include <string>

#include "io/obj_text_check.hpp"

namespace shrt {

bool scan_lines(const ByteSource& source, const std::function<void(std::string_view, uint64_t)>& line,
                const std::function<void(uint64_t)>& overlong, std::string& error, size_t max_length) {
    constexpr uint64_t kChunk = 1 << 20;
    std::string chunk, carry;
    uint64_t number = 0;
    bool too_long = false;  // the current line passed max_length: skip to its end
    auto end_line = [&] {
        ++number;
        if (too_long)
            overlong(number);
        else
            line(carry, number);
        carry.clear();
        too_long = false;
    };
    auto keep = [&](std::string_view part) {
        if (too_long) return;
        if (carry.size() + part.size() > max_length) {
            too_long = true;
            carry.clear();
            carry.shrink_to_fit();
            return;
        }
        carry.append(part);
    };
    for (uint64_t at = 0; at < source.size(); at += kChunk) {
        if (!source.read(at, std::min(kChunk, source.size() - at), chunk, error)) return false;
        std::string_view view(chunk);
        size_t start = 0;
        if (std::optional<ObjTextRefusal> refusal = refuse_non_obj_text(view, at == 0)) {
            // `number` lines ended before this chunk; its first bytes continue the next one.
            error = refusal->line == 0 ? refusal->message
                                       : "line " + std::to_string(number + refusal->line) + ": " + refusal->message;
            return false;
        }
        if (at == 0) start = utf8_byte_order_mark_length(view);
        for (size_t nl = view.find('\n', start); nl != std::string_view::npos; nl = view.find('\n', start)) {
            // Most lines lie within one chunk: handed on without a copy.
            if (carry.empty() && !too_long && nl - start <= max_length) {
                ++number;
                line(view.substr(start, nl - start), number);
            } else {
                keep(view.substr(start, nl - start));
                end_line();
            }
            start = nl + 1;
        }
        keep(view.substr(start));
    }
    if (!carry.empty() || too_long) end_line();
    return true;
}

}  // namespace shrt
