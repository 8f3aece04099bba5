// flatten on the nodes' JSON text (ops/flatten_document's text path) against flatten on the
// whole tree (flatten_nodes): the same messages, counts and staying nodes, a document
// that parses to the tree's, and every byte of the nodes it leaves alone kept.
#include <gtest/gtest.h>

#include "io/byte_source.hpp"
#include "ops/flatten_document.hpp"
#include "random_nodes.hpp"
#include "test_support.hpp"
#include "text/json_text.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

struct Flattened {
    bool in_text = false;
    DocumentFlatten flatten;
    json document;       // as it would be written, parsed again
    std::string nodes;   // the text path's "nodes" text
};

Flattened flatten(const std::string& text, const FlattenOptions& options, bool text_path) {
    std::string error;
    std::optional<UnparsedDocument> loaded = load_unparsed_from(memory_source(text), "t.gltf", ".", LoadOptions{}, error);
    EXPECT_TRUE(loaded) << error;
    std::optional<FlattenInput> input = loaded ? read_for_flatten(*loaded, options, error, text_path) : std::nullopt;
    EXPECT_TRUE(input) << error;
    Flattened out;
    if (!input) return out;
    out.in_text = input->in_text;
    out.flatten = flatten_document(*loaded, std::move(*input), options);
    JsonReplacements nodes;
    if (out.flatten.nodes_text) {
        nodes.push_back({"nodes", nullptr, *out.flatten.nodes_text});
        out.nodes = *out.flatten.nodes_text;
    }
    out.document = json::parse(dump_json(loaded->doc.json, nodes, -1, JsonZero::keep_sign));
    return out;
}

std::string staying_text(const FlattenResult& r) {
    std::string out;
    for (const StayingNode& s : r.staying) {
        out += std::to_string(s.node) + " " + s.label + ":";
        for (const std::string& reason : s.reasons) out += " " + reason;
        out += "\n";
    }
    return out;
}

// Both paths agree on `text`; returns whether the text path took it.
bool expect_same(const std::string& text, const FlattenOptions& options) {
    const Flattened tree = flatten(text, options, false);
    const Flattened got = flatten(text, options, true);
    EXPECT_FALSE(tree.in_text);
    const FlattenResult& a = got.flatten.result;
    const FlattenResult& b = tree.flatten.result;
    EXPECT_EQ(a.ok, b.ok) << text;
    EXPECT_EQ(a.nothing_selected, b.nothing_selected);
    EXPECT_EQ(a.errors, b.errors) << text;
    EXPECT_EQ(a.warnings, b.warnings) << text;
    EXPECT_EQ(a.notes, b.notes) << text;
    EXPECT_EQ(staying_text(a), staying_text(b)) << text;
    EXPECT_EQ(a.nodes_moved, b.nodes_moved);
    EXPECT_EQ(a.nodes_split, b.nodes_split);
    if (b.ok) {
        EXPECT_EQ(got.document, tree.document) << text;
    }
    return got.in_text;
}

FlattenOptions options(FlattenShear shear, const char* nodes = nullptr) {
    FlattenOptions o;
    o.shear = shear;
    if (nodes) {
        std::string error;
        o.nodes = parse_node_selector(nodes, error);
    }
    return o;
}

// The option sets the text path takes: --shear keep, split and error, with and without a
// selector (one that names nothing too).
std::vector<FlattenOptions> text_option_sets() {
    std::vector<FlattenOptions> out;
    for (FlattenShear shear : {FlattenShear::split, FlattenShear::keep, FlattenShear::error}) out.push_back(options(shear));
    for (const char* selector : {"n1*,2", "n3", "9999"}) out.push_back(options(FlattenShear::split, selector));
    return out;
}

TEST(FlattenDocument, AgreesWithTheTreeOnEveryTestScene) {
    const auto scenes = test::files_in(SHRT_TEST_DATA_DIR, ".gltf");
    size_t in_text = 0;
    for (const auto& [path, text] : scenes) {
        SCOPED_TRACE(path.string());
        for (const FlattenOptions& o : text_option_sets()) in_text += expect_same(text, o);
    }
    EXPECT_GE(scenes.size(), 8u);
    EXPECT_GE(in_text, scenes.size() * 5);  // nearly all: a few scenes are not plain on purpose
}

TEST(FlattenDocument, AgreesWithTheTreeOnRandomDocumentsInEveryLayout) {
    const uint64_t seed = 11;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rng(seed);
    const std::vector<FlattenOptions> sets = text_option_sets();
    size_t moved = 0, split = 0;
    for (int k = 0; k < 400; ++k) {
        SCOPED_TRACE("document " + std::to_string(k));
        json doc = test::random_document(rng);
        // Every node no other lists as a child is a root of the scene: more of them move.
        std::vector<bool> child(doc["nodes"].size(), false);
        for (const json& node : doc["nodes"])
            for (const json& c : node.value("children", json::array())) child[c.get<size_t>()] = true;
        doc["scenes"][0]["nodes"] = json::array();
        for (size_t i = 0; i < child.size(); ++i)
            if (!child[i]) doc["scenes"][0]["nodes"].push_back(i);
        const FlattenOptions& o = sets[k % sets.size()];
        for (const std::string& text : {dump_json(doc, -1, JsonZero::keep_sign), dump_json(doc, 2, JsonZero::keep_sign),
                                        doc.dump(), doc.dump(4)})
            EXPECT_TRUE(expect_same(text, o));
        const Flattened got = flatten(doc.dump(), o, true);
        moved += got.flatten.result.nodes_moved;
        split += got.flatten.result.nodes_split;
    }
    // The documents exercise what they are for: nodes moved, and sheared ones split.
    EXPECT_GT(moved, 100u) << moved;
    EXPECT_GT(split, 20u) << split;
}

// More nodes than one block of the text path's work (4,096), moved and split in every
// block, some keeping a child that stays: the same on one thread and on three.
TEST(FlattenDocument, AgreesWithTheTreeAcrossBlocksOnAnyThreads) {
    json nodes = json::array();
    const int count = 9000;
    json roots = json::array();
    for (int i = 0; i < count; i += 3) {
        roots.push_back(i);
        // A sheared parent, a child with a mesh (moves, its world sheared: split), and
        // under that an empty node (stays with its parent's split child).
        nodes.push_back({{"name", "p" + std::to_string(i)},
                         {"children", {i + 1}},
                         {"matrix", {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, i, 0, 0, 1}}});
        nodes.push_back({{"mesh", 0}, {"children", {i + 2}}, {"translation", {0, 1, 0}}});
        nodes.push_back({{"name", "e"}, {"scale", {2, 2, 2}}});
    }
    const json doc = {{"asset", {{"version", "2.0"}}}, {"scenes", {{{"nodes", roots}}}}, {"nodes", nodes},
                      {"meshes", {{{"primitives", json::array()}}}}};
    for (unsigned jobs : {1u, 3u}) {
        FlattenOptions o = options(FlattenShear::split);
        o.jobs = jobs;
        const std::string text = dump_json(doc, 2, JsonZero::keep_sign);
        EXPECT_TRUE(expect_same(text, o));
        const Flattened got = flatten(text, o, true);
        EXPECT_EQ(got.flatten.result.nodes_moved, 3000u);
        EXPECT_EQ(got.flatten.result.nodes_split, 3000u);
        // The last split child is the last node, and takes the empty node below it.
        ASSERT_EQ(got.document["nodes"].size(), 12000u);
        EXPECT_EQ(got.document["nodes"][11999]["children"], json::array({8999}));
        EXPECT_EQ(got.document["nodes"][8998]["children"], json::array({11999}));
    }
}

TEST(FlattenDocument, EditsOnlyTheNodesThatMoveOrLoseChildren) {
    const std::string text = "{" + test::kAsset + R"(,"scenes":[{"nodes":[0]}],"nodes":[
  { "name" : "Root", "children" : [1, 2],  "translation" : [1, 0, 0] },
  {"name":"Kept as written","translation":[0.50,0,0],"extras":{"why":"no mesh"}},
  {"name":"Mesh","mesh":0,"scale":[2,2,2]}
]})";
    const Flattened got = flatten(text, options(FlattenShear::split), true);
    ASSERT_TRUE(got.in_text);
    EXPECT_TRUE(got.flatten.result.ok);
    EXPECT_EQ(got.flatten.result.nodes_moved, 1u);
    EXPECT_EQ(got.nodes, R"([
  { "name" : "Root", "children" : [1], "translation" : [1, 0, 0] },
  {"name":"Kept as written","translation":[0.50,0,0],"extras":{"why":"no mesh"}},
  {"name":"Mesh","mesh":0,"translation":[1,0,0],"scale":[2,2,2]}
])");
    EXPECT_EQ(got.document["scenes"], json::parse(R"([{"nodes":[0,2]}])"));
}

TEST(FlattenDocument, PruneAndShearBakeTakeTheTree) {
    const std::string text = "{" + test::kAsset + R"(,"scenes":[{"nodes":[0]}],"nodes":[{"children":[1]},{"mesh":0}]})";
    FlattenOptions prune = options(FlattenShear::split);
    prune.prune = true;
    EXPECT_FALSE(flatten(text, prune, true).in_text);
    EXPECT_FALSE(flatten(text, options(FlattenShear::bake), true).in_text);
    EXPECT_TRUE(flatten(text, options(FlattenShear::keep), true).in_text);
}

}  // namespace
}  // namespace shrt
