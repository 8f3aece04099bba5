// Continuous Euler angles along an animation curve (CONVENTIONS §4 for one key alone).
#pragma once

#include <optional>

#include "math/euler.hpp"
#include "math/types.hpp"

namespace shrt {

// Euler angles of rotation keys that follow each other (an animation curve): each key's
// angles are, among the triples equivalent to its rotation, the one nearest the previous
// key's, so that no curve jumps by 360° or flips by 180° between keys.
// Equivalent triples: each angle ± 2πk, and the second solution — Tait-Bryan
// (α+π, π−β, γ+π), proper Euler (α+π, −β, γ+π) (in written order, either frame).
// "Nearest": smallest sum of absolute differences (as Blender's Euler.make_compatible).
// At gimbal lock (matrix_to_euler's gimbal_lock) only the sum or difference of the outer
// angles is fixed: the third angle keeps the previous key's value and the first is fitted
// to the rotation, then made nearest the previous first angle (± 2πk).
// gimbal_lock in the result is matrix_to_euler's flag for the rotation.
EulerAngles nearest_euler(const mat3& rotation, Sequence seq, Frame frame, const vec3& previous_radians,
                          double gimbal_tolerance = 1e-7);

// The curve's keys one after the other: the first key canonical (matrix_to_euler,
// CONVENTIONS §4), each later one nearest_euler of the one before.
class EulerCurve {
public:
    EulerCurve(Sequence seq, Frame frame, double gimbal_tolerance = 1e-7);
    EulerAngles next(const mat3& rotation);

private:
    Sequence seq_;
    Frame frame_;
    double gimbal_tolerance_;
    std::optional<vec3> previous_;
};

}  // namespace shrt
