#include "text/printable.hpp"

#include <cstdio>

#include "text/json_string.hpp"

namespace shrt {
namespace {

void append_escape(std::string& out, const char* form, unsigned value) {
    char buffer[8];
    std::snprintf(buffer, sizeof buffer, form, value);
    out += buffer;
}

}  // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    const char* p = text.data();
    const char* end = p + text.size();
    while (p < end) {
        const auto c = static_cast<unsigned char>(*p);
        if (c < 0x20 || c == 0x7f) {
            append_escape(out, "\\u%04x", c);
            ++p;
            continue;
        }
        if (c < 0x80) {
            out += *p++;
            continue;
        }
        const size_t n = utf8_sequence_length(p, end);
        if (n == 0) {
            append_escape(out, "\\x%02x", c);
            ++p;
        } else if (n == 2 && c == 0xc2 && static_cast<unsigned char>(p[1]) < 0xa0) {
            append_escape(out, "\\u%04x", static_cast<unsigned char>(p[1]));  // C1: U+0080..U+009F
            p += 2;
        } else {
            out.append(p, n);
            p += n;
        }
    }
    return out;
}

}  // namespace shrt
