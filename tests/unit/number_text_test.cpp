#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <limits>

#include "text/number_text.hpp"

namespace shrt {
namespace {

TEST(ParseDouble, AcceptsTheUsualForms) {
    EXPECT_EQ(parse_double("1"), 1.0);
    EXPECT_EQ(parse_double("-2.5"), -2.5);
    EXPECT_EQ(parse_double("+3"), 3.0);
    EXPECT_EQ(parse_double("1e-3"), 1e-3);
    EXPECT_EQ(parse_double("6.02E23"), 6.02e23);
    EXPECT_EQ(parse_double(".5"), 0.5);
    EXPECT_EQ(parse_double("0.1"), 0.1);
}

TEST(ParseDouble, RejectsPartialAndOddTokens) {
    for (const char* bad : {"", "+", "-", "1x", "1,5", "abc", "++1", "+-1", "1e", "0x10", " 1"})
        EXPECT_FALSE(parse_double(bad)) << bad;
}

TEST(ParseDouble, OutOfRangeBecomesInfinityOrZero) {
    EXPECT_EQ(parse_double("1e999"), HUGE_VAL);
    EXPECT_EQ(parse_double("-1e999"), -HUGE_VAL);
    EXPECT_EQ(parse_double("1e-999"), 0.0);
    EXPECT_TRUE(std::isnan(*parse_double("nan")));
    EXPECT_TRUE(std::isinf(*parse_double("inf")));
}

TEST(FormatNumber, ShortestRoundTrip) {
    EXPECT_EQ(format_shortest(0.1), "0.1");
    EXPECT_EQ(format_shortest(1.0), "1");
    EXPECT_EQ(format_shortest(-0.0), "0");
    EXPECT_EQ(format_shortest(0.49999999999999994), "0.49999999999999994");
    EXPECT_EQ(format_shortest(1e-20), "1e-20");
    for (double v : {M_PI, 1.0 / 3.0, 2.0 / 3.0 * 1e-300, 123456789.123456789})
        EXPECT_EQ(parse_double(format_shortest(v)), v);
}

TEST(FormatNumber, SignificantDigits) {
    EXPECT_EQ(format_significant(0.49999999999999994, 6), "0.5");
    EXPECT_EQ(format_significant(29.999999999999996, 6), "30");
    EXPECT_EQ(format_significant(0.70710678118654757, 6), "0.707107");
    EXPECT_EQ(format_significant(-0.0, 6), "0");
    EXPECT_EQ(format_significant(1234567, 3), "1.23e+06");
}

TEST(FormatNumber, NonFiniteValues) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(format_shortest(nan), "nan");
    EXPECT_EQ(format_shortest(-nan), "nan");  // to_chars writes "-nan" for a NaN with its sign bit set
    EXPECT_EQ(format_significant(std::copysign(nan, -1.0), 6), "nan");
    EXPECT_EQ(format_significant(-HUGE_VAL, 6), "-inf");
    EXPECT_EQ(join_significant({HUGE_VAL, -nan, 1}, 6), "inf nan 1");
}

TEST(FormatNumber, IgnoresTheLocale) {
    // shrt never calls setlocale(LC_ALL, ""), but a library might: numbers must not change.
    const char* old = std::setlocale(LC_NUMERIC, nullptr);
    std::string saved = old ? old : "C";
    if (std::setlocale(LC_NUMERIC, "de_DE.UTF-8") == nullptr) GTEST_SKIP() << "de_DE.UTF-8 not installed";
    EXPECT_EQ(format_shortest(0.5), "0.5");
    EXPECT_EQ(parse_double("0.5"), 0.5);
    std::setlocale(LC_NUMERIC, saved.c_str());
}

TEST(SplitNumberList, SpacesCommasAndEmptyTokens) {
    using V = std::vector<std::string_view>;
    EXPECT_EQ(split_number_list("1 2\t3"), (V{"1", "2", "3"}));
    EXPECT_EQ(split_number_list("1,2, 3 ,4"), (V{"1", "2", "3", "4"}));
    EXPECT_EQ(split_number_list("  1  "), (V{"1"}));
    EXPECT_EQ(split_number_list(""), V{});
    EXPECT_EQ(split_number_list("1,,2"), (V{"1", "", "2"}));
    EXPECT_EQ(split_number_list("1,"), (V{"1", ""}));
    EXPECT_EQ(split_number_list("1 2\r\n"), (V{"1", "2"}));
}

}  // namespace
}  // namespace shrt
