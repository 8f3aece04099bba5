// Normals and tangents under a linear map (CONVENTIONS §5).
#pragma once

#include "math/types.hpp"

namespace shrt {

// A normal is unit length when | |n| − 1 | is at most this (CLI.md, non-unit-normal).
inline constexpr double kNormalTolerance = 1e-3;

// cof(A) = det(A)·A⁻ᵀ, built from cross products of A's columns: no division, defined
// for singular A, and cross(A·u, A·v) = cof(A)·cross(u, v) for all u, v.
mat3 cofactor(const mat3& a);

// N = sign(det A)·cof(A) = |det A|·A⁻ᵀ: points normals the way the inverse transpose
// does (CONVENTIONS §5). For singular A (det 0) it is cof(A).
mat3 normal_matrix(const mat3& a);

// n' = normalize(N·n). Returns false, leaving n unchanged, when N·n has zero length.
bool transform_normal(const mat3& normal_matrix, vec3& n);

// TANGENT: xyz' = normalize(A·xyz), w' = w·sign(det A). Returns false, leaving t
// unchanged, when A·xyz has zero length.
bool transform_tangent(const mat3& a, double det_a, vec4& t);

}  // namespace shrt
