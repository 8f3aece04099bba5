#include <gtest/gtest.h>

#include "math/euler.hpp"
#include "math/quaternion.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

TEST(Quaternion, IdentityAndHalfTurns) {
    EXPECT_EQ(quaternion_from_matrix(mat3(1)), quat(1, 0, 0, 0));
    EXPECT_EQ(quaternion_from_matrix(mat3(1, 0, 0, 0, -1, 0, 0, 0, -1)), quat(0, 1, 0, 0));  // Rx(180°)
    EXPECT_EQ(quaternion_from_matrix(mat3(-1, 0, 0, 0, 1, 0, 0, 0, -1)), quat(0, 0, 1, 0));  // Ry(180°)
    EXPECT_EQ(quaternion_from_matrix(mat3(-1, 0, 0, 0, -1, 0, 0, 0, 1)), quat(0, 0, 0, 1));  // Rz(180°)
}

TEST(Quaternion, CanonicalSign) {
    EXPECT_EQ(canonical_sign(quat(-0.5, 0.5, 0.5, 0.5)), quat(0.5, -0.5, -0.5, -0.5));
    EXPECT_EQ(canonical_sign(quat(0, -1, 0, 0)), quat(0, 1, 0, 0));
    EXPECT_EQ(canonical_sign(quat(0, 0, -0.6, 0.8)), quat(0, 0, 0.6, -0.8));
    quat z = canonical_sign(quat(1, -0.0, -0.0, -0.0));
    EXPECT_FALSE(std::signbit(z.x));  // -0 printed as 0
}

TEST(Quaternion, RightAngleAboutZ) {
    mat3 r = euler_to_matrix(Sequence{{0, 1, 2}}, Frame::extrinsic, vec3(0, 0, 90), AngleUnit::degrees);
    quat q = quaternion_from_matrix(r);
    EXPECT_EQ(q.x, 0);
    EXPECT_EQ(q.y, 0);
    EXPECT_NEAR(q.z, std::sqrt(0.5), 1.2e-16);  // within one ulp
    EXPECT_NEAR(q.w, std::sqrt(0.5), 1.2e-16);
}

TEST(Quaternion, UnnormalisedInputGivesExactQuarterTurn) {
    EXPECT_EQ(matrix_from_quaternion(quat(1, 0, 0, 1)), mat3(0, 1, 0, -1, 0, 0, 0, 0, 1));  // (x,y,z,w) = (0,0,1,1)
    EXPECT_EQ(matrix_from_quaternion(quat(2, 0, 0, 0)), mat3(1));
    EXPECT_EQ(matrix_from_quaternion(quat(0, 0, 3, 0)), mat3(-1, 0, 0, 0, 1, 0, 0, 0, -1));  // Ry(180°)
}

TEST(Quaternion, RoundTripsRandomRotations) {
    const uint64_t seed = 20261213;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rnd(seed);
    for (int i = 0; i < 100000; ++i) {
        quat q = canonical_sign(rnd.rotation());
        mat3 r = matrix_from_quaternion(q);
        quat back = quaternion_from_matrix(r);
        ASSERT_GE(back.w, 0.0);
        ASSERT_NEAR(glm::length(back), 1.0, 3e-16);
        // Near w = 0 the sign is canonicalised on a tiny w; compare up to sign there.
        double d = std::fabs(glm::dot(back, q));
        ASSERT_NEAR(d, 1.0, 1e-15) << i;
        ASSERT_LE(test::max_abs_diff<3>(matrix_from_quaternion(back), r), 2e-15) << i;  // two conversions
    }
}

}  // namespace
}  // namespace shrt
