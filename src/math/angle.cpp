#include "math/angle.hpp"

#include <cmath>

namespace shrt {

double degrees_to_radians(double degrees) { return degrees * (pi / 180.0); }

double radians_to_degrees(double radians) {
    // Dividing by the double nearest pi/180 rounds atan2(1, 0) to exactly 90, which
    // multiplying by 180/pi does not always do.
    return radians / (pi / 180.0);
}

SinCos sincos_degrees(double degrees) {
    if (!std::isfinite(degrees)) return {NAN, NAN};
    double r = std::fmod(degrees, 360.0);  // exact
    if (r > 180.0) r -= 360.0;             // exact: both in [180, 360)
    if (r <= -180.0) r += 360.0;
    // r in (-180, 180]; fold to [-45, 45] around the nearest multiple of 90.
    int quadrant = static_cast<int>(std::nearbyint(r / 90.0));  // -2..2
    double rest = r - 90.0 * quadrant;                           // exact (Sterbenz)
    double s = std::sin(degrees_to_radians(rest));
    double c = std::cos(degrees_to_radians(rest));
    if (rest == 0.0) {
        s = 0.0;
        c = 1.0;
    } else if (std::fabs(rest) == 45.0) {  // sin 45° = cos 45°, correctly rounded
        c = std::sqrt(0.5);
        s = std::copysign(c, rest);
    }
    switch ((quadrant % 4 + 4) % 4) {
        case 0: return {s, c};
        case 1: return {c, -s};
        case 2: return {-s, -c};
        default: return {-c, s};
    }
}

SinCos sincos_radians(double radians) { return {std::sin(radians), std::cos(radians)}; }

double wrap_pi(double radians) {
    if (radians > pi || radians <= -pi) {
        radians = std::remainder(radians, 2.0 * pi);
        if (radians <= -pi) radians += 2.0 * pi;
    }
    return radians;
}

}  // namespace shrt
