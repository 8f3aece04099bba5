// One transform's report as text-table cells and as CSV fields, in the columns and the
// form of inspect's tables, for every report that shows transforms that way.
#pragma once

#include <initializer_list>
#include <string>
#include <vector>

#include "text/transform_json.hpp"
#include "text/table.hpp"

namespace shrt {

// Numbers to `digits` significant digits, separated by spaces.
void append_joined(std::string& out, std::initializer_list<double> values, int digits);
// The flags' names separated by `sep`.
void append_flags(std::string& out, FlagSet flags, const char* sep);

// The headers of transform_cells(): translation, quaternion xyzw, an euler column per
// order, scale, shear xy xz yz, det, error, flags.
void append_transform_headers(std::vector<std::string>& header, const Convention& c);
// translation … flags, as text cells.
void transform_cells(Table& t, const TransformReport& r, const Convention& c, int digits);

// ",tx,...,flags" column names, each after `prefix`.
void csv_columns(std::string& line, const Convention& c, const char* prefix);
// ",tx,...,flags" of one transform; empty fields without one.
void csv_transform_cells(std::string& line, const TransformReport* r, const Convention& c);

}  // namespace shrt
