// rotation → angles → rotation for all 24 conventions, far from and close to gimbal lock.
#include <gtest/gtest.h>

#include <cmath>

#include "math/euler.hpp"
#include "math/quaternion.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

using test::ld;

// Rebuilds the rotation of the angles in long double, so that only the angles' error is
// measured, not the rounding of the rebuild.
test::LMat3 rebuild(Sequence seq, Frame frame, vec3 radians) {
    test::LMat3 r[3];
    for (int i = 0; i < 3; ++i) {
        ld s = std::sin(static_cast<ld>(radians[i])), c = std::cos(static_cast<ld>(radians[i]));
        int a = seq.axes[i], p = (a + 1) % 3, q = (a + 2) % 3;
        r[i] = test::identity_long();
        r[i][p][p] = c;
        r[i][p][q] = s;
        r[i][q][p] = -s;
        r[i][q][q] = c;
    }
    return frame == Frame::extrinsic ? test::mul(r[2], test::mul(r[1], r[0])) : test::mul(r[0], test::mul(r[1], r[2]));
}


bool in_range(Sequence seq, vec3 a) {
    bool outer = a.x > -pi && a.x <= pi && a.z > -pi && a.z <= pi;
    bool middle = seq.proper() ? a.y >= 0 && a.y <= pi : a.y >= -pi / 2 && a.y <= pi / 2;
    return outer && middle;
}

TEST(EulerProperty, RandomRotationsRoundTripInEveryConvention) {
    const uint64_t seed = 0x5eed0003;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rnd(seed);
    ld worst = 0;
    for (int i = 0; i < 100000; ++i) {
        mat3 r = rnd.rotation_matrix();
        for (Frame frame : {Frame::extrinsic, Frame::intrinsic})
            for (Sequence seq : all_sequences()) {
                EulerAngles e = matrix_to_euler(r, seq, frame);
                ld err = test::max_abs_diff<3>(rebuild(seq, frame, e.radians), r);
                worst = std::max(worst, err);
                ASSERT_TRUE(in_range(seq, e.radians)) << test::order_name(seq, frame) << " rotation " << i;
                if (!e.gimbal_lock) {
                    ASSERT_LE(err, 1e-15L) << test::order_name(seq, frame) << " rotation " << i;
                }
            }
    }
    std::printf("worst rebuild error over 100000 rotations x 24 conventions: %.3Lg\n", worst);
}

// Middle angle 1e-12 to 1e-3 rad from lock: outside the band (distance > 1e-7) the angles
// rebuild R to 1e-15; inside it the third angle is 0 and the error is at most about the
// distance to lock.
TEST(EulerProperty, CloseToGimbalLock) {
    const uint64_t seed = 0x5eed0004;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rnd(seed);
    const double tolerance = 1e-7;
    ld worst_outside = 0, worst_inside_ratio = 0;
    int inside = 0, outside = 0;
    for (int i = 0; i < 20000; ++i) {
        for (Frame frame : {Frame::extrinsic, Frame::intrinsic})
            for (Sequence seq : all_sequences()) {
                double distance = rnd.log_uniform(1e-12, 1e-3);
                double lock = seq.proper() ? (rnd.coin() ? 0.0 : pi) : (rnd.coin() ? pi / 2 : -pi / 2);
                double toward = seq.proper() ? (lock == 0.0 ? 1.0 : -1.0) : (lock > 0 ? -1.0 : 1.0);
                vec3 in(rnd.uniform(-pi, pi), lock + toward * distance, rnd.uniform(-pi, pi));
                mat3 r = euler_to_matrix(seq, frame, in, AngleUnit::radians);
                EulerAngles e = matrix_to_euler(r, seq, frame, tolerance);
                ld err = test::max_abs_diff<3>(rebuild(seq, frame, e.radians), r);
                ASSERT_TRUE(in_range(seq, e.radians)) << test::order_name(seq, frame);
                if (distance > 1.01 * tolerance) {
                    ++outside;
                    ASSERT_FALSE(e.gimbal_lock) << test::order_name(seq, frame) << " distance " << distance;
                    ASSERT_LE(err, 1e-15L) << test::order_name(seq, frame) << " distance " << distance << " iteration " << i;
                    worst_outside = std::max(worst_outside, err);
                } else if (distance < 0.99 * tolerance) {
                    ++inside;
                    ASSERT_TRUE(e.gimbal_lock) << test::order_name(seq, frame) << " distance " << distance;
                    ASSERT_EQ(e.radians.z, 0.0) << "the third written angle is 0 at lock";
                    ASSERT_LE(err, 2.2 * distance + 1e-15) << test::order_name(seq, frame) << " distance " << distance;
                    worst_inside_ratio = std::max(worst_inside_ratio, err / distance);
                }
            }
    }
    std::printf("near lock: %d outside the band, worst %.3Lg; %d inside, worst error/distance %.3Lg\n", outside,
                worst_outside, inside, worst_inside_ratio);
    EXPECT_GT(inside, 1000);
    EXPECT_GT(outside, 1000);
}

TEST(EulerProperty, ZeroToleranceSnapsOnlyAtExactLock) {
    Sequence xyz{{0, 1, 2}};
    mat3 near = euler_to_matrix(xyz, Frame::extrinsic, vec3(0.3, pi / 2 - 1e-9, 0.2), AngleUnit::radians);
    EXPECT_FALSE(matrix_to_euler(near, xyz, Frame::extrinsic, 0.0).gimbal_lock);
    EXPECT_TRUE(matrix_to_euler(near, xyz, Frame::extrinsic, 1e-7).gimbal_lock);
    mat3 at = euler_to_matrix(xyz, Frame::extrinsic, vec3(30, 90, 10), AngleUnit::degrees);
    EXPECT_TRUE(matrix_to_euler(at, xyz, Frame::extrinsic, 0.0).gimbal_lock);
}

}  // namespace
}  // namespace shrt
