// --nodes SELECTOR: items, globs, subtrees; and rewrite limited to them, the text path
// agreeing with the tree path.
#include <gtest/gtest.h>

#include "gltf/node_selector.hpp"
#include "ops/rewrite_nodes.hpp"

namespace shrt {
namespace {

using json = nlohmann::ordered_json;

TEST(NodeSelector, ItemsAreIndicesOrGlobs) {
    std::string error;
    std::optional<NodeSelector> s = parse_node_selector("3,Arm*,?and,007,99999999999999999999999", error);
    ASSERT_TRUE(s) << error;
    EXPECT_EQ(s->indices, (std::vector<size_t>{3, 7, SIZE_MAX}));
    EXPECT_EQ(s->globs, (std::vector<std::string>{"Arm*", "?and"}));
    EXPECT_TRUE(s->matches(3, std::nullopt));
    EXPECT_TRUE(s->matches(5, "Arm.L"));
    EXPECT_TRUE(s->matches(6, "Hand"));
    EXPECT_FALSE(s->matches(6, "Hands"));
    EXPECT_FALSE(s->matches(4, std::nullopt));
    EXPECT_FALSE(parse_node_selector("a,,b", error));
    EXPECT_EQ(error, "empty item in 'a,,b'");
    EXPECT_FALSE(parse_node_selector("", error));
    EXPECT_FALSE(parse_node_selector("a,", error));
}

TEST(NodeSelector, GlobsMatchWholeNamesByCharacter) {
    EXPECT_TRUE(glob_match("*", ""));
    EXPECT_TRUE(glob_match("Arm*", "Arm"));
    EXPECT_TRUE(glob_match("*.L", "Arm.upper.L"));
    EXPECT_FALSE(glob_match("*.L", "Arm.L.R"));
    EXPECT_TRUE(glob_match("a*b*c", "aXXbYYbZc"));
    EXPECT_FALSE(glob_match("a*b*c", "aXXbYY"));
    EXPECT_TRUE(glob_match("?", "\xC3\xA9"));    // é: one character of two bytes
    EXPECT_FALSE(glob_match("??", "\xC3\xA9"));
    EXPECT_TRUE(glob_match("B?dy", "B\xC3\xB6" "dy"));
    EXPECT_FALSE(glob_match("arm", "Arm"));      // case matters, as in names
    EXPECT_TRUE(glob_match("**a", "ba"));
    // No blow-up on patterns of many stars against a long name that does not match.
    EXPECT_FALSE(glob_match(std::string(60, '*') + "x", std::string(10000, 'a')));
}

TEST(NodeSelector, SubtreesFollowTheGraph) {
    // 0 → 1 → 2, 3 alone, 4 → 5
    json doc = {{"asset", {{"version", "2.0"}}},
                {"nodes", {{{"children", {1}}}, {{"children", {2}}}, json::object(), json::object(), {{"children", {5}}},
                           json::object()}}};
    NodeGraph graph = build_node_graph(json::parse(doc.dump()));
    EXPECT_EQ(selected_subtrees(graph, {false, true, false, false, true, false}),
              (std::vector<bool>{false, true, true, false, true, true}));
}

// A chain Root (matrix) → Arm (matrix) → Hand (matrix), and Other (matrix).
json chain() {
    auto translate = [](double x) { return json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, x, 0, 0, 1}); };
    return json::parse(json{{"asset", {{"version", "2.0"}}},
                            {"nodes",
                             {{{"name", "Root"}, {"children", {1}}, {"matrix", translate(1)}},
                              {{"name", "Arm"}, {"children", {2}}, {"matrix", translate(2)}},
                              {{"name", "Hand"}, {"matrix", translate(3)}},
                              {{"name", "Other"}, {"matrix", translate(4)}}}}}
                           .dump());
}

TEST(NodeSelector, RewriteChangesOnlyTheSelectedSubtrees) {
    json doc = chain();
    RewriteOptions options;
    std::string error;
    options.nodes = parse_node_selector("Arm", error);
    RewriteResult r = rewrite_nodes(doc, options);
    EXPECT_TRUE(r.ok);
    EXPECT_EQ(r.changed, 2u);
    EXPECT_TRUE(doc["nodes"][0].contains("matrix"));
    EXPECT_EQ(doc["nodes"][1]["translation"], json::parse("[2.0, 0.0, 0.0]"));
    EXPECT_EQ(doc["nodes"][2]["translation"], json::parse("[3.0, 0.0, 0.0]"));
    EXPECT_TRUE(doc["nodes"][3].contains("matrix"));

    json none = chain();
    options.nodes = parse_node_selector("Foot*,9", error);
    RewriteResult n = rewrite_nodes(none, options);
    EXPECT_FALSE(n.ok);
    EXPECT_TRUE(n.nothing_selected);
    EXPECT_EQ(n.errors, std::vector<std::string>{"--nodes: 'Foot*,9' matches no node"});
    EXPECT_EQ(none, chain());
}

}  // namespace
}  // namespace shrt
