// Properties of decompose() over many random matrices (fixed seeds, CONVENTIONS §3).
#include <gtest/gtest.h>

#include <cmath>

#include "math/compose.hpp"
#include "math/decompose.hpp"
#include "math/quaternion.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

using test::ld;

// H·S of a decomposition, in long double.
test::LMat3 shear_times_scale(const Decomposition& d) {
    test::LMat3 hs;
    hs[0][0] = d.scale.x;
    hs[1][0] = static_cast<ld>(d.shear.xy) * d.scale.y;
    hs[1][1] = d.scale.y;
    hs[2][0] = static_cast<ld>(d.shear.xz) * d.scale.z;
    hs[2][1] = static_cast<ld>(d.shear.yz) * d.scale.z;
    hs[2][2] = d.scale.z;
    return hs;
}

struct Worst {
    ld reconstruction = 0, orthogonality = 0, determinant = 0, quaternion_norm = 0, quaternion_matrix = 0;
    // Matrices decompose() called singular, left out of the measures: of those at condition
    // 1e12 exactly, and of the others.
    int singular_at_threshold = 0, singular_other = 0;
};

// A = R·H·S with log-uniform scales 1e-6..1e6 (condition numbers to 1e12), shears in
// [−2, 2] and random mirrors; checks the factors shrt returns, measured in long double.
Worst check_random_matrices(uint64_t seed, int count) {
    test::Random rnd(seed);
    Worst w;
    for (int i = 0; i < count; ++i) {
        vec3 s(rnd.log_uniform(1e-6, 1e6), rnd.log_uniform(1e-6, 1e6), rnd.log_uniform(1e-6, 1e6));
        if (i % 10 == 0) {  // every tenth at condition 1e12 exactly, the extremes in random axes
            int big = rnd.integer(0, 2), small = (big + rnd.integer(1, 2)) % 3;
            s = vec3(1.0);
            s[big] = 1e6;
            s[small] = 1e-6;
        }
        for (int k = 0; k < 3; ++k)
            if (rnd.coin()) s[k] = -s[k];
        Shear h{rnd.uniform(-2, 2), rnd.uniform(-2, 2), rnd.uniform(-2, 2)};
        mat3 a = compose_linear(matrix_from_quaternion(rnd.rotation()), h, s);
        vec3 t(rnd.uniform(-100, 100), rnd.uniform(-100, 100), rnd.uniform(-100, 100));

        Decomposition d = decompose(affine(a, t));
        if (d.singular) {
            ++(i % 10 == 0 ? w.singular_at_threshold : w.singular_other);
            continue;
        }
        test::LMat3 r = test::to_long(d.rotation);
        test::LMat3 hs = shear_times_scale(d);
        test::LMat3 rhs = test::mul(r, hs);
        w.reconstruction = std::max(w.reconstruction, test::max_abs_diff<3>(a, rhs) / test::max_abs<3>(a));
        w.orthogonality = std::max(w.orthogonality, test::max_abs_diff<3>(test::mul(test::transpose(r), r),
                                                                         test::identity_long()));
        ld det = r[0][0] * (r[1][1] * r[2][2] - r[2][1] * r[1][2]) - r[1][0] * (r[0][1] * r[2][2] - r[2][1] * r[0][2]) +
                 r[2][0] * (r[0][1] * r[1][2] - r[1][1] * r[0][2]);
        w.determinant = std::max(w.determinant, std::fabs(det - 1));
        const quat& q = d.quaternion;
        ld qn = std::sqrt(static_cast<ld>(q.x) * q.x + static_cast<ld>(q.y) * q.y + static_cast<ld>(q.z) * q.z +
                          static_cast<ld>(q.w) * q.w);
        w.quaternion_norm = std::max(w.quaternion_norm, std::fabs(qn - 1));
        w.quaternion_matrix = std::max(w.quaternion_matrix, test::max_abs_diff<3>(matrix_from_quaternion(q), d.rotation));
        if (q.w < 0 || d.translation != t || (determinant3(a) < 0) != d.reflection) {
            ADD_FAILURE() << "matrix " << i << ": sign or translation wrong";
            break;
        }
    }
    return w;
}

TEST(DecomposeProperty, ExactFactorsWhateverTheCondition) {
    const uint64_t seed = 0x5eed0001;
    SCOPED_TRACE(test::seed_note(seed));
    Worst w = check_random_matrices(seed, 100000);
    // Singular means a scale at most kZeroScaleRatio = 1e-12 times the largest. The 10,000
    // matrices made at condition 1e12 exactly have their smallest scale on that threshold,
    // and the rounding of R·H·S puts it at or below for 7,862 of them with this seed (a
    // change to compose's or decompose's arithmetic moves this count: look at why). Every
    // other matrix has its scales within 1e12 of each other by a margin (log-uniform in
    // 1e-6..1e6: two of them would have to fall at both ends) and is never singular. So a
    // decompose that called more matrices singular than it should, their factors then left
    // unmeasured here, fails. The count is glibc's: another C library's sin, cos and pow
    // round some of the generated matrices differently (MinGW's gives 7,861), so elsewhere
    // it must only be within 0.1% of it.
#ifdef __GLIBC__
    EXPECT_EQ(w.singular_at_threshold, 7862);
#else
    EXPECT_NEAR(w.singular_at_threshold, 7862, 8);
#endif
    EXPECT_EQ(w.singular_other, 0);
    EXPECT_LE(w.reconstruction, 2e-15L);
    EXPECT_LE(w.orthogonality, 2e-15L);
    EXPECT_LE(w.determinant, 2e-15L);
    EXPECT_LE(w.quaternion_norm, 4e-16L);
    EXPECT_LE(w.quaternion_matrix, 2e-15L);
    std::printf("worst over 100000: reconstruction %.3Lg, orthogonality %.3Lg, |det R - 1| %.3Lg, "
                "| |q| - 1 | %.3Lg, |R(q) - R| %.3Lg\n",
                w.reconstruction, w.orthogonality, w.determinant, w.quaternion_norm, w.quaternion_matrix);
}

// A = R1·diag(1, σ, 1/κ)·R2 has nearly parallel columns, which R·H·S with bounded shear
// does not: this is where Gram-Schmidt without re-orthogonalisation loses about κ·eps.
TEST(DecomposeProperty, OrthonormalForNearlyParallelColumns) {
    const uint64_t seed = 0x5eed0006;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rnd(seed);
    ld worst_orth = 0, worst_rec = 0;
    for (int i = 0; i < 20000; ++i) {
        double kappa = std::pow(10.0, 4 + 8 * (i % 9) / 8.0);  // 1e4 … 1e12
        vec3 sv(1.0, rnd.log_uniform(1 / kappa, 1.0), 1 / kappa);
        mat3 a = rnd.rotation_matrix() * mat3(sv.x, 0, 0, 0, sv.y, 0, 0, 0, sv.z) * rnd.rotation_matrix();
        if (rnd.coin()) a[0] = -a[0];
        Decomposition d = decompose(mat4(a));
        ASSERT_FALSE(d.singular) << i;
        test::LMat3 r = test::to_long(d.rotation);
        worst_orth = std::max(worst_orth, test::max_abs_diff<3>(test::mul(test::transpose(r), r), test::identity_long()));
        test::LMat3 hs = shear_times_scale(d);
        worst_rec = std::max(worst_rec, test::max_abs_diff<3>(a, test::mul(r, hs)) / test::max_abs<3>(a));
    }
    std::printf("nearly parallel columns, condition 1e4..1e12: orthogonality %.3Lg, reconstruction %.3Lg\n",
                worst_orth, worst_rec);
    EXPECT_LE(worst_orth, 2e-15L);
    EXPECT_LE(worst_rec, 2e-15L);
}

// decompose() takes a straight-line path for the common case; it must give the general
// loop's results bit for bit, or a change to one of them has not reached the other.
TEST(DecomposeProperty, FastPathEqualsGeneralPathBitForBit) {
    const uint64_t seed = 0x5eed0009;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rnd(seed);
    for (int i = 0; i < 100000; ++i) {
        mat3 a;
        if (i % 2 == 0) {
            vec3 s(rnd.log_uniform(1e-6, 1e6), rnd.log_uniform(1e-6, 1e6), rnd.log_uniform(1e-6, 1e6));
            if (rnd.coin()) s[rnd.integer(0, 2)] *= -1;
            a = compose_linear(rnd.rotation_matrix(), Shear{rnd.uniform(-2, 2), rnd.uniform(-2, 2), rnd.uniform(-2, 2)}, s);
        } else {  // nearly parallel columns
            double kappa = std::pow(10.0, rnd.uniform(0, 12));
            a = rnd.rotation_matrix() * mat3(1, 0, 0, 0, rnd.log_uniform(1 / kappa, 1), 0, 0, 0, 1 / kappa) *
                rnd.rotation_matrix();
        }
        QrDecomposition fast = qr_decompose(a), general = qr_decompose_general(a);
        ASSERT_EQ(fast.q, general.q) << i;
        ASSERT_EQ(fast.scale, general.scale) << i;
        ASSERT_EQ(fast.shear, general.shear) << i;
        ASSERT_EQ(fast.singular, general.singular) << i;
        Decomposition d = decompose(mat4(a));
        ASSERT_EQ(d.reflection, determinant3(general.q) < 0.0) << i;
    }
}

TEST(DecomposeProperty, ComposeOfPartsReproducesTheMatrix) {
    const uint64_t seed = 0x5eed0002;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rnd(seed);
    for (int i = 0; i < 20000; ++i) {
        vec3 s(rnd.log_uniform(1e-3, 1e3), rnd.log_uniform(1e-3, 1e3), rnd.log_uniform(1e-3, 1e3));
        if (rnd.coin()) s.y = -s.y;
        Shear h{rnd.uniform(-2, 2), rnd.uniform(-2, 2), rnd.uniform(-2, 2)};
        mat4 m = compose(vec3(rnd.uniform(-10, 10), 0, 1), matrix_from_quaternion(rnd.rotation()), h, s);
        for (ReflectionPolicy p : {ReflectionPolicy::automatic, ReflectionPolicy::x, ReflectionPolicy::y,
                                   ReflectionPolicy::z, ReflectionPolicy::all}) {
            Decomposition d = decompose(m, p);
            ASSERT_LE(reconstruction_error(m, d), 4e-15) << "matrix " << i << " policy " << reflection_policy_name(p);
            ASSERT_LE(test::max_abs_diff<4>(compose(d.translation, d.rotation, d.shear, d.scale), m) /
                          std::max<ld>(1, test::max_abs<4>(m)),
                      4e-15L)
                << "matrix " << i;
        }
    }
}

}  // namespace
}  // namespace shrt
