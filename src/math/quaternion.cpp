#include "math/quaternion.hpp"

#include <cmath>

namespace shrt {

quat canonical_sign(quat q) {
    double lead = q.w != 0.0 ? q.w : q.x != 0.0 ? q.x : q.y != 0.0 ? q.y : q.z;
    if (lead < 0.0) q = -q;
    // Turn -0 into +0 so equal rotations print equal.
    return quat(q.w + 0.0, q.x + 0.0, q.y + 0.0, q.z + 0.0);
}

quat quaternion_from_matrix(const mat3& m) {
    // r(i, j) is row i, column j; glm stores m[column][row].
    auto r = [&](int i, int j) { return m[j][i]; };
    // Every product of two components, times 4, is a sum of entries of R:
    // k[i][j] = 4·q_i·q_j with q = (w, x, y, z). Shepperd's method takes the row of the
    // largest diagonal entry, q = k[i] / (2·sqrt(k[i][i])), so the square root is never of a
    // small difference. Selecting the row by index instead of by branches keeps random
    // rotations from costing a branch misprediction each.
    const double t = r(0, 0) + r(1, 1) + r(2, 2);
    const double k[4][4] = {
        {1.0 + t, r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1)},
        {r(2, 1) - r(1, 2), 1.0 + r(0, 0) - r(1, 1) - r(2, 2), r(0, 1) + r(1, 0), r(0, 2) + r(2, 0)},
        {r(0, 2) - r(2, 0), r(0, 1) + r(1, 0), 1.0 - r(0, 0) + r(1, 1) - r(2, 2), r(1, 2) + r(2, 1)},
        {r(1, 0) - r(0, 1), r(0, 2) + r(2, 0), r(1, 2) + r(2, 1), 1.0 - r(0, 0) - r(1, 1) + r(2, 2)},
    };
    int i = 0;
    for (int j = 1; j < 4; ++j) i = k[j][j] > k[i][i] ? j : i;
    const double f = 2.0 * std::sqrt(k[i][i]);  // 4·|q_i|
    double w = k[i][0] / f, x = k[i][1] / f, y = k[i][2] / f, z = k[i][3] / f;
    // R is orthonormal to a few ulps, so |q|² is 1 to a few ulps and one Newton step
    // (3 − n²)/2 gives 1/|q| to full precision without a square root.
    double n2 = x * x + y * y + z * z + w * w;
    double inv = std::fabs(n2 - 1.0) < 1e-8 ? 1.5 - 0.5 * n2 : 1.0 / std::sqrt(n2);
    return canonical_sign(quat(w * inv, x * inv, y * inv, z * inv));
}

mat3 matrix_from_quaternion(quat q) {
    // Dividing by |q|² once, instead of normalising each component by a rounded |q|,
    // keeps (0, 0, 1, 1) an exact quarter turn and costs no square root.
    double x = q.x, y = q.y, z = q.z, w = q.w;
    double s = 2.0 / (x * x + y * y + z * z + w * w);
    mat3 m;
    m[0][0] = 1.0 - s * (y * y + z * z);
    m[0][1] = s * (x * y + z * w);
    m[0][2] = s * (x * z - y * w);
    m[1][0] = s * (x * y - z * w);
    m[1][1] = 1.0 - s * (x * x + z * z);
    m[1][2] = s * (y * z + x * w);
    m[2][0] = s * (x * z + y * w);
    m[2][1] = s * (y * z - x * w);
    m[2][2] = 1.0 - s * (x * x + y * y);
    return m;
}

}  // namespace shrt
