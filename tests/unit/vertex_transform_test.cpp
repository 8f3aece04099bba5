#include <gtest/gtest.h>

#include "math/triangle_winding.hpp"
#include "math/vertex_transform.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace shrt {
namespace {

// Exact 90° about z: columns (0, 1, 0) and (-1, 0, 0).
const mat4 kQuarterTurnZ(0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1);

TEST(VertexTransform, TangentXTurnedAboutZBecomesY) {
    // The second component must come from the original x, not from an overwritten one.
    std::vector<double> t = {1, 0, 0, 1};
    EXPECT_EQ(transform_tangents(vertex_transform(kQuarterTurnZ), t), 0u);
    EXPECT_EQ(t, (std::vector<double>{0, 1, 0, 1}));
}

TEST(VertexTransform, MirrorFlipsTangentHandednessAndKeepsNormalsOutward) {
    const mat4 mirror_x = glm::scale(mat4(1.0), vec3(-1, 1, 1));
    const VertexTransform t = vertex_transform(mirror_x);
    std::vector<double> tangents = {1, 0, 0, 1, 0, 1, 0, -1};
    transform_tangents(t, tangents);
    EXPECT_EQ(tangents, (std::vector<double>{-1, 0, 0, -1, 0, 1, 0, 1}));
    std::vector<double> normals = {1, 0, 0, 0, 0, 1};
    transform_normals(t, normals);
    EXPECT_EQ(normals, (std::vector<double>{-1, 0, 0, 0, 0, 1}));
}

TEST(VertexTransform, NormalsUseTheInverseTransposeUnderNonUniformScale) {
    // Scale (2, 1, 1): the normal of the plane x + y = 1 becomes that of x/2 + y = 1,
    // i.e. (1, 2, 0)/√5, not the scaled (2, 1, 0)/√5.
    const VertexTransform t = vertex_transform(glm::scale(mat4(1.0), vec3(2, 1, 1)));
    std::vector<double> n = {1 / std::sqrt(2.0), 1 / std::sqrt(2.0), 0};
    transform_normals(t, n);
    EXPECT_NEAR(n[0], 1 / std::sqrt(5.0), 1e-16);
    EXPECT_NEAR(n[1], 2 / std::sqrt(5.0), 1e-16);
    EXPECT_EQ(n[2], 0.0);
}

TEST(VertexTransform, PositionsTakeTheTranslationAndDeltasDoNot) {
    mat4 m = glm::translate(mat4(1.0), vec3(5, 0, 0)) * glm::scale(mat4(1.0), vec3(1, 3, 0.5));
    const VertexTransform t = vertex_transform(m);
    std::vector<double> p = {1, 1, 1}, d = {1, 1, 1};
    transform_positions(t, p);
    transform_position_deltas(t, d);
    EXPECT_EQ(p, (std::vector<double>{6, 3, 0.5}));
    EXPECT_EQ(d, (std::vector<double>{1, 3, 0.5}));
}

TEST(VertexTransform, NormalDeltasKeepBasePlusDeltaOnTheTransformedMorphedNormal) {
    const VertexTransform t = vertex_transform(glm::scale(mat4(1.0), vec3(1, 3, 0.5)));
    const std::vector<double> base = {0, 0, 1};
    std::vector<double> delta = {0.6, 0, -0.2};
    transform_normal_deltas(t, base, delta);
    std::vector<double> n = base;
    transform_normals(t, n);
    const vec3 got = glm::normalize(vec3(n[0] + delta[0], n[1] + delta[1], n[2] + delta[2]));
    const vec3 want = glm::normalize(t.normal * vec3(0.6, 0, 0.8));
    EXPECT_LT(glm::length(got - want), 1e-15);
}

TEST(VertexTransform, ZeroScaleLeavesNormalsThatVanish) {
    const VertexTransform t = vertex_transform(glm::scale(mat4(1.0), vec3(1, 0, 1)));
    std::vector<double> n = {0, 0, 1, 0, 1, 0};
    EXPECT_EQ(transform_normals(t, n), 1u);
    EXPECT_EQ(n, (std::vector<double>{0, 0, 1, 0, 1, 0}));
}

TEST(TriangleWinding, ListsSwapTheSecondAndThirdIndex) {
    EXPECT_EQ(reversed_triangle_list(kModeTriangles, {0, 1, 2, 2, 1, 3, 7}), (std::vector<uint32_t>{0, 2, 1, 2, 3, 1, 7}));
}

TEST(TriangleWinding, StripsAlternateAndDropTheirJoins) {
    // Strip 0 1 2 3 draws (0 1 2) and (1 3 2); reversed: (0 2 1), (1 2 3).
    EXPECT_EQ(reversed_triangle_list(kModeTriangleStrip, {0, 1, 2, 3}), (std::vector<uint32_t>{0, 2, 1, 1, 2, 3}));
    // 0 1 2 2 3 4 draws (0 1 2), two degenerate joins, and (2 4 3) (odd: 2nd and 3rd
    // swapped); reversed, the joins left out: (0 2 1), (2 3 4).
    EXPECT_EQ(reversed_triangle_list(kModeTriangleStrip, {0, 1, 2, 2, 3, 4}),
              (std::vector<uint32_t>{0, 2, 1, 2, 3, 4}));
}

TEST(TriangleWinding, FansKeepTheirCentre) {
    // Fan 0 1 2 3 draws (1 2 0) and (2 3 0); reversed: (1 0 2), (2 0 3).
    EXPECT_EQ(reversed_triangle_list(kModeTriangleFan, {0, 1, 2, 3}), (std::vector<uint32_t>{1, 0, 2, 2, 0, 3}));
    EXPECT_TRUE(reversed_triangle_list(kModeTriangleFan, {0, 1}).empty());
}

}  // namespace
}  // namespace shrt
