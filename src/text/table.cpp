#include "text/table.hpp"

#include <algorithm>

namespace shrt {
namespace {

// Display width in code points, so UTF-8 names line up.
size_t width(const std::string& s) {
    return static_cast<size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

}  // namespace

std::string format_table(const Table& t, const std::string& indent) {
    size_t columns = t.header.size();
    for (const auto& r : t.rows) columns = std::max(columns, r.size());
    std::vector<size_t> w(columns, 0);
    auto measure = [&](const std::vector<std::string>& r) {
        for (size_t c = 0; c < r.size(); ++c) w[c] = std::max(w[c], width(r[c]));
    };
    measure(t.header);
    for (const auto& r : t.rows) measure(r);

    std::string out;
    auto emit = [&](const std::vector<std::string>& r) {
        std::string line = indent;
        for (size_t c = 0; c < r.size(); ++c) {
            size_t pad = w[c] - width(r[c]);
            bool right = c < t.right_aligned.size() && t.right_aligned[c];
            if (c > 0) line += "  ";
            if (right) line.append(pad, ' ');
            line += r[c];
            if (!right && c + 1 < r.size()) line.append(pad, ' ');
        }
        while (!line.empty() && line.back() == ' ') line.pop_back();
        out += line;
        out += '\n';
    };
    if (!t.header.empty()) emit(t.header);
    for (const auto& r : t.rows) emit(r);
    return out;
}

std::string csv_field(const std::string& value) {
    if (value.find_first_of(",\"\r\n") == std::string::npos) return value;
    std::string out = "\"";
    for (char c : value) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
    return out;
}

}  // namespace shrt
