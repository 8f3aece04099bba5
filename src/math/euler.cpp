// Euler extraction by reduction to two canonical cases.
//
// A signed permutation P with det P = +1 maps the sequence's first axis to x, its second
// to y and the remaining axis to ±z. Conjugating by a proper rotation keeps angles, so
// R' = P·R·Pᵀ is Rz(±γ)·Ry(β)·Rx(α) for Tait-Bryan sequences and Rx(γ)·Ry(β)·Rx(α) for
// proper Euler ones (Shoemake, "Euler Angle Conversion", Graphics Gems IV, uses a parity
// flag instead). Intrinsic abc equals extrinsic cba with the angles reversed.
#include "math/euler.hpp"

#include <cctype>
#include <cmath>

namespace shrt {
namespace {

// Row-major view of R' = P·R·Pᵀ: r(i, j) = sign_i · sign_j · R[axis_i][axis_j].
struct Canonical {
    double r[3][3];
    double operator()(int i, int j) const { return r[i][j]; }
};

// Which angle is set to 0 at gimbal lock: the third written one. For intrinsic input
// the extraction runs on the reversed (extrinsic) sequence, where that is the first.
enum class ZeroAtLock { third, first };

// 2×2 rotation angle closest (Frobenius) to [[a, b], [c, d]]: atan2(c − b, a + d).
double fit_angle(double a, double b, double c, double d) { return std::atan2(c - b, a + d); }

// R' = Rz(γ)·Ry(β)·Rx(α).
vec3 tait_bryan(const Canonical& r, double tolerance, ZeroAtLock zero, bool& locked) {
    double alpha = std::atan2(r(2, 1), r(2, 2));
    double beta = std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2)));
    locked = pi / 2 - std::fabs(beta) <= tolerance;
    double sb = std::sin(beta), cb = std::cos(beta);
    if (locked && zero == ZeroAtLock::third) {
        // R' ≈ Ry(β)·Rx(α): fit α to Ry(β)ᵀ·R'.
        alpha = fit_angle(r(1, 1), r(1, 2), sb * r(0, 1) + cb * r(2, 1), sb * r(0, 2) + cb * r(2, 2));
        return {alpha, beta, 0.0};
    }
    if (locked) {
        // R' ≈ Rz(γ)·Ry(β): fit γ to R'·Ry(β)ᵀ.
        double gamma = fit_angle(cb * r(0, 0) + sb * r(0, 2), r(0, 1), cb * r(1, 0) + sb * r(1, 2), r(1, 1));
        return {0.0, beta, gamma};
    }
    // γ from R'·Rx(α)ᵀ = Rz(γ)·Ry(β), whose column 1 is (−sin γ, cos γ, 0).
    double sa = std::sin(alpha), ca = std::cos(alpha);
    double gamma = std::atan2(sa * r(0, 2) - ca * r(0, 1), ca * r(1, 1) - sa * r(1, 2));
    return {alpha, beta, gamma};
}

// R' = Rx(γ)·Ry(β)·Rx(α).
vec3 proper_euler(const Canonical& r, double tolerance, ZeroAtLock zero, bool& locked) {
    double alpha = std::atan2(r(0, 1), r(0, 2));
    double beta = std::atan2(std::hypot(r(0, 1), r(0, 2)), r(0, 0));
    locked = std::fmin(beta, pi - beta) <= tolerance;
    double sb = std::sin(beta), cb = std::cos(beta);
    if (locked && zero == ZeroAtLock::third) {
        alpha = fit_angle(r(1, 1), r(1, 2), sb * r(0, 1) + cb * r(2, 1), sb * r(0, 2) + cb * r(2, 2));
        return {alpha, beta, 0.0};
    }
    if (locked) {
        double gamma = fit_angle(r(1, 1), cb * r(1, 2) - sb * r(1, 0), r(2, 1), cb * r(2, 2) - sb * r(2, 0));
        return {0.0, beta, gamma};
    }
    // γ from R'·Rx(α)ᵀ = Rx(γ)·Ry(β), whose column 1 is (0, cos γ, sin γ).
    double sa = std::sin(alpha), ca = std::cos(alpha);
    double gamma = std::atan2(ca * r(2, 1) - sa * r(2, 2), ca * r(1, 1) - sa * r(1, 2));
    return {alpha, beta, gamma};
}

EulerAngles extrinsic_to_euler(const mat3& R, Sequence seq, double tolerance, ZeroAtLock zero) {
    int a = seq.axes[0], b = seq.axes[1];
    int k = 3 - a - b;                           // the axis the first two leave out
    double sign_k = (b - a + 3) % 3 == 1 ? 1.0 : -1.0;  // keeps det P = +1
    const int axis[3] = {a, b, k};
    const double sign[3] = {1.0, 1.0, sign_k};
    Canonical c{};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) c.r[i][j] = sign[i] * sign[j] * R[axis[j]][axis[i]];

    EulerAngles out{};
    if (seq.proper()) {
        out.radians = proper_euler(c, tolerance, zero, out.gimbal_lock);
    } else {
        out.radians = tait_bryan(c, tolerance, zero, out.gimbal_lock);
        out.radians[2] *= sign_k;  // Rk(γ) became Rz(sign_k·γ)
    }
    out.radians[0] = wrap_pi(out.radians[0]);
    out.radians[2] = wrap_pi(out.radians[2]);
    return out;
}

}  // namespace

const std::array<Sequence, 12>& all_sequences() {
    static const std::array<Sequence, 12> sequences = {{
        {{0, 1, 2}}, {{0, 2, 1}}, {{1, 0, 2}}, {{1, 2, 0}}, {{2, 0, 1}}, {{2, 1, 0}},
        {{0, 1, 0}}, {{0, 2, 0}}, {{1, 0, 1}}, {{1, 2, 1}}, {{2, 0, 2}}, {{2, 1, 2}},
    }};
    return sequences;
}

std::optional<Sequence> parse_sequence(std::string_view name) {
    if (name.size() != 3) return std::nullopt;
    Sequence seq{};
    for (int i = 0; i < 3; ++i) {
        char ch = static_cast<char>(std::tolower(static_cast<unsigned char>(name[i])));
        if (ch < 'x' || ch > 'z') return std::nullopt;
        seq.axes[i] = ch - 'x';
    }
    for (const Sequence& known : all_sequences())
        if (known == seq) return seq;
    return std::nullopt;
}

std::string sequence_name(Sequence seq) {
    std::string name(3, 'x');
    for (int i = 0; i < 3; ++i) name[i] = static_cast<char>('x' + seq.axes[i]);
    return name;
}

std::string_view frame_name(Frame frame) {
    return frame == Frame::extrinsic ? "extrinsic" : "intrinsic";
}

mat3 axis_rotation(int axis, SinCos sc) {
    mat3 m(1.0);
    int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the plane the rotation turns
    m[i][i] = sc.cos;
    m[i][j] = sc.sin;  // column i, row j
    m[j][i] = -sc.sin;
    m[j][j] = sc.cos;
    return m;
}

mat3 euler_to_matrix(Sequence seq, Frame frame, vec3 angles, AngleUnit unit) {
    mat3 r[3];
    for (int i = 0; i < 3; ++i) r[i] = axis_rotation(seq.axes[i], sincos(angles[i], unit));
    return frame == Frame::extrinsic ? r[2] * r[1] * r[0] : r[0] * r[1] * r[2];
}

EulerAngles matrix_to_euler(const mat3& rotation, Sequence seq, Frame frame, double gimbal_tolerance) {
    if (frame == Frame::extrinsic) return extrinsic_to_euler(rotation, seq, gimbal_tolerance, ZeroAtLock::third);
    Sequence reversed{{seq.axes[2], seq.axes[1], seq.axes[0]}};
    EulerAngles out = extrinsic_to_euler(rotation, reversed, gimbal_tolerance, ZeroAtLock::first);
    std::swap(out.radians[0], out.radians[2]);
    return out;
}

}  // namespace shrt
