// Euler angles at right angles, in all 24 conventions (CONVENTIONS §4).
#include <gtest/gtest.h>

#include <cmath>

#include "math/euler.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {


TEST(EulerNames, ParseAndPrint) {
    EXPECT_EQ(all_sequences().size(), 12u);
    for (Sequence s : all_sequences()) EXPECT_EQ(parse_sequence(sequence_name(s)), s);
    EXPECT_EQ(parse_sequence("ZyX"), (Sequence{{2, 1, 0}}));
    EXPECT_FALSE(parse_sequence("xxy"));
    EXPECT_FALSE(parse_sequence("xyw"));
    EXPECT_FALSE(parse_sequence("xy"));
    EXPECT_FALSE(parse_sequence("xyzx"));
}

TEST(EulerExact, ElementaryRotationsAreRightHanded) {
    // Rz(90°) turns x into y, Rx(90°) turns y into z, Ry(90°) turns z into x.
    EXPECT_EQ(axis_rotation(2, sincos_degrees(90)) * vec3(1, 0, 0), vec3(0, 1, 0));
    EXPECT_EQ(axis_rotation(0, sincos_degrees(90)) * vec3(0, 1, 0), vec3(0, 0, 1));
    EXPECT_EQ(axis_rotation(1, sincos_degrees(90)) * vec3(0, 0, 1), vec3(1, 0, 0));
}

TEST(EulerExact, FrameMeansOrderOfProduct) {
    Sequence xyz{{0, 1, 2}}, zyx{{2, 1, 0}};
    vec3 a(10, 20, 30);
    mat3 rx = axis_rotation(0, sincos_degrees(10)), ry = axis_rotation(1, sincos_degrees(20)),
         rz = axis_rotation(2, sincos_degrees(30));
    EXPECT_EQ(euler_to_matrix(xyz, Frame::extrinsic, a, AngleUnit::degrees), rz * ry * rx);
    EXPECT_EQ(euler_to_matrix(xyz, Frame::intrinsic, a, AngleUnit::degrees), rx * ry * rz);
    // Extrinsic xyz (α, β, γ) is intrinsic zyx (γ, β, α).
    EXPECT_EQ(euler_to_matrix(xyz, Frame::extrinsic, a, AngleUnit::degrees),
              euler_to_matrix(zyx, Frame::intrinsic, vec3(30, 20, 10), AngleUnit::degrees));
}

// Every rotation by 0°, ±90° or 180° about one axis, in every convention, comes back as
// angles that are whole multiples of 90° and rebuild the matrix exactly.
TEST(EulerExact, RightAngleRotationsRoundTripExactly) {
    const double angles[] = {0, 90, -90, 180};
    for (Frame frame : {Frame::extrinsic, Frame::intrinsic})
        for (Sequence seq : all_sequences())
            for (int slot = 0; slot < 3; ++slot)
                for (double deg : angles) {
                    vec3 in(0);
                    in[slot] = deg;
                    mat3 r = euler_to_matrix(seq, frame, in, AngleUnit::degrees);
                    EulerAngles e = matrix_to_euler(r, seq, frame);
                    vec3 out(radians_to_degrees(e.radians.x), radians_to_degrees(e.radians.y),
                             radians_to_degrees(e.radians.z));
                    std::string where = test::order_name(seq, frame) + " slot " + std::to_string(slot) + " " + std::to_string(deg);
                    for (int i = 0; i < 3; ++i) {
                        EXPECT_EQ(std::fmod(out[i], 90.0), 0.0) << where << " angle " << i << " = " << out[i];
                        EXPECT_GT(out[i], -180.0) << where;
                        EXPECT_LE(out[i], 180.0) << where;
                    }
                    EXPECT_EQ(euler_to_matrix(seq, frame, out, AngleUnit::degrees), r) << where;
                    // A right angle about the middle axis of a Tait-Bryan sequence, or none
                    // or a half turn about it for a proper one, is gimbal lock.
                    double middle = std::fabs(out[1]);
                    bool lock = seq.proper() ? (middle == 0 || middle == 180) : middle == 90;
                    EXPECT_EQ(e.gimbal_lock, lock) << where;
                    if (e.gimbal_lock) {
                        EXPECT_EQ(out[2], 0) << where << ": third angle is 0 at lock";
                    }
                }
}

TEST(EulerExact, CanonicalRanges) {
    Sequence xyz{{0, 1, 2}}, zxz{{2, 0, 2}};
    // Ry(180°) has no xyz form with |β| <= 90° but (180°, 0°, 180°).
    EulerAngles e = matrix_to_euler(axis_rotation(1, sincos_degrees(180)), xyz, Frame::extrinsic);
    EXPECT_EQ(radians_to_degrees(e.radians.x), 180);
    EXPECT_EQ(radians_to_degrees(e.radians.y), 0);
    EXPECT_EQ(radians_to_degrees(e.radians.z), 180);
    // Proper Euler: middle angle in [0°, 180°].
    mat3 r = euler_to_matrix(zxz, Frame::extrinsic, vec3(10, -40, 20), AngleUnit::degrees);
    EulerAngles p = matrix_to_euler(r, zxz, Frame::extrinsic);
    EXPECT_NEAR(radians_to_degrees(p.radians.x), -170, 1e-12);
    EXPECT_NEAR(radians_to_degrees(p.radians.y), 40, 1e-12);
    EXPECT_NEAR(radians_to_degrees(p.radians.z), -160, 1e-12);
}

// Values cross-checked against SciPy's Rotation.from_euler/as_euler, whose lower-case
// sequences are extrinsic and upper-case intrinsic.
TEST(EulerExact, AgreesWithScipyConventions) {
    // R.from_euler('xyz', [10, 20, 30], degrees=True).as_matrix()[0] = [0.81379768, -0.44096961, 0.37852231]
    mat3 r = euler_to_matrix(Sequence{{0, 1, 2}}, Frame::extrinsic, vec3(10, 20, 30), AngleUnit::degrees);
    EXPECT_NEAR(r[0][0], 0.81379768, 1e-8);
    EXPECT_NEAR(r[1][0], -0.44096961, 1e-8);
    EXPECT_NEAR(r[2][0], 0.37852231, 1e-8);
    // R.from_euler('XYZ', [10, 20, 30], degrees=True).as_matrix()[0] = [0.81379768, -0.46984631, 0.34202014]
    mat3 ri = euler_to_matrix(Sequence{{0, 1, 2}}, Frame::intrinsic, vec3(10, 20, 30), AngleUnit::degrees);
    EXPECT_NEAR(ri[0][0], 0.81379768, 1e-8);
    EXPECT_NEAR(ri[1][0], -0.46984631, 1e-8);
    EXPECT_NEAR(ri[2][0], 0.34202014, 1e-8);
}

}  // namespace
}  // namespace shrt
