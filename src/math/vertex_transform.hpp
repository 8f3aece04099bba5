// Vertex data under an affine transform M = [A t; 0 1] (CONVENTIONS §5), on flat arrays of
// `count × components` doubles as accessors hold them. Every element is read into a local
// copy before it is written, so no component is computed from one already overwritten.
#pragma once

#include <cstddef>
#include <vector>

#include "math/types.hpp"

namespace shrt {

// The parts of M each attribute needs, computed once.
struct VertexTransform {
    mat4 m{1.0};
    mat3 a{1.0};       // linear part
    mat3 normal{1.0};  // sign(det A)·cof(A)
    double det = 1.0;
};
VertexTransform vertex_transform(const mat4& m);

// p' = M·p (VEC3).
void transform_positions(const VertexTransform& t, std::vector<double>& values);

// Morph-target position deltas: d' = A·d, no translation.
void transform_position_deltas(const VertexTransform& t, std::vector<double>& values);

// n' = normalize(N·n) (VEC3). Returns how many normals mapped to zero length and were
// left as they were.
size_t transform_normals(const VertexTransform& t, std::vector<double>& values);

// xyz' = normalize(A·xyz), w' = w·sign(det A) (VEC4). Returns how many were left as they
// were because A·xyz has zero length.
size_t transform_tangents(const VertexTransform& t, std::vector<double>& values);

// Morph-target normal deltas, scaled by the base normal's own factor: Δn' = N·Δn / |N·n|,
// so that n' + Δn' points along N·(n + Δn). `base` holds the primitive's normals (VEC3),
// one per delta. Deltas whose base maps to zero length are left as they were (counted).
size_t transform_normal_deltas(const VertexTransform& t, const std::vector<double>& base, std::vector<double>& deltas);

// Morph-target tangent deltas (VEC3): Δt' = A·Δt / |A·t|, `base` the TANGENT values (VEC4).
size_t transform_tangent_deltas(const VertexTransform& t, const std::vector<double>& base, std::vector<double>& deltas);

}  // namespace shrt
