// The node-table loader (a scanner, with the full parser behind it) against the full
// loader: the same table, or the same error, for every text.
#include <gtest/gtest.h>

#include <cstring>

#include "gltf/load_node_table.hpp"
#include "gltf/scan_node_table.hpp"
#include "io/byte_source.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// A table with its index lists resolved to entry texts: equal exactly when two tables say
// the same, wherever their entries are stored.
json resolved(const NodeTable& t) {
    auto list = [&](const IndexList& l) -> json {
        if (l.shape == IndexList::Shape::absent) return "absent";
        if (l.shape == IndexList::Shape::not_array) return "not an array";
        json items = json::array();
        for (size_t at = l.begin; at < l.end; ++at) items.push_back(t.item_text(at));
        return items;
    };
    auto numbers = [](const auto& m) -> json {
        json v = {static_cast<int>(m.shape), m.bad, m.bad_is_number};
        for (double d : m.values) {  // bit for bit: -0 and 0 differ
            uint64_t bits;
            std::memcpy(&bits, &d, 8);
            v.push_back(bits);
        }
        return v;
    };
    json out = json::array();
    for (const NodeRecord& r : t.nodes)
        out.push_back({r.is_object, r.name ? json(*r.name) : json(nullptr), list(r.children), numbers(r.matrix),
                       numbers(r.translation), numbers(r.rotation), numbers(r.scale),
                       {static_cast<int>(r.mesh.shape), r.mesh.index}, r.has_skin, r.has_camera, r.extensions});
    json scenes = json::array();
    for (const IndexList& s : t.scenes) scenes.push_back(list(s));
    return {{"nodes", out}, {"scenes", scenes}};
}

// "table: ..." or "error: ..." from either loader.
std::string through_node_table(const std::string& text) {
    std::string error;
    std::optional<LoadedNodes> n = load_node_table(*memory_source(text), "mem", LoadOptions{}, error);
    return n ? "table: " + resolved(n->table).dump() : "error: " + error;
}
std::string through_document(const std::string& text) {
    std::string error;
    std::optional<Document> d = load_document_from(memory_source(text), "t", ".", LoadOptions{}, error);
    return d ? "table: " + resolved(node_table_from_json(d->json)).dump() : "error: " + error;
}

const std::string kAsset = R"("asset": {"version": "2.0"})";

// Valid glTF the scanner reads itself.
const std::vector<std::string> kScanned = {
    "{" + kAsset + "}",
    "{" + kAsset + R"(, "nodes": []})",
    "\xEF\xBB\xBF{" + kAsset + "}",
    " \t\r\n{" + kAsset + R"(, "nodes": [{}, 3, null, [], "x"], "scenes": [7, {}, {"nodes": 2}, {"nodes": [1, 0]}]})",
    "{" + kAsset + R"(, "scenes": [{"nodes": [0, 5, -1]}], "nodes": [{"children": [1, 2, 99, -7]}, {}, {}]})",
    "{" + kAsset + R"(, "nodes": [{"name": "a\"b\\c\/d\b\f\n\r\t\u00e9\u2603\ud83d\ude00\u0000z"}, {"name": 5},
        {"name": "\u0041", "name": "last"}, {"name": "é☃😀"}, {"n\u0061me": "escaped key"}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [1, -0, -0.0, 0e5, 1E+2, 2.5e-310, 4e-324, 1.7976931348623157e308,
        123456789012345678901234567890, -9223372036854775809, 18446744073709551616, 0.1, 1e-7, -1.5E-3, 9e15, 1]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [1, 2]}, {"translation": "x"}, {"rotation": [0, 0, "z", 1]},
        {"scale": [1, null, [2]]}, {"scale": [1, 1, 1, 1]}, {"translation": [1, 2, 3], "translation": [4, 5, 6]},
        {"rotation": [0, 0, 0, 1], "rotation": 3}]})",
    "{" + kAsset + R"(, "extras": {"a": [[[{"b": [true, false, null, -1.5e+10, "\u00ff"]}]]], "": {}},
        "extensionsUsed": [], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "nodes": [{"mesh": 0, "extras": {"matrix": "not this one"}, "extensions": {"x": {"children": "no"}}}]})",
    // What a node draws or carries, as bake reads it: a mesh index is an unsigned integer
    // as the parser has one ("-0" and 1.0 are not; past 64 bits is a float).
    "{" + kAsset + R"(, "nodes": [{"mesh": 0}, {"mesh": 18446744073709551615}, {"mesh": 18446744073709551616},
        {"mesh": -0}, {"mesh": -3}, {"mesh": 1.0}, {"mesh": 1e0}, {"mesh": "1"}, {"mesh": null}, {"mesh": [1]},
        {"mesh": 2, "mesh": {}}, {"mesh": {}, "mesh": 7}, {"skin": null}, {"camera": 0, "skin": 1}, {"camera": {}},
        {"extensions": {"B": 1, "A": {"x": [1]}, "B": 2, "C": 3}}, {"extensions": []}, {"extensions": {}},
        {"extensions": {"A": 1}, "extensions": 5}, {"extensions": 5, "extensions": {"Z": null}}]})",
    R"({"asset": {"generator": "g", "version": "2.1", "extras": [1]}})",
    R"({"asset": {"version": "1.0"}})",
    R"({"asset": {"version": 2}})",
    R"({"asset": {"version": "2.0", "version": null}})",
    R"({"asset": []})",
    R"({"nodes": []})",
    "{" + kAsset + ", " + kAsset + R"(, "nodes": [{}], "nodes": [{}, {}], "scenes": [{}], "scenes": 1})",
    // 512 levels (the document and 511 arrays) is as deep as the parser goes.
    "{" + kAsset + R"(, "extras": )" + std::string(511, '[') + std::string(511, ']') + "}",
    "{" + kAsset + R"(, "extras": [1e308, -1.7976931348623157E+308, 1)" + std::string(299, '0') + "]}",
};

// Valid JSON left to the full parser, and texts it rejects.
const std::vector<std::string> kDeferred = {
    "\xEF\xBB\xBF\xEF\xBB\xBF{" + kAsset + "}",
    "{" + kAsset + R"(, "nodes": [{"children": [1.5]}, {"children": ["x"]}, {"children": [9223372036854775808]},
        {"children": [true, null, {}, [1]]}, {"children": [1e2]}]})",
    "{" + kAsset + R"(, "scenes": [{"nodes": [0.0, 18446744073709551616]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [1e400]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [-1e-400]}]})",
    "{" + kAsset + R"(, "extras": )" + std::string(600, '[') + std::string(600, ']') + "}",
    "{" + kAsset + R"(, "extras": )" + std::string(512, '[') + std::string(512, ']') + "}",
    "{" + kAsset + R"(, "extras": )" + std::string(511, '[') + "{}" + std::string(511, ']') + "}",
    // Past double range where the scanner skips: the parser's error (or, for underflow, value).
    "{" + kAsset + R"(, "extras": {"x": 1e400}})",
    "{" + kAsset + R"(, "meshes": [{"weights": [-1E+999]}], "nodes": [{"mesh": 0}]})",
    "{" + kAsset + R"(, "extras": [1)" + std::string(320, '0') + "]}",
    "{" + kAsset + R"(, "extras": [1e-400]})",
    "{" + kAsset + R"(, "nodes": [{"mesh": 1e400}]})",
    "{" + kAsset + R"(, "nodes": [{"mesh": 01}]})",
    "{" + kAsset + R"(, "nodes": [{"extensions": {"A": 1e999}}]})",
    "",
    "[]",
    "{" + kAsset + "} x",
    "{" + kAsset + ",}",
    "{" + kAsset + R"(, "nodes": [{},]})",
    "{" + kAsset + R"(, "nodes": [{"name": "unterminated}]})",
    "{" + kAsset + R"(, "nodes": [{"name": "bad \x escape"}]})",
    "{" + kAsset + R"(, "nodes": [{"name": "\ud800 lone high"}]})",
    "{" + kAsset + R"(, "nodes": [{"name": "\udc00 lone low"}]})",
    "{" + kAsset + R"(, "nodes": [{"name": "\u12g4"}]})",
    "{" + kAsset + ", \"nodes\": [{\"name\": \"tab\there\"}]}",
    "{" + kAsset + ", \"nodes\": [{\"name\": \"\xC0\x80 overlong\"}]}",
    "{" + kAsset + ", \"nodes\": [{\"name\": \"\xED\xA0\x80 surrogate\"}]}",
    "{" + kAsset + ", \"nodes\": [{\"name\": \"\xF5\x80\x80\x80 too big\"}]}",
    "{" + kAsset + ", \"nodes\": [{\"name\": \"\xE2\x98 cut\"}]}",
    "{" + kAsset + ", \"nodes\": [{\"name\": \"\x80 continuation\"}]}",
    "{" + kAsset + R"(, "nodes": [{"matrix": [01]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [1.]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [.5]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [-]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [+1]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [1e]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [NaN]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [tru]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [1 2]}]})",
    "{" + kAsset + R"(, "nodes" [{}]})",
    "{" + kAsset + R"(, nodes: []})",
    std::string("{\"asset\": {\"version\": \"2.0\"}, \"x\": \"nul\0here\"}", 40),
};

TEST(ScanNodeTable, ReadsValidDocumentsItself) {
    for (const std::string& text : kScanned) {
        EXPECT_TRUE(scan_node_table(without_bom(text))) << text;
        EXPECT_EQ(through_node_table(text), through_document(text)) << text;
    }
}

TEST(ScanNodeTable, LeavesTheRestToTheParserAndSaysWhatItSays) {
    for (const std::string& text : kDeferred) {
        EXPECT_FALSE(scan_node_table(without_bom(text))) << text;
        EXPECT_EQ(through_node_table(text), through_document(text)) << text;
    }
}

TEST(ScanNodeTable, RecordsWhereMembersAreAndNoKeyItDecoded) {
    const std::string text = "{" + kAsset + R"(, "nodes": [{"name": "a", "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}, 5, {}]})";
    NodeSpans spans;
    ASSERT_TRUE(scan_node_table(text, spans));
    EXPECT_TRUE(spans.plain);
    ASSERT_EQ(spans.top_level.size(), 2u);
    EXPECT_EQ(spans.top_level[1].key, "nodes");
    ASSERT_EQ(spans.nodes.size(), 3u);
    auto at = [&](TextSpan s) { return text.substr(s.begin, s.end - s.begin); };
    EXPECT_EQ(at(spans.nodes[1]), "5");
    EXPECT_EQ(at(spans.nodes[2]), "{}");
    EXPECT_EQ(spans.first_member, (std::vector<uint32_t>{0, 2, 2, 2}));
    EXPECT_EQ(at(spans.members[0].member), R"("name": "a")");
    EXPECT_EQ(at(spans.members[1].value), "[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]");
    // A decoded key lives in a buffer the value after it reuses (a longer escaped key there
    // moves it): it is not recorded, and the text is not plain.
    const std::string escaped = "{" + kAsset + R"(, "aaaaaaaaaaaaaaaaaaa\u0061": {"bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb)"
                                R"(bbbbbbbbbbbbbbbbbbb\u0062": 0}, "cccccccccccccccccccc": 0, "nodes": [{"n\u0061me": 1}]})";
    ASSERT_TRUE(scan_node_table(escaped, spans));
    EXPECT_FALSE(spans.plain);
    EXPECT_EQ(spans.top_level.size(), 3u);
    EXPECT_TRUE(spans.members.empty());
    // Repeated keys, among few members and among many.
    ASSERT_TRUE(scan_node_table("{" + kAsset + R"(, "nodes": [{"a": 1, "b": 2, "a": 3}]})", spans));
    EXPECT_FALSE(spans.plain);
    std::string many = "{" + kAsset + R"(, "nodes": [{)";
    for (int i = 0; i < 40; ++i) many += "\"k" + std::to_string(i) + "\": 0, ";
    ASSERT_TRUE(scan_node_table(many + R"("k0": 1}]})", spans));
    EXPECT_FALSE(spans.plain);
    ASSERT_TRUE(scan_node_table(many + R"("k40": 1}]})", spans));
    EXPECT_TRUE(spans.plain);
}

TEST(ScanNodeTable, NumbersAsTheParserReadsThem) {
    std::optional<ScannedNodes> s = scan_node_table(
        "{" + kAsset + R"(, "nodes": [{"translation": [-0, -0.0, 2.4703282292062328e-324]}]})");
    ASSERT_TRUE(s);
    const auto& t = s->table.nodes[0].translation.values;
    EXPECT_FALSE(std::signbit(t[0]));  // the integer -0 is 0
    EXPECT_TRUE(std::signbit(t[1]));
    EXPECT_EQ(t[2], 5e-324);
}

// Every text one byte away from a valid document, and some two: both loaders agree.
TEST(ScanNodeTable, AgreesWithTheParserOnDamagedText) {
    const std::string base = "{" + kAsset + R"(, "scenes": [{"nodes": [0]}], "nodes": [{"name": "n\u00e9", )"
                             R"("children": [1], "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1.5, -2e-3, 0, 1]}, )"
                             R"({"translation": [1, 2, 3], "rotation": [0, 0, 0, 1], "scale": [2, 2, 2], "extras": null}]})";
    const char replacements[] = {'"', '\\', ',', ':', '[', ']', '{', '}', '-', '.', 'e', '0', '9', ' ', 'u', '\x80'};
    uint64_t state = 42;
    auto next = [&state] { return (state = state * 6364136223846793005ull + 1442695040888963407ull) >> 33; };
    for (size_t at = 0; at < base.size(); ++at)
        for (char c : replacements) {
            std::string text = base;
            text[at] = c;
            if (next() % 4 == 0) text[next() % text.size()] = replacements[next() % sizeof replacements];
            ASSERT_EQ(through_node_table(text), through_document(text)) << text;
        }
}

}  // namespace
}  // namespace shrt
