#include "obj/transform_lines.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <vector>

#include "math/compose.hpp"
#include "math/decompose.hpp"
#include "math/normal_matrix.hpp"
#include "text/number_text.hpp"

namespace shrt {
namespace {

constexpr size_t kNumberRoom = 32;  // the longest number to_chars writes, with margin

bool is_blank(char c) { return c == ' ' || c == '\t'; }

struct Token {
    size_t begin, end;
};

// The space- or tab-separated tokens of text[from, to), at most `max` of them; returns
// how many there are (max + 1 when there are more).
size_t split(std::string_view text, size_t from, size_t to, Token* out, size_t max) {
    size_t count = 0;
    for (size_t i = from; i < to;) {
        while (i < to && is_blank(text[i])) ++i;
        if (i == to) break;
        size_t start = i;
        while (i < to && !is_blank(text[i])) ++i;
        if (count == max) return max + 1;
        out[count++] = {start, i};
    }
    return count;
}

// Appends to a string through a raw pointer: far fewer checks than std::string::append
// for the many small pieces of a line.
class Output {
public:
    explicit Output(std::string& s) : s_(s), size_(s.size()) {}
    ~Output() { s_.resize(size_); }
    Output(const Output&) = delete;
    Output& operator=(const Output&) = delete;

    void copy(std::string_view text, size_t from, size_t to) {
        char* p = room(to - from);
        std::memcpy(p, text.data() + from, to - from);
        size_ += to - from;
    }
    char* room(size_t n) {
        // Whole capacity first (a reused string has it), then by half again: little zero
        // filling, and a capacity that settles after the first chunks.
        if (size_ + n > s_.size()) s_.resize(std::max({s_.capacity(), size_ + n + (1 << 16), s_.size() / 2 * 3}));
        return s_.data() + size_;
    }
    void advance(char* end) { size_ = static_cast<size_t>(end - s_.data()); }

private:
    std::string& s_;
    size_t size_;
};

char* write_number(char* p, double v, int precision) {
    if (precision == 0) {
        float f = static_cast<float>(v);
        if (f == 0.0f) {  // -0 too
            *p = '0';
            return p + 1;
        }
        // Beyond float range the double is written rather than "inf".
        if (!std::isinf(f) || std::isinf(v)) return std::to_chars(p, p + kNumberRoom, f).ptr;
        return std::to_chars(p, p + kNumberRoom, v).ptr;
    }
    if (v == 0.0) {
        *p = '0';
        return p + 1;
    }
    return std::to_chars(p, p + kNumberRoom, v, std::chars_format::general, precision).ptr;
}

ChunkOutcome bad(uint64_t line, std::string message) { return {false, line, std::move(message)}; }

std::string not_a_number(std::string_view keyword, std::string_view token) {
    if (token == "\\") return std::string(keyword) + ": line continuations ('\\') are not supported here";
    return std::string(keyword) + ": '" + std::string(token) + "' is not a number";
}

}  // namespace

ObjCounts& ObjCounts::operator+=(const ObjCounts& o) {
    vertices += o.vertices;
    normals += o.normals;
    faces_reversed += o.faces_reversed;
    zero_normals += o.zero_normals;
    return *this;
}

ObjLineTransform::ObjLineTransform(const mat4& m, int precision)
    : a_(linear_part(m)),
      t_(translation_part(m)),
      normal_(normal_matrix(a_)),
      reverse_faces_(determinant3(a_) < 0.0),
      precision_(precision) {}

ChunkOutcome ObjLineTransform::rewrite(std::string_view text, std::string& out_string, ObjCounts& counts) const {
    Output out(out_string);
    std::vector<Token> groups;  // of an f line
    uint64_t line = 0;
    for (size_t at = 0; at < text.size();) {
        const void* nl = std::memchr(text.data() + at, '\n', text.size() - at);
        const size_t end = nl ? static_cast<size_t>(static_cast<const char*>(nl) - text.data()) : text.size();
        const size_t next = nl ? end + 1 : end;
        const size_t content_end = end > at && text[end - 1] == '\r' ? end - 1 : end;
        ++line;
        size_t i = at;
        while (i < content_end && is_blank(text[i])) ++i;
        size_t k = i;
        while (k < content_end && !is_blank(text[k])) ++k;
        const std::string_view keyword = text.substr(i, k - i);
        const bool vertex = keyword == "v", normal = keyword == "vn", face = keyword == "f" && reverse_faces_;
        if (!vertex && !normal && !face) {
            out.copy(text, at, next);
            at = next;
            continue;
        }
        const void* hash = std::memchr(text.data() + k, '#', content_end - k);
        const size_t body_end = hash ? static_cast<size_t>(static_cast<const char*>(hash) - text.data()) : content_end;

        if (face) {
            groups.clear();
            for (size_t j = k; j < body_end;) {
                while (j < body_end && is_blank(text[j])) ++j;
                if (j == body_end) break;
                size_t start = j;
                while (j < body_end && !is_blank(text[j])) ++j;
                groups.push_back({start, j});
            }
            const size_t n = groups.size();
            if (n < 3) {
                out.copy(text, at, next);
            } else {
                // The separators stay where they are; the groups after the first move.
                out.copy(text, at, groups[0].end);
                for (size_t j = 1; j < n; ++j) {
                    out.copy(text, groups[j - 1].end, groups[j].begin);
                    out.copy(text, groups[n - j].begin, groups[n - j].end);
                }
                out.copy(text, groups[n - 1].end, next);
                ++counts.faces_reversed;
            }
            at = next;
            continue;
        }

        Token tokens[7];
        const size_t count = split(text, k, body_end, tokens, 7);
        if (vertex ? !(count == 3 || count == 4 || count == 6 || count == 7) : count != 3)
            return bad(line, std::string(keyword) + ": expected " + (vertex ? "3, 4, 6 or 7" : "3") + " numbers, got " +
                                 (count > 7 ? "more than 7" : std::to_string(count)));
        double v[4] = {0, 0, 0, 1};
        const size_t parsed = vertex && (count == 4 || count == 7) ? 4 : 3;
        for (size_t j = 0; j < parsed; ++j) {
            std::string_view token = text.substr(tokens[j].begin, tokens[j].end - tokens[j].begin);
            std::optional<double> d = parse_double(token);
            if (!d) return bad(line, not_a_number(keyword, token));
            v[j] = *d;
        }
        vec3 p(v[0], v[1], v[2]);
        if (vertex) {
            p = a_ * p + v[3] * t_;
            ++counts.vertices;
        } else if (transform_normal(normal_, p)) {
            ++counts.normals;
        } else {
            ++counts.zero_normals;
            out.copy(text, at, next);
            at = next;
            continue;
        }
        out.copy(text, at, tokens[0].begin);
        for (int j = 0; j < 3; ++j) {
            if (j > 0) out.copy(text, tokens[j - 1].end, tokens[j].begin);
            out.advance(write_number(out.room(kNumberRoom), p[j], precision_));
        }
        out.copy(text, tokens[2].end, next);  // w, colours, comment and line ending as written
        at = next;
    }
    return {};
}

}  // namespace shrt
