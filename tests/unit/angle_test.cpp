#include <gtest/gtest.h>

#include <cmath>

#include "math/angle.hpp"

namespace shrt {
namespace {

TEST(SinCosDegrees, MultiplesOf90AreExact) {
    struct Case { double deg, sin, cos; };
    const Case cases[] = {{0, 0, 1},     {90, 1, 0},    {180, 0, -1},  {270, -1, 0}, {360, 0, 1},
                          {-90, -1, 0},  {-180, 0, -1}, {-270, 1, 0},  {450, 1, 0},  {-450, -1, 0},
                          {720, 0, 1},   {1e6 * 90, 0, 1}};
    for (const Case& c : cases) {
        SinCos sc = sincos_degrees(c.deg);
        EXPECT_EQ(sc.sin, c.sin) << c.deg;
        EXPECT_EQ(sc.cos, c.cos) << c.deg;
    }
}

TEST(SinCosDegrees, KeepsTheSymmetriesOfTheCircle) {
    for (double d = -720; d <= 720; d += 7.5) {
        SinCos a = sincos_degrees(d), b = sincos_degrees(90 - d), c = sincos_degrees(-d);
        EXPECT_EQ(a.sin, b.cos) << d;  // sin d = cos(90 − d), bit for bit
        EXPECT_EQ(a.sin, -c.sin) << d;
        EXPECT_EQ(a.cos, c.cos) << d;
        // Reference in long double on the exactly reduced angle: d·π/180 in double is
        // itself off by up to 1e-15 for |d| near 720, which is what the reduction avoids.
        long double rad = static_cast<long double>(std::fmod(d, 360.0)) * (3.141592653589793238462643383279503L / 180);
        EXPECT_NEAR(a.sin, static_cast<double>(std::sin(rad)), 2e-16) << d;
        EXPECT_NEAR(a.cos, static_cast<double>(std::cos(rad)), 2e-16) << d;
    }
}

TEST(SinCosDegrees, NonFiniteGivesNaN) {
    EXPECT_TRUE(std::isnan(sincos_degrees(INFINITY).sin));
    EXPECT_TRUE(std::isnan(sincos_degrees(NAN).cos));
}

TEST(AngleConversion, RightAnglesComeBackWhole) {
    EXPECT_EQ(radians_to_degrees(std::atan2(1.0, 0.0)), 90.0);
    EXPECT_EQ(radians_to_degrees(std::atan2(-1.0, 0.0)), -90.0);
    EXPECT_EQ(radians_to_degrees(std::atan2(0.0, -1.0)), 180.0);
    EXPECT_EQ(radians_to_degrees(std::atan2(1.0, 1.0)), 45.0);
    EXPECT_EQ(radians_to_degrees(pi), 180.0);
}

TEST(WrapPi, MapsIntoHalfOpenInterval) {
    EXPECT_EQ(wrap_pi(-pi), pi);
    EXPECT_EQ(wrap_pi(pi), pi);
    EXPECT_EQ(wrap_pi(0.5), 0.5);
    EXPECT_NEAR(wrap_pi(3 * pi), pi, 1e-15);
    EXPECT_NEAR(wrap_pi(-1.5 * pi), 0.5 * pi, 1e-15);
    EXPECT_GT(wrap_pi(-pi), 0);
}

}  // namespace
}  // namespace shrt
