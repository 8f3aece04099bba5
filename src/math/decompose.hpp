// Decomposition of an affine matrix into M = T·R·H·S (CONVENTIONS §3).
#pragma once

#include <string_view>
#include <optional>

#include "math/types.hpp"

namespace shrt {

// A matrix is singular when some |s_k| <= this × max|s|; a scale is set to zero only when its
// whole column of U is that small (CONVENTIONS §3.5).
inline constexpr double kZeroScaleRatio = 1e-12;

// Which scale axis carries a mirror (CONVENTIONS §3.4).
enum class ReflectionPolicy { automatic, x, y, z, all };

std::optional<ReflectionPolicy> parse_reflection_policy(std::string_view name);
std::string_view reflection_policy_name(ReflectionPolicy policy);

struct Decomposition {
    bool affine = true;         // bottom row is exactly (0, 0, 0, 1)
    vec4 bottom_row{0, 0, 0, 1};
    vec3 translation{0.0};
    mat3 rotation{1.0};         // proper rotation, det +1
    quat quaternion{1, 0, 0, 0};  // canonical sign, w >= 0
    vec3 scale{1.0};            // signed: a mirror shows as a negative component
    Shear shear;
    // A scale at most kZeroScaleRatio × the largest. It is zero (its column direction
    // completed, its shears 0) when its whole column of U was negligible or its residual
    // vanished exactly; otherwise kept as computed, with shears as large as they come.
    bool singular = false;
    bool reflection = false;    // det A < 0: one scale (or all, by policy) is negative
    double determinant = 1.0;   // det M (det A when affine)
};

// QR of A by modified Gram-Schmidt, re-orthogonalising a column once when projecting
// cost it more than half its squared norm (Kahan's criterion; "twice is enough", Giraud
// et al., Numer. Math. 101, 2005), so Q is orthonormal to a few ulps for any condition
// number. Exposed for tests and benchmarks; decompose() builds on it.
struct QrDecomposition {
    mat3 q{1.0};    // orthonormal, possibly det −1
    vec3 scale{0.0};  // U's diagonal, >= 0
    Shear shear;    // U's off-diagonal divided by the later axis's scale
    bool singular = false;
};
QrDecomposition qr_decompose(const mat3& a);

// The loop-based QR that handles every case (zero scales, scaled norms). qr_decompose and
// decompose take a straight-line path for the common case and must agree with this one
// bit for bit; exposed so a test can hold them to it.
QrDecomposition qr_decompose_general(const mat3& a);

Decomposition decompose(const mat4& m, ReflectionPolicy policy = ReflectionPolicy::automatic);

// max_ij |M − compose(t, quaternion, shear, scale)|_ij / max(1, max_ij |M_ij|), from the
// parts as reported (the quaternion, not the matrix R). NaN when M is not affine or
// anything is not finite.
double reconstruction_error(const mat4& m, const Decomposition& d);

// The same for T·R·S, the shear left out: what a glTF TRS node would lose of M.
double error_without_shear(const mat4& m, const Decomposition& d);

double determinant3(const mat3& a);

}  // namespace shrt
