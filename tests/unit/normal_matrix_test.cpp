// Normals by the sign-corrected cofactor, tangents by A (CONVENTIONS §5).
#include <gtest/gtest.h>

#include "math/compose.hpp"
#include "math/decompose.hpp"
#include "math/euler.hpp"
#include "math/normal_matrix.hpp"
#include "math/quaternion.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

using test::ld;

TEST(NormalMatrix, IsAbsDetTimesInverseTranspose) {
    mat3 a = compose_linear(euler_to_matrix(Sequence{{0, 1, 2}}, Frame::extrinsic, vec3(10, 20, 30), AngleUnit::degrees),
                            Shear{0.3, -0.2, 0.1}, vec3(2, -3, 0.5));
    mat3 expected = std::fabs(determinant3(a)) * glm::transpose(glm::inverse(a));
    mat3 n = normal_matrix(a);
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) EXPECT_NEAR(n[c][r], expected[c][r], 1e-14);
}

TEST(NormalMatrix, StaysDefinedWhenSingular) {
    mat3 flat(1, 0, 0, 0, 1, 0, 0, 0, 0);  // squash z
    mat3 n = normal_matrix(flat);
    EXPECT_EQ(n * vec3(0, 0, 1), vec3(0, 0, 1));  // the plane's normal survives
    EXPECT_EQ(n * vec3(1, 0, 0), vec3(0, 0, 0));  // in-plane normals vanish: reported, kept
    vec3 v(1, 0, 0);
    EXPECT_FALSE(transform_normal(n, v));
    EXPECT_EQ(v, vec3(1, 0, 0));
}

TEST(NormalMatrix, MirrorKeepsNormalsPointingOutward) {
    mat3 mirror(-1, 0, 0, 0, 1, 0, 0, 0, 1);
    vec3 n(1, 0, 0);
    ASSERT_TRUE(transform_normal(normal_matrix(mirror), n));
    EXPECT_EQ(n, vec3(-1, 0, 0));  // as A⁻ᵀ gives; cof(A) alone would give (1, 0, 0)
}

TEST(NormalMatrix, NonUniformScaleTiltsNormalsTheOtherWay) {
    mat3 a(2, 0, 0, 0, 1, 0, 0, 0, 1);  // stretch x
    vec3 n = glm::normalize(vec3(1, 1, 0));
    ASSERT_TRUE(transform_normal(normal_matrix(a), n));
    vec3 expected = glm::normalize(vec3(0.5, 1, 0));
    EXPECT_NEAR(n.x, expected.x, 1e-16);
    EXPECT_NEAR(n.y, expected.y, 1e-16);
}

TEST(Tangent, RotatedTangentUsesOriginalComponents) {
    // A tangent (1, 0, 0) rotated 90° about z becomes (0, 1, 0); code that computes y from
    // an already overwritten x gets this wrong.
    mat3 rz = euler_to_matrix(Sequence{{0, 1, 2}}, Frame::extrinsic, vec3(0, 0, 90), AngleUnit::degrees);
    vec4 t(1, 0, 0, 1);
    ASSERT_TRUE(transform_tangent(rz, determinant3(rz), t));
    EXPECT_EQ(t, vec4(0, 1, 0, 1));
}

TEST(Tangent, MirrorFlipsHandedness) {
    for (int axis = 0; axis < 3; ++axis) {
        mat3 m(1);
        m[axis][axis] = -1;
        vec4 t(glm::normalize(vec3(1, 2, 3)), -1);
        ASSERT_TRUE(transform_tangent(m, determinant3(m), t));
        EXPECT_EQ(t.w, 1) << axis;
        vec3 expected = glm::normalize(vec3(1, 2, 3));
        expected[axis] = -expected[axis];
        EXPECT_NEAR(glm::distance(vec3(t), expected), 0, 1e-16) << axis;
    }
}

TEST(Tangent, StaysPerpendicularToTheNormal) {
    mat3 a = compose_linear(mat3(1), Shear{0.7, 0, 0}, vec3(1, 3, 1));
    vec3 n(0, 0, 1);
    vec4 t(1, 0, 0, 1);
    ASSERT_TRUE(transform_normal(normal_matrix(a), n));
    ASSERT_TRUE(transform_tangent(a, determinant3(a), t));
    EXPECT_NEAR(glm::dot(n, vec3(t)), 0, 1e-16);
}

// cross(A·e1, A·e2) = cof(A)·cross(e1, e2): the oracle later tests use on real faces.
TEST(NormalMatrix, CofactorIdentityOnRandomMatrices) {
    const uint64_t seed = 0x5eed0005;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rnd(seed);
    ld worst = 0;
    for (int i = 0; i < 100000; ++i) {
        vec3 s(rnd.log_uniform(1e-3, 1e3), rnd.log_uniform(1e-3, 1e3), rnd.log_uniform(1e-3, 1e3));
        if (rnd.coin()) s.z = -s.z;
        mat3 a = compose_linear(matrix_from_quaternion(rnd.rotation()),
                                Shear{rnd.uniform(-2, 2), rnd.uniform(-2, 2), rnd.uniform(-2, 2)}, s);
        vec3 e1 = rnd.unit_vector() * rnd.log_uniform(1e-2, 1e2), e2 = rnd.unit_vector() * rnd.log_uniform(1e-2, 1e2);
        vec3 lhs = glm::cross(a * e1, a * e2);
        vec3 rhs = cofactor(a) * glm::cross(e1, e2);
        // Relative to the size of the products both sides are built from.
        ld scale = test::max_abs<3>(a) * test::max_abs<3>(a) * glm::length(e1) * glm::length(e2);
        ld err = 0;
        for (int k = 0; k < 3; ++k) err = std::max(err, std::fabs(static_cast<ld>(lhs[k]) - rhs[k]) / scale);
        worst = std::max(worst, err);
        ASSERT_LE(err, 1e-14L) << "matrix " << i;
    }
    std::printf("cofactor identity: worst relative error %.3Lg\n", worst);
}

}  // namespace
}  // namespace shrt
