// Double-precision GLM types used throughout shrt (CONVENTIONS §1: column vectors,
// column-major storage, m[c][r]). float32 only appears at the file-format edges.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <glm/gtc/quaternion.hpp>

namespace shrt {

using vec3 = glm::dvec3;
using vec4 = glm::dvec4;
using mat3 = glm::dmat3;
using mat4 = glm::dmat4;
using quat = glm::dquat;  // glm stores x, y, z, w; its constructor takes (w, x, y, z)

// Unit upper-triangular shear H = [[1, xy, xz], [0, 1, yz], [0, 0, 1]] (CONVENTIONS §2).
struct Shear {
    double xy = 0.0;
    double xz = 0.0;
    double yz = 0.0;
    friend bool operator==(const Shear&, const Shear&) = default;
};

}  // namespace shrt
