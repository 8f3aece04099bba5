// One matrix's decomposition as the reports give it: the conventions asked for (Euler
// orders, frame, unit, reflection policy, tolerances), and for a matrix its decomposition,
// reconstruction error, angles in each order and flags. The record that operations make
// and reports render (text/transform_json), below both.
#pragma once

#include <vector>

#include "math/decompose.hpp"
#include "math/euler.hpp"
#include "math/transform_flags.hpp"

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

// Angle in the convention's unit.
double angle_out(double radians, AngleUnit unit);

}  // namespace shrt
