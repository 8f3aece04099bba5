#include "math/svd3.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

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

    // Columns of W are U's columns scaled by σ; sort by σ descending.
    int order[3] = {0, 1, 2};
    vec3 norms(glm::length(w[0]), glm::length(w[1]), glm::length(w[2]));
    std::sort(order, order + 3, [&](int i, int j) { return norms[i] > norms[j]; });
    Svd3 out;
    mat3 u(0.0);
    for (int k = 0; k < 3; ++k) {
        out.sigma[k] = norms[order[k]];
        out.v[k] = v[order[k]];
        u[k] = w[order[k]];
    }
    // Normalise U's columns; columns of a zero σ are completed from the others, which the
    // QR of U does with the rules of decompose (CONVENTIONS §3.5).
    const double tiny = 1e-300;
    for (int k = 0; k < 3; ++k) u[k] = out.sigma[k] > tiny ? u[k] / out.sigma[k] : vec3(0.0);
    QrDecomposition qr = qr_decompose(u);
    out.u = qr.q;
    for (int k = 0; k < 3; ++k)
        if (out.sigma[k] > tiny && glm::dot(out.u[k], u[k]) < 0.0) out.u[k] = -out.u[k];

    // Make U and V rotations; the sign goes to the smallest singular value.
    if (determinant3(out.u) < 0.0) {
        out.u[2] = -out.u[2];
        out.sigma[2] = -out.sigma[2];
    }
    if (determinant3(out.v) < 0.0) {
        out.v[2] = -out.v[2];
        out.sigma[2] = -out.sigma[2];
    }
    return out;
}

}  // namespace shrt
