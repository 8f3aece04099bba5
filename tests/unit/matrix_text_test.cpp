#include <gtest/gtest.h>

#include "text/matrix_text.hpp"

namespace shrt {
namespace {

TEST(MatrixText, SixteenColumnMajorIsGltfOrder) {
    MatrixParse p = parse_matrix("1 0 0 0  0 1 0 0  0 0 1 0  7 8 9 1", Layout::column_major);
    ASSERT_TRUE(p.matrix) << p.error;
    EXPECT_EQ((*p.matrix)[3], vec4(7, 8, 9, 1));
}

TEST(MatrixText, SixteenRowMajorIsTransposed) {
    MatrixParse p = parse_matrix("1 0 0 7, 0 1 0 8, 0 0 1 9, 0 0 0 1", Layout::row_major);
    ASSERT_TRUE(p.matrix) << p.error;
    EXPECT_EQ((*p.matrix)[3], vec4(7, 8, 9, 1));
}

TEST(MatrixText, TwelveAndNine) {
    MatrixParse cm = parse_matrix("1 2 3 4 5 6 7 8 9 10 11 12", Layout::column_major);
    ASSERT_TRUE(cm.matrix);
    EXPECT_EQ((*cm.matrix)[0], vec4(1, 2, 3, 0));
    EXPECT_EQ((*cm.matrix)[3], vec4(10, 11, 12, 1));
    MatrixParse rm = parse_matrix("1 2 3 4 5 6 7 8 9 10 11 12", Layout::row_major);
    ASSERT_TRUE(rm.matrix);
    EXPECT_EQ((*rm.matrix)[0], vec4(1, 5, 9, 0));
    EXPECT_EQ((*rm.matrix)[3], vec4(4, 8, 12, 1));
    MatrixParse nine = parse_matrix("1 2 3 4 5 6 7 8 9", Layout::row_major);
    ASSERT_TRUE(nine.matrix);
    EXPECT_EQ((*nine.matrix)[0], vec4(1, 4, 7, 0));
    EXPECT_EQ((*nine.matrix)[3], vec4(0, 0, 0, 1));
}

TEST(MatrixText, ErrorsNameTheProblem) {
    EXPECT_EQ(parse_matrix("1 2 3", Layout::column_major).error, "expected 16, 12 or 9 numbers, got 3");
    EXPECT_EQ(parse_matrix("1 2 x 4", Layout::column_major).error, "'x' is not a number");
    EXPECT_EQ(parse_matrix("1 nan 3", Layout::column_major).error, "non-finite number 'nan'");
    EXPECT_EQ(parse_matrix("1,,3", Layout::column_major).error, "empty number in list");
    EXPECT_EQ(parse_matrix("", Layout::column_major).error, "expected 16, 12 or 9 numbers, got 0");
}

TEST(MatrixText, FormatRoundTripsBitForBit) {
    mat4 m(1);
    m[0][0] = 0.1;
    m[1][2] = -1.0 / 3.0;
    m[3][0] = 1e-300;
    for (Layout layout : {Layout::column_major, Layout::row_major}) {
        MatrixParse p = parse_matrix(format_matrix(m, layout), layout);
        ASSERT_TRUE(p.matrix);
        EXPECT_EQ(*p.matrix, m);
    }
    EXPECT_EQ(format_matrix(mat4(1), Layout::column_major), "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1");
}

}  // namespace
}  // namespace shrt
