#include "math/svd3.hpp"

#include <cmath>
#include <limits>

#include "math/decompose.hpp"

namespace shrt {

Svd3 svd3(const mat3& a) {
    mat3 w = a;
    mat3 v(1.0);
    const double eps = std::numeric_limits<double>::epsilon();
    for (int sweep = 0; sweep < 60; ++sweep) {
        bool rotated = false;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                double alpha = glm::dot(w[p], w[p]), beta = glm::dot(w[q], w[q]), gamma = glm::dot(w[p], w[q]);
                if (gamma == 0.0 || std::fabs(gamma) <= eps * std::sqrt(alpha) * std::sqrt(beta)) continue;
                rotated = true;
                double zeta = (beta - alpha) / (2.0 * gamma);
                double t = std::copysign(1.0, zeta) / (std::fabs(zeta) + std::hypot(1.0, zeta));
                double c = 1.0 / std::hypot(1.0, t), s = c * t;
                vec3 wp = w[p], vp = v[p];
                w[p] = c * wp - s * w[q];
                w[q] = s * wp + c * w[q];
                v[p] = c * vp - s * v[q];
                v[q] = s * vp + c * v[q];
            }
        if (!rotated) break;
    }

    // Columns of W are U's columns scaled by σ. They stay in the order of A's axes (no
    // sorting), so a shear in the xy plane splits into rotations about z alone.
    Svd3 out;
    out.v = v;
    mat3 u(0.0);
    const double tiny = 1e-300;
    for (int k = 0; k < 3; ++k) {
        out.sigma[k] = glm::length(w[k]);
        u[k] = out.sigma[k] > tiny ? w[k] / out.sigma[k] : vec3(0.0);
    }
    // Columns of a zero σ are completed from the others by the QR of U, with the rules of
    // decompose (CONVENTIONS §3.5); U's known columns are orthonormal, so QR keeps them.
    out.u = qr_decompose(u).q;

    // Make U and V rotations; a sign goes to the smallest singular value.
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (out.sigma[i] < out.sigma[k]) k = i;
    if (determinant3(out.u) < 0.0) {
        out.u[k] = -out.u[k];
        out.sigma[k] = -out.sigma[k];
    }
    if (determinant3(out.v) < 0.0) {
        out.v[k] = -out.v[k];
        out.sigma[k] = -out.sigma[k];
    }
    return out;
}

}  // namespace shrt
