#include "text/table.hpp"

#include <algorithm>

namespace shrt {
namespace {

// Display width in code points, so UTF-8 names line up.
size_t width(std::string_view s) {
    return static_cast<size_t>(std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

}  // namespace

Table::Table(std::vector<std::string> header, std::vector<bool> right_aligned)
    : header_(std::move(header)), right_aligned_(std::move(right_aligned)) {}

// Row r holds cells [row_ends_[r-1], row_ends_[r]); cell k is text_[cell_ends_[k-1], cell_ends_[k]).
std::string_view Table::cell_at(size_t k) const {
    size_t begin = k == 0 ? 0 : cell_ends_[k - 1];
    return std::string_view(text_).substr(begin, cell_ends_[k] - begin);
}

std::vector<size_t> Table::header_widths() const {
    std::vector<size_t> w(header_.size(), 0);
    for (size_t c = 0; c < header_.size(); ++c) w[c] = width(header_[c]);
    return w;
}

void Table::widen(std::vector<size_t>& w) const {
    for (size_t r = 0, k = 0; r < row_ends_.size(); ++r)
        for (size_t c = 0; k < row_ends_[r]; ++k, ++c) {
            if (c >= w.size()) w.resize(c + 1, 0);
            w[c] = std::max(w[c], width(cell_at(k)));
        }
}

template <class Cell>
void Table::emit(std::string& out, std::string_view indent, const std::vector<size_t>& w, size_t count,
                 Cell&& cell) const {
    size_t start = out.size();
    out += indent;
    for (size_t c = 0; c < count; ++c) {
        std::string_view s = cell(c);
        size_t pad = w[c] - width(s);
        bool right = c < right_aligned_.size() && right_aligned_[c];
        if (c > 0) out += "  ";
        if (right) out.append(pad, ' ');
        out += s;
        if (!right && c + 1 < count) out.append(pad, ' ');
    }
    while (out.size() > start && out.back() == ' ') out.pop_back();
    out += '\n';
}

void Table::format_header(std::string& out, std::string_view indent, const std::vector<size_t>& w) const {
    if (!header_.empty()) emit(out, indent, w, header_.size(), [&](size_t c) { return std::string_view(header_[c]); });
}

void Table::format_rows(std::string& out, std::string_view indent, const std::vector<size_t>& w) const {
    format_rows(out, indent, w, 0, row_ends_.size());
}

void Table::format_rows(std::string& out, std::string_view indent, const std::vector<size_t>& w, size_t first_row,
                        size_t last_row) const {
    for (size_t r = first_row; r < std::min(last_row, row_ends_.size()); ++r) {
        size_t first = r == 0 ? 0 : row_ends_[r - 1];
        emit(out, indent, w, row_ends_[r] - first, [&](size_t c) { return cell_at(first + c); });
    }
}

size_t Table::row_bytes(std::string_view indent, const std::vector<size_t>& w) {
    size_t bytes = indent.size() + 1;
    for (size_t c = 0; c < w.size(); ++c) bytes += w[c] * 4 + (c ? 2 : 0);  // a code point is up to 4 bytes
    return bytes;
}

void Table::format(std::string& out, std::string_view indent) const {
    std::vector<size_t> w = header_widths();
    widen(w);
    format_header(out, indent, w);
    format_rows(out, indent, w);
}

void append_csv_field(std::string& out, std::string_view value) {
    if (value.find_first_of(",\"\r\n") == std::string_view::npos) {
        out += value;
        return;
    }
    out += '"';
    for (char c : value) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
}

}  // namespace shrt
