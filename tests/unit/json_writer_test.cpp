#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "text/json_text.hpp"
#include "text/json_writer.hpp"
#include "text/table.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// A document of every shape inspect writes, through the writer.
void write_sample(JsonWriter& w) {
    w.begin_object();
    w.key("shrt").value("0.1.0");
    w.key("files").begin_array(false);
    w.begin_object();
    w.key("translation").begin_array(true);
    for (double v : {1.0, -0.0, 2.5e-310}) w.value(v);
    w.end_array();
    w.key("nothing").null();
    w.key("flags").begin_array(true);
    w.end_array();
    w.key("nested").begin_object();
    w.key("xyz").begin_array(true);
    w.value(int64_t{-3});
    w.end_array();
    w.end_object();
    w.key("none").begin_array(false);
    w.end_array();
    w.key("empty").begin_object();
    w.end_object();
    w.end_object();
    w.begin_object();
    w.key("index").value(7);
    w.end_object();
    w.end_array();
    w.end_object();
}

json sample_tree() {
    json file1 = {{"translation", {1.0, -0.0, 2.5e-310}}, {"nothing", nullptr}, {"flags", json::array()},
                  {"nested", {{"xyz", {-3}}}}, {"none", json::array()}, {"empty", json::object()}};
    return {{"shrt", "0.1.0"}, {"files", {file1, {{"index", 7}}}}};
}

TEST(JsonWriter, LaysOutExactlyAsDumpJson) {
    for (int indent : {-1, 2}) {
        std::string text;
        JsonWriter w(text, indent);
        write_sample(w);
        EXPECT_EQ(text, dump_json(sample_tree(), indent)) << indent;
    }
}

// Separators come from a string of spaces grown to the deepest level yet (40 levels of 7
// here); keys to escape take the longer way. The text is dump_json's.
TEST(JsonWriter, DeepNestingLongAndEscapedKeysLaidOutAsDumpJson) {
    const std::string long_key(300, 'k');
    for (int indent : {-1, 0, 2, 7}) {
        std::string text;
        JsonWriter w(text, indent);
        json tree = json::object();
        json* at = &tree;
        w.begin_object();
        for (int depth = 0; depth < 40; ++depth) {  // 40 levels of 7 spaces: past any buffer
            const std::string name = depth % 3 == 0 ? long_key : depth % 3 == 1 ? "q\"uote\n" : "d" + std::to_string(depth);
            w.key(name).begin_object();
            w.key("n").value(0.25 * depth);
            (*at)[name] = json::object();
            at = &(*at)[name];
            (*at)["n"] = 0.25 * depth;
        }
        w.key("items").begin_array(false);
        for (double v : {1.5, -2.0}) w.value(v);
        w.begin_array(true);
        w.value(3.0);
        w.value(-0.0);
        w.end_array();
        w.end_array();
        (*at)["items"] = {1.5, -2.0, {3.0, -0.0}};
        for (int depth = 0; depth < 40; ++depth) w.end_object();
        w.end_object();
        EXPECT_EQ(text, dump_json(tree, indent)) << "indent " << indent;
    }
}

TEST(JsonWriter, NumbersShortestUnsignedZeroAndNullForNonFinite) {
    std::string text;
    JsonWriter w(text);
    w.begin_array(true);
    for (double v : {-0.0, 0.1, 1.7976931348623157e308, 5e-324, -2e-310, 1e21, 123456789012345680.0, std::nan(""),
                     -HUGE_VAL})
        w.value(v);
    w.value(std::numeric_limits<int64_t>::min());
    w.end_array();
    EXPECT_EQ(text, "[0,0.1,1.7976931348623157e+308,5e-324,-2e-310,1e+21,123456789012345680,null,null,"
                    "-9223372036854775808]");
}

TEST(JsonWriter, EscapesWhatJsonRequiresAndKeepsUtf8) {
    std::string text;
    JsonWriter w(text);
    w.value("comma, \"quote\"\nline\ttab \\ / \xC3\xA9 \xE2\x98\x83 \x01\x7F\x1F");
    EXPECT_EQ(text, "\"comma, \\\"quote\\\"\\nline\\ttab \\\\ / \xC3\xA9 \xE2\x98\x83 \\u0001\x7F\\u001f\"");
}

TEST(JsonWriter, RawValuesAreCopied) {
    std::string text;
    JsonWriter w(text);
    w.begin_object();
    w.key("a").raw("{\"b\":[1,2]}");
    w.key("c").value(1);
    w.end_object();
    EXPECT_EQ(text, "{\"a\":{\"b\":[1,2]},\"c\":1}");
}

TEST(JsonWriter, MembersWrittenBeforeAreCopiedAndCounted) {
    std::string text;
    JsonWriter w(text);
    for (int line = 0; line < 2; ++line) {  // one writer, a top-level object a line
        w.begin_object();
        w.members("\"a\":1,\"b\":[2]", 2);
        w.key("c").value(line);
        w.end_object();
        text += '\n';
    }
    w.begin_object();
    w.key("z").value(0);
    w.members("\"a\":1", 1);
    w.members("", 0);
    w.end_object();
    EXPECT_EQ(text, "{\"a\":1,\"b\":[2],\"c\":0}\n{\"a\":1,\"b\":[2],\"c\":1}\n{\"z\":0,\"a\":1}");
}

TEST(Table, PadsColumnsByCodePointsAndTrimsLineEnds) {
    Table t({"n", "name", "x"}, {true, false});
    t.cell("1"), t.cell("\xC3\xA9t\xC3\xA9"), t.cell(""), t.end_row();
    t.cell("10"), t.cell("-"), t.cell("y"), t.end_row();
    std::string out = "before\n";
    t.format(out, "  ");
    EXPECT_EQ(out,
              "before\n"
              "   n  name  x\n"
              "   1  \xC3\xA9t\xC3\xA9\n"
              "  10  -     y\n");
    EXPECT_EQ(t.rows(), 2u);
}

TEST(Table, CsvFieldsQuotedOnlyWhenNeeded) {
    auto field = [](std::string_view v) {
        std::string out = "|";
        append_csv_field(out, v);
        return out;
    };
    EXPECT_EQ(field("plain name"), "|plain name");
    EXPECT_EQ(field("a,b"), "|\"a,b\"");
    EXPECT_EQ(field("say \"hi\""), "|\"say \"\"hi\"\"\"");
    EXPECT_EQ(field("two\nlines"), "|\"two\nlines\"");
    EXPECT_EQ(field("carriage\rreturn"), "|\"carriage\rreturn\"");
}

}  // namespace
}  // namespace shrt
