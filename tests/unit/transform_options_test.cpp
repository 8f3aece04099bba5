// The transform given on the command line: presets exactly, and usage errors.
#include <gtest/gtest.h>

#include "cli/transform_options.hpp"
#include "math/euler.hpp"

namespace shrt {
namespace {

TEST(TransformOptions, PresetsAreExactQuarterTurnsAboutX) {
    const mat3 to_y_up = preset_rotation("z-up-to-y-up"), to_z_up = preset_rotation("y-up-to-z-up");
    EXPECT_EQ(to_y_up * vec3(0, 0, 1), vec3(0, 1, 0));  // up stays up
    EXPECT_EQ(to_y_up * vec3(0, 1, 0), vec3(0, 0, -1));
    EXPECT_EQ(to_y_up * vec3(1, 0, 0), vec3(1, 0, 0));
    EXPECT_EQ(to_z_up * vec3(0, 1, 0), vec3(0, 0, 1));
    EXPECT_EQ(to_z_up * to_y_up, mat3(1.0));
    const Sequence xyz{{0, 1, 2}};
    EXPECT_EQ(to_y_up, euler_to_matrix(xyz, Frame::extrinsic, vec3(-90, 0, 0), AngleUnit::degrees));
    EXPECT_EQ(to_z_up, euler_to_matrix(xyz, Frame::extrinsic, vec3(90, 0, 0), AngleUnit::degrees));

    TransformArgs args;
    args.preset = "y-up-to-z-up";
    std::string error;
    std::optional<mat4> m = transform_from_args(args, Convention{}, error);
    ASSERT_TRUE(m);
    EXPECT_EQ(mat3(*m), to_z_up);
    EXPECT_EQ((*m)[3], vec4(0, 0, 0, 1));
}

TEST(TransformOptions, RotateNeedsOneOrder) {
    TransformArgs args;
    args.rotate = "1,2,3";
    Convention c;
    c.orders = {Sequence{{0, 1, 2}}, Sequence{{2, 1, 0}}};
    std::string error;
    EXPECT_FALSE(transform_from_args(args, c, error));
    EXPECT_EQ(error, "--rotate takes one --order, got 2");
}

}  // namespace
}  // namespace shrt
