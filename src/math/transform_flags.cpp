#include "math/transform_flags.hpp"

#include <algorithm>
#include <cmath>

namespace shrt {

double max_abs_shear(const Shear& h) {
    return std::max({std::fabs(h.xy), std::fabs(h.xz), std::fabs(h.yz)});
}

bool has_shear(const Shear& h, double tolerance) { return max_abs_shear(h) > tolerance; }

bool is_uniform_scale(const vec3& s, double relative_tolerance) {
    vec3 a = glm::abs(s);
    double hi = std::max({a.x, a.y, a.z});
    double lo = std::min({a.x, a.y, a.z});
    return hi - lo <= relative_tolerance * hi;
}

std::vector<std::string> transform_flags(const Decomposition& d, const Tolerances& tol, bool gimbal_lock) {
    std::vector<std::string> flags;
    if (!d.affine) {
        flags.emplace_back("non_affine");
        return flags;
    }
    if (has_shear(d.shear, tol.shear)) flags.emplace_back("shear");
    if (d.reflection) flags.emplace_back("reflection");
    if (gimbal_lock) flags.emplace_back("gimbal_lock");
    if (!is_uniform_scale(d.scale, tol.uniform_scale)) flags.emplace_back("non_uniform_scale");
    if (d.singular) flags.emplace_back("singular");
    return flags;
}

}  // namespace shrt
