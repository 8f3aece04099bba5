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
    double trace = r(0, 0) + r(1, 1) + r(2, 2);
    double x, y, z, w;
    if (trace >= r(0, 0) && trace >= r(1, 1) && trace >= r(2, 2)) {
        double s = 2.0 * std::sqrt(1.0 + trace);  // 4w
        w = 0.25 * s;
        x = (r(2, 1) - r(1, 2)) / s;
        y = (r(0, 2) - r(2, 0)) / s;
        z = (r(1, 0) - r(0, 1)) / s;
    } else if (r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2)) {
        double s = 2.0 * std::sqrt(1.0 + r(0, 0) - r(1, 1) - r(2, 2));  // 4x
        x = 0.25 * s;
        w = (r(2, 1) - r(1, 2)) / s;
        y = (r(0, 1) + r(1, 0)) / s;
        z = (r(0, 2) + r(2, 0)) / s;
    } else if (r(1, 1) >= r(2, 2)) {
        double s = 2.0 * std::sqrt(1.0 + r(1, 1) - r(0, 0) - r(2, 2));  // 4y
        y = 0.25 * s;
        w = (r(0, 2) - r(2, 0)) / s;
        x = (r(0, 1) + r(1, 0)) / s;
        z = (r(1, 2) + r(2, 1)) / s;
    } else {
        double s = 2.0 * std::sqrt(1.0 + r(2, 2) - r(0, 0) - r(1, 1));  // 4z
        z = 0.25 * s;
        w = (r(1, 0) - r(0, 1)) / s;
        x = (r(0, 2) + r(2, 0)) / s;
        y = (r(1, 2) + r(2, 1)) / s;
    }
    double n = std::sqrt(x * x + y * y + z * z + w * w);
    return canonical_sign(quat(w / n, x / n, y / n, z / n));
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
