#include <gtest/gtest.h>

#include "gltf/node_graph.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

NodeGraph graph(const char* text) { return build_node_graph(json::parse(text)); }

TEST(NodeGraph, ForestOrderHasParentsFirst) {
    NodeGraph g = graph(R"({"nodes": [{"children": [2]}, {}, {"children": [3]}, {}]})");
    EXPECT_TRUE(g.problems.empty());
    EXPECT_EQ(g.parent, (std::vector<int>{-1, -1, 0, 2}));
    EXPECT_EQ(g.order, (std::vector<int>{0, 2, 3, 1}));
}

TEST(NodeGraph, CycleIsReportedAndLeftOut) {
    NodeGraph g = graph(R"({"nodes": [{}, {"children": [2]}, {"children": [1]}]})");
    EXPECT_EQ(g.order, (std::vector<int>{0}));
    EXPECT_EQ(g.in_cycle, (std::vector<bool>{false, true, true}));
    EXPECT_EQ(g.problems, (std::vector<std::string>{"nodes[1]: in a cycle, or below one",
                                                    "nodes[2]: in a cycle, or below one"}));
}

TEST(NodeGraph, SelfChildAndTwoParents) {
    NodeGraph g = graph(R"({"nodes": [{"children": [0]}, {"children": [2]}, {}, {"children": [2]}]})");
    EXPECT_EQ(g.problems, (std::vector<std::string>{"nodes[0]: is its own child", "nodes[3]: child 2 already has parent 1"}));
    EXPECT_EQ(g.parent[2], 1);
}

TEST(NodeGraph, BadIndicesAndTypes) {
    NodeGraph g = graph(R"({"nodes": [{"children": [5, -1, "x", 1.5]}, {"children": 3}, 7]})");
    EXPECT_EQ(g.problems, (std::vector<std::string>{
                              "nodes[0].children[0]: 5 is not a node index", "nodes[0].children[1]: -1 is not a node index",
                              "nodes[0].children[2]: \"x\" is not a node index",
                              "nodes[0].children[3]: 1.5 is not a node index", "nodes[1].children: not an array",
                              "nodes[2]: not an object"}));
}

TEST(NodeGraph, SceneRootsMustBeRoots) {
    NodeGraph g = graph(R"({"scenes": [{"nodes": [0, 1, 9]}], "nodes": [{"children": [1]}, {}]})");
    EXPECT_EQ(g.problems, (std::vector<std::string>{"scenes[0].nodes[1]: node 1 is not a root (its parent is 0)",
                                                    "scenes[0].nodes[2]: 9 is not a node index"}));
}

TEST(NodeGraph, LongChainDoesNotRecurse) {
    json doc;
    const int n = 200000;
    for (int i = 0; i < n; ++i) doc["nodes"].push_back(i + 1 < n ? json{{"children", {i + 1}}} : json::object());
    NodeGraph g = build_node_graph(doc);
    EXPECT_TRUE(g.problems.empty());
    EXPECT_EQ(g.order.size(), static_cast<size_t>(n));
    EXPECT_EQ(g.order.back(), n - 1);
}

}  // namespace
}  // namespace shrt
