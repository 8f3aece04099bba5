// A decomposition record (math/transform_record) rendered: its conventions and its members
// as JSON (CLI.md's fields), and as aligned text lines, shared by decompose, inspect and
// rewrite --extras.
#pragma once

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "math/transform_record.hpp"
#include "text/json_writer.hpp"

namespace shrt {

// {"order": [...], "frame": ..., "unit": "deg"|"rad", "reflection": ...}
void write_convention_json(JsonWriter& writer, const Convention& convention);
nlohmann::ordered_json convention_json(const Convention& convention);

// The members translation, rotation {quaternion, euler}, scale, shear, determinant,
// reconstruction_error, flags (CLI.md), into the object being written; a non-affine
// matrix has "bottom_row" and nulls. Zeros are written unsigned.
void write_transform_json(JsonWriter& writer, const TransformReport& report, const Convention& convention);
// The same as an object.
nlohmann::ordered_json transform_json(const TransformReport& report, const Convention& convention);

// Aligned "label  values" lines, numbers to `digits` significant digits.
void write_transform_text(std::ostream& out, const TransformReport& report, const Convention& convention,
                          int digits);

}  // namespace shrt
