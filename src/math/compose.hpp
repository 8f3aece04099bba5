// Composition M = T·R·H·S (CONVENTIONS §2).
#pragma once

#include "math/types.hpp"

namespace shrt {

mat3 shear_matrix(const Shear& h);

// A = R·H·S, the linear part.
mat3 compose_linear(const mat3& rotation, const Shear& shear, const vec3& scale);

mat4 compose(const vec3& translation, const mat3& rotation, const Shear& shear, const vec3& scale);

mat3 linear_part(const mat4& m);
vec3 translation_part(const mat4& m);
mat4 affine(const mat3& linear, const vec3& translation);

}  // namespace shrt
