// Plain-text tables for people: columns padded to their widest cell, two spaces apart.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace shrt {

// Cells are appended to one buffer, row by row: a table of 100,000 rows holds no string
// per cell.
class Table {
public:
    Table() = default;  // no header, no rows
    Table(std::vector<std::string> header, std::vector<bool> right_aligned);

    // Append a cell's text to cell_text(), then end_cell(); end_row() after the last.
    std::string& cell_text() { return text_; }
    void end_cell() { cell_ends_.push_back(text_.size()); }
    void cell(std::string_view text) {
        text_ += text;
        end_cell();
    }
    void end_row() { row_ends_.push_back(cell_ends_.size()); }

    size_t rows() const { return row_ends_.size(); }
    size_t bytes() const { return text_.capacity() + (cell_ends_.capacity() + row_ends_.capacity()) * sizeof(size_t); }
    // Gives back what the buffers took beyond their size, for a table held long.
    void shrink_to_fit() {
        text_.shrink_to_fit();
        cell_ends_.shrink_to_fit();
        row_ends_.shrink_to_fit();
    }

    // Appends the header and the rows, each line starting with `indent`, no trailing
    // spaces.
    void format(std::string& out, std::string_view indent) const;

    // format() in parts, for a table made in blocks (tables of the same header) on several
    // threads: widths start at the header's and are widened by every block, then the
    // header and each block's rows are formatted with them.
    std::vector<size_t> header_widths() const;
    void widen(std::vector<size_t>& widths) const;
    void format_header(std::string& out, std::string_view indent, const std::vector<size_t>& widths) const;
    void format_rows(std::string& out, std::string_view indent, const std::vector<size_t>& widths) const;
    // Rows [first, last) only.
    void format_rows(std::string& out, std::string_view indent, const std::vector<size_t>& widths, size_t first,
                     size_t last) const;
    // Bytes of a row formatted with `widths` at most (its line break included).
    static size_t row_bytes(std::string_view indent, const std::vector<size_t>& widths);

private:
    std::string_view cell_at(size_t k) const;
    template <class Cell>
    void emit(std::string& out, std::string_view indent, const std::vector<size_t>& widths, size_t count,
              Cell&& cell) const;

    std::vector<std::string> header_;
    std::vector<bool> right_aligned_;  // per column; missing entries mean left
    std::string text_;
    std::vector<size_t> cell_ends_;  // offsets in text_
    std::vector<size_t> row_ends_;   // offsets in cell_ends_
};

// CSV field per RFC 4180: quoted when it holds a comma, quote or line break.
void append_csv_field(std::string& out, std::string_view value);

}  // namespace shrt
