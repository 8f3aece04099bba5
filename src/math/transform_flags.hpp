// Named properties of a decomposition (CONVENTIONS §3.8), as reported in `flags`.
#pragma once

#include <string>
#include <vector>

#include "math/decompose.hpp"

namespace shrt {

struct Tolerances {
    double shear = 1e-6;          // max(|hxy|, |hxz|, |hyz|) above this is shear
    double uniform_scale = 1e-6;  // max|s| − min|s| <= this × max|s| is uniform
};

bool has_shear(const Shear& h, double tolerance);
double max_abs_shear(const Shear& h);
bool is_uniform_scale(const vec3& scale, double relative_tolerance);

// Flag names in the order of CLI.md: shear, reflection, gimbal_lock,
// non_uniform_scale, singular, non_affine.
std::vector<std::string> transform_flags(const Decomposition& d, const Tolerances& tol, bool gimbal_lock);

}  // namespace shrt
