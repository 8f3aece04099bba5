// shrt bake on the bake scene (tools/bake_scene.hpp) and tests/data/scene.gltf, in memory:
// which nodes keep a transform, which meshes are copied, what becomes of quantized, morph
// and sparse data, thread counts, refusals and messages. Whether what a baked file draws is
// what its input draws is judged by tests/tools/bake_oracle.cpp, on the bytes the command
// line writes (cli.bake-oracle), without any of this code.
#include <gtest/gtest.h>

#include <cstring>

#include <cmath>

#include "gltf/accessor.hpp"
#include "gltf/data_references.hpp"
#include "gltf/node_queries.hpp"
#include "gltf/node_transform.hpp"
#include "gltf/uri.hpp"
#include "math/compose.hpp"
#include "math/decompose.hpp"
#include "math/quaternion.hpp"
#include "ops/bake_keep.hpp"
#include "ops/bake_transforms.hpp"
#include "tools/bake_scene.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

// `doc` as a Document read from a file named `name` (non-negative integers unsigned).
Document as_read(const json& doc, const char* name) {
    Document d;
    d.name = name;
    d.base_dir = ".";
    d.json = json::parse(doc.dump());
    d.source = memory_source("");
    return d;
}

Document bake_scene_document() {
    test::BuiltScene s = test::build_bake_scene();
    s.json["buffers"][0]["uri"] = "data:application/octet-stream;base64," + encode_base64(s.bin);
    return as_read(s.json, "bake.gltf");
}

std::vector<double> values(const Document& doc, BufferCache& cache, const json& index) {
    std::string error;
    std::optional<AccessorData> a = read_accessor(doc, cache, index.get<size_t>(), error);
    EXPECT_TRUE(a) << error;
    return a ? a->values : std::vector<double>{};
}

class BakeScene : public ::testing::Test {
protected:
    void SetUp() override {
        input = bake_scene_document();
        baked = bake_scene_document();
        result = bake_transforms(baked, BakeOptions{});
        ASSERT_TRUE(result.ok) << (result.errors.empty() ? "" : result.errors[0]);
    }
    const json& node(int i) const { return baked.json["nodes"][i]; }
    const json& accessor_of(int node_index, const char* semantic) const {
        const json& mesh = baked.json["meshes"][node(node_index)["mesh"].get<size_t>()];
        return baked.json["accessors"][mesh["primitives"][0]["attributes"][semantic].get<size_t>()];
    }
    Document input, baked;
    BakeResult result;
};

TEST_F(BakeScene, NodesBecomeIdentityExceptThoseThatMustKeepTheirTransform) {
    for (int i : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13}) {
        EXPECT_FALSE(node(i).contains("matrix") || node(i).contains("translation") || node(i).contains("rotation") ||
                     node(i).contains("scale"))
            << "nodes[" << i << "] " << node(i).dump();
    }
    EXPECT_EQ(node(12), input.json["nodes"][12]);  // animated: kept exactly
    EXPECT_EQ(node(14), input.json["nodes"][14]);  // outside the default scene
    ASSERT_EQ(result.kept.size(), 1u);
    EXPECT_EQ(result.kept[0].node, 12);
    EXPECT_EQ(result.kept[0].reasons, std::vector<std::string>{"animated"});
    EXPECT_EQ(result.nodes_cleared, 13u);
}

TEST_F(BakeScene, SharedMeshesAreCopiedPerTransformAndTheOriginalStaysWithItsUntouchedUser) {
    // Quad is drawn under five transforms, one of them (Elsewhere, outside the scene)
    // untouched; Quantized under two.
    EXPECT_EQ(result.meshes_added, 4u + 1u);
    EXPECT_EQ(node(14)["mesh"], 0);
    EXPECT_EQ(baked.json["meshes"][0], input.json["meshes"][0]);
    std::set<size_t> quads;
    for (int i : {2, 3, 9, 13}) quads.insert(node(i)["mesh"].get<size_t>());
    EXPECT_EQ(quads.size(), 4u);
    EXPECT_EQ(node(6)["mesh"], 3);  // the first user keeps the original index
}

TEST_F(BakeScene, MirrorsFlipTangentHandednessAndReverseFaces) {
    const json& t = accessor_of(3, "TANGENT");  // MirrorX: scale -1, 1, 1
    BufferCache cache(baked);
    std::vector<double> v = values(baked, cache, baked.json["meshes"][node(3)["mesh"].get<size_t>()]["primitives"][0]["attributes"]["TANGENT"]);
    EXPECT_EQ(t["componentType"], 5126);
    EXPECT_EQ(std::vector<double>(v.begin(), v.begin() + 4), (std::vector<double>{-1, 0, 0, -1}));
    EXPECT_EQ(std::vector<double>(v.begin() + 8, v.begin() + 12), (std::vector<double>{-1, 0, 0, 1}));
    const json& indices = baked.json["accessors"][baked.json["meshes"][node(3)["mesh"].get<size_t>()]["primitives"][0]["indices"].get<size_t>()];
    std::vector<double> idx = values(baked, cache, baked.json["meshes"][node(3)["mesh"].get<size_t>()]["primitives"][0]["indices"]);
    EXPECT_EQ(idx, (std::vector<double>{0, 2, 1, 0, 3, 2}));
    EXPECT_EQ(indices["componentType"], 5123);
    // Strips and fans become indexed triangle lists; lines keep their mode.
    for (int i : {4, 5}) {
        const json& prim = baked.json["meshes"][node(i)["mesh"].get<size_t>()]["primitives"][0];
        EXPECT_EQ(prim["mode"], 4) << i;
        EXPECT_TRUE(prim.contains("indices")) << i;
    }
    const json& strip = baked.json["meshes"][node(4)["mesh"].get<size_t>()]["primitives"][0];
    EXPECT_EQ(values(baked, cache, strip["indices"]), (std::vector<double>{0, 2, 1, 1, 2, 3, 2, 4, 3}));
    EXPECT_EQ(baked.json["accessors"][strip["indices"].get<size_t>()]["componentType"], 5123);
    const json& fan = baked.json["meshes"][node(5)["mesh"].get<size_t>()]["primitives"][0];
    EXPECT_EQ(values(baked, cache, fan["indices"]), (std::vector<double>{1, 0, 2, 2, 0, 3, 3, 0, 4}));
    EXPECT_EQ(baked.json["accessors"][fan["indices"].get<size_t>()]["componentType"], 5121);
    const json& lines = baked.json["meshes"][node(10)["mesh"].get<size_t>()]["primitives"][0];
    EXPECT_EQ(lines["mode"], 1);
    EXPECT_FALSE(lines.contains("indices"));
    EXPECT_EQ(result.primitives_reversed, 4u);  // MirrorX, MirrorY, MirrorZ, QuantMirror; Root·Mid·Leaf has det > 0
}

TEST_F(BakeScene, QuantizedDataKeepsItsTypeWhereItStillFitsElseBecomesFloat) {
    EXPECT_EQ(accessor_of(6, "POSITION")["componentType"], 5122);  // mirrored integers stay integers
    EXPECT_EQ(accessor_of(6, "POSITION")["min"], json({-100, 0, 0}));
    EXPECT_EQ(accessor_of(6, "POSITION")["max"], json({0, 100, 0}));
    EXPECT_EQ(accessor_of(6, "NORMAL")["componentType"], 5120);
    EXPECT_EQ(accessor_of(6, "NORMAL")["normalized"], true);
    EXPECT_EQ(accessor_of(6, "TANGENT")["componentType"], 5122);
    EXPECT_EQ(accessor_of(7, "POSITION")["componentType"], 5126);  // turned by 40°: promoted
    EXPECT_FALSE(accessor_of(7, "POSITION").contains("normalized"));
    EXPECT_EQ(accessor_of(7, "NORMAL")["componentType"], 5120);  // unit vectors still fit int8
    EXPECT_EQ(result.accessors_promoted, 1u);
    BufferCache cache(baked);
    const json& attrs = baked.json["meshes"][node(6)["mesh"].get<size_t>()]["primitives"][0]["attributes"];
    // int8 normal (0, 0, 127) mirrored in x stays (0, 0, 127); (127, 0, 0) becomes (-127, 0, 0).
    std::vector<double> n = values(baked, cache, attrs["NORMAL"]);
    EXPECT_EQ(n[2], 1.0);
    EXPECT_EQ(n[6], -1.0);
}

TEST_F(BakeScene, MorphDeltasTakeTheLinearPartOnly) {
    BufferCache cache(baked);
    const json& target = baked.json["meshes"][node(8)["mesh"].get<size_t>()]["primitives"][0]["targets"][0];
    // translation (5, 0, 0) and scale (1, 3, 0.5): (0, 0, 1) → (0, 0, 0.5), (0.5, 0.5, 0) → (0.5, 1.5, 0)
    std::vector<double> d = values(baked, cache, target["POSITION"]);
    EXPECT_EQ(d, (std::vector<double>{0, 0, 0.5, 0, 0, 0.5, 0.5, 1.5, 0}));
    EXPECT_EQ(baked.json["accessors"][target["POSITION"].get<size_t>()]["min"], json({0.0, 0.0, 0.0}));
    EXPECT_EQ(baked.json["accessors"][target["POSITION"].get<size_t>()]["max"], json({0.5, 1.5, 0.5}));
}

TEST_F(BakeScene, ZeroScaleLeavesNormalsThatVanishAndSaysSo) {
    bool said = false;
    for (const std::string& w : result.warnings) said = said || w.find("map to zero length") != std::string::npos;
    EXPECT_TRUE(said);
}

TEST_F(BakeScene, SparseDataIsDensifiedAndNothingReplacedIsLeftBehind) {
    EXPECT_FALSE(accessor_of(11, "POSITION").contains("sparse"));
    EXPECT_EQ(accessor_of(11, "POSITION")["max"], json({1.0, 1.0, -1.5}));
    DataReferences before = count_data_references(input.json), after = count_data_references(baked.json);
    auto unreferenced = [](const std::vector<size_t>& counts) { return std::count(counts.begin(), counts.end(), 0u); };
    // Unused in the input, and kept: the dense base of the sparse accessor and the two
    // accessors the scene builder made for the sparse indices and values.
    EXPECT_EQ(unreferenced(before.accessors), 3);
    EXPECT_EQ(unreferenced(after.accessors), 3);
    EXPECT_EQ(unreferenced(after.buffer_views), 0);
    EXPECT_EQ(baked.json["buffers"].size(), 1u);
    EXPECT_EQ(baked.held_buffers.size(), 0u);  // data URIs in, a data URI out
}

// tests/data/scene.gltf: a skin, an animated joint, a camera, a node extension, a shared
// mesh under a sheared parent chain.
TEST(Bake, SkinsCamerasAndExtensionsKeepTheirPlace) {
    std::string error;
    std::optional<Document> input = load_document(SHRT_TEST_DATA_DIR "/scene.gltf", LoadOptions{}, error);
    std::optional<Document> baked = load_document(SHRT_TEST_DATA_DIR "/scene.gltf", LoadOptions{}, error);
    ASSERT_TRUE(input && baked) << error;
    BakeResult r = bake_transforms(*baked, BakeOptions{});
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
    const json& in = input->json["nodes"];
    const json& out = baked->json["nodes"];
    EXPECT_EQ(out[0], in[0]);  // Root: a joint, and the parent of the animated Joint
    EXPECT_EQ(out[7], in[7]);  // Joint: animated
    EXPECT_EQ(out[8], in[8]);  // Camera, under Root
    EXPECT_EQ(out[9], in[9]);  // Skinned: never baked
    EXPECT_EQ(baked->json["meshes"][1], input->json["meshes"][1]);
    // Mirror (an extension) takes what its cleared parent Body handed down: Body × Mirror.
    std::string e;
    const mat4 body = read_node_transform(in[1], e)->matrix, mirror = read_node_transform(in[4], e)->matrix;
    EXPECT_EQ(out[4]["matrix"], matrix_json(body * mirror));
    EXPECT_FALSE(out[1].contains("matrix"));
    EXPECT_FALSE(out[3].contains("rotation") || out[3].contains("scale"));
    std::vector<int> kept;
    for (const KeptTransform& k : r.kept) kept.push_back(k.node);
    EXPECT_EQ(kept, (std::vector<int>{0, 4, 7, 8}));
}

// --keep translation: each cleared node keeps E's translation exactly, and hands on its
// linear part; a node whose members are already a translation alone stays as it is.
TEST(BakeKeep, TranslationLeavesEachNodeItsTranslationOnly) {
    Document input = bake_scene_document(), baked = bake_scene_document();
    BakeOptions options;
    options.keep = BakeKeep::translation;
    const BakeResult r = bake_transforms(baked, options);
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
    const json& in = input.json["nodes"];
    const json& out = baked.json["nodes"];
    std::string e;
    const mat4 root = read_node_transform(in[0], e)->matrix, mid = read_node_transform(in[1], e)->matrix;
    EXPECT_EQ(out[0]["translation"], in[0]["translation"]);
    EXPECT_EQ(out[1]["translation"], json::array({(root * mid)[3].x - root[3].x, (root * mid)[3].y - root[3].y,
                                                  (root * mid)[3].z - root[3].z}));
    EXPECT_EQ(out[8], (json{{"name", "Morph"}, {"mesh", 4}, {"translation", {5, 0, 0}}}));  // its scale baked
    EXPECT_EQ(out[11], in[11]);  // Sparse: a translation only, handed nothing
    for (int i : {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 13})
        EXPECT_FALSE(out[i].contains("matrix") || out[i].contains("rotation") || out[i].contains("scale")) << i;
    EXPECT_EQ(out[12], in[12]);  // Spin: animated
    EXPECT_EQ(r.nodes_reduced, 3u);  // Root, Mid, Morph (Sparse and Spin stay as they were)
    EXPECT_EQ(r.nodes_cleared, 9u);  // Leaf, the mirrors, QuantTurn, Zero, Lines, UnderSpin
}

// --keep translation,rotation: T·R of each node's decomposition stays; a mesh drawn by
// rigid nodes (matrices of a rotation and a translation, whose decomposition leaves a
// scale within an ulp or two of 1) is neither rewritten nor copied for them.
TEST(BakeKeep, RigidNodesKeepTheirRotationAndTheirMesh) {
    Document input = bake_scene_document(), baked = bake_scene_document();
    const quat turns[] = {glm::normalize(quat(0.9, 0.1, -0.3, 0.2)), glm::normalize(quat(0.2, 0.7, 0.4, -0.5))};
    const int rigid[] = {3, 9};  // MirrorX and Zero draw Quad, as Leaf, UnderSpin and Elsewhere do
    for (int k : {0, 1}) {
        const mat4 m = compose(vec3(k + 1.0, -2.0, 0.5), glm::mat3_cast(turns[k]), Shear{}, vec3(1.0));
        for (Document* d : {&input, &baked}) d->json["nodes"][rigid[k]] = json{{"mesh", 0u}, {"matrix", matrix_json(m)}};
    }
    BakeOptions options;
    options.keep = BakeKeep::translation_rotation;
    const BakeResult r = bake_transforms(baked, options);
    ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
    const json& out = baked.json["nodes"];
    for (int k : {0, 1}) {
        const json& n = out[rigid[k]];
        EXPECT_EQ(n["mesh"], 0) << k;  // the original Quad, as Elsewhere (outside the scene) keeps it
        EXPECT_FALSE(n.contains("matrix") || n.contains("scale")) << n.dump();
        EXPECT_EQ(n["translation"], json::array({k + 1.0, -2.0, 0.5}));
        const quat q(n["rotation"][3].get<double>(), n["rotation"][0].get<double>(), n["rotation"][1].get<double>(),
                     n["rotation"][2].get<double>());
        EXPECT_LT(std::abs(std::abs(glm::dot(q, turns[k])) - 1.0), 1e-15) << k;
    }
    // Leaf and UnderSpin still draw copies: Root's and their own scale went into them.
    EXPECT_EQ(r.meshes_added, 3u);
    EXPECT_NE(out[2]["mesh"], 0);
    EXPECT_NE(out[13]["mesh"], 0);
}

TEST(BakeKeep, SplitsETranslationRotationAndTheRest) {
    const quat q = glm::normalize(quat(0.6, -0.2, 0.5, 0.3));
    const Shear h{0.25, -0.5, 0.125};
    const vec3 s(2.0, -0.5, 3.0), t(4.0, 5.0, -6.0);
    const mat4 e = compose(t, glm::mat3_cast(q), h, s);
    const KeepSplit none = split_for_keep(e, BakeKeep::none);
    EXPECT_FALSE(none.keeps);
    EXPECT_EQ(none.baked, e);
    const KeepSplit moved = split_for_keep(e, BakeKeep::translation);
    EXPECT_TRUE(moved.keeps);
    EXPECT_EQ(moved.kept.translation, t);
    EXPECT_EQ(moved.kept.rotation, quat(1, 0, 0, 0));
    EXPECT_EQ(mat3(moved.baked), mat3(e));
    EXPECT_EQ(moved.baked[3], vec4(0, 0, 0, 1));
    const KeepSplit rigid = split_for_keep(e, BakeKeep::translation_rotation);
    const Decomposition d = decompose(e);
    EXPECT_EQ(rigid.kept.translation, t);
    EXPECT_EQ(rigid.kept.rotation, d.quaternion);
    const mat4 hs = compose(vec3(0.0), mat3(1.0), d.shear, d.scale);  // B is H·S, to rounding
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(rigid.baked[c][k], hs[c][k], 1e-14) << c << k;
    // K·B is E, to rounding.
    const mat4 back = compose(t, glm::mat3_cast(rigid.kept.rotation), Shear{}, vec3(1.0)) * rigid.baked;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(back[c][k], e[c][k], 1e-14) << c << k;
    // A matrix with no exact T·R·H·S (a zero scale under a column that is not negligible:
    // columns (1,0,0) and (1,0,0)): K·B is still E, and no vertex moves.
    mat4 folded(1.0);
    folded[1] = vec4(1, 0, 0, 0);
    const KeepSplit f = split_for_keep(folded, BakeKeep::translation_rotation);
    const mat4 f_back = compose(f.kept.translation, glm::mat3_cast(f.kept.rotation), Shear{}, vec3(1.0)) * f.baked;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(f_back[c][k], folded[c][k], 1e-15) << "folded " << c << k;
    EXPECT_EQ(parse_bake_keep("translation,rotation"), BakeKeep::translation_rotation);
    EXPECT_EQ(parse_bake_keep("rotation"), std::nullopt);
}

// The new accessors are made on several threads and written in plan order: the document,
// its bytes and the messages are the same for every thread count.
TEST(Bake, EveryThreadCountGivesTheSameDocument) {
    Document one = bake_scene_document();
    BakeOptions options;
    options.jobs = 1;
    const BakeResult r1 = bake_transforms(one, options);
    ASSERT_TRUE(r1.ok);
    // The scene's buffer is a data URI, and so is the baked one: the dump holds the bytes.
    ASSERT_TRUE(one.held_buffers.empty());
    ASSERT_EQ(one.json["buffers"][0]["uri"].get<std::string>().rfind("data:", 0), 0u);
    for (unsigned jobs : {2u, 3u, 8u}) {
        Document many = bake_scene_document();
        options.jobs = jobs;
        const BakeResult r = bake_transforms(many, options);
        ASSERT_TRUE(r.ok) << jobs;
        EXPECT_EQ(many.json.dump(), one.json.dump()) << jobs;
        EXPECT_EQ(r.warnings, r1.warnings) << jobs;
        EXPECT_EQ(r.accessors_promoted, r1.accessors_promoted) << jobs;
    }
    EXPECT_FALSE(r1.warnings.empty());  // the scene has data that warns (zero scale, promotion)
}

// One small mesh drawn by many nodes, each under its own transform (a mirror every third
// node): thousands of accessors made at once from the same two, while the bufferViews
// grow from one to thousands. While they are made, nothing may be written into the
// document they are read from: a write that moves the bufferViews under a reader is a
// use of freed memory that the sanitizer builds report, and in a release build such a
// race made the bake fail with "bufferView 0 does not exist".
Document one_mesh_many_nodes(size_t n) {
    std::string bin(72, '\0');
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, normals[9] = {0, 0, 1, 0, 0, 1, 0, 0, 1};
    std::memcpy(bin.data(), positions, sizeof positions);
    std::memcpy(bin.data() + 36, normals, sizeof normals);
    json doc = {{"asset", {{"version", "2.0"}}},
                {"scene", 0u},
                {"scenes", json::array({{{"nodes", json::array()}}})},
                {"buffers", json::array({{{"byteLength", 72u},
                                          {"uri", "data:application/octet-stream;base64," + encode_base64(bin)}}})},
                {"bufferViews", json::array({{{"buffer", 0u}, {"byteLength", 72u}}})},
                {"accessors", json::array({{{"bufferView", 0u}, {"componentType", 5126u}, {"count", 3u}, {"type", "VEC3"},
                                            {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
                                           {{"bufferView", 0u}, {"byteOffset", 36u}, {"componentType", 5126u},
                                            {"count", 3u}, {"type", "VEC3"}}})},
                {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0u}, {"NORMAL", 1u}}}}})}}})}};
    for (size_t i = 0; i < n; ++i) {
        const double x = static_cast<double>(i);
        doc["nodes"].push_back({{"mesh", 0u}, {"translation", {x, 0.5, -x}}, {"scale", {i % 3 ? 1.0 : -1.0, 2.0, 1.0}}});
        doc["scenes"][0]["nodes"].push_back(i);
    }
    return as_read(doc, "many.gltf");
}

TEST(Bake, OneMeshUnderManyTransformsOnManyThreadsGivesTheSameDocument) {
    Document one = one_mesh_many_nodes(5000);
    BakeOptions options;
    options.jobs = 1;
    ASSERT_TRUE(bake_transforms(one, options).ok);
    // The originals are gone; the mirrored triangles share one reversed index list.
    EXPECT_EQ(one.json["accessors"].size(), 2 * 5000u + 1);
    EXPECT_EQ(one.json["meshes"].size(), 5000u);
    for (int run = 0; run < 3; ++run) {
        Document many = one_mesh_many_nodes(5000);
        options.jobs = 8;
        const BakeResult r = bake_transforms(many, options);
        ASSERT_TRUE(r.ok) << (r.errors.empty() ? "" : r.errors[0]);
        EXPECT_EQ(r.primitives_reversed, 1667u);
        EXPECT_EQ(many.json.dump(), one.json.dump());
    }
}

TEST(Bake, SceneOptionBakesOnlyThatScene) {
    Document doc = bake_scene_document();
    BakeOptions options;
    options.scene = 1;
    BakeResult r = bake_transforms(doc, options);
    ASSERT_TRUE(r.ok);
    EXPECT_FALSE(doc.json["nodes"][14].contains("translation"));
    EXPECT_EQ(doc.json["nodes"][3]["scale"], json({-1.0, 1.0, 1.0}));
    EXPECT_EQ(r.nodes_cleared, 1u);
    EXPECT_EQ(r.meshes_added, 1u);  // Quad stays for the nodes of scene 0
    options.scene = 2;
    Document again = bake_scene_document();
    r = bake_transforms(again, options);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errors, std::vector<std::string>{"--scene 2: the file has 2 scenes"});
}

// A document of one triangle (float positions at 0, 1 and 1 on the axes) drawn by the
// nodes given, as read from a file.
Document triangle_document(const json& nodes, const json& roots) {
    std::string bin;
    for (float v : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}) bin.append(reinterpret_cast<const char*>(&v), 4);
    const json doc = {{"asset", {{"version", "2.0"}}},
                      {"scenes", {{{"nodes", roots}}}},
                      {"nodes", nodes},
                      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}}}}}}},
                      {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                                      {"min", {0, 0, 0}}, {"max", {1, 1, 0}}}}},
                      {"bufferViews", {{{"buffer", 0}, {"byteLength", 36}}}},
                      {"buffers", {{{"byteLength", 36}, {"uri", "data:application/octet-stream;base64," + encode_base64(bin)}}}}};
    return as_read(doc, "t.gltf");
}

// Transforms whose product, or whose effect on the data, a float cannot hold are refused:
// written, they would be null in the matrix or the bounds and infinite in the data.
TEST(Bake, RefusesWhatOverflowsInsteadOfWritingInfinity) {
    const json huge = {1e200, 1e200, 1e200};
    Document nested = triangle_document({{{"scale", huge}, {"children", {1}}}, {{"scale", huge}}}, {0});
    BakeResult r = bake_transforms(nested, BakeOptions{});
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errors, std::vector<std::string>{
                            "nodes[1]: its transform times those above it overflows (not finite), which cannot be baked"});

    for (bool whole : {false, true}) {
        Document drawn = triangle_document({{{"scale", huge}, {"mesh", 0}}}, {0});
        BakeOptions options;
        options.whole_accessors = whole;
        r = bake_transforms(drawn, options);
        EXPECT_FALSE(r.ok);
        EXPECT_EQ(r.errors, std::vector<std::string>{"nodes[0]: meshes[0].primitives[0].attributes.POSITION: accessors[0] "
                                                     "element 1 does not fit a float once transformed, which cannot be baked"})
            << whole;
    }
    // Large, and still a float: baked.
    Document large = triangle_document({{{"scale", {1e30, 1, 1}}, {"mesh", 0}}}, {0});
    r = bake_transforms(large, BakeOptions{});
    ASSERT_TRUE(r.ok) << r.errors[0];
    EXPECT_EQ(large.json["accessors"][0]["max"], json({1e30f, 1.0, 0.0}));
}

// A child index written -0 is node 0, for the node graph and for what its parent pushes
// down (before, the graph took it and the parent's transform was dropped on the way).
TEST(Bake, AChildWrittenMinusZeroTakesItsParentsTransform) {
    Document doc = triangle_document(json::array(), {1});
    doc.json["nodes"] = json::parse(R"([{"mesh": 0}, {"translation": [1, 2, 3], "children": [-0]}])");
    const BakeResult r = bake_transforms(doc, BakeOptions{});
    ASSERT_TRUE(r.ok) << r.errors[0];
    EXPECT_EQ(r.meshes_baked, 1u);
    EXPECT_EQ(doc.json["accessors"][0]["min"], json({1.0, 2.0, 3.0}));
    EXPECT_EQ(doc.json["nodes"][1], json::parse(R"({"children": [0]})"));
}

// Messages name the node that draws a primitive, the input's mesh and the member at
// fault, on the planning side and on the worker side alike.
TEST(Bake, MessagesNameThePlaceInTheInput) {
    auto errors_for = [](const json& primitive, const json& scale) {
        Document doc = triangle_document({{{"name", "Leg"}, {"scale", scale}, {"mesh", 1}}}, {0});
        doc.json["meshes"].push_back({{"primitives", {primitive}}});
        doc.json["accessors"].push_back({{"bufferView", 0u}, {"componentType", 5126u}, {"count", 4u}, {"type", "VEC2"}});
        return bake_transforms(doc, BakeOptions{}).errors;
    };
    const json plain = {2, 2, 2}, mirrored = {-1, 1, 1};
    const std::string at = "nodes[0] \"Leg\": meshes[1].primitives[0]";
    const std::vector<std::tuple<json, json, std::string>> cases = {
        {json::parse(R"({"attributes": 3})"), plain, ": attributes are required"},
        {json::parse(R"({"attributes": {"POSITION": 7}})"), plain, ".attributes.POSITION: not an accessor index"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "targets": 3})"), plain, ".targets: not an array"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "targets": [{"POSITION": 0}, 5]})"), plain,
         ".targets[1]: not an object"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "targets": [{"NORMAL": 9}]})"), plain,
         ".targets[0].NORMAL: not an accessor index"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "indices": 9})"), mirrored, ".indices: not an accessor index"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "mode": "x"})"), mirrored, ".mode: not an integer"},
        {json::parse(R"({"attributes": {"NORMAL": 0}})"), mirrored, ": a primitive without indices needs POSITION"},
        {json::parse(R"({"attributes": {"POSITION": 1}})"), plain,
         ".attributes.POSITION: accessors[1] has 2 components, POSITION needs 3"},
        {json::parse(R"({"attributes": {"POSITION": 0}, "targets": [{"TANGENT": 1}]})"), plain,
         ".targets[0].TANGENT: accessors[1] has 2 components, target TANGENT needs 3"},
    };
    for (const auto& [primitive, scale, message] : cases)
        EXPECT_EQ(errors_for(primitive, scale), std::vector<std::string>{at + message}) << primitive.dump();
}

}  // namespace
}  // namespace shrt
