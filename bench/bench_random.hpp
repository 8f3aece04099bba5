// Random inputs shared by the benchmarks. The uniform draws are built from raw
// mt19937_64 bits, whose sequence the standard fixes, rather than from <random>'s
// distributions, whose output differs between standard libraries: a printed seed then
// names the same inputs everywhere (up to the last bits of libm's sin and cos).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

namespace bench {

class Random {
public:
    explicit Random(std::uint64_t seed) : engine_(seed) {}

    // Uniform in [0, 1).
    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
    double log_uniform(double lo, double hi) {
        return std::exp(uniform(std::log(lo), std::log(hi)));
    }
    int index(int n) { return static_cast<int>(uniform() * n); }
    bool chance(double p) { return uniform() < p; }

    // Uniform on SO(3): Shoemake's uniform unit quaternion ("Uniform random rotations",
    // Graphics Gems III).
    glm::dmat3 rotation() {
        constexpr double two_pi = 6.283185307179586476925286766559;
        double u1 = uniform(), u2 = two_pi * uniform(), u3 = two_pi * uniform();
        double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
        glm::dquat q(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
        return glm::mat3_cast(q);
    }

private:
    std::mt19937_64 engine_;
};

}  // namespace bench
