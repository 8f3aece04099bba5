#include <gtest/gtest.h>

#include "math/compose.hpp"
#include "math/decompose.hpp"
#include "math/quaternion.hpp"
#include "math/svd3.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

using test::ld;

void expect_rotation(const mat3& r, const char* what, int i) {
    test::LMat3 l = test::to_long(r);
    ASSERT_LE(test::max_abs_diff<3>(test::mul(test::transpose(l), l), test::identity_long()), 4e-15L) << what << " " << i;
    ASSERT_NEAR(determinant3(r), 1.0, 4e-15) << what << " " << i;
}

TEST(Svd3, DiagonalAndMirror) {
    Svd3 s = svd3(mat3(2, 0, 0, 0, 3, 0, 0, 0, -1));
    EXPECT_EQ(s.sigma, vec3(2, 3, -1));  // axes keep their order
    EXPECT_EQ(s.u, mat3(1));
    EXPECT_EQ(s.v, mat3(1));
    expect_rotation(s.u, "u", 0);
    expect_rotation(s.v, "v", 0);
}

TEST(Svd3, ReconstructsRandomShearedMatrices) {
    const uint64_t seed = 0x5eed0007;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rnd(seed);
    ld worst = 0;
    for (int i = 0; i < 20000; ++i) {
        vec3 s(rnd.log_uniform(1e-3, 1e3), rnd.log_uniform(1e-3, 1e3), rnd.log_uniform(1e-3, 1e3));
        if (rnd.coin()) s.y = -s.y;
        mat3 a = compose_linear(rnd.rotation_matrix(), Shear{rnd.uniform(-2, 2), rnd.uniform(-2, 2), rnd.uniform(-2, 2)}, s);
        Svd3 d = svd3(a);
        expect_rotation(d.u, "u", i);
        expect_rotation(d.v, "v", i);
        int negative = (d.sigma.x < 0) + (d.sigma.y < 0) + (d.sigma.z < 0);
        ASSERT_EQ(negative, determinant3(a) < 0 ? 1 : 0) << i;
        test::LMat3 us = test::to_long(d.u);
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r) us[c][r] *= d.sigma[c];
        ld err = test::max_abs_diff<3>(test::mul(us, test::transpose(test::to_long(d.v))), a) / test::max_abs<3>(a);
        worst = std::max(worst, err);
        ASSERT_LE(err, 1e-14L) << i;
    }
    std::printf("svd3 worst relative reconstruction %.3Lg\n", worst);
}

TEST(Svd3, ShearInAPlaneRotatesOnlyInThatPlane) {
    Svd3 s = svd3(mat3(1, 0, 0, 0.5, 1, 0, 0, 0, 1));  // hxy = 0.5
    EXPECT_EQ(s.u[2], vec3(0, 0, 1));
    EXPECT_EQ(s.v[2], vec3(0, 0, 1));
    EXPECT_EQ(s.sigma.z, 1);
    EXPECT_NEAR(s.sigma.x * s.sigma.y, 1.0, 1e-15);  // det 1
}

TEST(Svd3, SingularMatrix) {
    Svd3 s = svd3(mat3(1, 0, 0, 2, 0, 0, 0, 0, 1));  // two parallel columns
    EXPECT_NEAR(std::min({std::fabs(s.sigma.x), std::fabs(s.sigma.y), std::fabs(s.sigma.z)}), 0.0, 1e-15);
    expect_rotation(s.u, "u", 0);
    expect_rotation(s.v, "v", 0);
}

}  // namespace
}  // namespace shrt
