// printable: what a terminal would act on is made visible, everything else kept.
#include "text/printable.hpp"

#include <gtest/gtest.h>

namespace shrt {
namespace {

TEST(Printable, EscapesControlCharactersOnly) {
    EXPECT_EQ(printable("Wheel.L"), "Wheel.L");
    EXPECT_EQ(printable("\x1b[31mred\x1b]0;title\x07"), "\\u001b[31mred\\u001b]0;title\\u0007");
    EXPECT_EQ(printable(std::string("a\0b\nc\td\r\x7f", 9)), "a\\u0000b\\u000ac\\u0009d\\u000d\\u007f");
    // C1 controls (CSI is U+009B) are escaped; U+00A0 and everything above is text.
    EXPECT_EQ(printable("\xc2\x80\xc2\x9b" "1m\xc2\x9f|\xc2\xa0|"), "\\u0080\\u009b1m\\u009f|\xc2\xa0|");
    EXPECT_EQ(printable("é ☃ 😀"), "é ☃ 😀");
    EXPECT_EQ(printable("back\\slash \"quoted\""), "back\\slash \"quoted\"");
}

TEST(Printable, ShowsBytesThatAreNotUtf8) {
    EXPECT_EQ(printable("\xff" "a\xc3"), "\\xffa\\xc3");             // stray byte, cut sequence
    EXPECT_EQ(printable("\xc0\x80"), "\\xc0\\x80");                  // overlong NUL
    EXPECT_EQ(printable("\xed\xa0\x80"), "\\xed\\xa0\\x80");         // surrogate
    EXPECT_EQ(printable("\xe2\x98\x83\xe2\x98"), "☃\\xe2\\x98");     // a whole one, then a cut one
}

}  // namespace
}  // namespace shrt
