#include "math/compose.hpp"

namespace shrt {

mat3 shear_matrix(const Shear& h) {
    mat3 m(1.0);
    m[1][0] = h.xy;  // column 1, row 0
    m[2][0] = h.xz;
    m[2][1] = h.yz;
    return m;
}

mat3 compose_linear(const mat3& rotation, const Shear& h, const vec3& s) {
    // Column j of H·S is s_j times column j of H; no full products needed.
    mat3 hs(0.0);
    hs[0] = vec3(s.x, 0.0, 0.0);
    hs[1] = vec3(h.xy * s.y, s.y, 0.0);
    hs[2] = vec3(h.xz * s.z, h.yz * s.z, s.z);
    return rotation * hs;
}

mat4 compose(const vec3& translation, const mat3& rotation, const Shear& shear, const vec3& scale) {
    return affine(compose_linear(rotation, shear, scale), translation);
}

}  // namespace shrt
