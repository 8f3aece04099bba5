#include "math/normal_matrix.hpp"

#include <cmath>

#include "math/decompose.hpp"

namespace shrt {

mat3 cofactor(const mat3& a) {
    return mat3(glm::cross(a[1], a[2]), glm::cross(a[2], a[0]), glm::cross(a[0], a[1]));
}

mat3 normal_matrix(const mat3& a) {
    mat3 c = cofactor(a);
    return determinant3(a) < 0.0 ? -c : c;
}

bool transform_normal(const mat3& n_matrix, vec3& n) {
    vec3 v = n_matrix * n;
    double len = glm::length(v);
    if (!(len > 0.0) || !std::isfinite(len)) return false;
    n = v / len;
    return true;
}

bool transform_tangent(const mat3& a, double det_a, vec4& t) {
    vec3 v = a * vec3(t);
    double len = glm::length(v);
    if (!(len > 0.0) || !std::isfinite(len)) return false;
    t = vec4(v / len, det_a < 0.0 ? -t.w : t.w);
    return true;
}

}  // namespace shrt
