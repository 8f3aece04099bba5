// shrt apply's glTF change: a root per scene carrying M, checked against world matrices
// walked independently, and the rule for reusing an identity root, case by case.
#include <gtest/gtest.h>

#include "gltf/node_transform.hpp"
#include "math/compose.hpp"
#include "math/euler.hpp"
#include "math/quaternion.hpp"
#include "ops/apply_root.hpp"
#include "test_support.hpp"
#include "world_walk.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

std::vector<mat4> world_matrices(const json& doc) { return test::walk_world_matrices(doc); }

const char* kScene = R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"name": "Main", "nodes": [0, 2]}],
  "nodes": [
    {"name": "Body", "children": [1], "matrix": [0,1,0,0, -1,0,0,0, 0,0,1,0, 2,0,0,1]},
    {"name": "Arm", "mesh": 0, "translation": [0, 3, 0]},
    {"name": "Lamp", "scale": [1, 2, 1]},
    {"name": "Orphan"}
  ],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
  "x_unknown": {"kept": [1, 2.5, null]}
})";

mat4 sample_transform() {
    return compose(vec3(1, 2, 3), euler_to_matrix(Sequence{{0, 1, 2}}, Frame::extrinsic, vec3(0, 0, 90), AngleUnit::degrees),
                   Shear{}, vec3(2.0));
}

TEST(ApplyRoot, NewRootCarriesTheTransformAboveTheFormerRoots) {
    json doc = json::parse(kScene);
    const json before = doc;
    const std::vector<mat4> world_before = world_matrices(doc);
    const mat4 m = sample_transform();
    ApplyRootResult r = apply_root(doc, m);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.added, 1u);
    EXPECT_EQ(r.reused, 0u);
    EXPECT_FALSE(r.split);
    EXPECT_EQ(r.carriers, std::vector<int>{4});
    ASSERT_EQ(doc["nodes"].size(), 5u);
    const json& root = doc["nodes"][4];
    EXPECT_EQ(root["translation"], json({1.0, 2.0, 3.0}));
    EXPECT_EQ(root["scale"], json({2.0, 2.0, 2.0}));
    EXPECT_EQ(root["rotation"][2].get<double>(), root["rotation"][3].get<double>());  // 90° about z, exactly
    EXPECT_EQ(root["children"], json({0, 2}));
    EXPECT_EQ(doc["scenes"][0].dump(), R"({"name":"Main","nodes":[4]})");
    // Nothing else changed, byte for byte.
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(doc["nodes"][i].dump(), before["nodes"][i].dump());
    json rest = doc, rest_before = before;
    for (json* j : {&rest, &rest_before}) j->erase("nodes"), j->erase("scenes");
    EXPECT_EQ(rest.dump(), rest_before.dump());
    // Every node of the scene moved by M, the orphan not at all.
    const std::vector<mat4> world_after = world_matrices(doc);
    for (int i : {0, 1, 2}) EXPECT_LT(test::max_abs_diff<4>(world_after[i], m * world_before[i]), 1e-15) << i;
    EXPECT_EQ(world_after[3], world_before[3]);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0], "nodes[3] is in no scene; left as it was");
}

// glTF requires node matrices to be TRS: a shear takes two TRS nodes, exactly.
TEST(ApplyRoot, ShearedTransformTakesTwoTrsNodesAndAMirrorOne) {
    json doc = json::parse(kScene);
    const std::vector<mat4> world_before = world_matrices(doc);
    const mat4 sheared = compose(vec3(0, 1, 0), euler_to_matrix(Sequence{{2, 1, 0}}, Frame::extrinsic, vec3(10, 20, 30),
                                                                AngleUnit::degrees),
                                 Shear{0.5, -0.25, 0.125}, vec3(2, -1, 0.5));
    ApplyRootResult r = apply_root(doc, sheared);
    ASSERT_TRUE(r.ok);
    EXPECT_TRUE(r.split);
    EXPECT_EQ(r.added, 2u);
    EXPECT_EQ(r.carriers, std::vector<int>{4});
    ASSERT_EQ(doc["nodes"].size(), 6u);
    EXPECT_EQ(doc["nodes"][4]["children"], json({5}));
    EXPECT_EQ(doc["nodes"][5]["children"], json({0, 2}));
    for (int i : {4, 5}) {
        EXPECT_FALSE(doc["nodes"][i].contains("matrix"));
        std::string error;
        EXPECT_TRUE(read_node_transform(doc["nodes"][i], error)->has_trs) << i;
    }
    EXPECT_EQ(doc["nodes"][5].size(), 2u);  // a rotation and the children only
    const std::vector<mat4> world_after = world_matrices(doc);
    for (int i : {0, 1, 2}) EXPECT_LT(test::max_abs_diff<4>(world_after[i], sheared * world_before[i]), 1e-14) << i;

    json mirrored = json::parse(kScene);
    r = apply_root(mirrored, compose(vec3(0.0), mat3(1.0), Shear{}, vec3(1, 1, -1)));
    ASSERT_TRUE(r.ok);
    EXPECT_FALSE(r.split);
    EXPECT_EQ(mirrored["nodes"][4].dump(), R"({"scale":[1.0,1.0,-1.0],"children":[0,2]})");

    // Shear within the tolerance is TRS (losing at most the tolerance).
    json slight = json::parse(kScene);
    r = apply_root(slight, compose(vec3(0.0), mat3(1.0), Shear{1e-9, 0, 0}, vec3(1.0)));
    EXPECT_FALSE(r.split);
    EXPECT_EQ(slight["nodes"][4].dump(), R"({"children":[0,2]})");

    // A free identity root takes the inner part.
    json reuse = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "Root", "children": [1]}, {"mesh": 0}]})");
    r = apply_root(reuse, sheared);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.reused, 1u);
    EXPECT_EQ(r.added, 1u);
    EXPECT_EQ(reuse["scenes"][0].dump(), R"({"nodes":[2]})");
    EXPECT_EQ(reuse["nodes"][2]["children"], json({0}));
    EXPECT_LT(test::max_abs_diff<4>(world_matrices(reuse)[1], sheared), 1e-14);

    json refused = json::parse(kScene);
    const json before = refused;
    mat4 projective(1.0);
    projective[2][3] = 0.5;
    r = apply_root(refused, projective);
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errors, std::vector<std::string>{"the transform is not affine (bottom row 0 0 0.5 1): a glTF node "
                                                 "cannot carry it"});
    EXPECT_EQ(refused, before);
}

TEST(ApplyRoot, ReusesASingleIdentityRootThatNothingReferences) {
    json doc = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
        "nodes": [{"name": "Root", "children": [1], "extras": {"a": 1}}, {"mesh": 0}]})");
    const mat4 m = sample_transform();
    ApplyRootResult r = apply_root(doc, m);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.reused, 1u);
    EXPECT_EQ(r.added, 0u);
    EXPECT_EQ(r.carriers, std::vector<int>{0});
    ASSERT_EQ(doc["nodes"].size(), 2u);
    EXPECT_EQ(doc["scenes"][0].dump(), R"({"nodes":[0]})");
    // Members kept in order; the transform goes at the end when there was none.
    std::vector<std::string> keys;
    for (auto it = doc["nodes"][0].begin(); it != doc["nodes"][0].end(); ++it) keys.push_back(it.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"name", "children", "extras", "translation", "rotation", "scale"}));
    EXPECT_LT(test::max_abs_diff<4>(world_matrices(doc)[1], m), 1e-15);

    // An identity written out (matrix or default TRS) is replaced where it stood.
    json written = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
        "nodes": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1], "name": "R"}]})");
    r = apply_root(written, compose(vec3(5, 0, 0), mat3(1.0), Shear{}, vec3(1.0)));
    EXPECT_EQ(r.reused, 1u);
    EXPECT_EQ(written["nodes"][0].dump(), R"({"translation":[5.0,0.0,0.0],"name":"R"})");
}

// Each way a single root is disqualified: it draws or carries something, it is not the
// identity, or something else refers to it.
TEST(ApplyRoot, DoesNotReuseARootThatIsNotFree) {
    struct Case {
        const char* node0;
        const char* extra;  // more top-level members
        const char* why;
    } cases[] = {
        {R"({"mesh": 0})", "", "has mesh"},
        {R"({"camera": 0})", "", "has camera"},
        {R"({"skin": 0})", "", "has skin"},
        {R"({"weights": [0.5]})", "", "has weights"},
        {R"({"extensions": {"KHR_lights_punctual": {"light": 0}}})", "", "has extensions"},
        {R"({"extensions": {}})", "", "has extensions"},
        {R"({"translation": [0, 0, 1e-300]})", "", "has a transform"},
        {R"({"scale": [1, 1, -1]})", "", "has a transform"},
        {R"({})", R"(, "animations": [{"channels": [{"sampler": 0, "target": {"node": 0, "path": "weights"}}]}])",
         "is animated"},
        {R"({})", R"(, "skins": [{"joints": [1, 0]}])", "is a skin joint or skeleton"},
        {R"({})", R"(, "skins": [{"joints": [1], "skeleton": 0}])", "is a skin joint or skeleton"},
        {R"({"children": [1]})", R"(, "animations": [{"channels": [{"target": {"path": "pointer",
            "extensions": {"KHR_animation_pointer": {"pointer": "/nodes/0/extensions/KHR_lights_punctual"}}}}]}])",
         "is named by a JSON pointer"},
        {R"({})", R"(, "extras": {"ref": "/nodes/0"})", "is named by a JSON pointer"},
    };
    for (const Case& c : cases) {
        std::string text = std::string(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [)") + c.node0 +
                           R"(, {"extensions": {"MSFT_lod": {"ids": [2]}}}, {}]})";
        text.insert(text.size() - 1, c.extra);
        json doc = json::parse(text);
        if (!doc["nodes"][0].contains("children")) doc["nodes"][0]["children"] = json::array();
        EXPECT_EQ(free_identity_root(doc, 0), c.why) << c.node0 << c.extra;
        ApplyRootResult r = apply_root(doc, sample_transform());
        EXPECT_TRUE(r.ok) << c.node0 << c.extra;
        EXPECT_EQ(r.added, 1u) << c.node0 << c.extra;
        EXPECT_EQ(r.carriers, std::vector<int>{3}) << c.node0 << c.extra;
        EXPECT_EQ(doc["nodes"][3]["children"], json({0})) << c.node0 << c.extra;
    }
    json lod = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [2]}],
        "nodes": [{"extensions": {"MSFT_lod": {"ids": [2]}}}, {}, {}]})");
    EXPECT_EQ(free_identity_root(lod, 2), "is in an MSFT_lod list");
    // "/nodes/10" and "/nodes/1x" do not name node 1.
    json pointers = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [1]}],
        "nodes": [{}, {}], "extras": ["/nodes/10", "/nodes/1x/y", "nodes/1"]})");
    EXPECT_EQ(free_identity_root(pointers, 1), "");
    // Two roots: never reused, even when both are free.
    json two = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0, 1]}], "nodes": [{}, {}]})");
    EXPECT_EQ(apply_root(two, sample_transform()).added, 1u);
}

TEST(ApplyRoot, EachSceneGetsItsRootAndScenesWithTheSameRootsShareOne) {
    json doc = json::parse(R"({"asset": {"version": "2.0"},
        "scenes": [{"nodes": [0, 1]}, {"nodes": [2]}, {"name": "again", "nodes": [0, 1]}, {"name": "empty"},
                   {"nodes": []}, {"nodes": [2]}],
        "nodes": [{"mesh": 0}, {"mesh": 0}, {"children": [3]}, {"mesh": 0}]})");
    const mat4 m = sample_transform();
    ApplyRootResult r = apply_root(doc, m);
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.carriers, (std::vector<int>{4, 2, 4, -1, -1, 2}));
    EXPECT_EQ(r.added, 1u);
    EXPECT_EQ(r.reused, 1u);
    EXPECT_EQ(doc["scenes"].dump(),
              R"([{"nodes":[4]},{"nodes":[2]},{"name":"again","nodes":[4]},{"name":"empty"},{"nodes":[]},{"nodes":[2]}])");
    std::vector<mat4> world = world_matrices(doc);
    for (int i : {0, 1, 3}) EXPECT_LT(test::max_abs_diff<4>(world[i], m), 1e-15) << i;
    EXPECT_TRUE(r.warnings.empty());
}

TEST(ApplyRoot, RefusesScenesThatShareSomeRootsAndInvalidGraphs) {
    json overlap = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0, 1]}, {"nodes": [1, 2]}],
        "nodes": [{}, {}, {}]})");
    const json before = overlap;
    ApplyRootResult r = apply_root(overlap, sample_transform());
    EXPECT_FALSE(r.ok);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0], "scenes[1]: shares root node 1 with scenes[0] but not all its roots; one new root cannot "
                           "be the parent of it in both");
    EXPECT_EQ(overlap, before);

    json twice = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0, 0]}], "nodes": [{}]})");
    r = apply_root(twice, sample_transform());
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errors, std::vector<std::string>{"scenes[0].nodes: lists node 0 twice"});

    json cycle = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}],
        "nodes": [{}, {"children": [2]}, {"children": [1]}]})");
    r = apply_root(cycle, sample_transform());
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errors.size(), 2u);
    EXPECT_EQ(cycle["nodes"].size(), 3u);
}

TEST(ApplyRoot, NoScenesLeavesTheDocumentAsItWas) {
    for (const char* text : {R"({"asset": {"version": "2.0"}, "nodes": [{}, {"mesh": 0}]})",
                             R"({"asset": {"version": "2.0"}, "scenes": [], "nodes": [{}]})"}) {
        json doc = json::parse(text);
        const json before = doc;
        ApplyRootResult r = apply_root(doc, sample_transform());
        EXPECT_TRUE(r.ok);
        EXPECT_EQ(doc, before);
        EXPECT_EQ(r.warnings,
                  std::vector<std::string>{"no scenes: nothing to apply the transform to; the document is written unchanged"});
    }
    json many = json::parse(R"({"asset": {"version": "2.0"}, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}]})");
    for (int i = 0; i < 12; ++i) many["nodes"].push_back(json::object());
    ApplyRootResult r = apply_root(many, sample_transform());
    EXPECT_EQ(r.warnings, std::vector<std::string>{"12 nodes are in no scene (nodes[1], nodes[2], nodes[3], nodes[4], "
                                                   "nodes[5], nodes[6], nodes[7], nodes[8], nodes[9], nodes[10], ...); "
                                                   "left as they were"});
}

}  // namespace
}  // namespace shrt
