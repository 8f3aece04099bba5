// Named properties of a decomposition (CONVENTIONS §3.8), as reported in `flags`.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "math/decompose.hpp"

namespace shrt {

struct Tolerances {
    double shear = 1e-6;          // max(|hxy|, |hxz|, |hyz|) above this is shear
    double uniform_scale = 1e-6;  // max|s| − min|s| <= this × max|s| is uniform
};

bool has_shear(const Shear& h, double tolerance);
// Every element a finite number.
bool is_finite(const mat4& m);
double max_abs_shear(const Shear& h);
bool is_uniform_scale(const vec3& scale, double relative_tolerance);

// The flags of one decomposition, in the order of CLI.md. A set of bits: reports hold one
// per node and make one for every node they write.
class FlagSet {
public:
    enum Flag : uint8_t { shear, reflection, gimbal_lock, non_uniform_scale, singular, non_affine, count };
    void add(Flag f) { bits_ = static_cast<uint8_t>(bits_ | (1u << f)); }
    bool has(Flag f) const { return (bits_ >> f) & 1u; }
    bool empty() const { return bits_ == 0; }
    // f(name) for each flag present, in order.
    template <class F>
    void for_each_name(F&& f) const {
        for (int i = 0; i < count; ++i)
            if (has(static_cast<Flag>(i))) f(flag_name(static_cast<Flag>(i)));
    }
    static std::string_view flag_name(Flag f);
    friend bool operator==(const FlagSet&, const FlagSet&) = default;

private:
    uint8_t bits_ = 0;
};

FlagSet transform_flag_set(const Decomposition& d, const Tolerances& tol, bool gimbal_lock);

// The names: shear, reflection, gimbal_lock, non_uniform_scale, singular, non_affine.
std::vector<std::string> transform_flags(const Decomposition& d, const Tolerances& tol, bool gimbal_lock);

}  // namespace shrt
