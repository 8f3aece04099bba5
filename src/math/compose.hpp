// Composition M = T·R·H·S (CONVENTIONS §2).
#pragma once

#include "math/types.hpp"

namespace shrt {

mat3 shear_matrix(const Shear& h);

// A = R·H·S, the linear part.
mat3 compose_linear(const mat3& rotation, const Shear& shear, const vec3& scale);

mat4 compose(const vec3& translation, const mat3& rotation, const Shear& shear, const vec3& scale);

inline mat3 linear_part(const mat4& m) { return mat3(m); }
inline vec3 translation_part(const mat4& m) { return vec3(m[3]); }
// Bottom row exactly (0, 0, 0, 1).
inline bool is_affine(const mat4& m) { return m[0][3] == 0.0 && m[1][3] == 0.0 && m[2][3] == 0.0 && m[3][3] == 1.0; }
inline mat4 affine(const mat3& linear, const vec3& translation) {
    mat4 m(linear);
    m[3] = vec4(translation, 1.0);
    return m;
}

}  // namespace shrt
