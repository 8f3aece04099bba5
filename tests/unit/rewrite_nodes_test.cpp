// shrt rewrite's document change, checked against an independent world-matrix walk.
#include <gtest/gtest.h>

#include "gltf/node_graph.hpp"
#include "gltf/node_transform.hpp"
#include "math/compose.hpp"
#include "math/euler.hpp"
#include "math/quaternion.hpp"
#include "ops/rewrite_nodes.hpp"
#include "test_support.hpp"
#include "world_walk.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

json matrix_json(const mat4& m) {
    json a = json::array();
    for (int i = 0; i < 16; ++i) a.push_back(m[i / 4][i % 4]);
    return a;
}

std::vector<mat4> world_matrices(const json& doc) { return test::walk_world_matrices(doc); }

RewriteOptions tree_options(ShearPolicy shear, RewriteTarget to = RewriteTarget::trs) {
    RewriteOptions o;
    o.shear = shear;
    o.to = to;
    return o;
}

// clear_transform is with_transform(node, {}) done in place, whatever the order of members.
TEST(NodeTransform, ClearTransformLeavesWhatWithTransformLeaves) {
    const std::vector<json> nodes = {
        json::parse(R"({"name":"a","translation":[1,2,3],"rotation":[0,0,0,1],"scale":[2,2,2],"mesh":0})"),
        json::parse(R"({"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,4,5,6,1],"children":[1,2]})"),
        json::parse(R"({"translation":[1,2,3],"name":"split","scale":[2,2,2],"extras":{"k":1}})"),
        json::parse(R"({"name":"none","mesh":3})"),
        json::parse(R"({"scale":[1,1,1]})"),
        json::parse(R"({})"),
    };
    for (const json& node : nodes) {
        json cleared = node;
        clear_transform(cleared);
        EXPECT_EQ(cleared.dump(), with_transform(node, json::object()).dump()) << node.dump();
    }
}

TEST(RewriteNodes, MatrixBecomesTrsWithDefaultsLeftOutExactly) {
    json doc = json::parse(R"({"nodes": [
        {"name": "a", "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0.000005,0,0,1], "mesh": 0},
        {"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]},
        {"matrix": [0,2,0,0, -2,0,0,0, 0,0,2,0, 1,2,3,1]}]})");
    RewriteResult r = rewrite_nodes(doc, tree_options(ShearPolicy::keep));
    ASSERT_TRUE(r.ok);
    EXPECT_EQ(r.changed, 3u);
    // Member order kept: the transform takes the matrix's place.
    EXPECT_EQ(doc["nodes"][0].dump(), R"({"name":"a","translation":[5e-06,0.0,0.0],"mesh":0})");
    EXPECT_EQ(doc["nodes"][1].dump(), "{}");
    const json& n2 = doc["nodes"][2];
    EXPECT_EQ(n2["translation"], json({1.0, 2.0, 3.0}));
    EXPECT_EQ(n2["scale"], json({2.0, 2.0, 2.0}));
    EXPECT_EQ(n2["rotation"][3].get<double>(), n2["rotation"][2].get<double>());  // 90° about z, exactly
}

TEST(RewriteNodes, ShearPolicies) {
    const char* text = R"({"nodes": [{"matrix": [1,0,0,0, 0.5,1,0,0, 0,0,1,0, 0,0,0,1], "mesh": 0}]})";
    json keep = json::parse(text);
    RewriteResult k = rewrite_nodes(keep, tree_options(ShearPolicy::keep));
    EXPECT_TRUE(k.ok);
    EXPECT_EQ(keep, json::parse(text));
    ASSERT_EQ(k.warnings.size(), 1u);
    EXPECT_EQ(k.warnings[0], "nodes[0]: shear xy=0.5 xz=0 yz=0 kept as matrix (--shear split makes it exact TRS)");

    json refuse = json::parse(text);
    RewriteResult e = rewrite_nodes(refuse, tree_options(ShearPolicy::error));
    EXPECT_FALSE(e.ok);
    EXPECT_EQ(e.errors.at(0), "nodes[0]: shear xy=0.5 xz=0 yz=0 cannot be TRS (--shear error)");

    json drop = json::parse(text);
    RewriteResult d = rewrite_nodes(drop, tree_options(ShearPolicy::drop));
    EXPECT_TRUE(d.ok);
    EXPECT_EQ(drop["nodes"][0].dump(), R"({"mesh":0})");
    EXPECT_EQ(d.warnings.at(0), "nodes[0]: shear xy=0.5 xz=0 yz=0 dropped, error 0.5");
}

// --shear split on random sheared nodes in a hierarchy: every original node's world
// matrix is unchanged to 1e-12 relative, and no matrix is left.
TEST(RewriteNodes, SplitKeepsEveryWorldMatrix) {
    const uint64_t seed = 0x5eed0008;
    SCOPED_TRACE(test::seed_note(seed));
    test::Random rnd(seed);
    for (int trial = 0; trial < 200; ++trial) {
        json doc;
        const int n = 6;
        for (int i = 0; i < n; ++i) {
            vec3 s(rnd.log_uniform(0.1, 10), rnd.log_uniform(0.1, 10), rnd.log_uniform(0.1, 10));
            if (rnd.coin()) s[rnd.integer(0, 2)] *= -1;
            Shear h{rnd.uniform(-2, 2), rnd.uniform(-2, 2), rnd.uniform(-2, 2)};
            vec3 t(rnd.uniform(-5, 5), rnd.uniform(-5, 5), rnd.uniform(-5, 5));
            json node = {{"name", "n" + std::to_string(i)}, {"matrix", matrix_json(compose(t, rnd.rotation_matrix(), h, s))}};
            if (i + 1 < n && i != 2) node["children"] = {i + 1};
            if (i % 2 == 0) node["mesh"] = 0;
            doc["nodes"].push_back(node);
        }
        std::vector<mat4> before = world_matrices(doc);
        RewriteResult r = rewrite_nodes(doc, tree_options(ShearPolicy::split));
        ASSERT_TRUE(r.ok);
        ASSERT_EQ(r.added, static_cast<size_t>(n));
        std::vector<mat4> after = world_matrices(doc);
        for (int i = 0; i < n; ++i) {
            const json& node = doc["nodes"][i];
            ASSERT_FALSE(node.contains("matrix"));
            ASSERT_FALSE(node.contains("mesh")) << "the mesh moves to the split child";
            // What node i drew is now drawn by its split child, with node i's old world matrix.
            int child = node["children"][0].get<int>();
            ASSERT_GE(child, n);
            EXPECT_EQ(doc["nodes"][child].contains("mesh"), i % 2 == 0);
            double rel = static_cast<double>(test::max_abs_diff<4>(after[child], before[i]) /
                                             std::max<test::ld>(1, test::max_abs<4>(before[i])));
            ASSERT_LE(rel, 1e-12) << "trial " << trial << " node " << i;
        }
    }
}

TEST(RewriteNodes, SplitLeavesJointsAndAnimatedNodes) {
    json doc = json::parse(R"({"nodes": [{"matrix": [1,0,0,0, 0.5,1,0,0, 0,0,1,0, 0,0,0,1]}],
                               "skins": [{"joints": [0]}]})");
    RewriteResult r = rewrite_nodes(doc, tree_options(ShearPolicy::split));
    EXPECT_TRUE(doc["nodes"][0].contains("matrix"));
    EXPECT_EQ(r.added, 0u);
    EXPECT_NE(r.warnings.at(0).find("a skin joint"), std::string::npos);
}

TEST(RewriteNodes, ToMatrixKeepsAnimatedSingularAndNonFiniteTrs) {
    json doc = json::parse(R"({"nodes": [{"translation": [1,2,3]}, {"rotation": [0,0,0,1]}, {"scale": [1,0,1]}, {},
        {"rotation": [0, 0, 0.7e308, 0.7]}],
        "animations": [{"channels": [{"target": {"node": 1, "path": "rotation"}, "sampler": 0}], "samplers": []}]})");
    RewriteResult r = rewrite_nodes(doc, tree_options(ShearPolicy::keep, RewriteTarget::matrix));
    EXPECT_EQ(doc["nodes"][0].dump(), R"({"matrix":[1.0,0.0,0.0,0.0,0.0,1.0,0.0,0.0,0.0,0.0,1.0,0.0,1.0,2.0,3.0,1.0]})");
    EXPECT_TRUE(doc["nodes"][1].contains("rotation"));
    EXPECT_TRUE(doc["nodes"][2].contains("scale"));
    EXPECT_EQ(doc["nodes"][3].dump(), "{}");
    // A quaternion that long overflows the matrix: nulls would make invalid glTF.
    EXPECT_EQ(doc["nodes"][4].dump(), R"({"rotation":[0,0,7e+307,0.7]})");
    ASSERT_EQ(r.warnings.size(), 3u);
    EXPECT_EQ(r.warnings[2], "nodes[4]: its TRS makes a matrix that is not finite, keeps TRS");
}

TEST(RewriteNodes, ToMatrixRemovesTrsBesideAMatrix) {
    json doc = json::parse(R"({"nodes": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 4,0,0,1], "scale": [2,2,2]}]})");
    RewriteResult r = rewrite_nodes(doc, tree_options(ShearPolicy::keep, RewriteTarget::matrix));
    EXPECT_EQ(doc["nodes"][0].dump(), R"({"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,4,0,0,1]})");
    EXPECT_EQ(r.warnings.at(0), "nodes[0]: had both matrix and TRS; the TRS members were removed");
}

TEST(RewriteNodes, ExtrasRecordTheDecompositionAndKeepOtherExtras) {
    json doc = json::parse(R"({"nodes": [{"matrix": [1,0,0,0, 0,0,1,0, 0,-1,0,0, 0,0,0,1], "extras": {"mine": [null, {}]}},
                                         {"extras": "text"}]})");
    RewriteOptions o = tree_options(ShearPolicy::keep);
    o.extras = true;
    RewriteResult r = rewrite_nodes(doc, o);
    const json& extras = doc["nodes"][0]["extras"];
    EXPECT_EQ(extras["mine"], json::parse("[null, {}]"));
    EXPECT_EQ(extras["shrt"]["order"], json({"xyz"}));
    EXPECT_EQ(extras["shrt"]["unit"], "deg");
    EXPECT_EQ(extras["shrt"]["euler"]["xyz"], json({90.0, 0.0, 0.0}));
    EXPECT_EQ(doc["nodes"][1]["extras"], "text");
    EXPECT_EQ(r.warnings.at(0), "nodes[1]: extras is not an object; decomposition not recorded");
}

TEST(RewriteNodes, RefusesBadGraphsAndMembers) {
    json cycle = json::parse(R"({"nodes": [{"children": [1]}, {"children": [0]}]})");
    EXPECT_FALSE(rewrite_nodes(cycle, tree_options(ShearPolicy::keep)).ok);
    json bad = json::parse(R"({"nodes": [{"matrix": [1,2,3]}]})");
    RewriteResult r = rewrite_nodes(bad, tree_options(ShearPolicy::keep));
    EXPECT_FALSE(r.ok);
    EXPECT_EQ(r.errors.at(0), "nodes[0].matrix: expected an array of 16 numbers");
    json projective = json::parse(R"({"nodes": [{"matrix": [1,0,0,0, 0,1,0,0, 0,0,1,1, 0,0,0,1]}]})");
    EXPECT_FALSE(rewrite_nodes(projective, tree_options(ShearPolicy::keep)).ok);
}

}  // namespace
}  // namespace shrt
