// Singular matrices (CONVENTIONS §3.5): a scale becomes zero only when its whole column of U
// is negligible; a small scale under a column that is not stays as computed, so that the
// decomposition still reproduces the matrix.
#include <gtest/gtest.h>

#include <cmath>

#include "math/compose.hpp"
#include "math/decompose.hpp"
#include "math/transform_flags.hpp"

namespace shrt {
namespace {

// Columns (2, 0, 1), (0, 3, 1) and their sum lifted by δ = 2^-42 along z: every entry is
// exact in binary. det A = δ · det[a1 a2 e3] = 6δ ≈ 1.36e-12, and |a1 × a2| = |(−3, −2, 6)| = 7,
// so sz = det A / (sx·sy) = 6δ/7 ≈ 1.95e-13, below 1e-12 × max|s|, while the third column of U
// is of order 1: U13 = q1·a3 = (6 + δ)/√5.
constexpr double kDelta = 0x1p-42;
mat4 nearly_dependent() { return mat4(mat3(2, 0, 1, 0, 3, 1, 2, 3, 2 + kDelta)); }

TEST(DecomposeSingular, NearlyDependentColumnKeepsItsSmallScale) {
    const mat4 m = nearly_dependent();
    const Decomposition d = decompose(m);
    EXPECT_TRUE(d.singular);
    EXPECT_FALSE(d.reflection);
    EXPECT_DOUBLE_EQ(d.determinant, 6 * kDelta);
    EXPECT_DOUBLE_EQ(d.scale.x, std::sqrt(5.0));
    // sx·sy = |a1 × a2| = 7; sz carries what is left of a3 after projecting out about 3
    // units: a few ulps of 3 absolute.
    EXPECT_DOUBLE_EQ(d.scale.x * d.scale.y, 7);
    EXPECT_NEAR(d.scale.z, 6 * kDelta / 7, 2e-15);
    EXPECT_GT(d.scale.z, 0);
    // The shears are U_jk / U_kk, huge, and times sz give back U's third column.
    EXPECT_NEAR(d.shear.xz * d.scale.z, (6 + kDelta) / std::sqrt(5.0), 1e-14);
    EXPECT_GT(std::fabs(d.shear.xz), 1e12);
    EXPECT_GT(std::fabs(d.shear.yz), 1e12);
    // Setting sz to zero and dropping its shears (the rule before §3.5 was revised) loses
    // the third column whole: error 3 / max(1, 3) = 1.
    EXPECT_LE(reconstruction_error(m, d), 2e-15);
    const std::vector<std::string> flags = transform_flags(d, Tolerances{}, false);
    EXPECT_EQ(flags, (std::vector<std::string>{"shear", "non_uniform_scale", "singular"}));
}

TEST(DecomposeSingular, NearlyParallelSecondColumnIsExact) {
    // a2 − (q1·a2) q1 = (0, 1e-13, 0) exactly: sy = 1e-13, hxy = 1 / 1e-13.
    const mat4 m(mat3(1, 0, 0, 1, 1e-13, 0, 0, 0, 1));
    const Decomposition d = decompose(m);
    EXPECT_TRUE(d.singular);
    EXPECT_EQ(d.scale, vec3(1, 1e-13, 1));
    EXPECT_EQ(d.shear, (Shear{1 / 1e-13, 0, 0}));
    EXPECT_EQ(d.rotation, mat3(1));
    EXPECT_LE(reconstruction_error(m, d), 1.2e-16);
}

TEST(DecomposeSingular, SmallNegativeDeterminantIsAMirror) {
    // The near-dependent matrix mirrored in z: a small scale kept as computed still has a
    // sign, and the auto policy puts it on the axis that leaves the least rotation.
    const mat4 m = mat4(mat3(1, 0, 0, 0, 1, 0, 0, 0, -1)) * nearly_dependent();
    const Decomposition d = decompose(m);
    EXPECT_TRUE(d.singular);
    EXPECT_TRUE(d.reflection);
    EXPECT_DOUBLE_EQ(d.determinant, -6 * kDelta);
    EXPECT_LT(d.scale.x * d.scale.y * d.scale.z, 0);
    EXPECT_LE(reconstruction_error(m, d), 2e-15);
}

TEST(DecomposeSingular, NegligibleColumnBecomesZero) {
    // Every entry of the third column of U is at most 4e-13 <= 1e-12 × max|s|: the column is
    // dropped, its direction completed as q1 × q2, its shears 0, and the error is what was
    // dropped, 4e-13.
    const mat4 m(mat3(1, 0, 0, 0, 1, 0, 3e-13, 4e-13, 1e-13));
    const Decomposition d = decompose(m);
    EXPECT_TRUE(d.singular);
    EXPECT_EQ(d.scale, vec3(1, 1, 0));
    EXPECT_EQ(d.shear, Shear{});
    EXPECT_EQ(d.rotation, mat3(1));
    EXPECT_EQ(reconstruction_error(m, d), 4e-13);
}

TEST(DecomposeSingular, NegligibleFirstColumnLeavesTheOthersWhole) {
    // Column 1 is negligible (1e-13 along a direction of its own); it is dropped before
    // the others are projected on it, so they keep their full length.
    const mat4 m(mat3(1e-13, 1e-13, 0, 0, 2, 0, 0, 0, 3));
    const Decomposition d = decompose(m);
    EXPECT_TRUE(d.singular);
    EXPECT_EQ(d.scale, vec3(0, 2, 3));
    EXPECT_EQ(d.shear, Shear{});
    EXPECT_EQ(d.rotation, mat3(1));
    EXPECT_EQ(reconstruction_error(m, d), 1e-13 / 3);
}

}  // namespace
}  // namespace shrt
