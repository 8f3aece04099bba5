// PieceText: views of held text and appended text, in order, the views into appended
// text never moved by later appends.
#include <gtest/gtest.h>

#include "text/piece_text.hpp"

namespace shrt {
namespace {

TEST(PieceText, ViewsAndAppendsInOrderAppendsJoined) {
    const std::string held = "{\"nodes\": [A, B, C]}";
    const std::string_view input(held);
    PieceText t;
    t.view(input.substr(0, 11));
    t.append("{\"x\"");
    t.append(": 1}");  // continues the append before it
    t.view(input.substr(12, 2));
    t.view(input.substr(14, 0));  // nothing
    t.append("{}");
    t.view(input.substr(15));
    EXPECT_EQ(t.joined(), "{\"nodes\": [{\"x\": 1}, {}, C]}");
    EXPECT_EQ(t.size(), t.joined().size());
    ASSERT_EQ(t.pieces().size(), 5u);
    EXPECT_EQ(t.pieces()[1], "{\"x\": 1}");
    EXPECT_EQ(t.pieces()[0].data(), held.data());  // a view, not a copy
    t.clear();
    EXPECT_EQ(t.joined(), "");
    EXPECT_TRUE(t.pieces().empty());
}

// Three megabytes appended in pieces of 1 to 997 bytes, and one of two megabytes: every
// piece reads as it was written once all are (AddressSanitizer would see a moved block).
TEST(PieceText, AppendedTextStaysWhereItWasWritten) {
    const std::string held(100, 'h');
    PieceText t;
    std::vector<std::string> written;
    std::string expected;
    for (size_t i = 0; expected.size() < (size_t{3} << 20); ++i) {
        written.push_back(std::string(1 + i * 7919 % 997, static_cast<char>('a' + i % 26)));
        t.view(std::string_view(held).substr(i % 100, 1));
        t.append(written.back());
        expected += held[i % 100];
        expected += written.back();
    }
    const std::string large(size_t{2} << 20, 'L');
    t.append(large);
    expected += large;
    // The large one has a block of its own: a piece of its own.
    ASSERT_EQ(t.pieces().size(), 2 * written.size() + 1);
    for (size_t i = 0; i < written.size(); ++i) ASSERT_EQ(t.pieces()[2 * i + 1], written[i]) << i;
    EXPECT_EQ(t.pieces().back(), large);
    EXPECT_EQ(t.joined(), expected);
    EXPECT_EQ(t.size(), expected.size());
}

}  // namespace
}  // namespace shrt
