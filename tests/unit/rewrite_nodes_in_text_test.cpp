// rewrite --to trs on the JSON text against the same rewrite on a tree (rewrite_nodes):
// the same messages and counts, a text that parses to the tree's result, every byte of
// what it leaves alone kept, and on text as dump_json writes it, the very bytes dump_json
// writes of the tree's result.
#include <gtest/gtest.h>

#include "gltf/scan_node_table.hpp"
#include "math/compose.hpp"
#include "ops/rewrite_nodes.hpp"
#include "math/euler.hpp"
#include "ops/rewrite_nodes_in_text.hpp"
#include "random_nodes.hpp"
#include "test_support.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

RewriteOptions text_options(ShearPolicy shear = ShearPolicy::keep, RewriteTarget to = RewriteTarget::trs,
                       bool extras = false) {
    RewriteOptions o;
    o.shear = shear;
    o.to = to;
    o.extras = extras;
    return o;
}

// Every option set.
std::vector<RewriteOptions> every_option_set() {
    std::vector<RewriteOptions> out;
    for (bool extras : {false, true}) {
        for (ShearPolicy shear : {ShearPolicy::keep, ShearPolicy::drop, ShearPolicy::error, ShearPolicy::split})
            out.push_back(text_options(shear, RewriteTarget::trs, extras));
        out.push_back(text_options(ShearPolicy::keep, RewriteTarget::matrix, extras));
    }
    // --nodes: a glob and an index (the random documents name some nodes n0, n1, ...),
    // and a selector that matches nothing.
    for (const char* selector : {"n1*,2", "a", "9999"}) {
        std::string error;
        RewriteOptions o = text_options(ShearPolicy::split, RewriteTarget::trs, false);
        o.nodes = parse_node_selector(selector, error);
        out.push_back(o);
    }
    return out;
}

// Scanned as rewrite_document scans: the nodes' links kept, on two threads where the text
// is long enough.
std::optional<TextRewrite> in_text(const std::string& text, const RewriteOptions& o, int indent = -1) {
    NodeSpans spans;
    NodeOutline outline(false, o.nodes ? &*o.nodes : nullptr);
    ScanOptions scan{2};
    scan.visitor = &outline;
    std::optional<ScannedNodes> scanned = scan_node_table(text, spans, scan);
    json members;
    if (!scanned || !parse_top_level_members(text, spans, {"animations", "skins"}, members)) return std::nullopt;
    return rewrite_nodes_in_text(text, scanned->table, outline, spans, members, o, indent);
}

// The outline rewrite scans into says which transform members each node has: nodes that
// cannot change are not read again (a matrix has no TRS to become, TRS no matrix).
TEST(RewriteNodesInText, TheOutlineTellsWhichTransformMembersANodeHas) {
    const std::string text = R"({"asset": {"version": "2.0"}, "nodes": [{}, {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]},
        {"translation": [1, 2, 3]}, {"scale": [1, 2, 3], "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]},
        {"rotation": [0, 0, 0]}, 7, {"name": "x"}]})";
    NodeSpans spans;
    NodeOutline outline(false);
    ScanOptions scan;
    scan.visitor = &outline;
    ASSERT_TRUE(scan_node_table(text, spans, scan));
    using T = NodeOutline::Transform;
    EXPECT_EQ(outline.transform,
              (std::vector<T>{T::neither, T::matrix, T::trs, T::matrix_and_trs, T::unreadable, T::none, T::neither}));
    EXPECT_EQ(spans.nodes.size(), 7u);
    // What the outline says decides which nodes are read again: told that node 1 has TRS,
    // --to trs leaves its matrix as written.
    const std::string sound = R"({"asset": {"version": "2.0"}, "nodes": [{"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1]},
        {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1]}]})";
    NodeOutline told(false);
    scan.visitor = &told;
    std::optional<ScannedNodes> scanned = scan_node_table(sound, spans, scan);
    ASSERT_TRUE(scanned);
    told.transform[1] = T::trs;
    const std::optional<TextRewrite> got = rewrite_nodes_in_text(
        sound, scanned->table, told, spans, json::object(), text_options(ShearPolicy::keep, RewriteTarget::trs, false), -1);
    ASSERT_TRUE(got && got->result.ok);
    EXPECT_EQ(got->result.changed, 1u);
    const std::string out = got->text.joined();
    EXPECT_NE(out.find(R"({"translation": [1, 2, 3]})"), std::string::npos) << out;
    EXPECT_NE(out.find(R"("matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 4, 5, 6, 1])"), std::string::npos) << out;
}

// The rewritten text is views of the input but for the nodes rewritten: of 2,000 nodes
// one has a matrix, and only its new text is held.
TEST(RewriteNodesInText, HoldsOnlyWhatItRewrites) {
    std::string text = R"({"asset": {"version": "2.0"}, "nodes": [)";
    for (int i = 0; i < 2000; ++i)
        text += (i ? ", " : "") + std::string(i == 1000 ? R"({"matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 1,2,3,1]})"
                                                        : R"({"name": "n", "translation": [1, 2, 3]})");
    text += "]}";
    std::optional<TextRewrite> got = in_text(text, text_options(ShearPolicy::keep, RewriteTarget::trs, false));
    ASSERT_TRUE(got && got->result.ok);
    size_t made = 0;
    for (std::string_view p : got->text.pieces())
        if (p.data() < text.data() || p.data() >= text.data() + text.size()) made += p.size();
    // (a node of one member joins new ones with a comma and the white space before it: none)
    const std::string node = R"({"translation": [1, 2, 3],"scale": [2, 2, 2]})";
    EXPECT_EQ(made, node.size());
    ASSERT_EQ(got->text.pieces().size(), 3u);
    EXPECT_EQ(got->text.pieces()[1], node);
    EXPECT_EQ(got->text.pieces()[0].data(), text.data());
}

// Both ways agree; returns the tree's result document.
json expect_same(const std::string& text, const RewriteOptions& o, int indent = -1) {
    json tree = json::parse(text);
    RewriteResult expected = rewrite_nodes(tree, o);
    std::optional<TextRewrite> got = in_text(text, o, indent);
    EXPECT_TRUE(got) << text;
    if (!got) return tree;
    EXPECT_EQ(got->result.ok, expected.ok) << text;
    EXPECT_EQ(got->result.warnings, expected.warnings) << text;
    EXPECT_EQ(got->result.errors, expected.errors) << text;
    EXPECT_EQ(got->result.nothing_selected, expected.nothing_selected) << text;
    EXPECT_EQ(got->result.changed, expected.changed) << text;
    if (expected.ok) {
        EXPECT_EQ(json::parse(got->text.joined()), tree) << text << "\nbecame\n" << got->text.joined();
    } else {
        EXPECT_EQ(got->text.joined(), "");
    }
    return tree;
}

using test::kAsset;

TEST(RewriteNodesInText, AgreesWithTheTreeOnHandWrittenNodes) {
    const std::vector<std::string> texts = {
        "{" + kAsset + "}",
        "{" + kAsset + R"(, "nodes": []})",
        "{" + kAsset + R"(, "nodes": [{"name": "a", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0.000005,0,0,1], "mesh": 0},
            {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]},
            {"mesh": 1, "matrix": [0,2,0,0, -2,0,0,0, 0,0,2,0, 1,2,3,1]},
            {"matrix": [-1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "name": "mirror", "extras": {"k": 1.50}},
            {"matrix": [1,0,0,0, 0.5,1,0,0, 0,0,1,0, 0,0,0,1], "name": "sheared"},
            {"matrix": [1,0,0,0, 0,0,0,0, 0,0,1,0, 0,0,0,1], "name": "zero scale"},
            {"translation": [1, 2, 3], "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 4,5,6,1], "scale": [2, 2, 2]},
            {"translation": [1.50, 2.0e0, 3], "rotation": [0, 0, 0, 1]},
            {"name": "t\u00e9st \"q\"", "matrix": [2,0,0,0, 0,2,0,0, 0,0,2,0, 0,0,0,1]},
            {}, {"children": [1, 2]}]})",
        "{" + kAsset + R"(, "nodes": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,2]}]})",
        "{" + kAsset + R"(, "animations": [{"channels": [{"target": {"node": 0, "path": "rotation"}},
            {"target": {"node": 1, "path": "weights"}}, {"target": {"node": 9}}, 5]}, 3],
            "nodes": [{"rotation": [0, 0, 1, 0]}, {"translation": [1, 0, 0], "extras": 7}, {"scale": [0, 1, 1]},
            {"extras": {"shrt": 1, "other": [1.50]}, "translation": [0, 0, 1]}, {"extras": null},
            {"rotation": [0, 0, 0.70710678118654761e308, 0.7071067811865476]}]})",
        "{" + kAsset + R"(, "nodes": [{"matrix": [1,0,0]}, {"matrix": "x"}, {"scale": [1, null, 1]}, 7]})",
        // unreadable members in a sound graph: errors, whether the node would change or not
        "{" + kAsset + R"(, "nodes": [{"matrix": [1,0,0]}, {"scale": [1, null, 1]}, {"rotation": [0, 0, 0]}, {}]})",
        "{" + kAsset + R"(, "nodes": [{"children": [1]}, {"children": [0]}]})",
        "{" + kAsset + R"(, "nodes": [{"children": [5]}]})",
        "{" + kAsset + R"(, "nodes": {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 1,0,0,1]}})",
        "\n{\n  \"nodes\" : [ { \"matrix\" :\t[ 1 , 0 , 0 , 0 , 0 , 1 , 0 , 0 , 0 , 0 , 1 , 0 , 7 , 8 , 9 , 1 ] } ] ,\n  " +
            kAsset + "\n}\n",
    };
    for (const std::string& text : texts)
        for (const RewriteOptions& o : every_option_set()) expect_same(text, o);
}

TEST(RewriteNodesInText, AgreesWithTheTreeOnRandomDocumentsInEveryLayout) {
    const uint64_t seed = 7;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rng(seed);
    const std::vector<RewriteOptions> sets = every_option_set();
    for (int k = 0; k < 400; ++k) {
        const json doc = test::random_document(rng);
        const RewriteOptions& o = sets[k % sets.size()];
        // One line and indented as shrt writes them: the text path writes the same bytes.
        for (int indent : {-1, 2}) {
            std::string text = dump_json(doc, indent, JsonZero::keep_sign) + (indent < 0 ? "" : "\n");
            json after = expect_same(text, o, indent);
            std::optional<TextRewrite> got = in_text(text, o, indent);
            ASSERT_TRUE(got);
            if (got->result.ok) {
                EXPECT_EQ(got->text.joined(), dump_json(after, indent, JsonZero::keep_sign) + (indent < 0 ? "" : "\n"))
                    << "document " << k;
            }
        }
        // As other tools write them: nlohmann's own layouts.
        expect_same(doc.dump(), o);
        expect_same(doc.dump(4), o, 2);
    }
}

TEST(RewriteNodesInText, KeepsEveryByteItDoesNotRewrite) {
    const std::string head = "{\n  " + kAsset + R"(,
  "nodes": [
    {"translation": [1.50, 2.0e0, 3], "extras": {"why": "kept as written"}},
    { "name" : "m",  "matrix" : [1,0,0,0, 0,1,0,0, 0,0,1,0, 1.0,2.0,3.0,1],  "mesh" : 0 },
    {"matrix": [1,0,0,0, 0.5,1,0,0, 0,0,1,0, 0,0,0,1]}
  ]
}
)";
    std::optional<TextRewrite> got = in_text(head, text_options(), 2);
    ASSERT_TRUE(got);
    ASSERT_TRUE(got->result.ok);
    EXPECT_EQ(got->result.changed, 1u);
    // Only the second node changed; its other members and separators are as they were.
    const std::string expected = "{\n  " + kAsset + R"(,
  "nodes": [
    {"translation": [1.50, 2.0e0, 3], "extras": {"why": "kept as written"}},
    { "name" : "m",  "translation" : [1, 2, 3],  "mesh" : 0 },
    {"matrix": [1,0,0,0, 0.5,1,0,0, 0,0,1,0, 0,0,0,1]}
  ]
}
)";
    EXPECT_EQ(got->text.joined(), expected);
}

TEST(RewriteNodesInText, LeavesToTheTreeWhatItCannotEditInPlace) {
    const std::string m = R"([1,0,0,0, 0,1,0,0, 0,0,1,0, 1,0,0,1])";
    // Repeated or escaped keys: a tree keeps one of a repeated key, text editing would not.
    for (const std::string& text : {"{" + kAsset + R"(, "nodes": [{"matrix": )" + m + R"(, "matrix": )" + m + "}]}",
                                    "{" + kAsset + R"(, "nodes": [{"m\u0061trix": )" + m + "}]}",
                                    "{" + kAsset + R"(, "nodes": [{"mesh": 0, "mesh": 1}]})",
                                    "{" + kAsset + ", " + kAsset + R"(, "nodes": []})"})
        EXPECT_FALSE(in_text(text, text_options())) << text;
    const std::string plain = "{" + kAsset + R"(, "nodes": [{"matrix": )" + m + "}]}";
    for (const RewriteOptions& o : every_option_set()) EXPECT_TRUE(in_text(plain, o));
}

TEST(RewriteNodesInText, SplitAppendsTheNewNodesInTheFilesLayout) {
    const std::string text = "{\n  " + kAsset + R"(,
  "nodes": [
    {"name": "keep", "mesh": 0},
    {
      "name": "sheared",
      "children": [0],
      "matrix": [1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
      "mesh": 1,
      "extensions": {"KHR_lights_punctual": {"light": 0}, "OTHER": {}}
    }
  ]
}
)";
    const RewriteOptions split = text_options(ShearPolicy::split);
    json tree = expect_same(text, split, 2);
    std::optional<TextRewrite> got = in_text(text, split, 2);
    ASSERT_TRUE(got);
    EXPECT_EQ(got->result.added, 1u);
    // The node keeps its place and its other members; the child is appended as dump_json
    // lays out a node of this file, after the separator its nodes have.
    const json& outer = tree["nodes"][1];
    const json& child = tree["nodes"][2];
    EXPECT_FALSE(outer.contains("translation"));  // zero: left out
    EXPECT_EQ(got->text.joined(), "{\n  " + kAsset + R"(,
  "nodes": [
    {"name": "keep", "mesh": 0},
    {
      "name": "sheared",
      "rotation": )" + dump_json(outer["rotation"], 2) + R"(,
      "scale": )" + dump_json(outer["scale"], 2) + R"(,
      "extensions": {
        "OTHER": {}
      },
      "children": [2]
    },
    {
      "name": "sheared.shear",
      "rotation": )" + dump_json(child["rotation"], 2) + R"(,
      "mesh": 1,
      "children": [0],
      "extensions": {
        "KHR_lights_punctual": {
          "light": 0
        }
      }
    }
  ]
}
)") << got->text.joined();
}

TEST(RewriteNodesInText, ExtrasAndMatricesInAnIndentedFile) {
    const std::string text = "{\n  " + kAsset + R"(,
  "nodes": [
    {"translation": [1.50, 2.0e0, 3],   "extras": {"why": "kept"}},
    {
      "name": "first",
      "rotation": [0, 0, 0, 1]
    },
    {}
  ]
}
)";
    RewriteOptions o = text_options(ShearPolicy::keep, RewriteTarget::matrix, true);
    o.convention.orders = {Sequence{{2, 1, 0}}};
    expect_same(text, o, 2);
    std::optional<TextRewrite> got = in_text(text, o, 2);
    ASSERT_TRUE(got);
    // The record as dump_json lays it out, its lines after the first indented by `base`.
    auto record = [](const std::string& base) {
        std::string text = "{\n  \"order\": [\"zyx\"],\n  \"frame\": \"extrinsic\",\n  \"unit\": \"deg\",\n"
                           "  \"reflection\": \"auto\",\n  \"euler\": {\n    \"zyx\": [0, 0, 0]\n  },\n"
                           "  \"shear\": {\n    \"xy\": 0,\n    \"xz\": 0,\n    \"yz\": 0\n  }\n}";
        std::string out;
        for (char c : text) out += c == '\n' ? "\n" + base : std::string(1, c);
        return out;
    };
    const std::string compact = R"({"order":["zyx"],"frame":"extrinsic","unit":"deg","reflection":"auto",)"
                                R"("euler":{"zyx":[0,0,0]},"shear":{"xy":0,"xz":0,"yz":0}})";
    // Members stay where they were and as written (the three spaces too); a new or changed
    // one follows its node's layout (one line, or across lines from the indentation of its
    // line), and one added to {} the file's.
    EXPECT_EQ(got->text.joined(), "{\n  " + kAsset + R"(,
  "nodes": [
    {"matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1.5, 2, 3, 1],   "extras": {"why":"kept","shrt":)" + compact + R"(}},
    {
      "name": "first",
      "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1],
      "extras": {
        "shrt": )" + record("        ") + R"(
      }
    },
    {
      "extras": {
        "shrt": )" + record("        ") + R"(
      }
    }
  ]
}
)");
}

TEST(RewriteNodesInText, AgreesWithTheTreeOnEveryTestScene) {
    const auto scenes = test::files_in(SHRT_TEST_DATA_DIR, ".gltf");
    for (const auto& [path, text] : scenes) {
        SCOPED_TRACE(path.string());
        expect_same(text, text_options(), 2);
    }
    EXPECT_GE(scenes.size(), 8u);
}

}  // namespace
}  // namespace shrt
