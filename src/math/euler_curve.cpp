#include "math/euler_curve.hpp"

#include <cmath>

namespace shrt {
namespace {

// Every angle ± 2πk is the same rotation, so each can be moved on its own.
double nearest_turn(double angle, double previous) { return previous + wrap_pi(angle - previous); }

vec3 nearest_turns(const vec3& angles, const vec3& previous) {
    return {nearest_turn(angles[0], previous[0]), nearest_turn(angles[1], previous[1]),
            nearest_turn(angles[2], previous[2])};
}

double distance(const vec3& a, const vec3& b) {
    return std::fabs(a[0] - b[0]) + std::fabs(a[1] - b[1]) + std::fabs(a[2] - b[2]);
}

vec3 second_solution(Sequence seq, const vec3& a) {
    return {a[0] + pi, seq.proper() ? -a[1] : pi - a[1], a[2] + pi};
}

// The rotation about `axis` closest to M; M is Ra(α) up to the error the lock allows.
double angle_about(int axis, const mat3& m) {
    int i = (axis + 1) % 3, j = (axis + 2) % 3;
    return std::atan2(m[i][j] - m[j][i], m[i][i] + m[j][j]);
}

}  // namespace

EulerAngles nearest_euler(const mat3& rotation, Sequence seq, Frame frame, const vec3& previous_radians,
                          double gimbal_tolerance) {
    EulerAngles out = matrix_to_euler(rotation, seq, frame, gimbal_tolerance);
    vec3 first = nearest_turns(out.radians, previous_radians);
    vec3 second = nearest_turns(second_solution(seq, out.radians), previous_radians);
    if (!out.gimbal_lock) {
        out.radians = distance(second, previous_radians) < distance(first, previous_radians) ? second : first;
        return out;
    }
    // A third angle of 0, as one key alone has it, would make the outer angles of a curve
    // that passes through lock jump; keeping the previous one keeps them where they were.
    double middle = std::fabs(second[1] - previous_radians[1]) < std::fabs(first[1] - previous_radians[1])
                        ? second[1]
                        : first[1];
    double third = previous_radians[2];
    mat3 rb = axis_rotation(seq.axes[1], sincos_radians(middle));
    mat3 rc = axis_rotation(seq.axes[2], sincos_radians(third));
    mat3 ra = frame == Frame::extrinsic ? glm::transpose(rb) * glm::transpose(rc) * rotation
                                        : rotation * glm::transpose(rc) * glm::transpose(rb);
    out.radians = {nearest_turn(angle_about(seq.axes[0], ra), previous_radians[0]), middle, third};
    return out;
}

EulerCurve::EulerCurve(Sequence seq, Frame frame, double gimbal_tolerance)
    : seq_(seq), frame_(frame), gimbal_tolerance_(gimbal_tolerance) {}

EulerAngles EulerCurve::next(const mat3& rotation) {
    EulerAngles out = previous_ ? nearest_euler(rotation, seq_, frame_, *previous_, gimbal_tolerance_)
                                : matrix_to_euler(rotation, seq_, frame_, gimbal_tolerance_);
    // A key that is no rotation (a zero or non-finite quaternion: NaN angles) is not the
    // previous key of the next: that one starts the curve again, canonical.
    if (std::isfinite(out.radians.x) && std::isfinite(out.radians.y) && std::isfinite(out.radians.z))
        previous_ = out.radians;
    else
        previous_.reset();
    return out;
}

}  // namespace shrt
