#include <gtest/gtest.h>

#include <cmath>

#include "text/json_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

TEST(JsonText, NumbersAreShortestWhereNlohmannIsNot) {
    // Why shrt writes its own numbers: nlohmann's Grisu2 output is longer than needed.
    json v = 4.1752050594835e+78;
    EXPECT_EQ(v.dump(), "4.1752050594835004e+78");
    EXPECT_EQ(dump_json(v), "4.1752050594835e+78");
    EXPECT_EQ(json(1.0).dump(), "1.0");
    EXPECT_EQ(dump_json(json(1.0)), "1");
    EXPECT_EQ(dump_json(json(-0.0)), "0");
    EXPECT_EQ(dump_json(json(0.1)), "0.1");
    EXPECT_EQ(dump_json(json(std::nan(""))), "null");
    EXPECT_EQ(dump_json(json(INFINITY)), "null");
}

TEST(JsonText, IntegersStringsAndLiterals) {
    json v = {{"i", -3}, {"u", uint64_t{18446744073709551615u}}, {"s", "a\"b\n\u00e9"}, {"t", true}, {"n", nullptr}};
    EXPECT_EQ(dump_json(v), R"({"i":-3,"u":18446744073709551615,"s":"a\"b\n)" "\u00e9" R"(","t":true,"n":null})");
}

// A message that quotes bytes from a file (an OBJ token, a file name) may not be UTF-8:
// written as U+FFFD, where nlohmann's escaper would throw (and lint --format json abort).
TEST(JsonText, BytesThatAreNotUtf8BecomeReplacementCharacters) {
    EXPECT_EQ(dump_json(json("'\xC5" "0' is not a number")), "\"'\xEF\xBF\xBD" "0' is not a number\"");
    EXPECT_EQ(dump_json(json::object({{"file\xFF", "ok"}})), "{\"file\xEF\xBF\xBD\":\"ok\"}");
    EXPECT_EQ(dump_json(json("caf\xC3\xA9")), "\"caf\xC3\xA9\"");  // valid UTF-8 is kept
}

TEST(JsonText, IndentedKeepsFlatArraysOnOneLine) {
    json v;
    v["translation"] = {1.0, 2.5, -3.0};
    v["nodes"] = json::array({json{{"index", 0}}});
    v["empty"] = json::object();
    v["none"] = json::array();
    EXPECT_EQ(dump_json(v, 2),
              "{\n"
              "  \"translation\": [1, 2.5, -3],\n"
              "  \"nodes\": [\n"
              "    {\n"
              "      \"index\": 0\n"
              "    }\n"
              "  ],\n"
              "  \"empty\": {},\n"
              "  \"none\": []\n"
              "}");
}

TEST(JsonText, RoundTripsThroughAParser) {
    json v = {{"a", {0.1, 1e-300, 123456789.125, -2.5e17}}, {"b", {{"c", "d"}}}};
    for (int indent : {-1, 2}) EXPECT_EQ(json::parse(dump_json(v, indent)), v) << indent;
}

// Replacing members writes what copying the document, changing them and dumping it would.
TEST(JsonText, ReplacedMembersAreWrittenInPlaceLeftOutOrAdded) {
    const json doc = json::parse(R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":4}],"nodes":[{"mesh":0}],
                                     "bufferViews":[{"buffer":0}]})");
    const json buffers = json::parse(R"([{"byteLength":8,"uri":"a.bin"}])");
    const json images = json::parse(R"([{"uri":"b.png"}])");
    json expected = doc;
    expected["buffers"] = buffers;
    expected.erase("bufferViews");
    expected["images"] = images;
    const JsonReplacements replaced = {{"buffers", &buffers, {}}, {"bufferViews", nullptr, {}}, {"images", &images, {}},
                                       {"absent", nullptr, {}}};
    for (int indent : {-1, 2})
        EXPECT_EQ(dump_json(doc, replaced, indent, JsonZero::keep_sign), dump_json(expected, indent, JsonZero::keep_sign))
            << indent;
    const JsonReplacements everything = {{"asset", nullptr, {}}, {"buffers", nullptr, {}}, {"nodes", nullptr, {}},
                                         {"bufferViews", nullptr, {}}};
    EXPECT_EQ(dump_json(doc, everything, 2, JsonZero::keep_sign), "{}");
}

// A member given as text is written as it is, in the member's place or, when the object
// lacks it, at the end; its value in the object is not read.
TEST(JsonText, MembersGivenAsTextAreWrittenAsTheyAre) {
    const json doc = json::parse(R"({"asset":{"version":"2.0"},"nodes":null,"scene":0})");
    const JsonReplacements nodes = {{"nodes", nullptr, "[ {\"mesh\" : 1.50} ]"}, {"extras", nullptr, "{}"}};
    EXPECT_EQ(dump_json(doc, nodes, -1, JsonZero::keep_sign),
              R"({"asset":{"version":"2.0"},"nodes":[ {"mesh" : 1.50} ],"scene":0,"extras":{}})");
    EXPECT_EQ(dump_json(doc, nodes, 2, JsonZero::keep_sign),
              "{\n  \"asset\": {\n    \"version\": \"2.0\"\n  },\n  \"nodes\": [ {\"mesh\" : 1.50} ],\n  \"scene\": 0,\n"
              "  \"extras\": {}\n}");
}

// In pieces, the same text, with the members given as text referred to where they are.
TEST(JsonText, MembersGivenAsTextAreNotCopiedIntoPieces) {
    const json doc = json::parse(R"({"asset":{"version":"2.0"},"nodes":null,"scene":0})");
    const std::string nodes_text = "[ {\"mesh\" : 1.50} ]", extras_text = "{}";
    const JsonReplacements given = {{"nodes", nullptr, nodes_text}, {"extras", nullptr, extras_text}};
    for (int indent : {-1, 2}) {
        const JsonPieces pieces = dump_json_pieces(doc, given, indent, JsonZero::keep_sign);
        std::string joined;
        for (std::string_view piece : pieces.pieces()) joined += piece;
        EXPECT_EQ(joined, dump_json(doc, given, indent, JsonZero::keep_sign));
        EXPECT_EQ(pieces.size(), joined.size());
        const std::vector<std::string_view> views = pieces.pieces();
        ASSERT_EQ(views.size(), 5u) << indent;  // text, nodes, text, extras, the closing brace
        EXPECT_EQ(views[1].data(), nodes_text.data());
        EXPECT_EQ(views[3].data(), extras_text.data());
        EXPECT_EQ(pieces.text.find(nodes_text), std::string::npos);
    }
}

// Long arrays are written in parts on several threads, and the text is the same as written
// on one: separators and line breaks at every edge of a part, flat and nested arrays, a
// member given as text between them, with and without indentation.
TEST(JsonText, ArraysWrittenInPartsOnThreadsAreTheSameText) {
    json doc = json::object();
    doc["asset"] = {{"version", "2.0"}};
    json& accessors = doc["accessors"] = json::array();
    for (int i = 0; i < 10000; ++i)  // 4 full parts and one of 1,808 elements
        accessors.push_back({{"count", i}, {"min", {i * 0.5, -i, 1e-7 * i}}, {"name", "a" + std::to_string(i)}});
    json& flat = doc["weights"] = json::array();
    for (int i = 0; i < 4096; ++i) flat.push_back(i * 0.25);  // exactly two parts
    doc["nodes"] = nullptr;
    doc["short"] = json::array({1, 2, 3});
    const std::string nodes_text = "[{\"mesh\":0}]";
    const JsonReplacements given = {{"nodes", nullptr, nodes_text}};
    for (int indent : {-1, 2}) {
        const std::string expected = dump_json(doc, given, indent, JsonZero::keep_sign);
        for (unsigned threads : {1u, 2u, 3u, 16u}) {
            const JsonPieces pieces = dump_json_pieces(doc, given, indent, JsonZero::keep_sign, threads);
            std::string joined;
            for (std::string_view piece : pieces.pieces()) joined += piece;
            EXPECT_EQ(joined, expected) << "indent " << indent << ", threads " << threads;
            EXPECT_EQ(pieces.size(), expected.size());
            EXPECT_EQ(pieces.parts.size(), threads > 1 ? 7u : 0u) << "indent " << indent << ", threads " << threads;
        }
    }
}

}  // namespace
}  // namespace shrt
