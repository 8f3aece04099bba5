#include <gtest/gtest.h>

#include "math/compose.hpp"
#include "math/euler.hpp"

namespace shrt {
namespace {

TEST(Compose, IdentityPartsGiveIdentity) {
    EXPECT_EQ(compose(vec3(0), mat3(1), Shear{}, vec3(1)), mat4(1));
}

TEST(Compose, TranslationIsColumnFour) {
    mat4 m = compose(vec3(1, 2, 3), mat3(1), Shear{}, vec3(1));
    EXPECT_EQ(m[3], vec4(1, 2, 3, 1));  // elements 12, 13, 14 of glTF's node.matrix
}

TEST(Compose, ShearMapsAsDefined) {
    // (x, y, z) ↦ (x + hxy·y + hxz·z, y + hyz·z, z)
    mat3 h = shear_matrix(Shear{2, 3, 5});
    EXPECT_EQ(h * vec3(7, 11, 13), vec3(7 + 2 * 11 + 3 * 13, 11 + 5 * 13, 13));
}

TEST(Compose, OrderIsScaleThenShearThenRotateThenTranslate) {
    mat3 r = euler_to_matrix(Sequence{{0, 1, 2}}, Frame::extrinsic, vec3(0, 0, 90), AngleUnit::degrees);
    Shear h{0.5, 0, 0};
    vec3 s(2, 3, 4), t(10, 20, 30), p(1, 1, 1);
    mat4 m = compose(t, r, h, s);
    // Scale: (2, 3, 4); shear: (2 + 0.5·3, 3, 4) = (3.5, 3, 4); Rz(90°): (−3, 3.5, 4); + t.
    EXPECT_EQ(vec3(m * vec4(p, 1)), vec3(7, 23.5, 34));
}

TEST(Compose, LinearPartMatchesFullProduct) {
    mat3 r = euler_to_matrix(Sequence{{2, 0, 1}}, Frame::intrinsic, vec3(10, 20, 30), AngleUnit::degrees);
    Shear h{0.25, -0.5, 0.75};
    vec3 s(2, -3, 0.5);
    mat3 full = r * shear_matrix(h) * mat3(s.x, 0, 0, 0, s.y, 0, 0, 0, s.z);
    mat3 fast = compose_linear(r, h, s);
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(fast[c][k], full[c][k], 1e-15);
}

TEST(Compose, WithoutShearIsGltfTrs) {
    quat q = glm::normalize(quat(0.9, 0.1, -0.3, 0.2));
    vec3 t(1, -2, 3), s(0.5, 2, 3);
    mat4 gltf = glm::translate(mat4(1), t) * glm::mat4_cast(q) * glm::scale(mat4(1), s);
    mat4 ours = compose(t, glm::mat3_cast(q), Shear{}, s);
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(ours[c][k], gltf[c][k], 1e-15);
}

}  // namespace
}  // namespace shrt
