// The node-table loader (a scanner, with the full parser behind it) against the full
// loader: the same table, or the same error, for every text.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <mutex>

#include "gltf/load_node_table.hpp"
#include "gltf/scan_node_table.hpp"
#include "io/byte_source.hpp"
#include "test_support.hpp"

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
    std::optional<LoadedNodes> n = load_node_table(memory_source(text), "mem", LoadOptions{}, error);
    return n ? "table: " + resolved(n->table).dump() : "error: " + error;
}
std::string through_document(const std::string& text) {
    std::string error;
    std::optional<Document> d = load_document_from(memory_source(text), "t", ".", LoadOptions{}, error);
    return d ? "table: " + resolved(node_table_from_json(d->json)).dump() : "error: " + error;
}

using test::kAsset;

// Valid glTF the scanner reads itself.
const std::vector<std::string> kScanned = {
    "{" + kAsset + "}",
    "{" + kAsset + R"(, "nodes": []})",
    "\xEF\xBB\xBF{" + kAsset + "}",
    " \t\r\n{" + kAsset + R"(, "nodes": [{}, 3, null, [], "x"], "scenes": [7, {}, {"nodes": 2}, {"nodes": [1, 0]}]})",
    "{" + kAsset + R"(, "scenes": [{"nodes": [0, 5, -1]}], "nodes": [{"children": [1, 2, 99, -7]}, {}, {}]})",
    "{" + kAsset + R"(, "nodes": [{"name": "a\"b\\c\/d\b\f\n\r\t\u00e9\u2603\ud83d\ude00\u0000z"}, {"name": 5},
        {"name": "\u0041", "name": "last"}, {"name": "é☃😀"}, {"n\u0061me": "escaped key"}]})",
    "{" + kAsset + R"(, "nodes": [{"translation": [0, -0, 1E+05]}, {"scale": [0.5e-1, -10.25, 1e0]}]})",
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
    // What from_chars reads and JSON does not.
    "{" + kAsset + R"(, "nodes": [{"matrix": [1.e5]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [-01]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [00]}]})",
    "{" + kAsset + R"(, "nodes": [{"matrix": [-.5]}]})",
    "{" + kAsset + R"(, "nodes": [{"translation": [inf, 0, 0]}]})",
    "{" + kAsset + R"(, "nodes": [{"translation": [-inf, 0, 0]}]})",
    "{" + kAsset + R"(, "nodes": [{"translation": [nan, 0, 0]}]})",
    "{" + kAsset + R"(, "nodes": [{"translation": [0x10, 0, 0]}]})",
    "{" + kAsset + R"(, "nodes": [{"scale": [1.5e+, 1, 1]}]})",
    "{" + kAsset + R"(, "nodes": [{"scale": [1.5.5, 1, 1]}]})",
    "{" + kAsset + R"(, "nodes": [{"scale": [1, 1, 1-2]}]})",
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
    // Its members, read again with the node.
    NodeRecord node;
    std::vector<MemberSpan> members;
    ASSERT_TRUE(scan_node(text, spans.nodes[0], node, members));
    ASSERT_EQ(members.size(), 2u);
    EXPECT_EQ(members[0].key, "name");
    EXPECT_EQ(at(members[0].member), R"("name": "a")");
    EXPECT_EQ(at(members[1].value), "[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]");
    EXPECT_EQ(node.name, "a");
    std::vector<MemberSpan> only;  // the spans alone
    ASSERT_TRUE(scan_node_members(text, spans.nodes[0], only));
    EXPECT_EQ(only, members);
    for (size_t i : {1, 2}) {
        EXPECT_TRUE(scan_node(text, spans.nodes[i], node, members));
        EXPECT_TRUE(members.empty());
    }
    // A decoded key lives in a buffer the value after it reuses (a longer escaped key there
    // moves it): it is not recorded, and the text is not plain.
    const std::string escaped = "{" + kAsset + R"(, "aaaaaaaaaaaaaaaaaaa\u0061": {"bbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbbb)"
                                R"(bbbbbbbbbbbbbbbbbbb\u0062": 0}, "cccccccccccccccccccc": 0, "nodes": [{"n\u0061me": 1}]})";
    ASSERT_TRUE(scan_node_table(escaped, spans));
    EXPECT_FALSE(spans.plain);
    EXPECT_EQ(spans.top_level.size(), 3u);
    EXPECT_FALSE(scan_node(escaped, spans.nodes[0], node, members));
    EXPECT_FALSE(scan_node_members(escaped, spans.nodes[0], members));
    // Read alone, a node with a repeated key is not plain either: among few members, and
    // among the many that are sorted to be compared.
    for (const std::string& repeated : {std::string(R"({"a": 1, "b": 2, "a": 3})"), [] {
             std::string many = "{";
             for (int i = 0; i < 40; ++i) many += "\"k" + std::to_string(i) + "\": 0, ";
             return many + R"("k7": 1})";
         }()}) {
        const std::string doc = "{" + kAsset + R"(, "nodes": [)" + repeated + "]}";
        const size_t begin = doc.find(repeated);
        EXPECT_FALSE(scan_node(doc, TextSpan{begin, begin + repeated.size()}, node, members)) << repeated;
        EXPECT_FALSE(scan_node_members(doc, TextSpan{begin, begin + repeated.size()}, members)) << repeated;
        const std::string fine = doc.substr(0, begin) + "{}" + doc.substr(begin + repeated.size());
        EXPECT_TRUE(scan_node(fine, TextSpan{begin, begin + 2}, node, members));
    }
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


// A node as large files have them (a name and TRS, some 110 bytes: large enough beside its
// tables that the scan reads them on two threads); `sep` between its tokens.
std::string named_trs_node(int i, const char* sep) {
    const std::string s(sep);
    return "{\"name\":" + s + "\"node " + std::to_string(i) + "\"," + s + "\"translation\":" + s + "[1.25," + s +
           "2.5," + s + "3]," + s + "\"rotation\":" + s + "[0," + s + "0.7071067811865476," + s + "0," + s +
           "0.7071067811865476]}";
}

// Everything a scan says, as text: the table, the spans, whether it scanned at all.
std::string scan_said(const std::string& text, const ScanOptions& options, size_t* aside = nullptr) {
    NodeSpans spans;
    std::optional<ScannedNodes> s = scan_node_table(text, spans, options);
    if (!s) return "deferred";
    if (aside) *aside = s->nodes_aside;
    auto span = [](TextSpan t) { return json{t.begin, t.end}; };
    auto members = [&](const std::vector<MemberSpan>& ms) {
        json out = json::array();
        for (const MemberSpan& m : ms) out.push_back({m.key, span(m.member), span(m.value)});
        return out;
    };
    json nodes = json::array(), node_members = json::array();
    for (TextSpan t : spans.nodes) {
        nodes.push_back(span(t));
        NodeRecord unused;
        std::vector<MemberSpan> ms;
        const bool plain = scan_node(text, t, unused, ms);  // read again, with its members
        node_members.push_back({plain, members(ms)});
        std::vector<MemberSpan> only;  // the same spans, the values not read
        EXPECT_EQ(scan_node_members(text, t, only), plain);
        if (plain) {
            EXPECT_EQ(members(only), members(ms));
        }
    }
    return json{resolved(s->table), s->asset.is_object, s->asset.version ? *s->asset.version : "-",
                members(spans.top_level), nodes, node_members, spans.plain}
        .dump();
}

// A random document of many nodes, with what could mislead a second thread starting
// halfway: names and extras holding `}, {`, escapes, repeated keys, a large member after
// the nodes that looks like more of them.
std::string many_nodes(uint64_t seed) {
    uint64_t state = seed;
    auto next = [&state] { return (state = state * 6364136223846793005ull + 1442695040888963407ull) >> 33; };
    auto space = [&] { return std::string(next() % 4 == 0 ? " \n\t" : next() % 2 ? " " : ""); };
    auto number = [&] {
        const char* forms[] = {"1", "-0", "0.5", "1e2", "-2.25E-3", "3.0", "12345678901234567"};
        return std::string(forms[next() % 7]);
    };
    auto numbers = [&](int n) {
        std::string a = "[";
        for (int i = 0; i < n; ++i) a += (i ? "," + space() : "") + number();
        return a + "]";
    };
    const size_t count = 20 + next() % 300;
    auto node = [&](size_t i) {
        std::vector<std::string> members;
        if (next() % 3) {
            const char* names[] = {"n", "a}, {b", R"(}, {\"name\": 1)", R"(\u0041}\\)", "é"};
            members.push_back("\"name\":" + space() + "\"" + names[next() % 5] + std::to_string(i) + "\"");
        }
        if (next() % 3 == 0) {
            std::string c = "[";
            for (int k = 0, n = static_cast<int>(next() % 4); k < n; ++k)
                c += (k ? "," : "") + std::to_string(next() % count);
            members.push_back("\"children\":" + space() + c + "]");
        }
        if (next() % 2)
            members.push_back("\"matrix\":" + numbers(next() % 8 ? 16 : 15));
        else {
            members.push_back("\"translation\":" + space() + numbers(3));
            members.push_back("\"rotation\":" + numbers(4));
        }
        if (next() % 2) members.push_back("\"mesh\":" + space() + std::to_string(next() % 3));
        if (next() % 5 == 0) members.push_back(R"("extras": {"list": [{"a": 1}, {"b": [2, {"c": "}, {"}]}]})");
        if (next() % 7 == 0) members.push_back(R"("extensions": {"KHR_lights_punctual": {"light": 0}})");
        if (next() % 40 == 0) members.push_back("\"mesh\": 1");          // repeated, or not
        if (next() % 60 == 0) members.push_back("\"sc\\u0061le\": [1, 1, 1]");  // an escaped key
        if (next() % 50 == 0) return std::string("7");                      // not an object
        std::string o = "{" + space();
        for (size_t k = 0; k < members.size(); ++k) o += (k ? "," + space() : "") + members[k];
        return o + space() + "}";
    };
    std::string text = "{" + kAsset + ", \"scenes\": [{\"nodes\": [0]}], \"nodes\":" + space() + "[";
    for (size_t i = 0; i < count; ++i) text += (i ? "," + space() : "") + node(i);
    text += "]";
    if (next() % 3 == 0) {  // after the nodes, more than their size of objects like them
        text += ", \"extras\": [";
        for (size_t i = 0; i < count + 50; ++i) text += (i ? ", " : "") + node(i);
        text += "]";
    }
    return text + "}";
}

// The room reserved for the two threads' tables follows the nodes, not what else the text
// holds: a scene of many roots read before them, or a large member after a few of them.
// Before, the first made the table reserve 3 GB of items for 100,000 nodes, the second
// some 19 million records (6.6 GB) for 40 nodes and a 50 MB string (8 MB here).
TEST(ScanNodeTable, TwoThreadsReserveForTheNodesOnly) {
    const ScanOptions two{2, 0};
    std::string roots = "{" + kAsset + R"(, "scenes": [{"nodes": [0)";
    for (int i = 1; i < 100000; ++i) roots += "," + std::to_string(i);
    roots += R"(]}], "nodes": [{})";
    for (int i = 1; i < 100000; ++i) roots += "," + named_trs_node(i, "");
    roots += "]}";
    // Both readings, compared whole (scan_said's text of these would be hundreds of MB).
    auto agree = [](const std::string& text, const ScannedNodes& two_threads, const NodeSpans& their_spans) {
        NodeSpans spans;
        std::optional<ScannedNodes> one = scan_node_table(text, spans, ScanOptions{1});
        return one && one->table == two_threads.table && spans == their_spans;
    };
    NodeSpans spans;
    std::optional<ScannedNodes> s = scan_node_table(roots, spans, two);
    ASSERT_TRUE(s);
    EXPECT_GT(s->nodes_aside, 0u);
    EXPECT_EQ(s->table.items.size(), 100000u);
    EXPECT_LT(s->table.items.capacity(), 400000u);
    EXPECT_TRUE(agree(roots, *s, spans));

    // 40 nodes, the last with 8 MB of "{},{},..." in a string: the second thread starts
    // in it, and stops once it has filled the room a rest of nodes like the first would take.
    std::string few = "{" + kAsset + R"(, "nodes": [{})";
    for (int i = 1; i < 40; ++i) few += R"(,{"name":"n","translation":[1,2,3]})";
    few += R"(,{"extras": ")";
    for (int i = 0; i < (8 << 20) / 3; ++i) few += "{},";
    few += R"("}]})";
    s = scan_node_table(few, spans, two);
    ASSERT_TRUE(s);
    EXPECT_EQ(s->nodes_aside, 0u);
    EXPECT_LT(s->table.nodes.capacity() * sizeof(NodeRecord), 8 * few.size());
    EXPECT_TRUE(agree(few, *s, spans));
}

// Read on two threads, a nodes array gives what one thread reads: every table, span and
// deferral alike, whether the second thread's start was a real element's, a string's
// inside, past the array, or in damaged text.
TEST(ScanNodeTable, TwoThreadsReadWhatOneReads) {
    const ScanOptions one{1}, two{2, 0};
    size_t split = 0, deferred = 0;
    for (uint64_t seed = 1; seed <= 300; ++seed) {
        std::string text = many_nodes(seed);
        if (seed % 4 == 0) {  // damage in the second half
            const size_t at = text.size() / 2 + seed * 7919 % (text.size() / 2);
            text[at] = "\"[]{},:-.e\\x"[seed % 12];
        }
        size_t aside = 0;
        const std::string alone = scan_said(text, one);
        ASSERT_EQ(scan_said(text, two, &aside), alone) << "seed " << seed;
        split += aside > 0;
        deferred += alone == "deferred";
    }
    // The test means something only if most texts were split and some deferred.
    EXPECT_GT(split, 100u);
    EXPECT_GT(deferred, 20u);
    EXPECT_LT(deferred, 100u);
}

TEST(ScanNodeTable, SplitsOnlyWhenAskedAndLargeEnough) {
    std::string text = "{" + kAsset + R"(, "nodes": [{"mesh": 0})";
    for (int i = 1; i < 200; ++i) text += ", " + named_trs_node(i, " ");
    text += "]}";
    size_t aside = 0;
    scan_said(text, ScanOptions{2, 0}, &aside);
    EXPECT_GT(aside, 80u);
    EXPECT_LT(aside, 100u);
    scan_said(text, ScanOptions{1, 0}, &aside);
    EXPECT_EQ(aside, 0u);
    scan_said(text, ScanOptions{2, text.size()}, &aside);
    EXPECT_EQ(aside, 0u);
}

// A visitor that keeps every record it is given, and where it was.
struct Recorder final : NodeVisitor {
    std::vector<NodeRecord> records;
    std::vector<TextSpan> spans;
    size_t appended = 0;  // of the records, those of a part
    void visit(const NodeRecord& record, TextSpan text) override {
        records.push_back(record);
        spans.push_back(text);
    }
    void restart() override { records.clear(), spans.clear(); }
    std::unique_ptr<NodeVisitor> part() const override { return std::make_unique<Recorder>(); }
    void append(NodeVisitor& visitor, uint32_t items) override {
        auto& part = static_cast<Recorder&>(visitor);
        appended += part.records.size();
        for (NodeRecord& r : part.records) {
            if (r.children.shape == IndexList::Shape::items) r.children.begin += items, r.children.end += items;
            records.push_back(r);
        }
        spans.insert(spans.end(), part.spans.begin(), part.spans.end());
    }
};

// What a scan with a visitor said: the table it kept (no records) with the visitor's
// records put in, and the spans, as scan_said has them; each span read again by
// scan_node must give its record but for the children.
// `spans_too`: scanned recording spans as well (as rewrite scans), which must be those of
// a scan without a visitor.
std::string visited_said(const std::string& text, ScanOptions options, size_t* aside = nullptr, bool spans_too = false) {
    Recorder recorder;
    std::optional<ScannedNodes> s;
    if (spans_too) {
        NodeSpans spans, alone;
        const bool scanned_alone = scan_node_table(text, alone, options).has_value();
        options.visitor = &recorder;
        s = scan_node_table(text, spans, options);
        EXPECT_EQ(s.has_value(), scanned_alone);
        if (s && scanned_alone) {
            EXPECT_EQ(spans, alone) << text;
        }
    } else {
        options.visitor = &recorder;
        s = scan_node_table(text, options);
    }
    if (!s) return "deferred";
    if (aside) *aside = s->nodes_aside;
    EXPECT_EQ(s->nodes_aside, recorder.appended);
    EXPECT_TRUE(s->table.nodes.empty());
    for (size_t i = 0; i < recorder.spans.size(); ++i) {
        NodeRecord again, expected = recorder.records[i];
        const TextSpan at = recorder.spans[i];
        EXPECT_TRUE(scan_node(std::string_view(text).substr(at.begin, at.end - at.begin), again));
        expected.children = IndexList{};
        EXPECT_EQ(again, expected) << "node " << i << " of " << text;
    }
    s->table.nodes = recorder.records;
    json nodes = json::array();
    for (TextSpan t : recorder.spans) nodes.push_back({t.begin, t.end});
    return json{resolved(s->table), s->asset.is_object, s->asset.version ? *s->asset.version : "-", nodes}.dump();
}
// The same parts of scan_said's text.
std::string recorded_said(const std::string& text, const ScanOptions& options) {
    const std::string said = scan_said(text, options);
    if (said == "deferred") return said;
    const json j = json::parse(said);
    return json{j[0], j[1], j[2], j[4]}.dump();
}

// A visitor is given what the table would hold, in order, with each element's span, on
// one thread or two: the same records, the same deferrals, and every node read again
// from its span alone as it was read in the whole; the spans recorded beside it are those
// recorded without it.
TEST(ScanNodeTable, AVisitorIsGivenWhatTheTableWouldHold) {
    for (const std::string& text : kScanned) {
        const std::string t(without_bom(text));
        EXPECT_EQ(visited_said(t, ScanOptions{1}), recorded_said(t, ScanOptions{1})) << text;
        EXPECT_EQ(visited_said(t, ScanOptions{1}, nullptr, true), recorded_said(t, ScanOptions{1})) << text;
    }
    for (const std::string& text : kDeferred) EXPECT_EQ(visited_said(text, ScanOptions{1}), "deferred") << text;
    const ScanOptions one{1}, two{2, 0};
    size_t split = 0;
    for (uint64_t seed = 1; seed <= 300; ++seed) {
        std::string text = many_nodes(seed);
        if (seed % 4 == 0) text[text.size() / 2 + seed * 7919 % (text.size() / 2)] = "\"[]{},:-.e\\x"[seed % 12];
        size_t aside = 0;
        const std::string alone = recorded_said(text, one);
        ASSERT_EQ(visited_said(text, one), alone) << "seed " << seed;
        ASSERT_EQ(visited_said(text, two, &aside), alone) << "seed " << seed;
        split += aside > 0;
        ASSERT_EQ(visited_said(text, two, nullptr, true), alone) << "seed " << seed;
    }
    EXPECT_GT(split, 100u);
}

// A text the scan leaves to the parser after its visitor saw some nodes: the visitor is
// restarted (it holds none), and the table has the records.
TEST(ScanNodeTable, ALoadTheParserFinishesLeavesTheVisitorEmpty) {
    const std::string text = "{" + kAsset + R"(, "nodes": [{"name": "a"}, {"children": [1.5]}, {}]})";
    Recorder recorder;
    ScanOptions options;
    options.visitor = &recorder;
    std::string error;
    std::optional<LoadedNodes> n = load_node_table(memory_source(text), "mem", LoadOptions{}, error, options);
    ASSERT_TRUE(n) << error;
    EXPECT_FALSE(n->visited);
    EXPECT_EQ(n->table.nodes.size(), 3u);
    EXPECT_TRUE(recorder.records.empty());

    const std::string scanned = "{" + kAsset + R"(, "nodes": [{"name": "a"}, {"children": [0]}]})";
    n = load_node_table(memory_source(scanned), "mem", LoadOptions{}, error, options);
    ASSERT_TRUE(n) << error;
    EXPECT_TRUE(n->visited);
    EXPECT_TRUE(n->table.nodes.empty());
    ASSERT_EQ(recorder.records.size(), 2u);
    // The source is gone: the held text's owner keeps its bytes (AddressSanitizer would
    // see them freed).
    ASSERT_TRUE(n->text.owner);
    EXPECT_EQ(n->text.text.substr(recorder.spans[1].begin, recorder.spans[1].end - recorder.spans[1].begin),
              R"({"children": [0]})");
}

// The scan tells done_with of what it has read as it goes: on one thread, ranges in order,
// each after the last, of 4 MiB or more within the nodes, the last ending where the
// document's last member does; on two, ranges that tile the text, each byte told once.
TEST(ScanNodeTable, TellsWhatTextItIsDoneWith) {
    std::string text = "{" + kAsset + R"(, "nodes": [{})";
    for (int i = 1; i < 150000; ++i) text += "," + named_trs_node(i, "");  // some 16 MB
    text += R"(], "extras": {"x": 1} })";
    const size_t last_member_end = text.size() - 2;
    for (unsigned threads : {1u, 2u}) {
        std::vector<std::pair<size_t, size_t>> told;
        ScanOptions options{threads, 0};
        std::mutex m;
        options.done_with = [&](size_t begin, size_t end) {
            std::lock_guard<std::mutex> lock(m);
            told.emplace_back(begin, end);
        };
        std::optional<ScannedNodes> s = scan_node_table(text, options);
        ASSERT_TRUE(s);
        ASSERT_GE(told.size(), 4u);
        for (auto [begin, end] : told) {
            EXPECT_LT(begin, end);
            EXPECT_LE(end, last_member_end);
        }
        if (threads == 1) {
            EXPECT_EQ(told.front().first, 0u);
            EXPECT_EQ(told.back().second, last_member_end);
            for (size_t i = 1; i < told.size(); ++i) EXPECT_EQ(told[i].first, told[i - 1].second) << i;
            EXPECT_GE(told[1].second - told[1].first, size_t{4} << 20);
        } else {
            EXPECT_GT(s->nodes_aside, 0u);
            std::sort(told.begin(), told.end());
            size_t covered = 0;
            for (auto [begin, end] : told) {
                EXPECT_EQ(begin, covered);  // no gap, no overlap
                covered = std::max(covered, end);
            }
            EXPECT_EQ(covered, last_member_end);
        }
    }
}

}  // namespace
}  // namespace shrt
