// Rotation matrix ↔ unit quaternion (CONVENTIONS §3.6).
#pragma once

#include "math/types.hpp"

namespace shrt {

// Shepperd's method: pivot on the largest of the trace and the diagonal, so no square
// root is taken of a small difference. The result is normalised and canonical.
quat quaternion_from_matrix(const mat3& rotation);

// Sign convention: w > 0; if w == 0, the first non-zero of x, y, z is positive.
quat canonical_sign(quat q);

// Rotation matrix of q / |q| (q need not be unit length).
mat3 matrix_from_quaternion(quat q);

}  // namespace shrt
