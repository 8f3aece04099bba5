#include "text/json_string.hpp"

#include <cstdint>

namespace shrt {
namespace {

// Four hex digits at `p`, or -1.
int64_t hex4(const char*& p, const char* end) {
    if (end - p < 4) return -1;
    int64_t v = 0;
    for (int k = 0; k < 4; ++k) {
        const char c = *p++;
        const int d = c >= '0' && c <= '9'   ? c - '0'
                      : c >= 'a' && c <= 'f' ? c - 'a' + 10
                      : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                             : -1;
        if (d < 0) return -1;
        v = v * 16 + d;
    }
    return v;
}

void append_utf8(std::string& out, uint32_t code) {
    auto byte = [&](uint32_t b) { out += static_cast<char>(b); };
    if (code < 0x80) {
        byte(code);
    } else if (code < 0x800) {
        byte(0xC0 | (code >> 6)), byte(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
        byte(0xE0 | (code >> 12)), byte(0x80 | ((code >> 6) & 0x3F)), byte(0x80 | (code & 0x3F));
    } else {
        byte(0xF0 | (code >> 18)), byte(0x80 | ((code >> 12) & 0x3F)), byte(0x80 | ((code >> 6) & 0x3F)),
            byte(0x80 | (code & 0x3F));
    }
}

}  // namespace

size_t utf8_sequence_length(const char* p, const char* end) {
    const auto* u = reinterpret_cast<const unsigned char*>(p);
    const size_t left = static_cast<size_t>(end - p);
    if (left == 0) return 0;
    // The second byte's range, then how many plain continuation bytes (0x80-0xBF) follow.
    unsigned lo = 0x80, hi = 0xBF;
    size_t more = 0;
    const unsigned lead = u[0];
    if (lead >= 0xC2 && lead <= 0xDF) more = 0;
    else if (lead == 0xE0) lo = 0xA0, more = 1;
    else if (lead >= 0xE1 && lead <= 0xEC) more = 1;
    else if (lead == 0xED) hi = 0x9F, more = 1;  // no surrogates
    else if (lead >= 0xEE && lead <= 0xEF) more = 1;
    else if (lead == 0xF0) lo = 0x90, more = 2;
    else if (lead >= 0xF1 && lead <= 0xF3) more = 2;
    else if (lead == 0xF4) hi = 0x8F, more = 2;  // nothing past U+10FFFF
    else return 0;
    if (left < 2 + more || u[1] < lo || u[1] > hi) return 0;
    for (size_t k = 0; k < more; ++k)
        if ((u[2 + k] & 0xC0) != 0x80) return 0;
    return 2 + more;
}

bool append_json_escape(const char*& p, const char* end, std::string& out) {
    if (p >= end) return false;
    switch (*p++) {
        case '"': out += '"'; return true;
        case '\\': out += '\\'; return true;
        case '/': out += '/'; return true;
        case 'b': out += '\b'; return true;
        case 'f': out += '\f'; return true;
        case 'n': out += '\n'; return true;
        case 'r': out += '\r'; return true;
        case 't': out += '\t'; return true;
        case 'u': break;
        default: return false;
    }
    int64_t code = hex4(p, end);
    if (code < 0 || (code >= 0xDC00 && code <= 0xDFFF)) return false;  // a low surrogate alone
    if (code >= 0xD800 && code <= 0xDBFF) {
        if (end - p < 2 || p[0] != '\\' || p[1] != 'u') return false;
        p += 2;
        const int64_t low = hex4(p, end);
        if (low < 0xDC00 || low > 0xDFFF) return false;
        code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
    }
    append_utf8(out, static_cast<uint32_t>(code));
    return true;
}

}  // namespace shrt
