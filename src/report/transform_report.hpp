// One matrix's decomposition as the reports show it: angles for each requested order,
// flags, and the JSON and text renderings shared by `decompose` and `inspect`.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "math/decompose.hpp"
#include "math/euler.hpp"
#include "math/transform_flags.hpp"
#include "text/json_writer.hpp"

namespace shrt {

struct Convention {
    std::vector<Sequence> orders{Sequence{{0, 1, 2}}};
    Frame frame = Frame::extrinsic;
    AngleUnit unit = AngleUnit::degrees;
    ReflectionPolicy reflection = ReflectionPolicy::automatic;
    double gimbal_tolerance = 1e-7;
    Tolerances tolerances;
};

struct TransformReport {
    Decomposition decomposition;
    double reconstruction_error = 0.0;  // NaN when not affine
    std::vector<EulerAngles> euler;  // one per Convention::orders
    FlagSet flags;
};

TransformReport report_transform(const mat4& m, const Convention& convention);

// Angles and flags for parts already known (a node's authored TRS); the reconstruction
// error is the one given.
TransformReport report_parts(const Decomposition& parts, double reconstruction_error, const Convention& convention);

// The same into a report made before, so that its angle list is reused.
void report_transform(const mat4& m, const Convention& convention, TransformReport& out);
void report_parts(const Decomposition& parts, double reconstruction_error, const Convention& convention,
                  TransformReport& out);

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

// Angle in the convention's unit.
double angle_out(double radians, AngleUnit unit);

}  // namespace shrt
