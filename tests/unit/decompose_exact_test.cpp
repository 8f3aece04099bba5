// Decompositions whose every number is known exactly (CONVENTIONS §3).
#include <gtest/gtest.h>

#include <cmath>

#include "math/compose.hpp"
#include "math/decompose.hpp"
#include "math/euler.hpp"
#include "math/transform_flags.hpp"
#include "test_support.hpp"

namespace shrt {
namespace {

mat4 diag4(double x, double y, double z) { return mat4(mat3(x, 0, 0, 0, y, 0, 0, 0, z)); }

mat3 rz(double deg) { return euler_to_matrix(Sequence{{0, 1, 2}}, Frame::extrinsic, vec3(0, 0, deg), AngleUnit::degrees); }

TEST(DecomposeExact, Identity) {
    mat4 m(1);
    Decomposition d = decompose(m);
    EXPECT_TRUE(d.affine);
    EXPECT_EQ(d.translation, vec3(0));
    EXPECT_EQ(d.rotation, mat3(1));
    EXPECT_EQ(d.quaternion, quat(1, 0, 0, 0));
    EXPECT_EQ(d.scale, vec3(1));
    EXPECT_EQ(d.shear, Shear{});
    EXPECT_EQ(d.determinant, 1);
    EXPECT_EQ(reconstruction_error(m, d), 0);
    EXPECT_FALSE(d.singular);
    EXPECT_FALSE(d.reflection);
}

TEST(DecomposeExact, TranslationScaleAndShear) {
    mat4 m = compose(vec3(4, -5, 6), mat3(1), Shear{0.5, 0.25, -2}, vec3(2, 4, 8));
    Decomposition d = decompose(m);
    EXPECT_EQ(d.translation, vec3(4, -5, 6));
    EXPECT_EQ(d.scale, vec3(2, 4, 8));
    EXPECT_EQ(d.shear, (Shear{0.5, 0.25, -2}));
    EXPECT_EQ(d.rotation, mat3(1));
    EXPECT_EQ(d.determinant, 64);
}

TEST(DecomposeExact, MirrorAlongZUnderAutoIsScaleOnly) {
    Decomposition d = decompose(diag4(1, 1, -1));
    EXPECT_EQ(d.scale, vec3(1, 1, -1));
    EXPECT_EQ(d.rotation, mat3(1));
    EXPECT_EQ(d.quaternion, quat(1, 0, 0, 0));
    EXPECT_TRUE(d.reflection);
    EXPECT_EQ(d.determinant, -1);
}

TEST(DecomposeExact, RotatedMirrorKeepsItsRotation) {
    // Rz(30°)·diag(1, 1, −1) → Rz(30°), scale (1, 1, −1); libraries that always negate x
    // report rotation (180°, 0°, −150°) with scale (−1, 1, 1) instead.
    mat3 r = rz(30);
    Decomposition d = decompose(mat4(r * mat3(1, 0, 0, 0, 1, 0, 0, 0, -1)));
    EXPECT_EQ(d.scale, vec3(1, 1, -1));
    EXPECT_EQ(d.rotation, r);
    EulerAngles e = matrix_to_euler(d.rotation, Sequence{{0, 1, 2}}, Frame::extrinsic);
    EXPECT_EQ(e.radians.x, 0);
    EXPECT_EQ(e.radians.y, 0);
    EXPECT_NEAR(radians_to_degrees(e.radians.z), 30, 4e-15);
}

TEST(DecomposeExact, MirrorEachAxisUnderEachPolicy) {
    struct Case {
        ReflectionPolicy policy;
        vec3 scale;
        mat3 rotation;
    };
    // diag(−1, 1, 1): Q = diag(−1, 1, 1).
    const Case cases[] = {
        {ReflectionPolicy::automatic, vec3(-1, 1, 1), mat3(1)},
        {ReflectionPolicy::x, vec3(-1, 1, 1), mat3(1)},
        {ReflectionPolicy::y, vec3(1, -1, 1), mat3(-1, 0, 0, 0, -1, 0, 0, 0, 1)},  // Rz(180°)
        {ReflectionPolicy::z, vec3(1, 1, -1), mat3(-1, 0, 0, 0, 1, 0, 0, 0, -1)},  // Ry(180°)
        {ReflectionPolicy::all, vec3(-1, -1, -1), mat3(1, 0, 0, 0, -1, 0, 0, 0, -1)},  // Rx(180°)
    };
    for (const Case& c : cases) {
        mat4 m = diag4(-1, 1, 1);
        Decomposition d = decompose(m, c.policy);
        EXPECT_EQ(d.scale, c.scale) << reflection_policy_name(c.policy);
        EXPECT_EQ(d.rotation, c.rotation) << reflection_policy_name(c.policy);
        EXPECT_EQ(reconstruction_error(m, d), 0) << reflection_policy_name(c.policy);
    }
    // Under auto, the mirrored axis is the one with the smallest diagonal entry of Q.
    EXPECT_EQ(decompose(diag4(1, -1, 1)).scale, vec3(1, -1, 1));
    EXPECT_EQ(decompose(diag4(1, 1, -1)).scale, vec3(1, 1, -1));
    EXPECT_EQ(decompose(diag4(-1, -1, -1)).scale, vec3(-1, 1, 1));  // ties: lowest axis
}

TEST(DecomposeExact, ReflectionFlipsTheShearsThatTouchTheMirroredAxis) {
    mat3 r = rz(90);
    Shear h{0.5, -0.25, 0.75};
    for (int k = 0; k < 3; ++k) {
        vec3 s(2, 3, 4);
        s[k] = -s[k];
        mat4 m = compose(vec3(0), r, h, s);
        ReflectionPolicy policy = k == 0 ? ReflectionPolicy::x : k == 1 ? ReflectionPolicy::y : ReflectionPolicy::z;
        Decomposition d = decompose(m, policy);
        EXPECT_EQ(d.scale, s) << k;
        EXPECT_EQ(d.rotation, r) << k;
        EXPECT_EQ(d.shear, h) << k;
    }
}

TEST(DecomposeExact, ZeroScales) {
    struct Case {
        vec3 diag;
        vec3 scale;
    };
    const Case cases[] = {
        {vec3(0, 2, 3), vec3(0, 2, 3)}, {vec3(2, 0, 3), vec3(2, 0, 3)}, {vec3(2, 3, 0), vec3(2, 3, 0)},
        {vec3(0, 0, 3), vec3(0, 0, 3)}, {vec3(0, 2, 0), vec3(0, 2, 0)}, {vec3(2, 0, 0), vec3(2, 0, 0)},
        {vec3(0, 0, 0), vec3(0, 0, 0)},
    };
    for (const Case& c : cases) {
        mat4 m = diag4(c.diag.x, c.diag.y, c.diag.z);
        Decomposition d = decompose(m);
        EXPECT_TRUE(d.singular);
        EXPECT_FALSE(d.reflection);
        EXPECT_EQ(d.scale, c.scale);
        EXPECT_EQ(d.rotation, mat3(1)) << "completed basis must be the coordinate one here";
        EXPECT_EQ(d.shear, Shear{});
        EXPECT_EQ(reconstruction_error(m, d), 0);
        EXPECT_EQ(d.determinant, 0);
    }
}

TEST(DecomposeExact, ZeroScaleUnderRotationCompletesRightHanded) {
    mat3 r = rz(90);
    Decomposition d = decompose(mat4(r * mat3(2, 0, 0, 0, 0, 0, 0, 0, 3)));
    EXPECT_TRUE(d.singular);
    EXPECT_EQ(d.scale, vec3(2, 0, 3));
    EXPECT_EQ(d.rotation, r);
    EXPECT_EQ(determinant3(d.rotation), 1);
}

TEST(DecomposeExact, TinyScaleRelativeToLargestIsZero) {
    // 1e-13 is below 1e-12 × max|s|: singular. 1e-11 is not.
    Decomposition a = decompose(diag4(1, 1e-13, 1));
    EXPECT_TRUE(a.singular);
    EXPECT_EQ(a.scale.y, 0);
    Decomposition b = decompose(diag4(1, 1e-11, 1));
    EXPECT_FALSE(b.singular);
    EXPECT_EQ(b.scale.y, 1e-11);
    // Small everywhere is not singular: the test is relative.
    Decomposition c = decompose(diag4(1e-20, 1e-20, 1e-20));
    EXPECT_FALSE(c.singular);
    EXPECT_EQ(c.scale, vec3(1e-20));
}

TEST(DecomposeExact, DependentColumnIsSingularAndReportsItsError) {
    // Column y is twice column x: no T·R·H·S reproduces it; the error says so.
    mat4 m(mat3(1, 0, 0, 2, 0, 0, 0, 0, 1));
    Decomposition d = decompose(m);
    EXPECT_TRUE(d.singular);
    EXPECT_EQ(d.scale.y, 0);
    EXPECT_EQ(d.shear.xy, 0);
    EXPECT_EQ(reconstruction_error(m, d), 1.0);  // |2 − 0| / max(1, 2)
}

TEST(DecomposeExact, NonFiniteInputGivesNonFiniteError) {
    for (int element : {0, 5, 12}) {  // A's diagonal, A's middle, the translation
        mat4 m(1);
        m[element / 4][element % 4] = std::nan("");
        EXPECT_TRUE(std::isnan(reconstruction_error(m, decompose(m)))) << element;
    }
}

TEST(DecomposeExact, NonAffineClaimsNothing) {
    mat4 m(1);
    m[2][3] = 1;  // bottom row (0, 0, 1, 1)
    Decomposition d = decompose(m);
    EXPECT_FALSE(d.affine);
    EXPECT_EQ(d.bottom_row, vec4(0, 0, 1, 1));
    EXPECT_TRUE(std::isnan(reconstruction_error(m, d)));
    EXPECT_EQ(transform_flags(d, Tolerances{}, false), std::vector<std::string>{"non_affine"});
}

TEST(DecomposeExact, FlagsFollowTheTolerances) {
    Decomposition d = decompose(compose(vec3(0), mat3(1), Shear{2e-6, 0, 0}, vec3(1, 1, -2)));
    std::vector<std::string> expected{"shear", "reflection", "non_uniform_scale"};
    EXPECT_EQ(transform_flags(d, Tolerances{}, false), expected);
    Tolerances loose;
    loose.shear = 1e-5;
    expected = {"reflection", "non_uniform_scale"};
    EXPECT_EQ(transform_flags(d, loose, false), expected);
    // Uniform within 1e-6 relative.
    EXPECT_TRUE(is_uniform_scale(vec3(1, 1 + 5e-7, -1), 1e-6));
    EXPECT_FALSE(is_uniform_scale(vec3(1, 1 + 2e-6, 1), 1e-6));
}

// The seed's two X-Y-Z gimbal-lock cases, with the sign slip of CONVENTIONS §8 corrected:
// at β = +90° α − γ = atan2(R12, R22); at β = −90° α + γ = atan2(−R12, R22).
TEST(DecomposeExact, SeedGimbalLockCases) {
    Sequence xyz{{0, 1, 2}};
    mat3 up = euler_to_matrix(xyz, Frame::extrinsic, vec3(30, 90, 10), AngleUnit::degrees);
    EulerAngles a = matrix_to_euler(up, xyz, Frame::extrinsic);
    EXPECT_TRUE(a.gimbal_lock);
    EXPECT_NEAR(radians_to_degrees(a.radians.x), 20, 1e-13);  // α − γ; the seed's sign gives −20
    EXPECT_EQ(radians_to_degrees(a.radians.y), 90);
    EXPECT_EQ(a.radians.z, 0);
    EXPECT_NEAR(radians_to_degrees(std::atan2(up[1][0], up[1][1])), 20, 1e-13);  // atan2(R12, R22)

    mat3 down = euler_to_matrix(xyz, Frame::extrinsic, vec3(30, -90, 10), AngleUnit::degrees);
    EulerAngles b = matrix_to_euler(down, xyz, Frame::extrinsic);
    EXPECT_TRUE(b.gimbal_lock);
    EXPECT_NEAR(radians_to_degrees(b.radians.x), 40, 1e-13);  // α + γ
    EXPECT_EQ(radians_to_degrees(b.radians.y), -90);
    EXPECT_EQ(b.radians.z, 0);
    EXPECT_NEAR(radians_to_degrees(std::atan2(-down[1][0], down[1][1])), 40, 1e-13);
}

}  // namespace
}  // namespace shrt
