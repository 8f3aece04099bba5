// bake on the nodes' JSON text (ops/bake_document's text path) against bake on the whole
// tree: the same messages, counts and kept nodes, the same binary data, a document that
// parses to the tree's, and every byte of the nodes it leaves alone kept.
#include <gtest/gtest.h>

#include "gltf/uri.hpp"
#include "io/byte_source.hpp"
#include "ops/bake_document.hpp"
#include "test_support.hpp"
#include "text/json_text.hpp"
#include "tools/bake_scene.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

struct Baked {
    bool in_text = false;
    DocumentBake bake;
    json document;    // as it would be written, parsed again
    std::string bin;  // buffer 0 as held after the bake
};

Baked bake(const std::string& text, const BakeOptions& options, bool text_path, const std::filesystem::path& dir = ".") {
    std::string error;
    std::optional<UnparsedDocument> loaded = load_unparsed_from(memory_source(text), "t.gltf", dir, LoadOptions{}, error);
    EXPECT_TRUE(loaded) << error;
    std::optional<BakeInput> input = loaded ? read_for_bake(*loaded, error, text_path) : std::nullopt;
    EXPECT_TRUE(input) << error;
    Baked out;
    if (!input) return out;
    out.in_text = input->in_text;
    out.bake = bake_document(*loaded, std::move(*input), options);
    JsonReplacements nodes;
    if (out.bake.nodes_text) nodes.push_back({"nodes", nullptr, *out.bake.nodes_text});
    out.document = json::parse(dump_json(loaded->doc.json, nodes, -1, JsonZero::keep_sign));
    if (auto b = loaded->doc.held_buffers.find(0); b != loaded->doc.held_buffers.end()) out.bin = b->second.bytes();
    return out;
}

std::string kept_text(const BakeResult& r) {
    std::string out;
    for (const KeptTransform& k : r.kept) {
        out += std::to_string(k.node) + " " + k.label + ":";
        for (const std::string& reason : k.reasons) out += " " + reason;
        out += "\n";
    }
    return out;
}

// Both paths agree on `text`; returns whether the text path took it.
bool expect_same(const std::string& text, const BakeOptions& options, const std::filesystem::path& dir = ".") {
    const Baked tree = bake(text, options, false, dir);
    const Baked got = bake(text, options, true, dir);
    EXPECT_FALSE(tree.in_text);
    const BakeResult& a = got.bake.result;
    const BakeResult& b = tree.bake.result;
    EXPECT_EQ(a.ok, b.ok) << text;
    EXPECT_EQ(a.errors, b.errors) << text;
    EXPECT_EQ(a.warnings, b.warnings) << text;
    EXPECT_EQ(kept_text(a), kept_text(b)) << text;
    EXPECT_EQ(a.scenes, b.scenes);
    EXPECT_EQ(a.nodes_cleared, b.nodes_cleared);
    EXPECT_EQ(a.meshes_baked, b.meshes_baked);
    EXPECT_EQ(a.meshes_added, b.meshes_added);
    EXPECT_EQ(a.primitives_reversed, b.primitives_reversed);
    EXPECT_EQ(a.accessors_promoted, b.accessors_promoted);
    if (b.ok) {
        EXPECT_EQ(got.document, tree.document) << text;
        EXPECT_EQ(got.bin, tree.bin);
    }
    return got.in_text;
}

std::string bake_scene_text(const json& nodes = json()) {
    test::BuiltScene s = test::build_bake_scene();
    s.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(s.bin);
    if (!nodes.is_null()) s.json["nodes"] = nodes;
    return dump_json(s.json, 2, JsonZero::keep_sign);
}

// Default, all scenes, one scene; one thread, and two (the nodes then edited while the
// vertex data is made, whatever the machine's cores); some subtrees (--nodes); --keep.
std::vector<BakeOptions> option_sets() {
    std::vector<BakeOptions> out(8);
    out[1].all_scenes = true;
    out[2].scene = 1;
    out[3].jobs = 1;
    out[4].jobs = 2;
    std::string unused;
    out[5].nodes = parse_node_selector("1,*i*", unused);
    out[6].keep = BakeKeep::translation_rotation;
    out[7].keep = BakeKeep::translation;
    out[7].nodes = out[5].nodes;
    return out;
}

TEST(BakeDocument, AgreesWithTheTreeOnTheBakeScene) {
    const std::string text = bake_scene_text();
    for (const BakeOptions& o : option_sets()) EXPECT_TRUE(expect_same(text, o));
    // The scene's cases are all there: mirrors, quantized data, morph targets, sparse data,
    // an animated node and its parent.
    const Baked got = bake(text, BakeOptions{}, true);
    EXPECT_EQ(got.bake.result.meshes_added, 5u);
    EXPECT_EQ(got.bake.result.primitives_reversed, 4u);
    EXPECT_EQ(kept_text(got.bake.result), "12 nodes[12] \"Spin\": animated\n");
}

TEST(BakeDocument, AgreesWithTheTreeOnEveryTestScene) {
    const auto scenes = test::files_in(SHRT_TEST_DATA_DIR, ".gltf");
    for (const auto& [path, text] : scenes) {
        SCOPED_TRACE(path.string());
        for (const BakeOptions& o : option_sets()) expect_same(text, o, SHRT_TEST_DATA_DIR);
    }
    EXPECT_GE(scenes.size(), 8u);
}

// Nodes over the bake scene's meshes: a random forest of matrix, TRS and bare nodes, some
// drawing a mesh (now and then one that is not there), some with a camera, a skin, a
// light or another extension, the animated node somewhere among them.
json random_nodes(test::Random& rng) {
    const int n = rng.integer(1, 24);
    json nodes = json::array();
    for (int i = 0; i < n; ++i) {
        json node = json::object();
        if (rng.coin()) node["name"] = "n" + std::to_string(i);
        switch (rng.integer(0, 3)) {
            case 0: break;
            case 1: {
                json m = json::array();
                for (int c = 0; c < 16; ++c)
                    m.push_back(c % 4 == 3 ? (c == 15 ? 1.0 : 0.0) : std::round(rng.uniform(-2, 2) * 4) / 4);
                node["matrix"] = m;
                break;
            }
            default:
                if (rng.coin()) node["translation"] = {rng.uniform(-5, 5), 0.5, -1.0};
                if (rng.coin()) {
                    const quat q = rng.rotation();
                    node["rotation"] = {q.x, q.y, q.z, q.w};
                }
                if (rng.coin()) node["scale"] = {rng.coin() ? -1.0 : 2.0, 1.0, rng.coin() ? 0.5 : 1.0};
        }
        if (rng.integer(0, 2) > 0) node["mesh"] = rng.integer(0, 80) == 0 ? 7 : rng.integer(0, 6);
        if (rng.integer(0, 15) == 0) node["camera"] = 0;
        if (rng.integer(0, 15) == 0) node["skin"] = 0;
        if (rng.integer(0, 15) == 0) node["extensions"] = {{rng.coin() ? "KHR_lights_punctual" : "X_other", {{"light", 0}}}};
        if (rng.integer(0, 3) == 0) node["extras"] = {{"note", "kept"}};
        nodes.push_back(node);
    }
    // Each node below one of the nodes before it, or a root.
    std::vector<json> children(static_cast<size_t>(n), json::array());
    for (int i = 1; i < n; ++i)
        if (rng.coin()) children[static_cast<size_t>(rng.integer(0, i - 1))].push_back(i);
    for (int i = 0; i < n; ++i)
        if (!children[static_cast<size_t>(i)].empty()) nodes[static_cast<size_t>(i)]["children"] = children[static_cast<size_t>(i)];
    return nodes;
}

TEST(BakeDocument, AgreesWithTheTreeOnRandomNodesInEveryLayout) {
    const uint64_t seed = 20261218;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rng(seed);
    test::BuiltScene s = test::build_bake_scene();
    s.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(s.bin);
    const std::vector<BakeOptions> sets = option_sets();
    size_t in_text = 0, ok = 0;
    for (int k = 0; k < 60; ++k) {
        json doc = s.json;
        doc["nodes"] = random_nodes(rng);
        const int n = static_cast<int>(doc["nodes"].size());
        json roots = json::array();
        for (int i = 0; i < n; ++i)
            if (!std::any_of(doc["nodes"].begin(), doc["nodes"].end(), [&](const json& node) {
                    return node.contains("children") && std::find(node["children"].begin(), node["children"].end(), i) !=
                                                            node["children"].end();
                }))
                roots.push_back(i);
        doc["scenes"] = {{{"nodes", roots}}, {{"nodes", json::array({roots[0]})}}};
        doc["skins"] = {{{"joints", {rng.integer(0, n - 1)}}}};
        doc["animations"][0]["channels"][0]["target"]["node"] = rng.integer(0, n - 1);
        const BakeOptions& o = sets[static_cast<size_t>(k) % sets.size()];
        SCOPED_TRACE("document " + std::to_string(k));
        for (const std::string& text : {dump_json(doc, -1, JsonZero::keep_sign), dump_json(doc, 2, JsonZero::keep_sign),
                                        doc.dump(), doc.dump(4)})
            in_text += expect_same(text, o);
        ok += bake(doc.dump(), o, true).bake.result.ok;
    }
    EXPECT_EQ(in_text, 240u);  // every one of them
    EXPECT_GE(ok, 40u);        // and most bake (a mesh that is not there fails the file)
}

TEST(BakeDocument, KeepsEveryByteOfTheNodesItDoesNotChange) {
    test::BuiltScene s = test::build_bake_scene();
    s.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(s.bin);
    s.json["scenes"] = {{{"nodes", {0, 1, 2, 3}}}};
    s.json.erase("animations");
    s.json["nodes"] = json::array();
    std::string text = dump_json(s.json, 2, JsonZero::keep_sign);
    const std::string nodes = R"([
    { "name" : "moved",  "translation" : [1.50, 2.0e0, 3], "extras": {"why": "kept as written"}},
    {"mesh" : 0,   "rotation":[0, 0, 0, 1]},
    {"name": "bare", "mesh": 0},
    {"camera": 0, "scale": [2, 2, 2]}
  ])";
    const std::string empty = "\"nodes\": []";
    text.replace(text.find(empty), empty.size(), "\"nodes\": " + nodes);
    const Baked got = bake(text, BakeOptions{}, true);
    ASSERT_TRUE(got.in_text);
    ASSERT_TRUE(got.bake.result.ok) << got.bake.result.errors[0];
    // Node 0 loses its translation (nothing else changes), node 1 its identity rotation and
    // node 2 nothing; the camera keeps its transform. Node 2 keeps the mesh; node 1 draws
    // it under the identity too, so neither needs a copy.
    EXPECT_EQ(*got.bake.nodes_text, R"([
    { "name" : "moved",  "extras": {"why": "kept as written"}},
    {"mesh" : 0},
    {"name": "bare", "mesh": 0},
    {"camera": 0, "scale": [2, 2, 2]}
  ])");
    EXPECT_EQ(got.bake.result.nodes_cleared, 2u);
    EXPECT_EQ(got.bake.result.meshes_added, 0u);
}

TEST(BakeDocument, CopiesOfAMeshAreNamedInTheNodesThatDrawThem) {
    test::BuiltScene s = test::build_bake_scene();
    s.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(s.bin);
    s.json["scenes"] = {{{"nodes", {0, 1}}}};
    s.json.erase("animations");
    s.json["nodes"] = json::array({json{{"mesh", 0}}, json{{"translation", {1, 0, 0}}, {"mesh", 0}, {"name", "x"}}});
    const size_t meshes = s.json["meshes"].size();
    const Baked got = bake(dump_json(s.json, -1, JsonZero::keep_sign), BakeOptions{}, true);
    ASSERT_TRUE(got.in_text);
    EXPECT_EQ(*got.bake.nodes_text, R"([{"mesh":0},{"mesh":)" + std::to_string(meshes) + R"(,"name":"x"}])");
}

TEST(BakeDocument, LeavesToTheTreeWhatItCannotEditInPlace) {
    const std::string asset = R"("asset": {"version": "2.0"})";
    const std::string scene = R"("scenes": [{"nodes": [0]}])";
    // Repeated or escaped keys, and GPU instancing, whose accessors the tree renumbers.
    for (const std::string& text :
         {"{" + asset + ", " + scene + R"(, "nodes": [{"mesh": 0, "mesh": 1}]})",
          "{" + asset + ", " + scene + R"(, "nodes": [{"m\u0065sh": 0}]})",
          "{" + asset + ", " + asset + ", " + scene + R"(, "nodes": [{}]})",
          "{" + asset + ", " + scene +
              R"(, "nodes": [{"extensions": {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": 0}}}}]})"}) {
        EXPECT_FALSE(bake(text, BakeOptions{}, true).in_text) << text;
        expect_same(text, BakeOptions{});
    }
    EXPECT_TRUE(bake("{" + asset + ", " + scene + R"(, "nodes": [{"extensions": {"KHR_lights_punctual": {"light": 0}}}]})",
                     BakeOptions{}, true)
                    .in_text);
    // A version the tree path refuses is refused in the same words.
    std::string error;
    std::optional<UnparsedDocument> loaded =
        load_unparsed_from(memory_source(R"({"asset": {"version": "1.0"}})"), "t.gltf", ".", LoadOptions{}, error);
    ASSERT_TRUE(loaded);
    EXPECT_FALSE(read_for_bake(*loaded, error));
    std::string tree_error;
    EXPECT_FALSE(load_document_from(memory_source(R"({"asset": {"version": "1.0"}})"), "t.gltf", ".", LoadOptions{},
                                    tree_error));
    EXPECT_EQ(error, tree_error);
}

// The node changes are told once, before the vertex data is made (the accessors are
// still the input's), and are then the ones the bake returns; a bake refused before it
// knows them tells nothing.
TEST(BakeDocument, NodeChangesAreToldOnceBeforeTheDataIsMade) {
    test::BuiltScene s = test::build_bake_scene();
    s.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(s.bin);
    Document doc;
    doc.json = json::parse(dump_json(s.json));  // indices as a file has them: unsigned
    const json input_accessors = doc.json["accessors"];
    const NodeTable table = node_table_from_json(doc.json);
    NodeChanges changes;
    int told = 0;
    bool same_object = false, accessors_as_input = false;
    size_t nodes_told = 0;
    BakeOptions options;
    options.node_changes_known = [&](const NodeChanges& known) {
        ++told;
        same_object = &known == &changes;
        nodes_told = known.nodes.size();
        accessors_as_input = doc.json["accessors"] == input_accessors;
    };
    const BakeResult r = bake_transforms(doc, table, options, changes);
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
    EXPECT_EQ(told, 1);
    EXPECT_TRUE(same_object);
    EXPECT_EQ(nodes_told, changes.nodes.size());
    EXPECT_GE(changes.nodes.size(), 10u);
    EXPECT_TRUE(accessors_as_input);
    EXPECT_NE(doc.json["accessors"], input_accessors);  // made after

    told = 0;
    options.scene = 7;  // no such scene
    Document refused;
    refused.json = json::parse(dump_json(s.json));
    EXPECT_FALSE(bake_transforms(refused, table, options, changes).ok);
    EXPECT_EQ(told, 0);
}

// A bake that fails once the node changes are known (here on an attribute naming no
// accessor, found while the accessors are planned) leaves the tree's nodes as they were.
TEST(BakeDocument, AFailedBakeLeavesTheNodesAsTheyWere) {
    test::BuiltScene s = test::build_bake_scene();
    s.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(s.bin);
    Document doc;
    doc.json = json::parse(dump_json(s.json));
    doc.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 99999u;
    const json nodes = doc.json["nodes"];
    const BakeResult r = bake_transforms(doc, BakeOptions{});
    ASSERT_FALSE(r.ok);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_NE(r.errors[0].find("attributes.POSITION: not an accessor index"), std::string::npos) << r.errors[0];
    EXPECT_EQ(doc.json["nodes"], nodes);
}

}  // namespace
}  // namespace shrt
