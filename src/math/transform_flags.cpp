#include "math/transform_flags.hpp"

#include <algorithm>
#include <cmath>

namespace shrt {

double max_abs_shear(const Shear& h) {
    return std::max({std::fabs(h.xy), std::fabs(h.xz), std::fabs(h.yz)});
}

bool is_finite(const mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

bool has_shear(const Shear& h, double tolerance) { return max_abs_shear(h) > tolerance; }

bool is_uniform_scale(const vec3& s, double relative_tolerance) {
    vec3 a = glm::abs(s);
    double hi = std::max({a.x, a.y, a.z});
    double lo = std::min({a.x, a.y, a.z});
    return hi - lo <= relative_tolerance * hi;
}

std::string_view FlagSet::flag_name(Flag f) {
    static constexpr std::string_view names[] = {"shear", "reflection", "gimbal_lock", "non_uniform_scale",
                                                 "singular", "non_affine"};
    return names[f];
}

FlagSet transform_flag_set(const Decomposition& d, const Tolerances& tol, bool gimbal_lock) {
    FlagSet flags;
    if (!d.affine) {
        flags.add(FlagSet::non_affine);
        return flags;
    }
    if (has_shear(d.shear, tol.shear)) flags.add(FlagSet::shear);
    if (d.reflection) flags.add(FlagSet::reflection);
    if (gimbal_lock) flags.add(FlagSet::gimbal_lock);
    if (!is_uniform_scale(d.scale, tol.uniform_scale)) flags.add(FlagSet::non_uniform_scale);
    if (d.singular) flags.add(FlagSet::singular);
    return flags;
}

std::vector<std::string> transform_flags(const Decomposition& d, const Tolerances& tol, bool gimbal_lock) {
    std::vector<std::string> names;
    transform_flag_set(d, tol, gimbal_lock).for_each_name([&](std::string_view n) { names.emplace_back(n); });
    return names;
}

}  // namespace shrt
