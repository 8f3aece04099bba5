// Angle units and trigonometry that is exact where a person expects it to be.
#pragma once

namespace shrt {

enum class AngleUnit { degrees, radians };

inline constexpr double pi = 3.141592653589793238462643383279502884;

double degrees_to_radians(double degrees);
double radians_to_degrees(double radians);

struct SinCos {
    double sin;
    double cos;
};

// sin and cos of an angle in degrees. The argument is reduced exactly (fmod is exact) to
// [-45°, 45°] before conversion, so multiples of 90° give exact 0 and ±1 and the results
// keep the symmetries of the circle: Rx(90°) built from it has no 6e-17 residue.
SinCos sincos_degrees(double degrees);

SinCos sincos_radians(double radians);

inline SinCos sincos(double angle, AngleUnit unit) {
    return unit == AngleUnit::degrees ? sincos_degrees(angle) : sincos_radians(angle);
}

// Wraps an angle in radians into (-pi, pi].
double wrap_pi(double radians);

}  // namespace shrt
