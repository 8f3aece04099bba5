// Plain-text tables for people: columns padded to their widest cell, two spaces apart.
#pragma once

#include <string>
#include <vector>

namespace shrt {

struct Table {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::vector<bool> right_aligned;  // per column; missing entries mean left
};

// Each line starts with `indent`; no trailing spaces.
std::string format_table(const Table& table, const std::string& indent = "");

// CSV field per RFC 4180: quoted when it holds a comma, quote or line break.
std::string csv_field(const std::string& value);

}  // namespace shrt
