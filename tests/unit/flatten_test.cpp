// shrt flatten on tests/data/flatten-traps.gltf, in memory: what moves, what stays and why,
// every world matrix kept; and --prune's renumbering. What a flattened file draws is judged
// by tests/tools/bake_oracle.cpp on the bytes the command line writes (cli.bake-oracle).
#include <gtest/gtest.h>

#include <cmath>

#include "gltf/node_graph.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "io/byte_source.hpp"
#include "ops/flatten_nodes.hpp"
#include "ops/prune_nodes.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

Document traps() {
    std::string error;
    std::optional<Document> doc = load_document(SHRT_TEST_DATA_DIR "/flatten-traps.gltf", LoadOptions{}, error);
    EXPECT_TRUE(doc) << error;
    return doc ? std::move(*doc) : Document{};
}

std::vector<mat4> worlds(const json& doc) {
    const NodeGraph graph = build_node_graph(doc);
    std::vector<std::optional<mat4>> local;
    for (const json& node : doc["nodes"]) {
        std::string why;
        local.push_back(read_node_transform(node, why)->matrix);
    }
    std::vector<mat4> out;
    for (const std::optional<mat4>& w : world_matrices(graph, local)) out.push_back(w.value_or(mat4(0.0)));
    return out;
}

bool is_root_of_scene_0(const json& doc, size_t node) {
    for (const json& n : doc["nodes"])
        if (n.contains("children"))
            for (const json& c : n["children"])
                if (c.get<size_t>() == node) return false;
    const json& roots = doc["scenes"][0]["nodes"];
    return std::find(roots.begin(), roots.end(), json(node)) != roots.end();
}

TEST(Flatten, MovesWhatDrawsAndKeepsEveryWorldMatrix) {
    Document doc = traps();
    const std::vector<mat4> before = worlds(doc.json);
    FlattenOptions keep;
    keep.shear = FlattenShear::keep;  // no node added: the same indices to compare
    const FlattenResult r = flatten_nodes(doc, keep);
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
    EXPECT_EQ(r.nodes_moved, 4u);  // Turned, Tip, Mirror, Cam
    for (size_t i : {1, 2, 5, 6}) EXPECT_TRUE(is_root_of_scene_0(doc.json, i)) << i;
    EXPECT_EQ(doc.json["scenes"][0]["nodes"], json::array({0, 3, 9, 1, 2, 5, 6}));
    EXPECT_EQ(doc.json["nodes"][0]["children"], json::array({4}));  // Stretch keeps Group, which carries nothing
    EXPECT_EQ(doc.json["nodes"][4]["children"], json::array({7}));  // Group keeps Spinner
    // Turned and Tip are sheared (a rotation under a non-uniform scale): matrices, with a
    // warning each; Mirror is TRS with its mirror in a scale.
    EXPECT_TRUE(doc.json["nodes"][1].contains("matrix"));
    EXPECT_TRUE(doc.json["nodes"][2].contains("matrix"));
    EXPECT_EQ(r.warnings.size(), 2u);
    EXPECT_EQ(doc.json["nodes"][5]["scale"], json::array({-2.0, 1.0, 1.0}));  // Stretch's scale, mirrored
    EXPECT_EQ(doc.json["nodes"][5]["translation"], json::array({0.0, 0.0, 1.0}));
    for (int k = 0; k < 4; ++k)  // Stretch's rotation, to rounding
        EXPECT_NEAR(doc.json["nodes"][5]["rotation"][k].get<double>(), doc.json["nodes"][0]["rotation"][k].get<double>(),
                    4e-16);
    ASSERT_EQ(r.staying.size(), 2u);
    EXPECT_EQ(r.staying[0].label, "nodes[8] \"Rider\"");
    EXPECT_EQ(r.staying[0].reasons, std::vector<std::string>{"below animated nodes[7] \"Spinner\""});
    EXPECT_EQ(r.staying[1].label, "nodes[11] \"Body\"");
    EXPECT_EQ(r.staying[1].reasons, std::vector<std::string>{"skinned mesh"});
    const std::vector<mat4> after = worlds(doc.json);
    ASSERT_EQ(after.size(), before.size());
    for (size_t i = 0; i < before.size(); ++i)
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 4; ++k) EXPECT_NEAR(after[i][c][k], before[i][c][k], 1e-15 * 4) << i << " " << c << k;
}

TEST(Flatten, ShearSplitGivesEachShearedNodeAChildAndErrorRefuses) {
    Document doc = traps();
    const FlattenResult r = flatten_nodes(doc, FlattenOptions{});  // --shear split, the default
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.nodes_split, 2u);
    EXPECT_EQ(doc.json["nodes"][1]["children"], json::array({13}));
    EXPECT_EQ(doc.json["nodes"][13]["name"], "Turned.shear");
    EXPECT_EQ(doc.json["nodes"][13]["mesh"], 0u);
    EXPECT_EQ(doc.json["nodes"][14]["children"], json::array({12}));  // Tip.shear took Hollow
    EXPECT_FALSE(doc.json["nodes"][13].contains("children"));  // Tip left Turned before the split
    EXPECT_TRUE(is_root_of_scene_0(doc.json, 2));
    EXPECT_TRUE(r.warnings.empty());

    Document refused = traps();
    FlattenOptions error;
    error.shear = FlattenShear::error;
    const FlattenResult e = flatten_nodes(refused, error);
    EXPECT_FALSE(e.ok);
    ASSERT_EQ(e.errors.size(), 2u);
    EXPECT_EQ(e.errors[0].rfind("nodes[1] \"Turned\": shear xy=", 0), 0u) << e.errors[0];
}

TEST(Flatten, ASelectionMovesOnlyItsSubtree) {
    Document doc = traps();
    FlattenOptions o;
    std::string unused;
    o.nodes = parse_node_selector("Group", unused);
    const FlattenResult r = flatten_nodes(doc, o);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.nodes_moved, 2u);  // Mirror, Cam
    EXPECT_EQ(doc.json["nodes"][0]["children"], json::array({1, 4}));
    EXPECT_EQ(doc.json["scenes"][0]["nodes"], json::array({0, 3, 9, 5, 6}));
    o.nodes = parse_node_selector("Nobody", unused);
    Document none = traps();
    EXPECT_TRUE(flatten_nodes(none, o).nothing_selected);
}

Document from_json(const char* text) {
    Document d;
    d.name = "test.gltf";
    d.base_dir = ".";
    d.json = json::parse(text);
    d.source = memory_source("");
    return d;
}

// A node whose morph weights are animated keeps its place (a split would hand its mesh to
// a child the channel does not name), and so does what is below a node that
// KHR_animation_pointer animates; a document without scenes gains none.
TEST(Flatten, NodesAnAnimationNamesInAnyWayStay) {
    Document doc = from_json(R"({
      "asset": {"version": "2.0"}, "scenes": [{"nodes": [0, 2]}],
      "nodes": [{"children": [1], "rotation": [0, 0, 0.25881904510252074, 0.9659258262890683], "scale": [2, 1, 1]},
                {"mesh": 0, "rotation": [0, 0, 0.3826834323650898, 0.9238795325112867], "weights": [0]},
                {"children": [3]}, {"mesh": 0}],
      "animations": [{"channels": [{"sampler": 0, "target": {"node": 1, "path": "weights"}},
                                   {"sampler": 0, "target": {"path": "pointer",
                                    "extensions": {"KHR_animation_pointer": {"pointer": "/nodes/2/rotation"}}}}],
                      "samplers": [{"input": 0, "output": 1}]}]
    })");
    const json before = doc.json;
    const FlattenResult r = flatten_nodes(doc, FlattenOptions{});
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.nodes_moved, 0u);
    ASSERT_EQ(r.staying.size(), 2u);
    EXPECT_EQ(r.staying[0].reasons, std::vector<std::string>{"animated"});
    EXPECT_EQ(r.staying[1].reasons, std::vector<std::string>{"below animated nodes[2]"});
    EXPECT_EQ(doc.json, before);

    Document sceneless = from_json(R"({"asset": {"version": "2.0"}, "nodes": [{"children": [1]}, {"mesh": 0}]})");
    const json as_read = sceneless.json;
    EXPECT_TRUE(flatten_nodes(sceneless, FlattenOptions{}).ok);
    EXPECT_EQ(sceneless.json, as_read);
}

TEST(Prune, RemovesWhatCarriesNothingAndRenumbersEveryReference) {
    json doc = json::parse(R"({
      "asset": {"version": "2.0"},
      "scenes": [{"nodes": [0, 1, 4, 5, 6]}],
      "nodes": [{"name": "Gone"}, {"name": "A", "children": [2, 3]}, {"name": "B"}, {"name": "J", "camera": 0},
                {"name": "Target"}, {"name": "Joint"}, {"name": "Tail"}],
      "skins": [{"joints": [5], "skeleton": 5}],
      "animations": [{"channels": [{"sampler": 0, "target": {"node": 4, "path": "weights"}}],
                      "samplers": [{"input": 0, "output": 1}]}]
    })");
    std::string why_not;
    EXPECT_EQ(prune_empty_nodes(doc, std::vector<bool>(7, true), why_not), 3u);  // Gone, B, Tail
    EXPECT_EQ(why_not, "");
    EXPECT_EQ(doc["nodes"], json::parse(R"([{"name": "A", "children": [1]}, {"name": "J", "camera": 0},
                                           {"name": "Target"}, {"name": "Joint"}])"));
    EXPECT_EQ(doc["scenes"][0]["nodes"], json::array({0, 2, 3}));
    EXPECT_EQ(doc["skins"][0], json::parse(R"({"joints": [3], "skeleton": 3})"));
    EXPECT_EQ(doc["animations"][0]["channels"][0]["target"]["node"], 2u);
}

TEST(Prune, LeavesADocumentWithAnUnknownExtensionAsItIs) {
    json doc = json::parse(R"({"asset": {"version": "2.0"}, "extensionsUsed": ["KHR_lights_punctual", "EXT_names_nodes"],
                               "scenes": [{"nodes": [0]}], "nodes": [{}]})");
    const json before = doc;
    std::string why_not;
    EXPECT_EQ(prune_empty_nodes(doc, {true}, why_not), 0u);
    EXPECT_EQ(why_not, "extension EXT_names_nodes may name nodes");
    EXPECT_EQ(doc, before);
    // A scene left with no node loses its nodes member, and the document its nodes, which
    // glTF wants non-empty.
    json alone = json::parse(R"({"scenes": [{"nodes": [0]}], "nodes": [{"name": "Empty"}]})");
    EXPECT_EQ(prune_empty_nodes(alone, {true}, why_not), 1u);
    EXPECT_EQ(alone, json::parse(R"({"scenes": [{}]})"));
    // Only candidates go.
    json two = json::parse(R"({"scenes": [{"nodes": [0, 1]}], "nodes": [{}, {}]})");
    EXPECT_EQ(prune_empty_nodes(two, {false, true}, why_not), 1u);
    EXPECT_EQ(two["scenes"][0]["nodes"], json::array({0}));
}

}  // namespace
}  // namespace shrt
