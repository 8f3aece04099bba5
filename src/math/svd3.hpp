// Singular value decomposition of a 3×3 matrix, A = U·Σ·Vᵀ, with U and V proper rotations
// and any reflection carried by Σ: what splitting a sheared node into TRS nodes needs
// (T·A = T·R(U)·S(Σ) · R(Vᵀ)).
#pragma once

#include "math/types.hpp"

namespace shrt {

struct Svd3 {
    mat3 u{1.0};      // det +1
    vec3 sigma{0.0};  // in the order of A's axes; the smallest is < 0 exactly when det A < 0
    mat3 v{1.0};      // det +1
};

// One-sided Jacobi (Hestenes): plane rotations orthogonalise the columns of A·V until every
// pair is orthogonal to working precision, which gives singular values to high relative
// accuracy (Demmel and Veselić, SIAM J. Matrix Anal. Appl. 13, 1992).
Svd3 svd3(const mat3& a);

}  // namespace shrt
